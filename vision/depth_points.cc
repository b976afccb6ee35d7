#include "vision/depth_points.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "vision/images.h"

namespace rigidcal::vision {

double DepthNoiseModel::ReadingRms_m(double z_m) const {
  const double stereo = StereoRms_m(z_m);
  return std::sqrt(stereo * stereo + quantisation_m * quantisation_m / 12.0);
}

Eigen::Matrix3Xd DepthToPoints(const cv::Mat& depth_mm, const CameraIntrinsics& camera,
                               const cv::Mat& mask) {
  if (const std::string why = WhyDepthImageInvalid(depth_mm, camera); !why.empty()) {
    throw std::invalid_argument("DepthToPoints: " + why);
  }
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != depth_mm.size())) {
    throw std::invalid_argument("DepthToPoints: the mask must be CV_8UC1 of the depth image's size");
  }
  // Count first so that the matrix is allocated once.
  Eigen::Index count = 0;
  for (int v = 0; v < depth_mm.rows; ++v) {
    const uint16_t* depth_row = depth_mm.ptr<uint16_t>(v);
    const uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<uint8_t>(v);
    for (int u = 0; u < depth_mm.cols; ++u) {
      if (depth_row[u] != 0 && (mask_row == nullptr || mask_row[u] != 0)) ++count;
    }
  }
  Eigen::Matrix3Xd p_CQ(3, count);
  const bool pinhole = camera.distortion.empty();
  Eigen::Index column = 0;
  for (int v = 0; v < depth_mm.rows; ++v) {
    const uint16_t* depth_row = depth_mm.ptr<uint16_t>(v);
    const uint8_t* mask_row = mask.empty() ? nullptr : mask.ptr<uint8_t>(v);
    const double y_normalised = (v - camera.cy) / camera.fy;
    for (int u = 0; u < depth_mm.cols; ++u) {
      if (depth_row[u] == 0 || (mask_row != nullptr && mask_row[u] == 0)) continue;
      const double z_m = 1e-3 * depth_row[u];
      if (pinhole) {
        p_CQ.col(column++) << (u - camera.cx) / camera.fx * z_m, y_normalised * z_m, z_m;
      } else {
        p_CQ.col(column++) = BackProjectPixel(camera, Eigen::Vector2d(u, v), z_m);
      }
    }
  }
  return p_CQ;
}

}  // namespace rigidcal::vision
