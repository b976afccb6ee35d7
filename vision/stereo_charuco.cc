#include "vision/stereo_charuco.h"

#include <map>
#include <sstream>
#include <stdexcept>

#include "vision/aruco_detection.h"

namespace rigidcal::vision {

StereoPatchResult EstimatePatchFromStereoImages(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                                                const RectifiedStereo& stereo, const Board& board,
                                                double corner_sigma_px,
                                                double max_viewing_angle_rad) {
  const char* who = "EstimatePatchFromStereoImages";
  if (const std::string why = stereo.WhyInvalid(); !why.empty())
    throw std::invalid_argument(std::string(who) + ": " + why);
  if (board.pattern != BoardPattern::kCharuco)
    throw std::invalid_argument(std::string(who) + ": the board has no ChArUco patch");
  if (const std::string why = board.WhyInvalid(); !why.empty())
    throw std::invalid_argument(std::string(who) + ": board: " + why);
  const CharucoTarget patch = board.CharucoPatch();
  const Eigen::Isometry3d X_MT = board.X_MT();
  CameraIntrinsics right_camera = stereo.left;
  right_camera.cx = stereo.right_cx_px;
  StereoPatchResult result;
  result.left = DetectCharuco(left_rgb8, stereo.left, patch);
  result.right = DetectCharuco(right_rgb8, right_camera, patch);
  const Eigen::Matrix3Xd p_TQ = patch.CornersInTarget();
  if (result.left.usable) {
    result.left_X_CM = result.left.X_CT * X_MT.inverse();
    Eigen::Matrix3Xd p_MQ(3, static_cast<Eigen::Index>(result.left.ids.size()));
    for (size_t k = 0; k < result.left.ids.size(); ++k)
      p_MQ.col(static_cast<Eigen::Index>(k)) = X_MT * Eigen::Vector3d(p_TQ.col(result.left.ids[k]));
    result.left_predicted =
        PredictStereoPointsPoseError(*result.left_X_CM, p_MQ, stereo, board, corner_sigma_px, true);
  }
  for (const auto& [eye, detection] : {std::pair{"left", &result.left}, {"right", &result.right}}) {
    if (detection->ids.empty()) {
      result.reason = std::string(eye) + " eye: " + detection->reason;
      return result;
    }
  }
  // The corners both eyes found, by id (each detection's ids ascend).
  std::map<int, Eigen::Index> in_right;
  for (size_t k = 0; k < result.right.ids.size(); ++k)
    in_right[result.right.ids[k]] = static_cast<Eigen::Index>(k);
  std::vector<Eigen::Index> left_columns, right_columns;
  for (size_t k = 0; k < result.left.ids.size(); ++k) {
    if (const auto found = in_right.find(result.left.ids[k]); found != in_right.end()) {
      left_columns.push_back(static_cast<Eigen::Index>(k));
      right_columns.push_back(found->second);
    }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(left_columns.size());
  result.corners_matched = static_cast<int>(n);
  StereoTargetPoints points;
  points.p_MQ.resize(3, n);
  points.left_px.resize(2, n);
  points.right_px.resize(2, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const int id = result.left.ids[static_cast<size_t>(left_columns[static_cast<size_t>(k)])];
    points.p_MQ.col(k) = X_MT * Eigen::Vector3d(p_TQ.col(id));
    points.left_px.col(k) = result.left.corners_px.col(left_columns[static_cast<size_t>(k)]);
    points.right_px.col(k) = result.right.corners_px.col(right_columns[static_cast<size_t>(k)]);
  }
  result.stereo = EstimateTargetFromStereo(points, stereo);
  MarkerDetectionOptions limits;
  limits.max_viewing_angle_rad = max_viewing_angle_rad;
  // The joint fit from both poses the eyes gave: the left's one-image pose (solvePnP on its
  // corners) and the triangulated one.
  std::vector<Eigen::Isometry3d> starts;
  std::vector<std::string> start_names;
  if (result.left_X_CM) {
    starts.push_back(*result.left_X_CM);
    start_names.push_back("left eye's pose");
  }
  if (result.stereo.usable) {
    starts.push_back(result.stereo.X_CM);
    start_names.push_back("triangulated pose");
  }
  if (n < StereoTargetOptions{}.min_points) {
    result.joint.reason = std::to_string(n) + " corners seen by both eyes (at least " +
                          std::to_string(StereoTargetOptions{}.min_points) + ")";
  } else if (starts.empty()) {
    result.joint.reason = "no starting pose: " + result.left.reason + "; " + result.stereo.reason;
  } else {
    result.joint = FitPoseToStereoPoints(points, stereo, starts);
    if (result.joint.start >= 0)
      result.joint_start = start_names[static_cast<size_t>(result.joint.start)];
  }
  if (result.joint.usable) {
    result.joint_viewing_angle_rad = ViewingAngleRad(result.joint.X_CM);
    if (std::string oblique = WhyTooOblique(result.joint_viewing_angle_rad, limits);
        !oblique.empty()) {
      result.joint.usable = false;
      result.joint.reason = "the joint fit's " + oblique;
    }
  }
  if (result.joint.usable)
    result.joint_predicted = PredictStereoPointsPoseError(result.joint.X_CM, points.p_MQ, stereo,
                                                          board, corner_sigma_px);
  if (!result.stereo.usable) {
    result.reason = result.stereo.reason;
    return result;
  }
  result.viewing_angle_rad = ViewingAngleRad(result.stereo.X_CM);
  if (std::string oblique = WhyTooOblique(result.viewing_angle_rad, limits); !oblique.empty()) {
    result.reason = "the triangulated patch's " + oblique;
    return result;
  }
  result.predicted = PredictStereoTargetError(points, stereo, board, corner_sigma_px);
  result.usable = true;
  return result;
}

}  // namespace rigidcal::vision
