#include "vision/stereo_rectification.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace rigidcal::vision {
namespace {

// How far from exact a calibration file's numbers may be and still be what they claim (YAML and
// camera_info carry them in decimal: 1e-9 is far below any pixel).
constexpr double kTolerance = 1e-9;

std::string Fail(const char* eye, const std::string& what) {
  return std::string(eye) + " eye's camera_info: " + what;
}

// Why one eye's calibration is unusable, or empty.
std::string WhyEyeInvalid(const EyeCalibration& eye, const char* name) {
  if (const std::string why = eye.raw.WhyInvalid(); !why.empty()) return Fail(name, why);
  const Eigen::Matrix3d& R = eye.R;
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      R.determinant() < 0) {
    std::ostringstream why;
    why << "R is not a rotation: [" << R.format(Eigen::IOFormat(6, 0, ", ", "; ")) << "]";
    return Fail(name, why.str());
  }
  const Eigen::Matrix<double, 3, 4>& P = eye.P;
  const bool pinhole = P.allFinite() && P(0, 0) > 0 && P(1, 1) > 0 &&
                       std::abs(P(0, 1)) <= kTolerance && std::abs(P(1, 0)) <= kTolerance &&
                       std::abs(P(1, 3)) <= kTolerance && std::abs(P(2, 0)) <= kTolerance &&
                       std::abs(P(2, 1)) <= kTolerance && std::abs(P(2, 2) - 1) <= kTolerance &&
                       std::abs(P(2, 3)) <= kTolerance;
  if (!pinhole) {
    std::ostringstream why;
    why << "P is not a rectified projection [fx 0 cx Tx; 0 fy cy 0; 0 0 1 0]: ["
        << P.format(Eigen::IOFormat(6, 0, ", ", "; ")) << "]";
    return Fail(name, why.str());
  }
  return "";
}

void Tabulate(const EyeCalibration& eye, cv::Mat* map_x, cv::Mat* map_y) {
  cv::Mat K, R, P;
  cv::eigen2cv(eye.raw.K(), K);
  cv::eigen2cv(eye.R, R);
  cv::eigen2cv(Eigen::Matrix3d(eye.P.leftCols<3>()), P);
  const cv::Mat D = eye.raw.distortion.empty() ? cv::Mat() : cv::Mat(eye.raw.distortion).clone();
  cv::initUndistortRectifyMap(K, D, R, P, cv::Size(eye.raw.width, eye.raw.height), CV_32FC1, *map_x,
                              *map_y);
}

bool IsIdentity(const EyeCalibration& eye) {
  bool no_distortion = true;
  for (double d : eye.raw.distortion) no_distortion = no_distortion && d == 0;
  return no_distortion && eye.R == Eigen::Matrix3d::Identity() &&
         Eigen::Matrix3d(eye.P.leftCols<3>()) == eye.raw.K();
}

}  // namespace

EyeCalibration EyeCalibrationOfCameraInfo(const CameraIntrinsics& raw,
                                          const std::array<double, 9>& R,
                                          const std::array<double, 12>& P, bool images_rectified) {
  bool calibrated = false;
  for (double p : P) calibrated = calibrated || p != 0.0;
  if (!calibrated) {
    throw std::invalid_argument(
        "camera_info P is all zero: the eye has no stereo calibration (camera_calibration's "
        "cameracalibrator.py with --approximate for a stereo pair)");
  }
  EyeCalibration eye;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) eye.P(r, c) = P[static_cast<size_t>(4 * r + c)];
  }
  if (images_rectified) {
    eye.raw.camera_name = raw.camera_name;
    eye.raw.width = raw.width;
    eye.raw.height = raw.height;
    eye.raw.fx = eye.P(0, 0);
    eye.raw.fy = eye.P(1, 1);
    eye.raw.cx = eye.P(0, 2);
    eye.raw.cy = eye.P(1, 2);
    if (const std::string why = eye.raw.WhyInvalid(); !why.empty())
      throw std::invalid_argument("camera_info P: " + why);
    return eye;  // R = I
  }
  eye.raw = raw;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) eye.R(r, c) = R[static_cast<size_t>(3 * r + c)];
  }
  return eye;
}

