#include "vision/aruco_detection.h"

#include <algorithm>
#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "calib/units.h"
#include "vision/corner_edge_fit.h"
#include "vision/cv_conversions.h"
#include "vision/images.h"

namespace rigidcal::vision {
namespace {

std::string IdList(const std::vector<int>& ids) {
  std::ostringstream list;
  list << "[";
  for (size_t i = 0; i < ids.size(); ++i) list << (i ? ", " : "") << ids[i];
  list << "]";
  return list.str();
}

cv::Ptr<cv::aruco::DetectorParameters> RefiningParameters(CornerRefinement refinement) {
  cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  // kEdgeFit starts from cornerSubPix's corners.
  parameters->cornerRefinementMethod = refinement == CornerRefinement::kContour
                                           ? cv::aruco::CORNER_REFINE_CONTOUR
                                           : cv::aruco::CORNER_REFINE_SUBPIX;
  // OpenCV's default stops refining at 0.1 px, which is the accuracy we want to reach, not the
  // step at which to stop; 0.01 px and more iterations let cornerSubPix converge.
  parameters->cornerRefinementMinAccuracy = 0.01;
  parameters->cornerRefinementMaxIterations = 100;
  return parameters;
}

struct RawDetections {
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
};

RawDetections Detect(const cv::Mat& gray, int dictionary_id, CornerRefinement refinement) {
  RawDetections raw;
  cv::aruco::detectMarkers(gray, cv::aruco::getPredefinedDictionary(dictionary_id), raw.corners,
                           raw.ids, RefiningParameters(refinement));
  return raw;
}

// "no marker of DICT_4X4_50 is in the colour image" with, where another dictionary finds markers,
// which ones: the usual cause is a board file naming the wrong dictionary.
std::string NothingFoundReason(const cv::Mat& gray, const Board& board,
                               const MarkerDetectionOptions& options) {
  std::ostringstream why;
  why << "marker not found: no marker of " << board.aruco_dictionary << " is in the colour image";
  if (!options.diagnose_other_dictionaries) return why.str();
  const int board_dictionary = ArucoDictionaryId(board.aruco_dictionary);
  std::vector<std::string> others;
  for (size_t id = 0; id < ArucoDictionaryNames().size(); ++id) {
    if (static_cast<int>(id) == board_dictionary) continue;
    RawDetections raw = Detect(gray, static_cast<int>(id), options.corner_refinement);
    if (raw.ids.empty()) continue;
    std::sort(raw.ids.begin(), raw.ids.end());
    others.push_back(ArucoDictionaryNames()[id] + " ids " + IdList(raw.ids));
  }
  if (!others.empty()) {
    why << ", but markers of other dictionaries are (";
    for (size_t i = 0; i < others.size(); ++i) why << (i ? "; " : "") << others[i];
    why << "): is the board's aruco_dictionary right?";
  }
  return why.str();
}

}  // namespace

const std::vector<std::string>& ArucoDictionaryNames() {
  // In the order of cv::aruco::PREDEFINED_DICTIONARY_NAME (OpenCV 4.6, aruco/dictionary.hpp).
  static const std::vector<std::string> names = {
      "DICT_4X4_50",         "DICT_4X4_100",       "DICT_4X4_250",       "DICT_4X4_1000",
      "DICT_5X5_50",         "DICT_5X5_100",       "DICT_5X5_250",       "DICT_5X5_1000",
      "DICT_6X6_50",         "DICT_6X6_100",       "DICT_6X6_250",       "DICT_6X6_1000",
      "DICT_7X7_50",         "DICT_7X7_100",       "DICT_7X7_250",       "DICT_7X7_1000",
      "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_16h5", "DICT_APRILTAG_25h9", "DICT_APRILTAG_36h10",
      "DICT_APRILTAG_36h11"};
  return names;
}

int ArucoDictionaryId(const std::string& name) {
  const std::vector<std::string>& names = ArucoDictionaryNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string known;
    for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("ArucoDictionaryId: unknown ArUco dictionary '" + name +
                                "' (OpenCV 4.6 knows " + known + ")");
  }
  return static_cast<int>(it - names.begin());
}

