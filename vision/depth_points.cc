#include "vision/depth_points.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "vision/images.h"

namespace rigidcal::vision {

namespace {

// As sim/pixel_pass.h (which vision cannot include): with GCC on x86-64 the loop is compiled for
// AVX2 beside the baseline, the same IEEE operations in each, so the same bytes.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute(target_clones)
#define RIGIDCAL_VISION_PIXEL_PASS __attribute__((target_clones("avx2", "default")))
#endif
#endif
#ifndef RIGIDCAL_VISION_PIXEL_PASS
#define RIGIDCAL_VISION_PIXEL_PASS
#endif

/// z[u] = depth_mm[u] * 0.001f: an exact integer to float, times the float nearest to 1/1000
/// (within a unit of float's last place of depth / 1000: 3e-8 m at 0.5 m); 0 stays 0. A loop that
/// vectorises.
RIGIDCAL_VISION_PIXEL_PASS void MillimetresToMetres(const uint16_t* __restrict depth_mm,
                                                    float* __restrict z_m, size_t n) {
  for (size_t u = 0; u < n; ++u) z_m[u] = static_cast<float>(depth_mm[u]) * 0.001f;
}

}  // namespace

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
    throw std::invalid_argument(
        "DepthToPoints: the mask must be CV_8UC1 of the depth image's size");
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

void DepthToOrganisedPoints(const cv::Mat& depth_mm, const CameraIntrinsics& camera,
                            OrganisedPoints& points) {
  if (const std::string why = WhyDepthImageInvalid(depth_mm, camera); !why.empty()) {
    throw std::invalid_argument("DepthToOrganisedPoints: " + why);
  }
  for (double k : camera.distortion) {
    if (k != 0) {
      throw std::invalid_argument(
          "DepthToOrganisedPoints: the camera has distortion; its rays are not per row and column "
          "(DepthToPoints removes it)");
    }
  }
  const size_t W = static_cast<size_t>(depth_mm.cols), H = static_cast<size_t>(depth_mm.rows);
  points.width = depth_mm.cols;
  points.height = depth_mm.rows;
  points.ray_x.resize(W);
  points.ray_y.resize(H);
  for (size_t u = 0; u < W; ++u) points.ray_x[u] = static_cast<float>((u - camera.cx) / camera.fx);
  for (size_t v = 0; v < H; ++v) points.ray_y[v] = static_cast<float>((v - camera.cy) / camera.fy);
  points.z_m.resize(W * H);
  for (size_t v = 0; v < H; ++v) {
    const uint16_t* __restrict depth_row = depth_mm.ptr<uint16_t>(static_cast<int>(v));
    float* __restrict z = points.z_m.data() + v * W;
    MillimetresToMetres(depth_row, z, W);
  }
}

}  // namespace rigidcal::vision
