#include "sim/stereo_camera.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "calib/units.h"
#include "sim/rgbd_noise.h"

namespace rigidcal::sim {

Eigen::Isometry3d TrueRightEyeInLeft(const CameraConfig& camera, const NoiseConfig& noise) {
  const double fy_px = camera.height / 2.0 / std::tan(camera.fovy_deg * kRadPerDeg / 2);
  return Eigen::Translation3d(camera.baseline_m, 0.0, 0.0) *
         Eigen::AngleAxisd(std::atan(noise.stereo_epipolar_px / fy_px), Eigen::Vector3d::UnitX());
}

void ApplyLensBlur(double sigma_px, RenderedFrame& frame) {
  if (sigma_px <= 0) return;
  cv::Mat rgb(frame.height, frame.width, CV_8UC3, frame.rgb.data());
  // The kernel out to 4 sigma (odd); the border reflected, as a lens sees past the sensor's edge.
  const int half = static_cast<int>(std::ceil(4 * sigma_px));
  cv::GaussianBlur(rgb.clone(), rgb, cv::Size(2 * half + 1, 2 * half + 1), sigma_px, sigma_px,
                   cv::BORDER_REFLECT_101);
}

StereoFrame RenderStereoPair(Renderer& renderer, mjData& data, const TrueCell& cell,
                             std::uint64_t left_key, std::uint64_t right_key) {
  if (!cell.config().camera.stereo() || cell.right_camera_id() < 0) {
    throw std::invalid_argument("RenderStereoPair: the cell's camera is " +
                                cell.config().camera.model + ", not " + kCameraModelStereo);
  }
  const NoiseConfig& noise = cell.config().noise;
  const int threads = PixelPassThreads();
  StereoFrame out;
  out.width = renderer.width();
  out.height = renderer.height();
  RenderedFrame left = renderer.Render(data, cell.camera_id());
  ApplyLensBlur(noise.lens_blur_px, left);
  ApplyColorNoise(noise, left, left_key, threads);
  out.left_rgb = std::move(left.rgb);
  RenderedFrame right = renderer.Render(data, cell.right_camera_id());
  ApplyLensBlur(noise.lens_blur_px, right);
  ApplyColorNoise(noise, right, right_key, threads);
  out.right_rgb = std::move(right.rgb);
  return out;
}

}  // namespace rigidcal::sim
