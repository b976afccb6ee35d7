#include "sim/rgbd_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/counter_random.h"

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

namespace rigidcal::sim {
namespace {

// A frame with what the masks look at: a tilted plane, a step, a hole and grazing pixels.
RenderedFrame Scene(int width, int height) {
  RenderedFrame frame;
  frame.width = width, frame.height = height;
  frame.depth_m.resize(static_cast<size_t>(width) * height);
  frame.rgb.resize(static_cast<size_t>(width) * height * 3);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const size_t i = static_cast<size_t>(v) * width + u;
      float z = 0.37f + 0.0004f * u + 0.0002f * v;
      if (u > width / 2) z += 0.05f;                             // a depth step
      if ((u - 10) * (u - 10) + (v - 10) * (v - 10) < 9) z = 0;  // a hole
      if (u > width - 6) z = 0.3f + 0.02f * u;                   // a nearly edge-on strip
      frame.depth_m[i] = z;
      for (int k = 0; k < 3; ++k)
        frame.rgb[3 * i + k] = static_cast<std::uint8_t>((u * 7 + v * 3 + k * 50) % 256);
    }
  }
  return frame;
}

TEST(RgbdNoiseTest, TheSameKeyGivesTheSameBytesWhateverTheThreadsAndThePath) {
  const NoiseConfig noise;  // every knob on, as the simulator's default
  const CameraIntrinsics camera = Camera(160, 90);
  const RenderedFrame scene = Scene(160, 90);
  RenderedFrame one = scene;
  ApplyDepthNoise(noise, camera, one, 77, 1);
  ApplyColorNoise(noise, one, 78, 1);
  for (int threads : {2, 3, 7}) {
    RenderedFrame many = scene;
    ApplyDepthNoise(noise, camera, many, 77, threads);
    ApplyColorNoise(noise, many, 78, threads);
    EXPECT_EQ(many.depth_m, one.depth_m) << threads << " threads";
    EXPECT_EQ(many.rgb, one.rgb) << threads << " threads";
  }
  // The draws made beforehand (the capture's path) give the same bytes as the keys.
  FrameDraws draws;
  DrawFrameNoise(noise, 160, 90, 77, 78, draws);
  RenderedFrame drawn = scene;
  ApplyDepthNoise(noise, camera, drawn, draws, 2);
  ApplyColorNoise(noise, drawn, draws, 2);
  EXPECT_EQ(drawn.depth_m, one.depth_m);
  EXPECT_EQ(drawn.rgb, one.rgb);
  // The generator's stream: pixel i's deviate is NormalDeviate(key, i) (rgbd_noise.h), so a valid
  // pixel of the plane is its depth, scaled, plus RMS_z times that deviate, on the 1 mm grid.
  const size_t i = 40 * 160 + 30;
  const double z = scene.depth_m[i];
  const double expected =
      z * (1 + noise.depth_scale_bias) + DepthNoiseRms(noise, z) * NormalDeviate(77, i);
  EXPECT_NEAR(one.depth_m[i], 1e-3 * std::round(expected * 1e3), 1e-7);
  // Another key, other noise.
  RenderedFrame other = scene;
  ApplyDepthNoise(noise, camera, other, 79, 1);
  EXPECT_NE(other.depth_m, one.depth_m);
}

