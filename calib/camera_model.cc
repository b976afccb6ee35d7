#include "calib/camera_model.h"

#include <cmath>
#include <sstream>

namespace rigidcal {
namespace {

// plumb_bob (Brown-Conrady): normalised (x, y) -> distorted (x', y').
Eigen::Vector2d Distort(const std::vector<double>& d, const Eigen::Vector2d& xy) {
  if (d.empty()) return xy;
  const double x = xy.x(), y = xy.y(), r2 = x * x + y * y;
  const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  return {x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x),
          y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y};
}

}  // namespace

std::string CameraIntrinsics::WhyInvalid() const {
  std::ostringstream why;
  if (width <= 0 || height <= 0) {
    why << "image size " << width << " x " << height << " is not positive";
  } else if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy)) {
    why << "focal lengths fx = " << fx << ", fy = " << fy << " are not positive";
  } else if (!(cx >= 0 && cx <= width) || !(cy >= 0 && cy <= height)) {
    why << "principal point (" << cx << ", " << cy << ") is outside the " << width << " x "
        << height << " image";
  } else if (distortion_model != "plumb_bob" && distortion_model != "none") {
    why << "distortion model '" << distortion_model << "' is not supported (plumb_bob)";
  } else if (!distortion.empty() && distortion.size() != 5) {
    why << "plumb_bob needs 5 distortion coefficients [k1, k2, p1, p2, k3], got "
        << distortion.size();
  }
  return why.str();
}

Eigen::Matrix3d CameraIntrinsics::K() const {
  Eigen::Matrix3d K;
  K << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return K;
}

Eigen::Vector2d ProjectToPixel(const CameraIntrinsics& camera, const Eigen::Vector3d& p_CQ) {
  const Eigen::Vector2d xy = Distort(camera.distortion, p_CQ.head<2>() / p_CQ.z());
  return {camera.fx * xy.x() + camera.cx, camera.fy * xy.y() + camera.cy};
}

Eigen::Vector3d BackProjectPixel(const CameraIntrinsics& camera, const Eigen::Vector2d& pixel,
                                 double z_m) {
  const Eigen::Vector2d distorted((pixel.x() - camera.cx) / camera.fx,
                                  (pixel.y() - camera.cy) / camera.fy);
  Eigen::Vector2d xy = distorted;
  for (int iteration = 0; iteration < 20 && !camera.distortion.empty(); ++iteration) {
    xy += distorted - Distort(camera.distortion, xy);
  }
  return {xy.x() * z_m, xy.y() * z_m, z_m};
}

}  // namespace rigidcal
