#include "vision/stereo_object_finders.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace rigidcal::vision {
namespace {

/// One object's largest component of its colour in each eye.
struct StereoBlob {
  MaskComponent left, right;
};

constexpr double kRadiusTolerance = 0.1;
constexpr double kMinVisibleLimb = 0.3;

void CheckInputs(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8, const RectifiedStereo& stereo,
                 const char* what) {
  if (const std::string why = stereo.WhyInvalid(); !why.empty()) {
    throw std::invalid_argument(std::string(what) + ": " + why);
  }
  for (const cv::Mat* image : {&left_rgb8, &right_rgb8}) {
    if (image->type() != CV_8UC3 || image->cols != stereo.left.width ||
        image->rows != stereo.left.height) {
      throw std::invalid_argument(std::string(what) + ": an eye's image is not rgb8 of " +
                                  std::to_string(stereo.left.width) + " x " +
                                  std::to_string(stereo.left.height) + " px");
    }
  }
}

bool TouchesBorder(const cv::Rect& box, const cv::Mat& image) {
  return box.x <= 0 || box.y <= 0 || box.x + box.width >= image.cols ||
         box.y + box.height >= image.rows;
}

// A colour's strength in an rgb8 pixel, linear in the share of the pixel that the object covers
// over a grey background (the board, its marker, the instruments): R - B for the ring's orange
// (0.95, 0.35, 0.1), G - (R + B) / 2 for the marker's green (0.1, 0.85, 0.2); 0 on grey.
using Strength = float (*)(const cv::Vec3b&);
float OrangeStrength(const cv::Vec3b& p) { return float(p[0]) - float(p[2]); }
float GreenStrength(const cv::Vec3b& p) { return float(p[1]) - 0.5f * (float(p[0]) + float(p[2])); }

/// The object's coverage of each pixel (CV_32FC1, 0 outside the band): 1 inside the component
/// (less a pixel), and in a band of 3 px about its boundary the pixel's strength over the
/// strongest interior strength within 4 px (its own shade), clipped to [0, 1]. A sub-pixel
/// silhouette, which the thresholded component is not: its edge pixels are in or out by how their
/// blend with the background falls against the thresholds, so that the background under the edge
/// (the marker's black and white, seen through different parallax by each eye) moved the
/// component's centroid by up to 0.2 px.
cv::Mat Coverage(const cv::Mat& rgb8, const MaskComponent& component, Strength strength) {
  cv::Mat interior, band;
  cv::erode(component.mask, interior, cv::Mat());
  cv::dilate(component.mask, band, cv::Mat(), cv::Point(-1, -1), 3);
  cv::Mat interior_strength = cv::Mat::zeros(rgb8.size(), CV_32F);
  for (int v = 0; v < rgb8.rows; ++v) {
    const cv::Vec3b* pixel = rgb8.ptr<cv::Vec3b>(v);
    const std::uint8_t* in = interior.ptr<std::uint8_t>(v);
    float* out = interior_strength.ptr<float>(v);
    for (int u = 0; u < rgb8.cols; ++u) {
      if (in[u]) out[u] = strength(pixel[u]);
    }
  }
  cv::Mat shade;
  cv::dilate(interior_strength, shade, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)),
             cv::Point(-1, -1), 2);
  cv::Mat coverage = cv::Mat::zeros(rgb8.size(), CV_32F);
  for (int v = 0; v < rgb8.rows; ++v) {
    const cv::Vec3b* pixel = rgb8.ptr<cv::Vec3b>(v);
    const std::uint8_t* in = interior.ptr<std::uint8_t>(v);
    const std::uint8_t* near = band.ptr<std::uint8_t>(v);
    const float* full = shade.ptr<float>(v);
    float* out = coverage.ptr<float>(v);
    for (int u = 0; u < rgb8.cols; ++u) {
      if (!near[u]) continue;
      out[u] = in[u] ? 1.0f
                     : (full[u] > 0 ? std::clamp(strength(pixel[u]) / full[u], 0.0f, 1.0f) : 0.0f);
    }
  }
  return coverage;
}

/// The centroid of a coverage image.
Eigen::Vector2d CentroidOf(const cv::Mat& coverage) {
  double sum_w = 0, sum_u = 0, sum_v = 0;
  for (int v = 0; v < coverage.rows; ++v) {
    const float* w = coverage.ptr<float>(v);
    for (int u = 0; u < coverage.cols; ++u) {
      sum_w += w[u], sum_u += w[u] * u, sum_v += w[u] * v;
    }
  }
  return Eigen::Vector2d(sum_u / sum_w, sum_v / sum_w);
}

/// A circle in the image fitted to a sphere's coverage where its limb shows.
struct LimbCircle {
  std::string reason;  ///< Why there is none; empty when fitted.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius_px = 0;
  double visible_fraction = 0;  ///< Of the circle's circumference, where the limb was seen.
};