MarkerDetection DetectMarker(const cv::Mat& color_rgb8, const CameraIntrinsics& camera,
                             const Board& board, const MarkerDetectionOptions& options) {
  if (const std::string why = camera.WhyInvalid(); !why.empty()) {
    throw std::invalid_argument("DetectMarker: invalid intrinsics: " + why);
  }
  if (const std::string why = WhyColorImageInvalid(color_rgb8, camera); !why.empty()) {
    throw std::invalid_argument("DetectMarker: " + why);
  }
  if (!(board.marker_size_m > 0)) {
    throw std::invalid_argument("DetectMarker: marker_size_m = " +
                                std::to_string(board.marker_size_m) + " is not positive");
  }
  const int dictionary_id = ArucoDictionaryId(board.aruco_dictionary);
  if (options.corner_refinement == CornerRefinement::kEdgeFit) {
    for (double k : camera.distortion) {
      if (k != 0)
        throw std::invalid_argument(
            "DetectMarker: the edge fit needs an undistorted image (camera '" + camera.camera_name +
            "' has distortion): rectify it first");
    }
  }

  cv::Mat gray;
  cv::cvtColor(color_rgb8, gray, cv::COLOR_RGB2GRAY);
  const RawDetections raw = Detect(gray, dictionary_id, options.corner_refinement);

  MarkerDetection detection;
  detection.ids_seen = raw.ids;
  std::sort(detection.ids_seen.begin(), detection.ids_seen.end());
  const auto matches = std::count(raw.ids.begin(), raw.ids.end(), board.marker_id);
  if (raw.ids.empty()) {
    detection.reason = NothingFoundReason(gray, board, options);
    return detection;
  }
  if (matches == 0) {
    detection.reason = "marker not found: the colour image shows " + board.aruco_dictionary +
                       " ids " + IdList(detection.ids_seen) + " but the board's marker is id " +
                       std::to_string(board.marker_id);
    return detection;
  }
  if (matches > 1) {
    detection.reason = "marker id " + std::to_string(board.marker_id) + " is seen " +
                       std::to_string(matches) + " times: which one is the board's is ambiguous";
    return detection;
  }
  detection.found = true;
  const size_t index = static_cast<size_t>(
      std::find(raw.ids.begin(), raw.ids.end(), board.marker_id) - raw.ids.begin());
  std::array<Eigen::Vector2d, 4> corners_px;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2f& corner = raw.corners[index][static_cast<size_t>(k)];
    corners_px[static_cast<size_t>(k)] = Eigen::Vector2d(corner.x, corner.y);
  }
  if (options.corner_refinement == CornerRefinement::kEdgeFit) {
    const EdgeFitResult fit = FitMarkerOutline(gray, corners_px);
    if (!fit.converged) {
      detection.corners_px = corners_px;
      detection.reason = "the marker's outline fit failed: " + fit.reason;
      return detection;
    }
    double shift = 0;
    for (int k = 0; k < 4; ++k) shift = std::max(shift, (fit.corners_px[k] - corners_px[k]).norm());
    corners_px = fit.corners_px;
    detection.edge_fit_residual_rms = fit.residual_rms;
    detection.edge_fit_shift_px = shift;
  }
  EstimateMarkerPoseFromCorners(corners_px, camera, board, options, &detection);
  return detection;
}

Eigen::Isometry3d MirrorTilt(const Eigen::Isometry3d& X_CM) {
  const Eigen::Vector3d v = -X_CM.translation().normalized();  // marker centre to camera
  const Eigen::Vector3d n = X_CM.linear().col(2);
  const Eigen::Vector3d n_mirror = 2 * n.dot(v) * v - n;
  Eigen::Isometry3d X_CM_mirror = X_CM;
  X_CM_mirror.linear() =
      Eigen::Quaterniond::FromTwoVectors(n, n_mirror).toRotationMatrix() * X_CM.linear();
  return X_CM_mirror;
}

double ViewingAngleRad(const Eigen::Isometry3d& X_CM) {
  const Eigen::Vector3d towards_camera = -X_CM.translation().normalized();
  const Eigen::Vector3d z_M = X_CM.linear().col(2);
  return std::acos(std::clamp(z_M.dot(towards_camera), -1.0, 1.0));
}

std::string WhyTooOblique(double viewing_angle_rad, const MarkerDetectionOptions& options) {
  if (viewing_angle_rad <= options.max_viewing_angle_rad) return {};
  std::ostringstream why;
  why.precision(3);
  why << "marker seen too obliquely: " << viewing_angle_rad * kDegPerRad
      << " degrees between its normal and the viewing ray (limit "
      << options.max_viewing_angle_rad * kDegPerRad << ")";
  return why.str();
}

std::string WhyTooSmall(double min_side_px, const MarkerDetectionOptions& options) {
  if (min_side_px >= options.min_side_px) return {};
  std::ostringstream why;
  why.precision(3);
  why << "marker too small to trust: its shortest side is " << min_side_px << " px (limit "
      << options.min_side_px << " px)";
  return why.str();
}

