#include "vision/object_finders.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "calib/plane_fit.h"
#include "vision/ransac_plane.h"

namespace rigidcal::vision {
namespace {

constexpr double kHuber_m = 0.5e-3;
constexpr int kIterations = 30;

double HuberWeight(double residual) {
  const double a = std::abs(residual);
  return a <= kHuber_m ? 1.0 : kHuber_m / a;
}

// A frame whose images the finders can read: of `camera`'s size, continuous (read by pixel index).
bool Fits(const cv::Mat& image, const CameraIntrinsics& camera, int type) {
  return image.type() == type && image.cols == camera.width && image.rows == camera.height &&
         image.isContinuous();
}

std::string WhyFrameInvalid(const RgbdImages& images, const CameraIntrinsics& camera) {
  if (camera.width <= 0 || camera.height <= 0) return "the frame has no pixels";
  if (!Fits(images.color_rgb8, camera, CV_8UC3))
    return "the colour image does not match the intrinsics";
  if (!Fits(images.depth_mm, camera, CV_16UC1))
    return "the depth image does not match the intrinsics";
  if (!images.depth_m.empty() && !Fits(images.depth_m, camera, CV_32FC1)) {
    return "the metric depth image does not match the intrinsics";
  }
  return {};
}

/// The depth of pixel index i in metres (0 = no data): the frame's metric depth where it has one
/// (not rounded to the stream's millimetres), else its 16UC1 millimetres.
double DepthAt_m(const RgbdImages& images, size_t i) {
  return images.depth_m.empty() ? 1e-3 * images.depth_mm.ptr<std::uint16_t>()[i]
                                : static_cast<double>(images.depth_m.ptr<float>()[i]);
}

/// The back-projected points of the pixels of `mask` with valid depth, and their pixels.
Eigen::Matrix3Xd PointsOf(const RgbdImages& images, const CameraIntrinsics& camera,
                          const cv::Mat& mask, std::vector<cv::Point>* pixels = nullptr) {
  std::vector<Eigen::Vector3d> points;
  for (int v = 0; v < mask.rows; ++v) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < mask.cols; ++u) {
      if (m[u] == 0) continue;
      const double z_m = DepthAt_m(images, static_cast<size_t>(v) * mask.cols + u);
      if (z_m <= 0) continue;
      points.push_back(BackProjectPixel(camera, Eigen::Vector2d(u, v), z_m));
      if (pixels) pixels->emplace_back(u, v);
    }
  }
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points[i];
  return out;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr CloudOf(const Eigen::Matrix3Xd& p) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(static_cast<size_t>(p.cols()));
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p(0, i)), static_cast<float>(p(1, i)),
                                   static_cast<float>(p(2, i))));
  }
  return cloud;
}

Eigen::Matrix3Xd Columns(const Eigen::Matrix3Xd& p, const std::vector<int>& indices) {
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(indices.size()));
  for (size_t i = 0; i < indices.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = p.col(indices[i]);
  return out;
}

/// The indices of the largest Euclidean cluster: points joined when closer than `tolerance_m`
/// (region growing on PCL's k-d tree; pcl::EuclideanClusterExtraction's algorithm, without
/// pcl_segmentation, whose CMake package drags in VTK).
std::vector<int> LargestCluster(const Eigen::Matrix3Xd& p, double tolerance_m) {
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = CloudOf(p);
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<int> label(cloud->size(), -1), best;
  std::vector<int> neighbours;
  std::vector<float> distances;
  int next = 0;
  for (size_t seed = 0; seed < cloud->size(); ++seed) {
    if (label[seed] >= 0) continue;
    std::vector<int> members = {static_cast<int>(seed)};
    label[seed] = next;
    for (size_t k = 0; k < members.size(); ++k) {
      tree.radiusSearch((*cloud)[static_cast<size_t>(members[k])], tolerance_m, neighbours,
                        distances);
      for (int n : neighbours) {
        if (label[static_cast<size_t>(n)] < 0) {
          label[static_cast<size_t>(n)] = next;
          members.push_back(n);
        }
      }
    }
    ++next;
    if (members.size() > best.size()) best = std::move(members);
  }
  std::sort(best.begin(), best.end());
  return best;
}

