#include "vision/charuco_detection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "vision/aruco_detection.h"
#include "vision/cv_conversions.h"
#include "vision/images.h"

namespace rigidcal::vision {
namespace {

cv::Ptr<cv::aruco::CharucoBoard> OpenCvBoard(const CharucoTarget& target) {
  if (const std::string why = target.WhyInvalid(); !why.empty()) {
    throw std::invalid_argument("ChArUco target: " + why);
  }
  return cv::aruco::CharucoBoard::create(
      target.squares_x, target.squares_y, static_cast<float>(target.square_length_m),
      static_cast<float>(target.marker_length_m),
      cv::aruco::getPredefinedDictionary(ArucoDictionaryId(target.aruco_dictionary)));
}

}  // namespace

Eigen::Matrix3Xd OpenCvCharucoCorners(const CharucoTarget& target) {
  const cv::Ptr<cv::aruco::CharucoBoard> board = OpenCvBoard(target);
  Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(board->chessboardCorners.size()));
  for (size_t k = 0; k < board->chessboardCorners.size(); ++k) {
    const cv::Point3f& c = board->chessboardCorners[k];
    p.col(static_cast<Eigen::Index>(k)) << c.x, c.y, c.z;
  }
  return p;
}

cv::Mat CharucoTargetImage(const CharucoTarget& target, int px_per_square, int margin_px) {
  if (px_per_square < 10 || margin_px < 0) {
    throw std::invalid_argument(
        "CharucoTargetImage: px_per_square must be at least 10, margin >= 0");
  }
  // The board for drawing is given in pixels: CharucoBoard::draw fits the board's float lengths to
  // the image, and with metres (0.025f * 8 / 1600 against 0.15f / 1200) the float round-off makes
  // the chessboard 1599 px wide, its squares 199.875 px, drawn at truncated offsets: corners up to
  // 0.9 px (0.1 mm) off the target's geometry. In pixels the fit is exactly 1.
  CharucoTarget in_pixels = target;
  in_pixels.square_length_m = px_per_square;
  in_pixels.marker_length_m = px_per_square * (target.marker_length_m / target.square_length_m);
  const cv::Ptr<cv::aruco::CharucoBoard> board = OpenCvBoard(in_pixels);
  const cv::Size size(target.squares_x * px_per_square + 2 * margin_px,
                      target.squares_y * px_per_square + 2 * margin_px);
  cv::Mat gray, rgb;
  board->draw(size, gray, margin_px, 1);
  cv::cvtColor(gray, rgb, cv::COLOR_GRAY2RGB);
  return rgb;
}

CharucoDetection DetectCharuco(const cv::Mat& color_rgb8, const CameraIntrinsics& camera,
                               const CharucoTarget& target,
                               const CharucoDetectionOptions& options) {
  if (const std::string why = camera.WhyInvalid(); !why.empty()) {
    throw std::invalid_argument("DetectCharuco: invalid intrinsics: " + why);
  }
  if (const std::string why = WhyColorImageInvalid(color_rgb8, camera); !why.empty()) {
    throw std::invalid_argument("DetectCharuco: " + why);
  }
  const cv::Ptr<cv::aruco::CharucoBoard> board = OpenCvBoard(target);
  cv::Mat gray;
  cv::cvtColor(color_rgb8, gray, cv::COLOR_RGB2GRAY);
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  // No refinement of the markers' corners: the ChArUco corners are refined themselves
  // (cornerSubPix on the chessboard's saddle points, inside interpolateCornersCharuco).
  cv::aruco::detectMarkers(gray, board->dictionary, marker_corners, marker_ids);
  CharucoDetection detection;
  detection.markers_seen = static_cast<int>(marker_ids.size());
  if (marker_ids.empty()) {
    detection.reason = "ChArUco target not found: no marker of " + target.aruco_dictionary +
                       " in the colour image";
    return detection;
  }
  const cv::Mat K = CameraMatrixCv(camera), distortion = DistortionCv(camera);
  std::vector<cv::Point2f> charuco_corners;
  std::vector<int> charuco_ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray, board, charuco_corners,
                                       charuco_ids, K, distortion);
  // OpenCV 4.6's interpolateCornersCharuco refines the corners it projects from the markers with
  // its default criteria (0.1 px, 30 iterations) and leaves every one +0.5 px off in u and in v:
  // measured on a drawn target seen head-on (vision/test/charuco_detection_test.cc) and on every
  // rendered frame of the ChArUco session (sim/test/charuco_session_test.cc: +0.47 to +0.52 px,
  // 0.3 mm of the pose at 0.37 m), while cornerSubPix itself finds a drawn saddle to 0.002 px. So
  // each corner is refined once more by cornerSubPix to 0.001 px, its half-window at most 5 px and
  // 2 px short of the nearest marker corner (OpenCV's own rule, so the window never reaches a
  // marker's edge).
  for (size_t k = 0; k < charuco_corners.size(); ++k) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const std::vector<cv::Point2f>& marker : marker_corners) {
      for (const cv::Point2f& corner : marker) {
        nearest = std::min(nearest, static_cast<double>(cv::norm(corner - charuco_corners[k])));
      }
    }
    const int half_window = std::clamp(static_cast<int>(nearest - 2), 1, 5);
    std::vector<cv::Point2f> one = {charuco_corners[k]};
    cv::cornerSubPix(
        gray, one, cv::Size(half_window, half_window), cv::Size(),
        cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS, 100, 0.001));
    charuco_corners[k] = one[0];
  }
  std::vector<size_t> order(charuco_ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return charuco_ids[a] < charuco_ids[b]; });
  std::vector<int> ids;
  Eigen::Matrix2Xd corners(2, static_cast<Eigen::Index>(order.size()));
  for (size_t k = 0; k < order.size(); ++k) {
    ids.push_back(charuco_ids[order[k]]);
    corners.col(static_cast<Eigen::Index>(k)) << charuco_corners[order[k]].x,
        charuco_corners[order[k]].y;
  }
  EstimateCharucoPoseFromCorners(ids, corners, camera, target, options, &detection);
  return detection;
}

