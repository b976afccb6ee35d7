#pragma once
// A stereo endoscope's raw pair rectified as ROS's stereo_image_proc rectifies it (facts.md,
// "Stereo endoscopes": dvrk_video publishes `/<rig>/left/image_raw` and `/<rig>/right/image_raw`,
// each with the camera_info of camera_calibration's stereo calibration). Each eye's camera_info
// holds its raw camera (K, D: plumb_bob), the rotation R from the raw eye to the rectified one, and
// the rectified projection P = [fx' 0 cx' Tx; 0 fy' cy' 0; 0 0 1 0], Tx = -fx' B for the right eye
// and 0 for the left. A rectified pixel (u, v) of an eye shows the raw pixel
//   K distort(R^T P'^-1 (u, v, 1)),  P' the 3 x 3 part of P,
// which cv::initUndistortRectifyMap(K, D, R, P') tabulates; the image is sampled there bilinearly
// (stereo_image_proc's default interpolation). The rectified pair is what the rest of rigidcal takes
// (calib/stereo_marker.h's RectifiedStereo; the dataset's images and camera_right.yaml): the left
// eye's rectified camera is the camera frame C.

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <string>

#include "calib/camera_model.h"
#include "calib/stereo_marker.h"

namespace rigidcal::vision {

/// One eye's calibration as its camera_info states it.
struct EyeCalibration {
  CameraIntrinsics raw;                             ///< K and D of the raw image; its size.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< Raw eye to rectified eye.
  Eigen::Matrix<double, 3, 4> P = Eigen::Matrix<double, 3, 4>::Zero();  ///< Rectified projection.
};

/// One eye's calibration from its camera_info's fields (facts.md, "Stereo endoscopes"), the one
/// conversion of that convention (rig/ros's live camera and `rigidcal import`'s bags both call it):
/// `R` row-major 3 x 3, `P` row-major 3 x 4. For raw images (`images_rectified` false) `raw` is
/// the raw camera (K and D, as the caller converted them), R and P the rectification; for
/// rectified images (stereo_image_proc's image_rect_color, which keeps the raw camera_info) only P
/// applies: the raw camera is P's 3 x 3 part without distortion (`raw`'s name and size kept), R
/// the identity. Throws std::invalid_argument for an all-zero P (an eye without a stereo
/// calibration) or a P whose camera is unusable; the rest is StereoRectifier's to check.
EyeCalibration EyeCalibrationOfCameraInfo(const CameraIntrinsics& raw,
                                          const std::array<double, 9>& R,
                                          const std::array<double, 12>& P, bool images_rectified);

/// The rectification of a calibrated pair: built once from both eyes' calibrations, then applied to
/// every frame.
class StereoRectifier {
 public:
  /// Checks that the two calibrations make a rectified pair and tabulates the maps. Throws
  /// std::invalid_argument, naming the eye and the value, for an invalid raw camera, R not a
  /// rotation, a P that is not [fx 0 cx Tx; 0 fy cy 0; 0 0 1 0] with fx, fy > 0, the left's Tx not
  /// 0, the right's not < 0 (B = -Tx / fx, the right eye at +B along C's x), eyes of different
  /// sizes, or P's fx, fy and cy differing between the eyes (the rows would not align).
  StereoRectifier(const EyeCalibration& left, const EyeCalibration& right);

  /// The rectified pair: the left eye's camera (P's fx, fy, cx, cy, no distortion, the raw
  /// camera's name and size), the right's cx, and B.
  const RectifiedStereo& pair() const { return pair_; }
  /// Whether both eyes' images are rectified already: no distortion, R = I and P's 3 x 3 part K
  /// (a publisher of rectified images, or the simulator's pair). Then Rectify returns the images
  /// unchanged, byte for byte.
  bool identity() const { return identity_; }

  /// The eye's image (any type OpenCV remaps, of its raw camera's size) rectified. Throws
  /// std::invalid_argument for an image of another size.
  cv::Mat RectifyLeft(const cv::Mat& raw) const;
  cv::Mat RectifyRight(const cv::Mat& raw) const;

 private:
  cv::Mat Rectify(const cv::Mat& raw, const cv::Mat& map_x, const cv::Mat& map_y,
                  const char* eye) const;

  RectifiedStereo pair_;
  bool identity_ = false;
  cv::Mat left_x_, left_y_, right_x_, right_y_;
};

/// The raw pixel that the eye's rectified pixel `rectified_px` shows: the map's value there,
/// computed directly (for tests and for a pixel's worth of checking).
Eigen::Vector2d RawPixelOfRectified(const EyeCalibration& eye, const Eigen::Vector2d& rectified_px);

}  // namespace rigidcal::vision