/// The indices of the RANSAC plane's inliers, `threshold_m` from the plane.
std::vector<int> PlaneInliers(const Eigen::Matrix3Xd& p, double threshold_m) {
  RansacPlaneOptions options;
  options.threshold_m = threshold_m;
  options.max_iterations = 200;
  return FindPlaneRansac(p, options).inliers;
}

}  // namespace

MaskComponent LargestComponent(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  MaskComponent out;
  for (int label = 1; label < count; ++label) {
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area > out.area) best = label, out.area = area;
  }
  if (best == 0) return out;
  out.mask = labels == best;
  out.centroid = Eigen::Vector2d(centroids.at<double>(best, 0), centroids.at<double>(best, 1));
  out.box =
      cv::Rect(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
               stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT));
  return out;
}

ColourRange RingColour() { return {175, 13, 140, 60}; }
ColourRange MarkerColour() { return {45, 85, 120, 50}; }

cv::Mat SegmentColour(const cv::Mat& color_rgb8, const ColourRange& range) {
  cv::Mat hsv;
  cv::cvtColor(color_rgb8, hsv, cv::COLOR_RGB2HSV);
  cv::Mat mask;
  if (range.hue_low <= range.hue_high) {
    cv::inRange(hsv, cv::Scalar(range.hue_low, range.saturation_min, range.value_min),
                cv::Scalar(range.hue_high, 255, 255), mask);
  } else {
    cv::Mat upper, lower;
    cv::inRange(hsv, cv::Scalar(range.hue_low, range.saturation_min, range.value_min),
                cv::Scalar(180, 255, 255), upper);
    cv::inRange(hsv, cv::Scalar(0, range.saturation_min, range.value_min),
                cv::Scalar(range.hue_high, 255, 255), lower);
    mask = upper | lower;
  }
  cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  return mask;
}

Eigen::Vector3d FitSphereCentre(const Eigen::Matrix3Xd& points, double radius_m,
                                const Eigen::Vector3d& initial, double* rms_m) {
  Eigen::Vector3d c = initial;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jte = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const Eigen::Vector3d d = points.col(i) - c;
      const double distance = d.norm();
      if (distance < 1e-12) continue;
      const double e = distance - radius_m;
      const Eigen::Vector3d J = -d / distance;
      const double w = HuberWeight(e);
      JtJ += w * J * J.transpose();
      Jte += w * J * e;
    }
    const Eigen::Vector3d step = JtJ.ldlt().solve(-Jte);
    c += step;
    if (step.norm() < 1e-12) break;
  }
  if (rms_m) {
    double sum = 0;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const double e = (points.col(i) - c).norm() - radius_m;
      sum += e * e;
    }
    *rms_m = points.cols() > 0 ? std::sqrt(sum / static_cast<double>(points.cols())) : 0.0;
  }
  return c;
}