StereoRectifier::StereoRectifier(const EyeCalibration& left, const EyeCalibration& right) {
  for (const auto& [eye, name] : {std::pair{&left, "left"}, std::pair{&right, "right"}}) {
    if (const std::string why = WhyEyeInvalid(*eye, name); !why.empty()) {
      throw std::invalid_argument(why);
    }
  }
  std::ostringstream why;
  if (left.raw.width != right.raw.width || left.raw.height != right.raw.height) {
    why << "the eyes' images differ in size: left " << left.raw.width << " x " << left.raw.height
        << ", right " << right.raw.width << " x " << right.raw.height;
  } else if (std::abs(left.P(0, 3)) > kTolerance) {
    why << "the left eye's P[0][3] (Tx) is " << left.P(0, 3)
        << ", not 0: the left eye is the camera frame";
  } else if (!(right.P(0, 3) < 0)) {
    why << "the right eye's P[0][3] (Tx = -fx B) is " << right.P(0, 3)
        << ", not < 0: the right eye must be at +B along the left's x (are the eyes swapped?)";
  } else if (std::abs(left.P(0, 0) - right.P(0, 0)) > kTolerance ||
             std::abs(left.P(1, 1) - right.P(1, 1)) > kTolerance ||
             std::abs(left.P(1, 2) - right.P(1, 2)) > kTolerance) {
    why << "the eyes' P differ in fx, fy or cy (left " << left.P(0, 0) << ", " << left.P(1, 1)
        << ", " << left.P(1, 2) << "; right " << right.P(0, 0) << ", " << right.P(1, 1) << ", "
        << right.P(1, 2) << "): not a rectified pair, whose rows align";
  }
  if (!why.str().empty()) throw std::invalid_argument("stereo calibration: " + why.str());

  pair_.left.camera_name = left.raw.camera_name;
  pair_.left.width = left.raw.width;
  pair_.left.height = left.raw.height;
  pair_.left.fx = left.P(0, 0);
  pair_.left.fy = left.P(1, 1);
  pair_.left.cx = left.P(0, 2);
  pair_.left.cy = left.P(1, 2);
  pair_.right_cx_px = right.P(0, 2);
  pair_.baseline_m = -right.P(0, 3) / right.P(0, 0);
  if (const std::string invalid = pair_.WhyInvalid(); !invalid.empty()) {
    throw std::invalid_argument("stereo calibration: the rectified pair: " + invalid);
  }
  identity_ = IsIdentity(left) && IsIdentity(right);
  if (!identity_) {
    Tabulate(left, &left_x_, &left_y_);
    Tabulate(right, &right_x_, &right_y_);
  }
}

cv::Mat StereoRectifier::RectifyLeft(const cv::Mat& raw) const {
  return Rectify(raw, left_x_, left_y_, "left");
}

cv::Mat StereoRectifier::RectifyRight(const cv::Mat& raw) const {
  return Rectify(raw, right_x_, right_y_, "right");
}

cv::Mat StereoRectifier::Rectify(const cv::Mat& raw, const cv::Mat& map_x, const cv::Mat& map_y,
                                 const char* eye) const {
  if (raw.cols != pair_.left.width || raw.rows != pair_.left.height) {
    throw std::invalid_argument(std::string("StereoRectifier: the ") + eye + " image is " +
                                std::to_string(raw.cols) + " x " + std::to_string(raw.rows) +
                                ", its camera_info says " + std::to_string(pair_.left.width) +
                                " x " + std::to_string(pair_.left.height));
  }
  if (identity_) return raw.clone();
  cv::Mat rectified;
  cv::remap(raw, rectified, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar());
  return rectified;
}

Eigen::Vector2d RawPixelOfRectified(const EyeCalibration& eye,
                                    const Eigen::Vector2d& rectified_px) {
  const Eigen::Matrix3d P = eye.P.leftCols<3>();
  const Eigen::Vector3d ray = eye.R.transpose() * P.inverse() * rectified_px.homogeneous();
  return ProjectToPixel(eye.raw, ray);
}

}  // namespace rigidcal::vision