/// The circle whose coverage (a pixel's share inside it, max(0, min(1, rho - |p - c| + 1/2)), a
/// straight edge's) best fits `coverage` near its edge, by Gauss-Newton over (c, rho) from the
/// component's smallest enclosing circle. A pixel the circle covers but the object does not (the
/// instrument in front of the sphere) is hidden, not limb, and is left out of each step: so a
/// sphere partly hidden is fitted by the limb that shows. The silhouette of a sphere is an
/// ellipse, not a circle: its centre moves outward by about (r / Z)^2 of its distance from the
/// principal point (under 0.1 px in the endoscope's view), nearly alike in both eyes.
LimbCircle FitLimbCircle(const cv::Mat& coverage, const MaskComponent& component) {
  LimbCircle circle;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(component.mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::Point2f start_centre;
  float start_radius = 0;
  cv::minEnclosingCircle(contours.front(), start_centre, start_radius);
  Eigen::Vector2d c(start_centre.x, start_centre.y);
  double rho = start_radius + 1;  // the component is eroded by a pixel
  constexpr double kBandPx = 2.5;
  int edge_pixels = 0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    edge_pixels = 0;
    const int u0 = std::max(0, int(c.x() - rho - kBandPx - 1)),
              u1 = std::min(coverage.cols - 1, int(c.x() + rho + kBandPx + 1));
    const int v0 = std::max(0, int(c.y() - rho - kBandPx - 1)),
              v1 = std::min(coverage.rows - 1, int(c.y() + rho + kBandPx + 1));
    // Hidden: inside the circle by more than half a pixel, and not in the image. Its neighbours
    // within 2 px are left out too: where the hidden part meets the limb, a pixel that the circle
    // covers less than half is not limb either, and kept it pulled the circle away by 0.5 px.
    const cv::Rect roi(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
    cv::Mat hidden = cv::Mat::zeros(roi.size(), CV_8U);
    for (int v = v0; v <= v1; ++v) {
      const float* observed = coverage.ptr<float>(v);
      for (int u = u0; u <= u1; ++u) {
        const double inside = rho - (Eigen::Vector2d(u, v) - c).norm() + 0.5;
        if (inside >= 1 && observed[u] < 0.5) hidden.at<std::uint8_t>(v - v0, u - u0) = 1;
      }
    }
    cv::dilate(hidden, hidden, cv::Mat(), cv::Point(-1, -1), 2);
    for (int v = v0; v <= v1; ++v) {
      const float* observed = coverage.ptr<float>(v);
      const std::uint8_t* is_hidden = hidden.ptr<std::uint8_t>(v - v0);
      for (int u = u0; u <= u1; ++u) {
        if (is_hidden[u - u0]) continue;
        const Eigen::Vector2d d = Eigen::Vector2d(u, v) - c;
        const double distance = d.norm();
        const double inside = rho - distance + 0.5;
        if (std::abs(rho - distance) > kBandPx || distance < 1e-9) continue;
        if (inside <= 0 || inside >= 1) continue;  // flat: no gradient
        const double predicted = inside;
        ++edge_pixels;
        const Eigen::Vector3d J(d.x() / distance, d.y() / distance, 1.0);
        JtJ += J * J.transpose();
        Jtr += J * (observed[u] - predicted);
      }
    }
    if (edge_pixels < 12) {
      circle.reason = "its limb shows in " + std::to_string(edge_pixels) + " edge pixels only";
      return circle;
    }
    const Eigen::Vector3d step = JtJ.ldlt().solve(Jtr);
    c += step.head<2>();
    rho += step.z();
    if (!(rho > 1) || !c.allFinite()) {
      circle.reason = "the limb's circle did not converge";
      return circle;
    }
    if (step.norm() < 1e-5) break;
  }
  circle.centre = c;
  circle.radius_px = rho;
  circle.visible_fraction = edge_pixels / (2 * std::numbers::pi * rho);
  return circle;
}

/// The largest component of `colour` in each eye, or the reason why there is none usable: too few
/// pixels, cut by the border.
std::string FindComponents(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                           const ColourRange& colour, int min_pixels, const char* object,
                           StereoBlob& blob) {
  blob.left = LargestComponent(SegmentColour(left_rgb8, colour));
  blob.right = LargestComponent(SegmentColour(right_rgb8, colour));
  std::ostringstream why;
  for (const auto& [eye, component, image] : {std::tuple{"left", &blob.left, &left_rgb8},
                                              std::tuple{"right", &blob.right, &right_rgb8}}) {
    if (component->area < min_pixels) {
      why << "no " << object << " in the " << eye << " eye's view (" << component->area
          << " pixels of its colour, at least " << min_pixels << ")";
      return why.str();
    }
    if (TouchesBorder(component->box, *image)) {
      why << "the " << object << " is cut by the " << eye
          << " image's border: its centre's image is not measurable";
      return why.str();
    }
  }
  return "";
}

/// The point seen at the centres `left_px` and `right_px`, or the reason: rows that disagree, no
/// positive disparity.
std::string Triangulate(const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px,
                        const RectifiedStereo& stereo, const char* object, Eigen::Vector3d& p_C) {
  std::ostringstream why;
  const double rows_px = left_px.y() - right_px.y();
  if (std::abs(rows_px) > kMaxRowsPx) {
    why << "the " << object << "'s rows differ between the eyes by " << rows_px << " px (at most "
        << kMaxRowsPx << "): the pair is not rectified, or the two blobs are different objects";
    return why.str();
  }
  const double disparity_px = (left_px.x() - stereo.left.cx) - (right_px.x() - stereo.right_cx_px);
  if (!(disparity_px > 0)) {
    why << "the " << object << "'s disparity is " << disparity_px
        << " px: not in front of the pair (or the two blobs are different objects)";
    return why.str();
  }
  p_C = TriangulateRectified(stereo, left_px, right_px);
  return "";
}

/// The point seen at the two eyes' coverage centroids of `blob`, or the reason: areas that differ
/// between the eyes (partly hidden in one), and Triangulate's.
std::string TriangulateCentroids(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                                 const RectifiedStereo& stereo, const StereoBlob& blob,
                                 Strength strength, const char* object, Eigen::Vector3d& p_C) {
  const double larger = std::max(blob.left.area, blob.right.area);
  if (std::abs(blob.left.area - blob.right.area) > kMaxAreaMismatch * larger) {
    std::ostringstream why;
    why << "the " << object << "'s areas differ between the eyes (" << blob.left.area << " and "
        << blob.right.area << " px, by more than " << kMaxAreaMismatch * 100
        << " %): it is partly hidden in one eye";
    return why.str();
  }
  return Triangulate(CentroidOf(Coverage(left_rgb8, blob.left, strength)),
                     CentroidOf(Coverage(right_rgb8, blob.right, strength)), stereo, object, p_C);
}

}  // namespace

