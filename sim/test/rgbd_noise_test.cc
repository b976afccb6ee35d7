#include "sim/rgbd_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rigidcal::sim {
namespace {

CameraIntrinsics Camera(int width, int height) {
  CameraIntrinsics camera;
  camera.width = width, camera.height = height;
  camera.fx = camera.fy = 920 * height / 720.0;
  camera.cx = 0.5 * (width - 1), camera.cy = 0.5 * (height - 1);
  return camera;
}

RenderedFrame Flat(int width, int height, float z_m) {
  RenderedFrame frame;
  frame.width = width, frame.height = height;
  frame.depth_m.assign(static_cast<size_t>(width) * height, z_m);
  frame.rgb.assign(static_cast<size_t>(width) * height * 3, 128);
  return frame;
}

TEST(RgbdNoiseTest, FormulaMatchesFactsWorkedExamples) {
  const NoiseConfig noise;  // s = 0.08, f = 640 px, B = 50 mm
  // facts.md: 0.23 mm at 0.3 m, 0.63 mm at 0.5 m (1280 x 720): 0.3^2 0.08 / (640 0.05) = 0.225 mm.
  EXPECT_NEAR(DepthNoiseRms(noise, 0.3) * 1e3, 0.225, 1e-9);
  EXPECT_NEAR(DepthNoiseRms(noise, 0.5) * 1e3, 0.625, 1e-9);
  EXPECT_NEAR(MinimumRange(noise), 640 * 0.05 / 126, 1e-12);  // 0.254 m
}

TEST(RgbdNoiseTest, MeasuredDepthNoiseRmsMatchesTheFormulaAtTwoDistances) {
  NoiseConfig noise = NoiseConfig::Zero();
  noise.depth_subpixel = 0.08;
  std::mt19937_64 rng(42);
  for (float z : {0.3f, 0.6f}) {
    RenderedFrame frame = Flat(200, 100, z);
    ApplyDepthNoise(noise, Camera(200, 100), frame, rng);
    double sum2 = 0;
    for (float measured : frame.depth_m) sum2 += (measured - z) * (measured - z);
    const double rms = std::sqrt(sum2 / static_cast<double>(frame.depth_m.size()));
    // 20000 samples: the RMS's relative standard error is 1/sqrt(2N) = 0.5 %, so 10 % is far out;
    // float storage adds 3e-8 m, 0.01 % of 0.225 mm.
    EXPECT_NEAR(rms, DepthNoiseRms(noise, z), 0.1 * DepthNoiseRms(noise, z)) << "at " << z << " m";
  }
}

TEST(RgbdNoiseTest, ZeroKnobsLeaveTheFrameExact) {
  std::mt19937_64 rng(1);
  RenderedFrame frame = Flat(40, 30, 0.1f);  // nearer than Z_min, but the minimum is off
  frame.depth_m[5] = 0.37123f;
  const RenderedFrame before = frame;
  ApplyDepthNoise(NoiseConfig::Zero(), Camera(40, 30), frame, rng);
  ApplyColorNoise(NoiseConfig::Zero(), frame, rng);
  EXPECT_EQ(frame.depth_m, before.depth_m);
  EXPECT_EQ(frame.rgb, before.rgb);
}

TEST(RgbdNoiseTest, InvalidPixelsBiasAndQuantisation) {
  NoiseConfig noise = NoiseConfig::Zero();
  noise.disparity_search_px = 126;
  noise.depth_edge_jump_mm = 10;
  noise.depth_scale_bias = -0.02;
  noise.depth_quantisation_mm = 1;
  std::mt19937_64 rng(1);
  RenderedFrame frame = Flat(20, 10, 0.4f);
  for (int v = 0; v < 10; ++v) frame.depth_m[static_cast<size_t>(v) * 20 + 3] = 0.2f;  // too near
  for (int v = 0; v < 10; ++v) {
    for (int u = 12; u < 20; ++u) frame.depth_m[static_cast<size_t>(v) * 20 + u] = 0.5f;  // a step
  }
  ApplyDepthNoise(noise, Camera(20, 10), frame, rng);
  auto at = [&](int u, int v) { return frame.depth_m[static_cast<size_t>(v) * 20 + u]; };
  EXPECT_EQ(at(3, 5), 0.0f) << "nearer than Z_min = 0.254 m";
  EXPECT_EQ(at(11, 5), 0.0f) << "at the 100 mm depth edge";
  EXPECT_EQ(at(12, 5), 0.0f) << "at the 100 mm depth edge";
  EXPECT_FLOAT_EQ(at(8, 5), 0.392f) << "0.4 m scaled by 0.98, on the 1 mm grid";
  EXPECT_FLOAT_EQ(at(15, 5), 0.490f);
  const std::vector<std::uint16_t> mm = DepthToMillimetres(frame.depth_m);
  EXPECT_EQ(mm[5 * 20 + 8], 392);
  EXPECT_EQ(mm[5 * 20 + 3], 0);
}

TEST(RgbdNoiseTest, GrazingPixelsAreInvalid) {
  NoiseConfig noise = NoiseConfig::Zero();
  noise.grazing_margin_deg = 5;
  std::mt19937_64 rng(1);
  const CameraIntrinsics camera = Camera(40, 30);
  RenderedFrame frame = Flat(40, 30, 0.4f);
  // A plane through (0, 0, 0.4) whose normal is 87 deg off the optical axis: the ray through pixel
  // (20, 15) meets it at 86 deg incidence (cos = 0.065 < sin 5 deg = 0.087).
  const Eigen::Vector3d n(std::sin(87 * std::numbers::pi / 180), 0,
                          std::cos(87 * std::numbers::pi / 180));
  for (int v = 0; v < 30; ++v) {
    for (int u = 0; u < 40; ++u) {
      const Eigen::Vector3d ray((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1);
      const double z = n.dot(Eigen::Vector3d(0, 0, 0.4)) / n.dot(ray);
      frame.depth_m[static_cast<size_t>(v) * 40 + u] =
          z > 0 && z < 5 ? static_cast<float>(z) : 0.0f;
    }
  }
  RenderedFrame facing = Flat(40, 30, 0.4f);
  ApplyDepthNoise(noise, camera, frame, rng);
  ApplyDepthNoise(noise, camera, facing, rng);
  EXPECT_EQ(frame.depth_m[15 * 40 + 20], 0.0f);
  EXPECT_EQ(facing.depth_m[15 * 40 + 20], 0.4f);
}

}  // namespace
}  // namespace rigidcal::sim

