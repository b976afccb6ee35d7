#include "vision/stereo_depth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <random>
#include <stdexcept>

namespace rigidcal::vision {
namespace {

// The endoscope's rectified pair (models/cell_endoscope.yaml) at a smaller size.
RectifiedStereo Pair(double right_cx_offset_px) {
  RectifiedStereo stereo;
  stereo.left.width = 320;
  stereo.left.height = 240;
  stereo.left.fx = stereo.left.fy = 1035;
  stereo.left.cx = 159.5;
  stereo.left.cy = 119.5;
  stereo.right_cx_px = stereo.left.cx - right_cx_offset_px;
  stereo.baseline_m = 0.0043;
  return stereo;
}

// A random grey texture and the
// right eye's view of it on a fronto-parallel plane: u_R = u_L - shift_px, the same rows.
struct TexturedPair {
  cv::Mat left, right;
};

TexturedPair FrontoParallel(const RectifiedStereo& stereo, int shift_px) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> level(0, 255);
  const int w = stereo.left.width, h = stereo.left.height;
  cv::Mat texture(h, w + shift_px, CV_8UC1);
  for (int v = 0; v < texture.rows; ++v)
    for (int u = 0; u < texture.cols; ++u) texture.at<std::uint8_t>(v, u) = level(rng);
  TexturedPair pair;
  cv::Mat left_grey = texture(cv::Rect(0, 0, w, h)).clone();
  cv::Mat right_grey = texture(cv::Rect(shift_px, 0, w, h)).clone();  // right(u) = left(u + shift)
  cv::Mat channels_l[] = {left_grey, left_grey, left_grey};
  cv::Mat channels_r[] = {right_grey, right_grey, right_grey};
  cv::merge(channels_l, 3, pair.left);
  cv::merge(channels_r, 3, pair.right);
  return pair;
}

// The fraction of the interior pixels (outside the matching's invalid left band and a block's
// margin) whose depth is within `tolerance_mm` of `expected_mm`.
double FractionNear(const cv::Mat& depth_mm, double expected_mm, double tolerance_mm) {
  int near = 0, total = 0;
  for (int v = 10; v < depth_mm.rows - 10; ++v) {
    for (int u = 110; u < depth_mm.cols - 10; ++u) {
      ++total;
      if (std::abs(depth_mm.at<std::uint16_t>(v, u) - expected_mm) <= tolerance_mm) ++near;
    }
  }
  return static_cast<double>(near) / total;
}

// A textured plane at a whole-pixel disparity: SGBM finds it exactly (its sub-pixel fit is
// symmetric about an exact match), so every interior depth is Z = fx B / d rounded to 1 mm.
// d = 30 px is Z = 148.35 mm at fx 1035 px, B 4.3 mm.
TEST(StereoDepthTest, ATexturedPlaneGetsItsDepthFromTheDisparity) {
  const RectifiedStereo stereo = Pair(0);
  const TexturedPair pair = FrontoParallel(stereo, 30);
  const cv::Mat depth = DepthFromRectifiedPair(pair.left, pair.right, stereo);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(depth.size(), pair.left.size());
  const double expected_mm = 1035 * 4.3 / 30;
  EXPECT_GT(FractionNear(depth, expected_mm, 0.5), 0.95);
}

// The right eye's principal point offset is part of the disparity: with cx_R = cx_L - 2 px, a
// shift of 30 px between the images is a disparity of 28 px (Z = fx B / 28 = 158.95 mm). An
// implementation that ignored it would put the plane at 148.35 mm.
TEST(StereoDepthTest, TheRightEyesPrincipalPointOffsetIsTakenOut) {
  const RectifiedStereo stereo = Pair(2);
  const TexturedPair pair = FrontoParallel(stereo, 30);
  const cv::Mat depth = DepthFromRectifiedPair(pair.left, pair.right, stereo);
  EXPECT_GT(FractionNear(depth, 1035 * 4.3 / 28, 0.5), 0.95);
}

// A depth beyond the searched range is no match (0), not a wrong depth: 30 px is 148 mm, outside
// 50-120 mm.
TEST(StereoDepthTest, ADepthOutsideTheSearchedRangeIsNoMatch) {
  const RectifiedStereo stereo = Pair(0);
  const TexturedPair pair = FrontoParallel(stereo, 30);
  StereoMatchingOptions options;
  options.max_depth_m = 0.12;
  const cv::Mat depth = DepthFromRectifiedPair(pair.left, pair.right, stereo, options);
  EXPECT_LT(FractionNear(depth, 1035 * 4.3 / 30, 5), 0.01);
}

TEST(StereoDepthTest, RefusesWrongImagesAndOptions) {
  const RectifiedStereo stereo = Pair(0);
  const TexturedPair pair = FrontoParallel(stereo, 30);
  EXPECT_THROW(DepthFromRectifiedPair(pair.left, pair.right(cv::Rect(0, 0, 300, 240)), stereo),
               std::invalid_argument);
  cv::Mat grey;
  cv::extractChannel(pair.left, grey, 0);
  EXPECT_THROW(DepthFromRectifiedPair(grey, pair.right, stereo), std::invalid_argument);
  StereoMatchingOptions even_block;
  even_block.block_px = 8;
  EXPECT_THROW(DepthFromRectifiedPair(pair.left, pair.right, stereo, even_block),
               std::invalid_argument);
  StereoMatchingOptions reversed;
  reversed.min_depth_m = 0.3;
  reversed.max_depth_m = 0.1;
  EXPECT_THROW(DepthFromRectifiedPair(pair.left, pair.right, stereo, reversed),
               std::invalid_argument);
  RectifiedStereo no_baseline = stereo;
  no_baseline.baseline_m = 0;
  EXPECT_THROW(DepthFromRectifiedPair(pair.left, pair.right, no_baseline), std::invalid_argument);
}

// The alignment's noise model is the stereo term with the pair's fx and B: Z^2 sigma_d / (fx B),
// 3.24 mm at 120 mm for 1 px (facts.md, "Stereo endoscopes").
TEST(StereoDepthTest, TheNoiseModelIsTheStereoTermOfThePair) {
  const DepthNoiseModel noise = StereoDepthNoise(Pair(0));
  EXPECT_NEAR(noise.StereoRms_m(0.12), 0.12 * 0.12 * 1.0 / (1035 * 0.0043), 1e-12);
  EXPECT_NEAR(noise.StereoRms_m(0.12), 3.24e-3, 0.01e-3);
}

}  // namespace
}  // namespace rigidcal::vision