RingDetection FindRingStereo(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                             const RectifiedStereo& stereo) {
  CheckInputs(left_rgb8, right_rgb8, stereo, "FindRingStereo");
  constexpr int kMinRingPixels = 30;  // as FindRing's minimum of ring points
  RingDetection detection;
  StereoBlob blob;
  detection.reason =
      FindComponents(left_rgb8, right_rgb8, RingColour(), kMinRingPixels, "ring", blob);
  detection.ring_points = blob.left.area;
  if (!detection.reason.empty()) return detection;
  detection.reason = TriangulateCentroids(left_rgb8, right_rgb8, stereo, blob, OrangeStrength,
                                          "ring", detection.p_C);
  if (!detection.reason.empty()) return detection;
  detection.found = true;
  detection.n_C = -detection.p_C.normalized();
  return detection;
}

TipMarkerDetection FindTipMarkerStereo(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                                       const RectifiedStereo& stereo, double radius_m) {
  CheckInputs(left_rgb8, right_rgb8, stereo, "FindTipMarkerStereo");
  if (!(radius_m > 0) || !std::isfinite(radius_m)) {
    throw std::invalid_argument("FindTipMarkerStereo: the radius must be finite and > 0");
  }
  constexpr int kMinSpherePixels = 12;  // as FindTipMarker's
  TipMarkerDetection detection;
  StereoBlob blob;
  detection.reason =
      FindComponents(left_rgb8, right_rgb8, MarkerColour(), kMinSpherePixels, "marker", blob);
  detection.points = blob.left.area;
  detection.pixel = blob.left.centroid;
  if (!detection.reason.empty()) return detection;
  const LimbCircle left = FitLimbCircle(Coverage(left_rgb8, blob.left, GreenStrength), blob.left);
  const LimbCircle right =
      FitLimbCircle(Coverage(right_rgb8, blob.right, GreenStrength), blob.right);
  for (const auto& [eye, circle] : {std::pair{"left", &left}, std::pair{"right", &right}}) {
    if (!circle->reason.empty()) {
      detection.reason = std::string("the marker in the ") + eye + " eye: " + circle->reason;
      return detection;
    }
    if (circle->visible_fraction < kMinVisibleLimb) {
      std::ostringstream why;
      why << "the marker's limb shows along " << circle->visible_fraction * 100
          << " % of its circle in the " << eye << " eye (at least " << kMinVisibleLimb * 100
          << " %): hidden too much to fit";
      detection.reason = why.str();
      return detection;
    }
  }
  detection.pixel = left.centre;
  detection.reason = Triangulate(left.centre, right.centre, stereo, "marker", detection.p_C);
  if (!detection.reason.empty()) return detection;
  // The limb's radius at the triangulated depth is about f r / Z (the silhouette's ellipse is a
  // little longer radially): a circle far from it is another object's or a wrong fit.
  const double expected_px = stereo.left.fx * radius_m / detection.p_C.z();
  for (const auto& [eye, circle] : {std::pair{"left", &left}, std::pair{"right", &right}}) {
    if (std::abs(circle->radius_px - expected_px) > kRadiusTolerance * expected_px) {
      std::ostringstream why;
      why << "the marker's limb in the " << eye << " eye (radius " << circle->radius_px
          << " px) is not a " << radius_m * 1e3 << " mm sphere's at the triangulated "
          << detection.p_C.z() * 1e3 << " mm (" << expected_px << " px, within "
          << kRadiusTolerance * 100 << " %): another object of its colour, or a wrong baseline";
      detection.reason = why.str();
      return detection;
    }
  }
  detection.found = true;
  return detection;
}

}  // namespace rigidcal::vision