Eigen::Vector3d FitTorusCentre(const Eigen::Matrix3Xd& points, double centre_line_radius_m,
                               double tube_radius_m, const Eigen::Vector3d& axis,
                               const Eigen::Vector3d& plane_point, double* rms_m) {
  const Eigen::Vector3d n = axis.normalized();
  // An in-plane basis (u, v).
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = n.cross(helper).normalized(), v = n.cross(u);
  const Eigen::Vector3d centroid = points.rowwise().mean();
  const Eigen::Vector3d origin = centroid - n.dot(centroid - plane_point) * n;
  Eigen::Vector2d ab = Eigen::Vector2d::Zero();
  const auto residual = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& c,
                            Eigen::Vector2d* J) {
    const Eigen::Vector3d d = p - c;
    const double h = d.dot(n);
    const Eigen::Vector3d w = d - h * n;
    const double rho = std::max(w.norm(), 1e-12);
    const double s = std::max(std::hypot(rho - centre_line_radius_m, h), 1e-12);
    if (J) {
      const double drho_scale = (rho - centre_line_radius_m) / s / rho;
      (*J)(0) = drho_scale * w.dot(-u);
      (*J)(1) = drho_scale * w.dot(-v);
    }
    return s - tube_radius_m;
  };
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    const Eigen::Vector3d c = origin + ab(0) * u + ab(1) * v;
    Eigen::Matrix2d JtJ = Eigen::Matrix2d::Zero();
    Eigen::Vector2d Jte = Eigen::Vector2d::Zero();
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      Eigen::Vector2d J;
      const double e = residual(points.col(i), c, &J);
      const double weight = HuberWeight(e);
      JtJ += weight * J * J.transpose();
      Jte += weight * J * e;
    }
    const Eigen::Vector2d step = JtJ.ldlt().solve(-Jte);
    ab += step;
    if (step.norm() < 1e-12) break;
  }
  const Eigen::Vector3d c = origin + ab(0) * u + ab(1) * v;
  if (rms_m) {
    double sum = 0;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const double e = residual(points.col(i), c, nullptr);
      sum += e * e;
    }
    *rms_m = points.cols() > 0 ? std::sqrt(sum / static_cast<double>(points.cols())) : 0.0;
  }
  return c;
}

