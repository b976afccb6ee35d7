#pragma once
// The conversions between OpenCV's conventions and rigidcal's, each done once, here.
//   - A pose as OpenCV's solvePnP returns it, a Rodrigues rotation vector rvec and a translation
//     tvec that map marker coordinates into the camera (p_C = R(rvec) p_M + tvec), is X_CM.
//   - OpenCV's camera matrix and distortion vector from CameraIntrinsics.
// Frames: see calib/frames.h.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "calib/camera_model.h"

namespace rigidcal::vision {

/// The pose X_AB of OpenCV's (rvec, tvec) for the map p_A = R(rvec) p_B + tvec (solvePnP's output
/// with A the camera and B the object). Lengths in the unit of tvec (metres in rigidcal).
Eigen::Isometry3d TransformFromRvecTvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec);

/// The inverse of TransformFromRvecTvec: (rvec, tvec) of X_AB.
void RvecTvecFromTransform(const Eigen::Isometry3d& X_AB, cv::Vec3d& rvec, cv::Vec3d& tvec);

/// The 3 x 3 camera matrix K as a CV_64F cv::Mat.
cv::Mat CameraMatrixCv(const CameraIntrinsics& camera);

/// The plumb_bob coefficients [k1, k2, p1, p2, k3] as a 1 x 5 CV_64F cv::Mat (all zero when the
/// intrinsics have none: OpenCV's "no distortion").
cv::Mat DistortionCv(const CameraIntrinsics& camera);

}  // namespace rigidcal::vision
