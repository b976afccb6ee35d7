#include "vision/stereo_depth.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "vision/images.h"

namespace rigidcal::vision {
namespace {

void CheckImage(const cv::Mat& image, const CameraIntrinsics& camera, const char* eye) {
  if (const std::string why = WhyColorImageInvalid(image, camera); !why.empty())
    throw std::invalid_argument(std::string("DepthFromRectifiedPair: ") + eye + " eye: " + why);
}

void CheckOptions(const StereoMatchingOptions& o) {
  if (!(o.min_depth_m > 0) || !(o.max_depth_m > o.min_depth_m) || !std::isfinite(o.max_depth_m))
    throw std::invalid_argument("StereoMatchingOptions: the depths need 0 < min < max, finite");
  if (o.block_px < 1 || o.block_px % 2 == 0 || o.block_px > 31)
    throw std::invalid_argument("StereoMatchingOptions: block_px must be odd, 1 to 31");
  if (o.uniqueness_percent < 0 || o.speckle_window_px < 0 || !(o.disparity_sigma_px > 0))
    throw std::invalid_argument(
        "StereoMatchingOptions: uniqueness and speckle window >= 0, disparity sigma > 0");
}

}  // namespace

cv::Mat DepthFromRectifiedPair(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                               const RectifiedStereo& stereo,
                               const StereoMatchingOptions& options) {
  if (const std::string why = stereo.WhyInvalid(); !why.empty())
    throw std::invalid_argument("DepthFromRectifiedPair: " + why);
  CheckOptions(options);
  CheckImage(left_rgb8, stereo.left, "left");
  CheckImage(right_rgb8, stereo.left, "right");
  // StereoSGBM's disparity is u_L - u_R; the depth's is that less the principal points' offset.
  const double fB = stereo.left.fx * stereo.baseline_m;
  const double offset_px = stereo.left.cx - stereo.right_cx_px;
  const int min_disparity = static_cast<int>(std::floor(fB / options.max_depth_m + offset_px)) - 1;
  const int max_disparity = static_cast<int>(std::ceil(fB / options.min_depth_m + offset_px)) + 1;
  const int disparities = (max_disparity - min_disparity + 15) / 16 * 16;
  const int b = options.block_px;
  const cv::Ptr<cv::StereoSGBM> matcher = cv::StereoSGBM::create(
      min_disparity, disparities, b, 8 * b * b, 32 * b * b, /*disp12MaxDiff=*/1,
      /*preFilterCap=*/0, options.uniqueness_percent, options.speckle_window_px,
      /*speckleRange=*/2, cv::StereoSGBM::MODE_SGBM);
  cv::Mat left_grey, right_grey, disparity_x16;
  cv::cvtColor(left_rgb8, left_grey, cv::COLOR_RGB2GRAY);
  cv::cvtColor(right_rgb8, right_grey, cv::COLOR_RGB2GRAY);
  matcher->compute(left_grey, right_grey, disparity_x16);  // CV_16S, 4 fractional bits
  cv::Mat depth_mm(left_rgb8.size(), CV_16UC1, cv::Scalar(0));
  const int invalid_x16 = (min_disparity - 1) * 16;
  for (int v = 0; v < depth_mm.rows; ++v) {
    const auto* d = disparity_x16.ptr<std::int16_t>(v);
    auto* z = depth_mm.ptr<std::uint16_t>(v);
    for (int u = 0; u < depth_mm.cols; ++u) {
      if (d[u] <= invalid_x16) continue;
      const double disparity_px = d[u] / 16.0 - offset_px;
      if (!(disparity_px > 0)) continue;
      const double mm = std::round(fB / disparity_px * 1e3);
      if (mm >= 1 && mm <= 65535) z[u] = static_cast<std::uint16_t>(mm);
    }
  }
  return depth_mm;
}

DepthNoiseModel StereoDepthNoise(const RectifiedStereo& stereo,
                                 const StereoMatchingOptions& options) {
  DepthNoiseModel noise;
  noise.subpixel = options.disparity_sigma_px;
  noise.focal_px = stereo.left.fx;
  noise.baseline_m = stereo.baseline_m;
  noise.quantisation_m = 0.001;
  return noise;
}

}  // namespace rigidcal::vision
