#pragma once
// The pinhole camera with plumb_bob distortion, as the ROS camera_calibration YAML and OpenCV
// describe it. Points are in the camera optical frame C (x right, y down, z forward), metres;
// pixels are (u, v) with the origin at the centre of the top-left pixel.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rigidcal {

struct CameraIntrinsics {
  std::string camera_name = "camera";
  int width = 0, height = 0;              ///< Pixels.
  double fx = 0, fy = 0, cx = 0, cy = 0;  ///< Pixels.
  std::string distortion_model = "plumb_bob";
  std::vector<double> distortion;  ///< Empty (none) or [k1, k2, p1, p2, k3].

  /// Why these intrinsics are unusable (sizes or focal lengths not positive, principal point off
  /// the image, a distortion vector that is neither empty nor 5 values, an unknown model), or
  /// empty.
  std::string WhyInvalid() const;

  /// The 3 x 3 camera matrix K.
  Eigen::Matrix3d K() const;
};

/// The pixel where p_CQ (z > 0) appears, distortion applied.
Eigen::Vector2d ProjectToPixel(const CameraIntrinsics& camera, const Eigen::Vector3d& p_CQ);

/// The point at depth `z_m` (along the optical axis) seen at `pixel`, distortion removed by
/// fixed-point iteration (converges for the mild distortion of a D435's colour camera).
Eigen::Vector3d BackProjectPixel(const CameraIntrinsics& camera, const Eigen::Vector2d& pixel,
                                 double z_m);

}  // namespace rigidcal
