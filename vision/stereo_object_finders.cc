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

constexpr double kAreaTolerance = 0.15;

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

/// The centroid of the object's coverage: 1 inside the component (less a pixel), and in a band of
/// 3 px about its boundary the pixel's strength over the strongest interior strength within 4 px
/// (its own shade), clipped to [0, 1]. A sub-pixel silhouette, which the thresholded component is
/// not: its edge pixels are in or out by how their blend with the background falls against the
/// thresholds, so that the background under the edge (the marker's black and white, seen through
/// different parallax by each eye) moved the component's centroid by up to 0.2 px.
Eigen::Vector2d CoverageCentroid(const cv::Mat& rgb8, const MaskComponent& component,
                                 Strength strength) {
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
  double sum_w = 0, sum_u = 0, sum_v = 0;
  for (int v = 0; v < rgb8.rows; ++v) {
    const cv::Vec3b* pixel = rgb8.ptr<cv::Vec3b>(v);
    const std::uint8_t* in = interior.ptr<std::uint8_t>(v);
    const std::uint8_t* near = band.ptr<std::uint8_t>(v);
    const float* full = shade.ptr<float>(v);
    for (int u = 0; u < rgb8.cols; ++u) {
      if (!near[u]) continue;
      const double w =
          in[u] ? 1.0
                : (full[u] > 0 ? std::clamp(double(strength(pixel[u])) / full[u], 0.0, 1.0) : 0.0);
      sum_w += w, sum_u += w * u, sum_v += w * v;
    }
  }
  return sum_w > 0 ? Eigen::Vector2d(sum_u / sum_w, sum_v / sum_w) : component.centroid;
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

std::string Triangulate(const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px,
                        const RectifiedStereo& stereo, const char* object, Eigen::Vector3d& p_C);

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
  return Triangulate(CoverageCentroid(left_rgb8, blob.left, strength),
                     CoverageCentroid(right_rgb8, blob.right, strength), stereo, object, p_C);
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
  detection.reason = TriangulateCentroids(left_rgb8, right_rgb8, stereo, blob, GreenStrength,
                                          "marker", detection.p_C);
  if (!detection.reason.empty()) return detection;
  // A sphere wholly in view: its silhouette's area at the triangulated depth, pi (f r / Z)^2, less
  // the segmentation's eroded pixel. The instrument hides a part of it from most of the
  // endoscope's close views (half, over the spiral): such a silhouette's centroid is not the
  // centre's image (0.8-1.2 mm off), so it is refused.
  const double radius_px = stereo.left.fx * radius_m / detection.p_C.z() - 1;
  const double expected_area = std::numbers::pi * radius_px * radius_px;
  if (std::abs(blob.left.area - expected_area) > kAreaTolerance * expected_area) {
    std::ostringstream why;
    why << "the marker's image (" << blob.left.area << " px) is not a whole " << radius_m * 1e3
        << " mm sphere's at the triangulated " << detection.p_C.z() * 1e3 << " mm ("
        << expected_area << " px, within " << kAreaTolerance * 100
        << " %): partly hidden (by the instrument), or another object of its colour";
    detection.reason = why.str();
    return detection;
  }
  detection.found = true;
  return detection;
}

}  // namespace rigidcal::vision