RingDetection FindRing(const RgbdImages& images, const CameraIntrinsics& camera,
                       const RingGeometry& ring) {
  RingDetection detection;
  if (const std::string why = WhyFrameInvalid(images, camera); !why.empty()) {
    detection.reason = why;
    return detection;
  }
  const cv::Mat& colour = images.color_rgb8;
  const cv::Mat mask = SegmentColour(colour, RingColour());
  std::vector<cv::Point> pixels;
  const Eigen::Matrix3Xd all = PointsOf(images, camera, mask, &pixels);
  constexpr int kMinRingPoints = 30;
  if (all.cols() < kMinRingPoints) {
    detection.reason =
        "no ring in view (" + std::to_string(all.cols()) + " ring-coloured pixels with depth)";
    return detection;
  }
  // Strays (noise, a partly seen object of the same colour) are dropped: the largest cluster wins.
  const std::vector<int> cluster = LargestCluster(all, 2e-3);
  if (static_cast<int>(cluster.size()) < kMinRingPoints) {
    detection.reason = "the ring's points do not form a cluster";
    return detection;
  }
  const Eigen::Matrix3Xd ring_points = Columns(all, cluster);
  std::vector<cv::Point> ring_pixels;
  for (int index : cluster) ring_pixels.push_back(pixels[static_cast<size_t>(index)]);
  // The board around the ring: a box twice the ring's image size, less the ring (dilated).
  const cv::Rect box = cv::boundingRect(ring_pixels);
  const int margin = std::max(box.width, box.height);
  const cv::Rect region =
      cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
      cv::Rect(0, 0, colour.cols, colour.rows);
  cv::Mat ring_area = cv::Mat::zeros(colour.size(), CV_8UC1);
  for (const cv::Point& pixel : ring_pixels) ring_area.at<std::uint8_t>(pixel) = 255;
  cv::dilate(ring_area, ring_area, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
  cv::Mat board_mask = cv::Mat::zeros(colour.size(), CV_8UC1);
  board_mask(region).setTo(255);
  board_mask.setTo(0, ring_area);
  const Eigen::Matrix3Xd board_all = PointsOf(images, camera, board_mask);
  if (board_all.cols() < 50) {
    detection.reason = "too little board around the ring to fit its plane";
    return detection;
  }
  const std::vector<int> inliers = PlaneInliers(board_all, 1.5e-3);
  if (inliers.size() < 50) {
    detection.reason = "no plane in the depth around the ring";
    return detection;
  }
  const PlaneFit plane = FitPlane(Columns(board_all, inliers));
  Eigen::Vector3d n = plane.normal;
  if (n.dot(plane.centroid) > 0) n = -n;  // towards the camera (at C's origin)
  const double tube_radius = ring.tube_diameter_m / 2;
  double rms = 0;
  // The ring lies on the board: its centre is half a tube above the plane.
  detection.p_C = FitTorusCentre(ring_points, ring.centre_line_radius_m(), tube_radius, n,
                                 plane.centroid + tube_radius * n, &rms);
  detection.n_C = n;
  detection.ring_points = static_cast<int>(ring_points.cols());
  detection.board_points = static_cast<int>(inliers.size());
  detection.fit_rms_m = rms;
  detection.found = true;
  return detection;
}

namespace {

using MarkerPixels = MaskComponent;

/// The largest connected component of the marker's colour.
MarkerPixels LargestMarkerComponent(const RgbdImages& images) {
  return LargestComponent(SegmentColour(images.color_rgb8, MarkerColour()));
}

constexpr int kMinMarkerPixels = 12;

/// The marker's pixels in `frame` (the largest component of its colour), or nothing with the reason
/// in `detection`: an invalid frame, or too few pixels of the marker's colour.
std::optional<MarkerPixels> MarkerPixelsOf(const RgbdImages& images, const CameraIntrinsics& camera,
                                           TipMarkerDetection* detection) {
  if (std::string why = WhyFrameInvalid(images, camera); !why.empty()) {
    detection->reason = std::move(why);
    return std::nullopt;
  }
  MarkerPixels marker = LargestMarkerComponent(images);
  if (marker.area < kMinMarkerPixels) {
    detection->reason =
        "the marker is not in view (" + std::to_string(marker.area) + " marker pixels)";
    return std::nullopt;
  }
  return marker;
}

}  // namespace

TipMarkerDetection FindTipMarker(const RgbdImages& images, const CameraIntrinsics& camera,
                                 double radius_m) {
  TipMarkerDetection detection;
  const std::optional<MarkerPixels> found = MarkerPixelsOf(images, camera, &detection);
  if (!found) return detection;
  const MarkerPixels& marker = *found;
  const Eigen::Matrix3Xd points = PointsOf(images, camera, marker.mask);
  if (points.cols() < kMinMarkerPixels) {
    detection.reason = "the marker's pixels have no depth";
    return detection;
  }
  const Eigen::Vector3d centroid = points.rowwise().mean();
  // The depth holds the near surface; start one radius behind it along the ray.
  const Eigen::Vector3d initial = centroid + radius_m * centroid.normalized();
  detection.p_C = FitSphereCentre(points, radius_m, initial, &detection.fit_rms_m);
  detection.pixel = marker.centroid;
  detection.points = static_cast<int>(points.cols());
  detection.found = true;
  return detection;
}

TipMarkerDetection FindTipMarkerAtCentroid(const RgbdImages& images, const CameraIntrinsics& camera,
                                           double radius_m) {
  TipMarkerDetection detection;
  const std::optional<MarkerPixels> found = MarkerPixelsOf(images, camera, &detection);
  if (!found) return detection;
  const MarkerPixels& marker = *found;
  // The depth of the pixel nearest to the centroid, as the paper reads it. (A blob hidden in part
  // need not contain its centroid; that pixel's depth is then another surface's, and the error
  // against the truth shows it.)
  const int u = static_cast<int>(std::lround(marker.centroid.x()));
  const int v = static_cast<int>(std::lround(marker.centroid.y()));
  const double z_m = DepthAt_m(images, static_cast<size_t>(v) * camera.width + u);
  if (!(z_m > 0)) {
    detection.reason = "the marker's centroid pixel has no depth";
    return detection;
  }
  // The centroid itself (sub-pixel) is back-projected: near the sphere's nearest point its surface
  // is flat to second order, so the nearest pixel's depth holds there too.
  const Eigen::Vector3d p_C_surface = BackProjectPixel(camera, marker.centroid, z_m);
  detection.p_C = p_C_surface + radius_m * p_C_surface.normalized();
  detection.pixel = marker.centroid;
  detection.points = 1;
  detection.found = true;
  return detection;
}

}  // namespace rigidcal::vision