void EstimateMarkerPoseFromCorners(const std::array<Eigen::Vector2d, 4>& corners_px,
                                   const CameraIntrinsics& camera, const Board& board,
                                   const MarkerDetectionOptions& options,
                                   MarkerDetection* detection_out) {
  MarkerDetection& detection = *detection_out;
  std::vector<cv::Point2d> image_points;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d& corner = corners_px[static_cast<size_t>(k)];
    detection.corners_px[static_cast<size_t>(k)] = corner;
    image_points.emplace_back(corner.x(), corner.y());
  }
  detection.has_corners = true;
  detection.min_side_px = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < 4; ++k) {
    detection.min_side_px =
        std::min(detection.min_side_px,
                 (detection.corners_px[k] - detection.corners_px[(k + 1) % 4]).norm());
  }

  // Pose: IPPE for a square (Collins and Bartoli, "Infinitesimal plane-based pose estimation",
  // IJCV 2014) gives both solutions of the planar ambiguity; each is refined by
  // Levenberg-Marquardt on the reprojection error (the maximum-likelihood pose for Gaussian corner
  // noise) and the better refined one is the pose. IPPE's own order is not trusted: on nearly
  // face-on views OpenCV 4.6's IPPE_SQUARE can return two poses 90 px off the corners, from which
  // LM reaches either tilt. The mirror tilt of the better (its normal reflected about the
  // viewing ray, refined) is a candidate too: where the two tilts are distinct minima it is the
  // other one, and otherwise LM brings it back.
  const Eigen::Matrix<double, 3, 4> p_MCorner = MarkerCornersInMarker(board.marker_size_m);
  std::vector<cv::Point3d> object_points;
  for (int k = 0; k < 4; ++k) {
    object_points.emplace_back(p_MCorner(0, k), p_MCorner(1, k), p_MCorner(2, k));
  }
  const cv::Mat K = CameraMatrixCv(camera), distortion = DistortionCv(camera);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat reprojection_errors;
  const int solutions = cv::solvePnPGeneric(object_points, image_points, K, distortion, rvecs,
                                            tvecs, false, cv::SOLVEPNP_IPPE_SQUARE, cv::noArray(),
                                            cv::noArray(), reprojection_errors);
  if (solutions < 1) {
    detection.reason = "marker pose: OpenCV's IPPE found no pose for the detected corners";
    detection.usable = false;
    return;
  }
  if (solutions > 1) {
    const double best = reprojection_errors.at<double>(0),
                 other = reprojection_errors.at<double>(1);
    detection.ambiguity_ratio = best > 0 ? other / best : std::numeric_limits<double>::infinity();
  }
  const auto rms_of = [&](const Eigen::Isometry3d& X_CM) {
    double squared = 0;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d predicted = ProjectToPixel(camera, X_CM * p_MCorner.col(k));
      squared += (predicted - corners_px[static_cast<size_t>(k)]).squaredNorm();
    }
    return std::sqrt(squared / 8);
  };
  const auto refined = [&](const Eigen::Isometry3d& X_CM_start) {
    cv::Vec3d rvec, tvec;
    RvecTvecFromTransform(X_CM_start, rvec, tvec);
    cv::Mat r(rvec), t(tvec);
    cv::solvePnPRefineLM(object_points, image_points, K, distortion, r, t);
    return TransformFromRvecTvec(cv::Vec3d(r), cv::Vec3d(t));
  };
  double best_rms = std::numeric_limits<double>::infinity();
  for (int s = 0; s < solutions; ++s) {
    const Eigen::Isometry3d X_CM = refined(TransformFromRvecTvec(
        cv::Vec3d(rvecs[static_cast<size_t>(s)]), cv::Vec3d(tvecs[static_cast<size_t>(s)])));
    if (const double rms = rms_of(X_CM); rms < best_rms) {
      best_rms = rms;
      detection.X_CM = X_CM;
    }
  }
  const Eigen::Isometry3d X_CM_mirror = refined(MirrorTilt(detection.X_CM));
  if (const double rms = rms_of(X_CM_mirror); rms < best_rms) {
    best_rms = rms;
    detection.X_CM = X_CM_mirror;
  }
  detection.reprojection_rms_px = best_rms;
  detection.viewing_angle_rad = ViewingAngleRad(detection.X_CM);

  std::ostringstream why;
  why.precision(3);
  if (std::string oblique = WhyTooOblique(detection.viewing_angle_rad, options); !oblique.empty()) {
    why << oblique;
  } else if (std::string small = WhyTooSmall(detection.min_side_px, options); !small.empty()) {
    why << small;
  } else if (detection.reprojection_rms_px > options.max_reprojection_rms_px) {
    why << "marker corners do not fit a flat square: reprojection RMS "
        << detection.reprojection_rms_px << " px (limit " << options.max_reprojection_rms_px
        << " px; wrong intrinsics or a bent print?)";
  }
  detection.reason = why.str();
  detection.usable = detection.reason.empty();
}

}  // namespace rigidcal::vision
