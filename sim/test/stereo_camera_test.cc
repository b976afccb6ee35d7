#include "sim/stereo_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <set>

#include "calib/test/testing.h"
#include "calib/units.h"
#include "sim/config.h"
#include "sim/mjcf.h"
#include "sim/renderer.h"
#include "sim/simulator.h"
#include "sim/true_cell.h"
#include "vision/aruco_detection.h"

namespace rigidcal::sim {
namespace {

std::filesystem::path EndoscopeConfigPath() {
  return DefaultConfigPath().parent_path() / "cell_endoscope.yaml";
}

std::filesystem::path WriteFile(const std::string& name, const std::string& text) {
  const std::filesystem::path file = testing::TestTempPath(name);
  std::ofstream(file) << text;
  return file;
}

std::string LoadError(const std::filesystem::path& file) {
  try {
    LoadSimulationConfig(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StereoCameraTest, EndoscopeCellLoadsWithTheXisFigures) {
  const SimulationConfig config = LoadSimulationConfig(EndoscopeConfigPath());
  EXPECT_TRUE(config.camera.stereo());
  EXPECT_EQ(config.camera.baseline_m, 0.0043);
  EXPECT_EQ(config.camera.width, 1280);
  EXPECT_EQ(config.camera.height, 1024);
  // fovy 52.641915 deg at 1024 rows: fy = 512 / tan(fovy / 2) = 1035.0000 px (facts.md: 1035).
  EXPECT_NEAR(PinholeIntrinsicsFromFovy("left", 1280, 1024, config.camera.fovy_deg).fy, 1035, 1e-3);
  // Its text (a dataset's provenance) reads back to the same configuration.
  const std::filesystem::path file = WriteFile("endoscope.yaml", SimulationConfigYaml(config));
  EXPECT_EQ(SimulationConfigYaml(LoadSimulationConfig(file)), SimulationConfigYaml(config));
  // An RGB-D cell's text has no stereo key (every recorded result's provenance as it was).
  EXPECT_EQ(SimulationConfigYaml(DefaultSimulationConfig()).find(", model:"), std::string::npos);
  EXPECT_NE(SimulationConfigYaml(config).find(", model: stereo_endoscope, baseline_m: 0.0043}"),
            std::string::npos);
}

// `camera: {model: stereo_endoscope}` alone is a cell: the D435's error knobs, which the endoscope
// does not model, start at 0 for it, and every other knob keeps the default cell's level.
TEST(StereoCameraTest, TheModelAloneIsACellWithoutTheD435sErrors) {
  const SimulationConfig config =
      LoadSimulationConfig(WriteFile("alone.yaml", "camera: {model: stereo_endoscope}\n"));
  const NoiseConfig defaults = DefaultSimulationConfig().noise;
  for (const NoiseKnob& knob : NoiseKnobs()) {
    const std::string name = knob.name;
    const bool d435_only = std::set<std::string>{"depth_ripple_mm",
                                                 "depth_edge_window_px",
                                                 "depth_drift_mm",
                                                 "color_depth_extrinsic_mm",
                                                 "color_depth_extrinsic_deg",
                                                 "intrinsics_focal_px",
                                                 "intrinsics_principal_px",
                                                 "intrinsics_k1"}
                               .count(name) > 0;
    EXPECT_EQ(config.noise.*knob.member, d435_only ? 0.0 : defaults.*knob.member) << name;
  }
  EXPECT_GT(defaults.depth_ripple_mm, 0);  // the default cell has them on: the test can fail
}

TEST(StereoCameraTest, BadStereoSettingsAreRefusedWithFileAndKey) {
  const std::filesystem::path model =
      WriteFile("model.yaml", "camera: {model: stereo_endoskope}\n");
  EXPECT_NE(LoadError(model).find(model.string() + ": camera.model: 'stereo_endoskope' is not"),
            std::string::npos)
      << LoadError(model);
  const std::filesystem::path baseline =
      WriteFile("baseline.yaml", "camera: {model: stereo_endoscope, baseline_m: 0}\n");
  EXPECT_NE(LoadError(baseline).find("camera.baseline_m: must be in (0, 0.05]"), std::string::npos)
      << LoadError(baseline);
  // A D435 error knob the endoscope does not model is refused rather than ignored; those not set
  // start at 0 for it (the default cell has them all on at a typical D435's levels).
  const std::filesystem::path knob = WriteFile(
      "knob.yaml", "camera: {model: stereo_endoscope}\nnoise: {intrinsics_focal_px: 5}\n");
  EXPECT_NE(LoadError(knob).find("noise.intrinsics_focal_px: must be 0 with camera.model "
                                 "stereo_endoscope"),
            std::string::npos)
      << LoadError(knob);
}

// The two eyes in the model: the right is the left moved by +B along the left's x, with the same
// orientation and field of view (a rectified pair). 1e-9 m: the MJCF's printed poses and
// MuJoCo's forward kinematics in double.
TEST(StereoCameraTest, TheRightEyeIsTheLeftMovedByTheBaseline) {
  SimulationConfig config = LoadSimulationConfig(EndoscopeConfigPath());
  config.noise = NoiseConfig::Zero();
  const TrueCell cell(config, 7);
  ASSERT_GE(cell.right_camera_id(), 0);
  const mjModel& model = cell.model();
  DataPtr data = MakeData(model);
  mj_forward(&model, data.get());
  const Eigen::Isometry3d X_WL = CameraPoseInWorld(model, *data, cell.camera_id());
  const Eigen::Isometry3d X_WR = CameraPoseInWorld(model, *data, cell.right_camera_id());
  const Eigen::Isometry3d X_LR(Eigen::Translation3d(0.0043, 0, 0));
  EXPECT_TRUE(testing::CompareTransforms(X_WR, X_WL * X_LR, 1e-9, 1e-9));
  EXPECT_EQ(model.cam_fovy[cell.camera_id()], model.cam_fovy[cell.right_camera_id()]);
  // The left eye is the camera frame C on the ECM tip (camera_mount), as the truth has it.
  EXPECT_TRUE(testing::CompareTransforms(X_WL, cell.TrueCameraPoseAt(Eigen::Vector4d(0, 0, 0, 0)),
                                         1e-9, 1e-9));
  EXPECT_EQ(TrueCell(DefaultSimulationConfig(), 7).right_camera_id(), -1);
}

// Both eyes' markers in a stereo capture, the corners by the outline fit (the stereo methods'
// refinement, vision/corner_edge_fit.h).
std::pair<vision::MarkerDetection, vision::MarkerDetection> DetectInBothEyes(
    rig::RgbdFrame& frame, const CameraIntrinsics& camera, const Board& board) {
  vision::MarkerDetectionOptions options;
  options.corner_refinement = vision::CornerRefinement::kEdgeFit;
  const auto detect = [&](std::vector<std::uint8_t>& rgb) {
    return vision::DetectMarker(cv::Mat(camera.height, camera.width, CV_8UC3, rgb.data()), camera,
                                board, options);
  };
  return {detect(frame.rgb), detect(frame.right_rgb)};
}

// The stereo calibration's error (noise.stereo_epipolar_px): the true right eye turned about its
// x axis, so that its rows sit that much lower than the left's; the left eye is untouched, and at
// 0 the pair is the rectified one bit for bit. Measured on the rendered marker's corners (the
// outline fit: good to about 0.03 px): 0.6 px asked, 0.6 px between the rows at the corners, 60
// px from the centre (the rotation gives e (1 + (v / fy)^2): 0.2 % more there).
TEST(StereoCameraTest, TheStereoCalibrationsErrorLowersTheRightEyesRows) {
  SimulationConfig config = LoadSimulationConfig(EndoscopeConfigPath());
  config.noise = NoiseConfig::Zero();
  const auto rows_and_frame = [&](double epipolar_px) {
    config.noise.stereo_epipolar_px = epipolar_px;
    Simulator simulator(config, 7);
    simulator.SetTrueJoints("ECM", config.procedure.ecm_calibration_jp);
    rig::RgbdFrame frame = simulator.camera().capture();
    const auto [left, right] = DetectInBothEyes(frame, simulator.intrinsics(), config.cell.board);
    EXPECT_TRUE(left.usable && right.usable) << left.reason << right.reason;
    double rows = 0;
    for (int k = 0; k < 4; ++k) rows += (right.corners_px[k].y() - left.corners_px[k].y()) / 4;
    return std::pair(rows, std::move(frame));
  };
  const auto [rows_0, frame_0] = rows_and_frame(0);
  const auto [rows_6, frame_6] = rows_and_frame(0.6);
  EXPECT_NEAR(rows_0, 0.0, 0.02);
  EXPECT_NEAR(rows_6, 0.6, 0.03);
  EXPECT_EQ(frame_0.rgb, frame_6.rgb);  // the left eye is C, untouched
  EXPECT_NE(frame_0.right_rgb, frame_6.right_rgb);
  // The right eye's pose: the baseline, then the turn about x.
  const double fy = config.camera.height / 2.0 / std::tan(config.camera.fovy_deg * kRadPerDeg / 2);
  config.noise.stereo_epipolar_px = 0.6;
  const Eigen::Isometry3d X_CR = TrueRightEyeInLeft(config.camera, config.noise);
  const Eigen::Vector3d ahead = X_CR.inverse() * Eigen::Vector3d(0.0043, 0, 0.12);
  EXPECT_NEAR(fy * ahead.y() / ahead.z(), 0.6, 1e-9);
  config.noise.stereo_epipolar_px = 0;
  EXPECT_TRUE(TrueRightEyeInLeft(config.camera, config.noise)
                  .isApprox(Eigen::Isometry3d(Eigen::Translation3d(0.0043, 0, 0)), 0));
  // A D435 cell has no right eye to be off, and its blur is not modelled: both are refused there.
  for (const char* knob : {"stereo_epipolar_px", "lens_blur_px", "image_warp_px"}) {
    const std::filesystem::path d435 =
        WriteFile("d435.yaml", "noise: {" + std::string(knob) + ": 0.5}\n");
    EXPECT_NE(LoadError(d435).find("noise." + std::string(knob) +
                                   ": must be 0 with camera.model rgbd_d435"),
              std::string::npos)
        << LoadError(d435);
  }
}

// The lens's blur (noise.lens_blur_px): a step edge convolved with the sampled Gaussian (weights
// exp(-k^2 / 2 sigma^2) out to 4 sigma, normalised), to a level (OpenCV blurs 8-bit images with
// fixed-point weights: 0.8 levels off the exact sum here); nothing changes at 0.
TEST(StereoCameraTest, TheLensBlursAStepEdgeByItsGaussian) {
  RenderedFrame frame;
  frame.width = 64, frame.height = 8;
  frame.rgb.assign(64 * 8 * 3, 0);
  for (int v = 0; v < 8; ++v) {
    for (int u = 32; u < 64; ++u) {
      for (int c = 0; c < 3; ++c) frame.rgb[(v * 64 + u) * 3 + c] = 200;
    }
  }
  RenderedFrame unblurred = frame;
  ApplyLensBlur(0, unblurred);
  EXPECT_EQ(unblurred.rgb, frame.rgb);
  const double sigma = 1.5;
  ApplyLensBlur(sigma, frame);
  const int half = static_cast<int>(std::ceil(4 * sigma));
  double total = 0;
  for (int k = -half; k <= half; ++k) total += std::exp(-k * k / (2 * sigma * sigma));
  for (int u = 24; u < 40; ++u) {
    double expected = 0;  // the share of the kernel on the bright side (pixels 32 and on)
    for (int k = -half; k <= half; ++k) {
      if (u - k >= 32) expected += 200 * std::exp(-k * k / (2 * sigma * sigma)) / total;
    }
    EXPECT_NEAR(frame.rgb[(4 * 64 + u) * 3], expected, 1.0) << "pixel " << u;
  }
  EXPECT_LT(frame.rgb[(4 * 64 + 30) * 3], 60);  // blurred, not a step: the test can fail
  EXPECT_GT(frame.rgb[(4 * 64 + 30) * 3], 20);
}

double Rms(const std::vector<float>& values) {
  double squares = 0;
  for (float v : values) squares += static_cast<double>(v) * v;
  return std::sqrt(squares / static_cast<double>(values.size()));
}

// The warp's field (noise.image_warp_px): each axis's RMS is the level (float rounding: 1e-6
// relative), its draws are the key's alone, and it is smooth at a pixel and about independent
// four grid spacings (128 px) away.
TEST(StereoCameraTest, TheImageWarpFieldHasItsRmsAndItsCorrelationLength) {
  const int w = 1280, h = 1024;
  const WarpField field = ImageWarpField(w, h, 0.1, 42);
  EXPECT_NEAR(Rms(field.dx), 0.1, 1e-6);
  EXPECT_NEAR(Rms(field.dy), 0.1, 1e-6);
  EXPECT_EQ(ImageWarpField(w, h, 0.1, 42).dx, field.dx);
  EXPECT_NE(ImageWarpField(w, h, 0.1, 43).dx, field.dx);
  EXPECT_NE(field.dx, field.dy);
  const auto correlation = [&](const std::vector<float>& f, int lag) {
    double product = 0, a2 = 0, b2 = 0;
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u + lag < w; ++u) {
        const double a = f[v * w + u], b = f[v * w + u + lag];
        product += a * b, a2 += a * a, b2 += b * b;
      }
    }
    return product / std::sqrt(a2 * b2);
  };
  EXPECT_GT(correlation(field.dx, 1), 0.99);  // smooth: a bicubic of nodes 32 px apart
  EXPECT_GT(correlation(field.dx, 8), 0.8);
  // Four spacings apart: the interpolation's reach is two nodes, so the true correlation is 0; the
  // estimate over about 40 x 32 independent nodes has a standard error near 1 / sqrt(1280) = 0.03.
  EXPECT_LT(std::abs(correlation(field.dx, 4 * kImageWarpSpacing_px)), 0.15);
  const WarpField none = ImageWarpField(w, h, 0, 42);
  EXPECT_EQ(Rms(none.dx) + Rms(none.dy), 0);
  EXPECT_THROW(ImageWarpField(w, h, -0.1, 42), std::invalid_argument);
}

// The warp moves the image by the field: a constant field of (0.3, -0.2) px turns a blob of sigma
// 3 px into the same blob drawn 0.3 px right and 0.2 px up, to a level (the cubic convolution's
// error on it is under half a level before the 8-bit rounding), while the unmoved blob differs
// from it by 12 levels: the sign is ApplyWarpField's. At 0 nothing changes, byte for byte.
TEST(StereoCameraTest, TheImageWarpMovesTheImageByItsField) {
  const auto blob = [](double u0, double v0) {
    RenderedFrame frame;
    frame.width = frame.height = 64;
    frame.rgb.assign(64 * 64 * 3, 0);
    for (int v = 0; v < 64; ++v) {
      for (int u = 0; u < 64; ++u) {
        const double r2 = std::pow(u - u0, 2) + std::pow(v - v0, 2);
        for (int c = 0; c < 3; ++c)
          frame.rgb[(v * 64 + u) * 3 + c] =
              static_cast<std::uint8_t>(std::lround(200 * std::exp(-r2 / (2 * 3.0 * 3.0))));
      }
    }
    return frame;
  };
  const auto largest_difference = [](const RenderedFrame& a, const RenderedFrame& b) {
    int largest = 0;
    for (size_t i = 0; i < a.rgb.size(); ++i)
      largest = std::max(largest, std::abs(a.rgb[i] - b.rgb[i]));
    return largest;
  };
  RenderedFrame frame = blob(31, 30.5);
  const RenderedFrame expected = blob(31.3, 30.3);
  RenderedFrame unwarped = frame;
  ApplyImageWarp(0, 42, unwarped);
  EXPECT_EQ(unwarped.rgb, frame.rgb);
  EXPECT_GE(largest_difference(frame, expected), 10);  // the test can fail
  WarpField field;
  field.width = field.height = 64;
  field.dx.assign(64 * 64, 0.3f);
  field.dy.assign(64 * 64, -0.2f);
  ApplyWarpField(field, frame);
  EXPECT_LE(largest_difference(frame, expected), 1);
  // The rows split over threads give the same bytes.
  RenderedFrame one_thread = blob(31, 30.5), four_threads = one_thread;
  const WarpField random_field = ImageWarpField(64, 64, 0.3, 42);
  ApplyWarpField(random_field, one_thread, 1);
  ApplyWarpField(random_field, four_threads, 4);
  EXPECT_EQ(one_thread.rgb, four_threads.rgb);
  // A field far beyond any image samples the reflected border, without leaving int's range.
  field.dx.assign(64 * 64, 1e12f);
  EXPECT_NO_THROW(ApplyWarpField(field, frame));
  field.dx.pop_back();
  EXPECT_THROW(ApplyWarpField(field, frame), std::invalid_argument);
  RenderedFrame one_pixel;
  one_pixel.width = one_pixel.height = 1;
  one_pixel.rgb.assign(3, 0);
  WarpField one;
  one.width = one.height = 1;
  one.dx = one.dy = {0.5f};
  EXPECT_THROW(ApplyWarpField(one, one_pixel), std::invalid_argument);
}

// The resampling takes the pixels inside the image without reflecting their indices (its fast
// path): the bytes must be those of the plain loop that reflects every tap, here written out, on a
// random image under fields that reach the border (3 px) and that do not (0.1 px).
TEST(StereoCameraTest, TheImageWarpsFastPathGivesThePlainLoopsBytes) {
  constexpr int w = 61, h = 47;
  RenderedFrame image;
  image.width = w;
  image.height = h;
  std::mt19937 random(5);
  for (int i = 0; i < w * h * 3; ++i) image.rgb.push_back(static_cast<std::uint8_t>(random()));
  const auto keys = [](double x) {
    x = std::abs(x);
    if (x < 1) return (1.5 * x - 2.5) * x * x + 1;
    if (x < 2) return ((-0.5 * x + 2.5) * x - 4) * x + 2;
    return 0.0;
  };
  const auto reflect = [](int i, int n) {
    while (i < 0 || i >= n) i = i < 0 ? -i : 2 * (n - 1) - i;
    return i;
  };
  for (const double rms : {3.0, 0.1}) {
    const WarpField field = ImageWarpField(w, h, rms, 9);
    RenderedFrame plain = image;
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const size_t i = static_cast<size_t>(v) * w + u;
        const double su = std::clamp(u - static_cast<double>(field.dx[i]), -2.0, w + 1.0);
        const double sv = std::clamp(v - static_cast<double>(field.dy[i]), -2.0, h + 1.0);
        const int u0 = static_cast<int>(std::floor(su)), v0 = static_cast<int>(std::floor(sv));
        double out[3] = {0, 0, 0};
        for (int j = 0; j < 4; ++j) {
          for (int k = 0; k < 4; ++k) {
            const double weight = keys(sv - (v0 - 1 + j)) * keys(su - (u0 - 1 + k));
            const size_t at = (static_cast<size_t>(reflect(v0 - 1 + j, h)) * w +
                               static_cast<size_t>(reflect(u0 - 1 + k, w))) *
                              3;
            for (int c = 0; c < 3; ++c) out[c] += weight * image.rgb[at + c];
          }
        }
        for (int c = 0; c < 3; ++c)
          plain.rgb[i * 3 + c] =
              static_cast<std::uint8_t>(std::clamp(std::lround(out[c]), 0L, 255L));
      }
    }
    RenderedFrame fast = image;
    ApplyWarpField(field, fast, 2);
    EXPECT_EQ(fast.rgb, plain.rgb) << rms << " px";
    EXPECT_NE(fast.rgb, image.rgb);  // the test can fail
  }
}

