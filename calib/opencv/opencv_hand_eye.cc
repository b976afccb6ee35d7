#include "calib/opencv/opencv_hand_eye.h"

#include <cctype>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <sstream>

#include "calib/transform.h"

namespace rigidcal {
namespace {

struct CvPose {
  cv::Mat R, t;  // 3 x 3 and 3 x 1, CV_64F
};

CvPose ToCv(const Eigen::Isometry3d& X) {
  CvPose pose;
  const Eigen::Matrix3d R = X.linear();
  const Eigen::Vector3d t = X.translation();
  cv::eigen2cv(R, pose.R);
  cv::eigen2cv(t, pose.t);
  return pose;
}

Eigen::Isometry3d FromCv(const cv::Mat& R_cv, const cv::Mat& t_cv) {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  cv::cv2eigen(R_cv, R);
  cv::cv2eigen(t_cv, t);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = t;
  return X;
}

// The classic eye-in-hand form: R_gripper2base = R_BkK, R_target2cam = R_CM, output cam2gripper X_KC.
Eigen::Isometry3d SolveEyeInHand(const HandEyeMotions& motions, cv::HandEyeCalibrationMethod method) {
  std::vector<cv::Mat> R_gripper2base, t_gripper2base, R_target2cam, t_target2cam;
  for (size_t j = 0; j < motions.X_BkK.size(); ++j) {
    const CvPose K = ToCv(motions.X_BkK[j]), M = ToCv(motions.X_CM[j]);
    R_gripper2base.push_back(K.R);
    t_gripper2base.push_back(K.t);
    R_target2cam.push_back(M.R);
    t_target2cam.push_back(M.t);
  }
  cv::Mat R_cam2gripper, t_cam2gripper;
  cv::calibrateHandEye(R_gripper2base, t_gripper2base, R_target2cam, t_target2cam, R_cam2gripper,
                       t_cam2gripper, method);
  return FromCv(R_cam2gripper, t_cam2gripper);
}

// The robot-world form AX = ZB: world2cam = X_CM, base2gripper = X_KBk; outputs base2world X_MBk
// (unused here) and gripper2cam X_CK, so X_KC is its inverse.
Eigen::Isometry3d SolveRobotWorld(const HandEyeMotions& motions,
                                  cv::RobotWorldHandEyeCalibrationMethod method) {
  std::vector<cv::Mat> R_world2cam, t_world2cam, R_base2gripper, t_base2gripper;
  for (size_t j = 0; j < motions.X_BkK.size(); ++j) {
    const CvPose M = ToCv(motions.X_CM[j]), K_inv = ToCv(motions.X_BkK[j].inverse());
    R_world2cam.push_back(M.R);
    t_world2cam.push_back(M.t);
    R_base2gripper.push_back(K_inv.R);
    t_base2gripper.push_back(K_inv.t);
  }
  cv::Mat R_base2world, t_base2world, R_gripper2cam, t_gripper2cam;
  cv::calibrateRobotWorldHandEye(R_world2cam, t_world2cam, R_base2gripper, t_base2gripper,
                                 R_base2world, t_base2world, R_gripper2cam, t_gripper2cam, method);
  return FromCv(R_gripper2cam, t_gripper2cam).inverse();
}

}  // namespace

const std::vector<OpenCvHandEyeMethod>& AllOpenCvHandEyeMethods() {
  static const std::vector<OpenCvHandEyeMethod> all = {
      OpenCvHandEyeMethod::kTsai,       OpenCvHandEyeMethod::kPark, OpenCvHandEyeMethod::kHoraud,
      OpenCvHandEyeMethod::kAndreff,    OpenCvHandEyeMethod::kDaniilidis,
      OpenCvHandEyeMethod::kShah,       OpenCvHandEyeMethod::kLi};
  return all;
}

std::string_view OpenCvHandEyeKey(OpenCvHandEyeMethod method) {
  switch (method) {
    case OpenCvHandEyeMethod::kTsai: return "opencv_tsai";
    case OpenCvHandEyeMethod::kPark: return "opencv_park";
    case OpenCvHandEyeMethod::kHoraud: return "opencv_horaud";
    case OpenCvHandEyeMethod::kAndreff: return "opencv_andreff";
    case OpenCvHandEyeMethod::kDaniilidis: return "opencv_daniilidis";
    case OpenCvHandEyeMethod::kShah: return "opencv_shah";
    case OpenCvHandEyeMethod::kLi: return "opencv_li";
  }
  return "opencv_unknown";
}

HandEyeEstimate SolveHandEyeOpenCv(const HandEyeMotions& motions, OpenCvHandEyeMethod method) {
  HandEyeEstimate estimate;
  estimate.summary.reason = WhyMotionsDegenerate(motions);
  if (!estimate.summary.reason.empty()) return estimate;
  try {
    switch (method) {
      case OpenCvHandEyeMethod::kTsai:
        estimate.X_KC = SolveEyeInHand(motions, cv::CALIB_HAND_EYE_TSAI);
        break;
      case OpenCvHandEyeMethod::kPark:
        estimate.X_KC = SolveEyeInHand(motions, cv::CALIB_HAND_EYE_PARK);
        break;
      case OpenCvHandEyeMethod::kHoraud:
        estimate.X_KC = SolveEyeInHand(motions, cv::CALIB_HAND_EYE_HORAUD);
        break;
      case OpenCvHandEyeMethod::kAndreff:
        estimate.X_KC = SolveEyeInHand(motions, cv::CALIB_HAND_EYE_ANDREFF);
        break;
      case OpenCvHandEyeMethod::kDaniilidis:
        estimate.X_KC = SolveEyeInHand(motions, cv::CALIB_HAND_EYE_DANIILIDIS);
        break;
      case OpenCvHandEyeMethod::kShah:
        estimate.X_KC = SolveRobotWorld(motions, cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH);
        break;
      case OpenCvHandEyeMethod::kLi:
        estimate.X_KC = SolveRobotWorld(motions, cv::CALIB_ROBOT_WORLD_HAND_EYE_LI);
        break;
    }
  } catch (const cv::Exception& e) {
    std::string what = e.what();
    while (!what.empty() && std::isspace(static_cast<unsigned char>(what.back()))) what.pop_back();
    estimate.summary.reason = "OpenCV failed: " + what;
    return estimate;
  }
  const std::string why_not_rigid = WhyNotRigid(estimate.X_KC.matrix(), 1e-6);
  if (!why_not_rigid.empty()) {
    estimate.summary.reason = "OpenCV 4.6 returned no valid transform: " + why_not_rigid;
    return estimate;
  }
  ComputeHandEyeResiduals(motions, estimate.X_KC, &estimate.summary);
  const HandEyeSummary reference = SolveHandEyeTsaiLenz(motions).summary;
  const double max_rotation_rad =
      kResidualRatio * reference.rotation_residual_rad + kResidualFloorRotation_rad;
  const double max_translation_m =
      kResidualRatio * reference.translation_residual_m + kResidualFloorTranslation_m;
  if (!(estimate.summary.rotation_residual_rad <= max_rotation_rad) ||
      !(estimate.summary.translation_residual_m <= max_translation_m)) {
    std::ostringstream why;
    why << "OpenCV 4.6's solution does not fit the motions: RMS residual "
        << estimate.summary.rotation_residual_rad * 180 / std::numbers::pi << " degrees and "
        << estimate.summary.translation_residual_m * 1e3 << " mm, against at most "
        << max_rotation_rad * 180 / std::numbers::pi << " degrees and " << max_translation_m * 1e3
        << " mm (" << kResidualRatio << " times the project's Tsai-Lenz on the same captures)";
    estimate.summary.reason = why.str();
    return estimate;
  }
  estimate.summary.usable = true;
  return estimate;
}

}  // namespace rigidcal