TEST(RgbdNoiseTest, TheMasksAreThoseOfThePixelByPixelModel) {
  // The masks of the vectorised pass against the model written out pixel by pixel in double
  // (the pass's edge test is exact; its grazing test in float may differ only where the incidence
  // is within float rounding of the limit, which this scene does not have).
  NoiseConfig noise = NoiseConfig::Zero();
  noise.disparity_search_px = 126;
  noise.depth_edge_jump_mm = 10;
  noise.grazing_margin_deg = 5;
  const CameraIntrinsics camera = Camera(160, 90);
  RenderedFrame frame = Scene(160, 90);
  const RenderedFrame exact = frame;
  ApplyDepthNoise(noise, camera, frame, 1, 2);
  const int W = 160, H = 90;
  auto at = [&](int u, int v) { return exact.depth_m[static_cast<size_t>(v) * W + u]; };
  int invalidated = 0;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const float z0 = at(u, v);
      bool invalid = z0 > 0 && z0 < MinimumRange(noise);
      if (z0 > 0 && u > 0 && v > 0 && u + 1 < W && v + 1 < H) {
        bool all_valid = true;
        for (float zn : {at(u - 1, v), at(u + 1, v), at(u, v - 1), at(u, v + 1)}) {
          if (zn <= 0 || std::abs(zn - z0) > 0.010) invalid = true;
          all_valid = all_valid && zn > 0;
        }
        if (all_valid) {
          auto point = [&](int uu, int vv) {
            const double zz = at(uu, vv);
            return Eigen::Vector3d((uu - camera.cx) / camera.fx * zz,
                                   (vv - camera.cy) / camera.fy * zz, zz);
          };
          const Eigen::Vector3d n =
              (point(u + 1, v) - point(u - 1, v)).cross(point(u, v + 1) - point(u, v - 1));
          const Eigen::Vector3d ray = point(u, v);
          if (std::abs(n.dot(ray)) < std::sin(5 * std::numbers::pi / 180) * n.norm() * ray.norm())
            invalid = true;
        }
      }
      const float expected = z0 <= 0 ? z0 : (invalid ? 0.0f : z0);
      ASSERT_EQ(frame.depth_m[static_cast<size_t>(v) * W + u], expected)
          << "pixel " << u << ", " << v;
      invalidated += invalid ? 1 : 0;
    }
  }
  EXPECT_GT(invalidated, 100) << "the scene exercises the masks";
}

TEST(RgbdNoiseTest, DepthNoiseIsIndependentBetweenNeighbouringPixels) {
  // A flat frame at 0.6 m (RMS 1.1 mm, no quantisation): the noise of horizontal and vertical
  // neighbours is uncorrelated, and of two keys too, within 5 standard errors (1/sqrt(N)).
  NoiseConfig noise = NoiseConfig::Zero();
  noise.depth_subpixel = 0.08;
  const int W = 640, H = 360;
  RenderedFrame frame = Flat(W, H, 0.6f), second = Flat(W, H, 0.6f);
  ApplyDepthNoise(noise, Camera(W, H), frame, 11, 1);
  ApplyDepthNoise(noise, Camera(W, H), second, 12, 1);
  const double sigma = DepthNoiseRms(noise, 0.6);
  auto e = [&](const RenderedFrame& f, int u, int v) {
    return (f.depth_m[static_cast<size_t>(v) * W + u] - 0.6) / sigma;
  };
  double right = 0, down = 0, keys = 0, n = 0;
  for (int v = 0; v + 1 < H; ++v) {
    for (int u = 0; u + 1 < W; ++u) {
      right += e(frame, u, v) * e(frame, u + 1, v);
      down += e(frame, u, v) * e(frame, u, v + 1);
      keys += e(frame, u, v) * e(second, u, v);
      n += 1;
    }
  }
  EXPECT_NEAR(right / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(down / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(keys / n, 0.0, 5 / std::sqrt(n));
}

TEST(RgbdNoiseTest, MillimetresRoundHalvesAwayFromZeroAndDropTheUnrepresentable) {
  const std::vector<float> depth_m = {0.0f, 0.0625f, 0.3924f, 65.535f, 65.6f, 70.0f, -0.1f};
  const std::vector<std::uint16_t> mm = DepthToMillimetres(depth_m);
  EXPECT_EQ(mm, (std::vector<std::uint16_t>{0, 63, 392, 65535, 0, 0, 0}));
}

TEST(RgbdNoiseTest, DrawsOfAnotherSizeAreRefused) {
  const NoiseConfig noise;
  FrameDraws draws;
  DrawFrameNoise(noise, 20, 10, 1, 2, draws);
  RenderedFrame frame = Flat(20, 11, 0.4f);
  EXPECT_THROW(ApplyDepthNoise(noise, Camera(20, 11), frame, draws), std::invalid_argument);
  EXPECT_THROW(ApplyColorNoise(noise, frame, draws), std::invalid_argument);
  EXPECT_THROW(DrawFrameNoise(noise, -1, 10, 1, 2, draws), std::invalid_argument);
  frame.depth_m.pop_back();
  EXPECT_THROW(ApplyDepthNoise(noise, Camera(20, 11), frame, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::sim
