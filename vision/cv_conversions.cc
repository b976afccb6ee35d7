#include "vision/cv_conversions.h"

#include <opencv2/calib3d.hpp>

namespace rigidcal::vision {

Eigen::Isometry3d TransformFromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  cv::Matx33d R_cv;
  cv::Rodrigues(rvec, R_cv);
  Eigen::Matrix3d R_AB;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R_AB(r, c) = R_cv(r, c);
  }
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
  X_AB.linear() = R_AB;
  X_AB.translation() = Eigen::Vector3d(tvec[0], tvec[1], tvec[2]);
  return X_AB;
}

void RvecTvecFromTransform(const Eigen::Isometry3d& X_AB, cv::Vec3d& rvec, cv::Vec3d& tvec) {
  cv::Matx33d R_cv;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R_cv(r, c) = X_AB.linear()(r, c);
  }
  cv::Rodrigues(R_cv, rvec);
  const Eigen::Vector3d& p_AB = X_AB.translation();
  tvec = cv::Vec3d(p_AB.x(), p_AB.y(), p_AB.z());
}

cv::Mat CameraMatrixCv(const CameraIntrinsics& camera) {
  return (cv::Mat_<double>(3, 3) << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
}

cv::Mat DistortionCv(const CameraIntrinsics& camera) {
  cv::Mat distortion = cv::Mat::zeros(1, 5, CV_64F);
  for (size_t i = 0; i < camera.distortion.size() && i < 5; ++i) {
    distortion.at<double>(0, static_cast<int>(i)) = camera.distortion[i];
  }
  return distortion;
}

}  // namespace rigidcal::vision