// What the warp is for: it puts the rendered marker corners off by about its level, as a real
// camera's are (facts.md: 0.05-0.1 px), where the renderer's own are about 0.002 px off. Measured
// as the rows' disagreement between the eyes (each eye's field is its own draw, the stereo
// calibration exact): the RMS over the corners of 5 captures' 4, over sqrt(2). With the warp at
// 0.1 px it was 0.068 px at seed 7 (the outline fit averages the field along each 129 px edge,
// about four correlation lengths, and the corner, two edges' meeting, brings back most of the
// level: 0.6-0.8 of it from 0.05 to 0.2 px); the bounds are the level within -50 % / +50 %, about
// 2.5 times the sampling error of 20 corners' RMS (16 %) about 0.7 of it. Without it the rows
// agree to 0.01 px (the renderer's floor).
TEST(StereoCameraTest, TheImageWarpPutsTheCornersOffByAboutItsLevel) {
  SimulationConfig config = LoadSimulationConfig(EndoscopeConfigPath());
  config.noise = NoiseConfig::Zero();
  const auto corner_sigma = [&](double warp_px) {
    config.noise.image_warp_px = warp_px;
    Simulator simulator(config, 7);
    std::vector<Eigen::VectorXd> poses = config.procedure.ecm_further_jp;
    poses.push_back(config.procedure.ecm_calibration_jp);
    double squares = 0;
    int corners = 0;
    for (const Eigen::VectorXd& q : poses) {
      simulator.SetTrueJoints("ECM", q);
      rig::RgbdFrame frame = simulator.camera().capture();
      const auto [left, right] = DetectInBothEyes(frame, simulator.intrinsics(), config.cell.board);
      EXPECT_TRUE(left.has_corners && right.has_corners) << left.reason << right.reason;
      if (!left.has_corners || !right.has_corners) continue;
      for (int k = 0; k < 4; ++k) {
        squares += std::pow(right.corners_px[k].y() - left.corners_px[k].y(), 2);
        ++corners;
      }
    }
    return std::sqrt(squares / std::max(corners, 1) / 2);
  };
  EXPECT_LT(corner_sigma(0), 0.01);
  const double warped = corner_sigma(0.1);
  EXPECT_GT(warped, 0.05);
  EXPECT_LT(warped, 0.15);
}

// A capture holds both eyes and no depth; the eyes differ (the board shifted by the disparity).
TEST(StereoCameraTest, ACaptureHoldsBothEyesAndNoDepth) {
  SimulationConfig config = LoadSimulationConfig(EndoscopeConfigPath());
  Simulator simulator(config, 7);
  simulator.SetTrueJoints("ECM", config.procedure.ecm_calibration_jp);
  const rig::RgbdFrame frame = simulator.camera().capture();
  const size_t bytes = 1280u * 1024u * 3u;
  ASSERT_EQ(frame.rgb.size(), bytes);
  ASSERT_EQ(frame.right_rgb.size(), bytes);
  EXPECT_TRUE(frame.depth_mm.empty());
  EXPECT_TRUE(frame.depth_m.empty());
  EXPECT_NE(frame.rgb, frame.right_rgb);
}

}  // namespace
}  // namespace rigidcal::sim