namespace rigidcal::sim {
namespace {

TEST(RgbdNoiseTest, ColourNoiseHasTheConfiguredSpreadAndNoBias) {
  // A uniform grey frame: after noise and rounding each channel is 128 + round(g), g ~ N(0, sigma^2),
  // whose variance is sigma^2 + 1/12 to within 1e-3 for sigma >= 1 (Sheppard's correction). With
  // 2.8 million channels the sample standard deviation's own spread is about 0.05 %, so 1 % is a
  // bound that only a wrong distribution fails; the mean must stay at 128 within 0.01 levels.
  NoiseConfig noise = NoiseConfig::Zero();
  noise.color_noise_sigma = 2.0;
  RenderedFrame frame;
  frame.width = 1280;
  frame.height = 720;
  frame.rgb.assign(1280 * 720 * 3, 128);
  std::mt19937_64 rng(5);
  ApplyColorNoise(noise, frame, rng);
  double sum = 0, sum_sq = 0;
  for (std::uint8_t channel : frame.rgb) {
    sum += channel;
    sum_sq += static_cast<double>(channel) * channel;
  }
  const double n = static_cast<double>(frame.rgb.size());
  const double mean = sum / n, std_dev = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 128.0, 0.01);
  EXPECT_NEAR(std_dev / std::sqrt(4.0 + 1.0 / 12.0), 1.0, 0.01);
}

}  // namespace
}  // namespace rigidcal::sim