void EstimateCharucoPoseFromCorners(const std::vector<int>& ids, const Eigen::Matrix2Xd& corners_px,
                                    const CameraIntrinsics& camera, const CharucoTarget& target,
                                    const CharucoDetectionOptions& options,
                                    CharucoDetection* detection_out) {
  CharucoDetection& detection = *detection_out;
  detection.ids = ids;
  detection.corners_px = corners_px;
  detection.usable = false;
  if (static_cast<Eigen::Index>(ids.size()) != corners_px.cols()) {
    throw std::invalid_argument("EstimateCharucoPoseFromCorners: " + std::to_string(ids.size()) +
                                " ids for " + std::to_string(corners_px.cols()) + " corners");
  }
  if (static_cast<int>(ids.size()) < options.min_corners) {
    detection.reason = "ChArUco target: " + std::to_string(ids.size()) +
                       " corners found, fewer than the " + std::to_string(options.min_corners) +
                       " a pose needs";
    return;
  }
  const Eigen::Matrix3Xd p_TQ = target.CornersInTarget();
  std::vector<cv::Point3d> object_points;
  std::vector<cv::Point2d> image_points;
  for (size_t k = 0; k < ids.size(); ++k) {
    if (ids[k] < 0 || ids[k] >= p_TQ.cols()) {
      throw std::invalid_argument("EstimateCharucoPoseFromCorners: corner id " +
                                  std::to_string(ids[k]) + " is not on the target");
    }
    const Eigen::Vector3d p = p_TQ.col(ids[k]);
    object_points.emplace_back(p.x(), p.y(), p.z());
    image_points.emplace_back(corners_px(0, static_cast<Eigen::Index>(k)),
                              corners_px(1, static_cast<Eigen::Index>(k)));
  }
  const cv::Mat K = CameraMatrixCv(camera), distortion = DistortionCv(camera);
  // IPPE (planar) for the start, Levenberg-Marquardt on the reprojection error after it: the
  // maximum-likelihood pose for Gaussian corner noise.
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(object_points, image_points, K, distortion, rvec, tvec, false,
                    cv::SOLVEPNP_IPPE)) {
    detection.reason = "ChArUco target: OpenCV's IPPE found no pose for the corners";
    return;
  }
  cv::solvePnPRefineLM(object_points, image_points, K, distortion, rvec, tvec);
  detection.X_CT = TransformFromRvecTvec(cv::Vec3d(rvec), cv::Vec3d(tvec));
  double squared = 0;
  for (size_t k = 0; k < ids.size(); ++k) {
    const Eigen::Vector2d predicted =
        ProjectToPixel(camera, detection.X_CT * Eigen::Vector3d(p_TQ.col(ids[k])));
    squared += (predicted - corners_px.col(static_cast<Eigen::Index>(k))).squaredNorm();
  }
  detection.reprojection_rms_px = std::sqrt(squared / (2.0 * static_cast<double>(ids.size())));
  if (detection.reprojection_rms_px > options.max_reprojection_rms_px) {
    std::ostringstream why;
    why.precision(3);
    why << "ChArUco corners do not fit the flat target: reprojection RMS "
        << detection.reprojection_rms_px << " px (limit " << options.max_reprojection_rms_px
        << " px)";
    detection.reason = why.str();
    return;
  }
  detection.usable = true;
  detection.reason.clear();
}

}  // namespace rigidcal::vision
