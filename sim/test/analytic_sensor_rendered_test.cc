// The analytic sensor model's corner noise against the rendered cell's: the spread of the ArUco
// corners that vision/ detects over frames of the same pose with fresh colour noise, against
// AnalyticSensorModel::corner_sigma_px. This is the measurement that calibrates the model's
// cornerSubPix efficiency (sim/analytic_sensor.cc) and the marker's contrast.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <opencv2/core.hpp>

#include "sim/analytic_sensor.h"
#include "sim/simulator.h"
#include "sim/test/mujoco_fixture.h"
#include "vision/aruco_detection.h"

namespace rigidcal::sim {
namespace {

class AnalyticSensorRenderedTest : public testing::MujocoTest {};

TEST_F(AnalyticSensorRenderedTest, CornerNoiseMatchesTheRenderedSpread) {
  SimulationConfig config = DefaultSimulationConfig();
  config.noise = NoiseConfig::Zero();
  // The model's efficiency was calibrated at 24 levels (sim/analytic_sensor.cc); this checks it at
  // half that (the model is linear in sigma; the default 2 levels give 0.014 px, too little to
  // measure beside the renderer's deterministic corner bias in a few frames).
  config.noise.color_noise_sigma = 12;
  Simulator simulator(config, 7, Context());
  const AnalyticSensorModel model = AnalyticSensorModelOf(config);
  constexpr int kFrames = 24;
  std::vector<std::array<Eigen::Vector2d, 4>> corners;
  double white = 0, black = 0;
  for (int run = 0; run < kFrames; ++run) {
    simulator.SeedReadingNoise(static_cast<std::uint32_t>(run + 1));
    const rig::RgbdFrame frame = simulator.camera().capture();
    const cv::Mat rgb(frame.camera.height, frame.camera.width, CV_8UC3,
                      const_cast<std::uint8_t*>(frame.rgb.data()));
    const vision::MarkerDetection detection =
        vision::DetectMarker(rgb, frame.camera, config.cell.board);
    ASSERT_TRUE(detection.usable) << detection.reason;
    corners.push_back(detection.corners_px);
    {
      // The contrast: the black border just inside corner 0 against the white board just outside.
      const Eigen::Vector2d c = detection.corners_px[0], d = detection.corners_px[2];
      const Eigen::Vector2d inward = (d - c).normalized();
      auto grey = [&](const Eigen::Vector2d& p) {
        const cv::Vec3b v = rgb.at<cv::Vec3b>(static_cast<int>(std::lround(p.y())),
                                              static_cast<int>(std::lround(p.x())));
        return 0.299 * v[0] + 0.587 * v[1] + 0.114 * v[2];
      };
      for (int k = 3; k < 6; ++k) {
        black += grey(c + k * inward) / (3 * kFrames);
        white += grey(c - k * inward) / (3 * kFrames);
      }
    }
  }
  double sum2 = 0;
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& c : corners) mean += c[static_cast<size_t>(k)] / kFrames;
    for (const auto& c : corners) {
      sum2 += (c[static_cast<size_t>(k)] - mean).squaredNorm();
      n += 2;
    }
  }
  const double measured_px = std::sqrt(sum2 / (n - 8));  // 8 means estimated
  RecordProperty("measured_corner_sigma_px", std::to_string(measured_px));
  RecordProperty("model_corner_sigma_px", std::to_string(model.corner_sigma_px));
  RecordProperty("contrast_levels", std::to_string(white - black));
  std::cout << "corner sigma: rendered " << measured_px << " px, model " << model.corner_sigma_px
            << " px; contrast " << white - black << " levels (white " << white << ", black "
            << black << ")\n";
  // 24 frames x 8 coordinates (176 degrees of freedom): the sample sd is within 16 % of the true
  // one with probability 0.997 (relative sd 1 / sqrt(2 x 176) = 5.3 %) if the corners were
  // independent; a corner's two coordinates share its window, so 25 % is allowed.
  EXPECT_NEAR(model.corner_sigma_px, measured_px, 0.25 * measured_px);
}

TEST_F(AnalyticSensorRenderedTest, RenderedCornerErrorMatchesTheModelsTerms) {
  // The model's rendered corner error (AnalyticSensorModel::corner_*, measured once by
  // sim/tools/corner_error.cc on 1260 corners) against a fresh rendering of 4 seeds x the
  // procedure's 5 ECM poses (80 corners), colour noise off: a guard that the renderer and OpenCV
  // still make the error the constants describe.
  // The constants describe the detector on the renderer's pinhole image, against the nominal
  // projection: the true camera's intrinsics errors (which move every true pixel and resample the
  // image, sim/camera_error.h) are 0 here, as when they were measured.
  SimulationConfig config = DefaultSimulationConfig();
  config.noise.color_noise_sigma = 0;
  config.noise.intrinsics_focal_px = config.noise.intrinsics_principal_px =
      config.noise.intrinsics_k1 = 0;
  const AnalyticSensorModel model = AnalyticSensorModelOf(config);
  std::vector<double> inward, tangential_residual, sin4;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Simulator simulator(config, seed, Context());
    for (const auto& [arm, q] : config.procedure.park_jp) simulator.arm(arm).move_jp(q);
    std::vector<Eigen::VectorXd> poses = {config.procedure.ecm_calibration_jp};
    for (const Eigen::VectorXd& q : config.procedure.ecm_further_jp) poses.push_back(q);
    for (const Eigen::VectorXd& q : poses) {
      simulator.arm("ECM").move_jp(q);
      const rig::RgbdFrame frame = simulator.camera().capture();
      const cv::Mat rgb(frame.camera.height, frame.camera.width, CV_8UC3,
                        const_cast<std::uint8_t*>(frame.rgb.data()));
      const vision::MarkerDetection detection =
          vision::DetectMarker(rgb, frame.camera, config.cell.board);
      ASSERT_TRUE(detection.usable) << detection.reason;
      // The marker frame M is W; its corners through the camera's true pose.
      const Eigen::Matrix<double, 3, 4> p_CCorner =
          simulator.true_X_WC().inverse() * MarkerCornersInMarker(config.cell.board.marker_size_m);
      std::array<Eigen::Vector2d, 4> true_px;
      for (int k = 0; k < 4; ++k) true_px[k] = ProjectToPixel(frame.camera, p_CCorner.col(k));
      for (int k = 0; k < 4; ++k) {
        const CornerFrame corner = CornerFrameOf(true_px, k);
        const Eigen::Vector2d e = detection.corners_px[k] - true_px[k];
        const double s4 = std::sin(4 * corner.grid_turn_rad);
        inward.push_back(e.dot(corner.inward));
        sin4.push_back(s4);
        tangential_residual.push_back(e.dot(corner.tangential) +
                                      model.corner_turn_amplitude_px * s4);
      }
    }
  }
  const auto mean_sd = [](const std::vector<double>& v) {
    double m = 0, s2 = 0;
    for (double x : v) m += x / v.size();
    for (double x : v) s2 += (x - m) * (x - m) / (v.size() - 1);
    return std::pair(m, std::sqrt(s2));
  };
  const auto [inward_mean, inward_sd] = mean_sd(inward);
  const auto [tangential_mean, tangential_sd] = mean_sd(tangential_residual);
  // The amplitude's least-squares correction through the origin, and its standard error.
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < sin4.size(); ++i) {
    sxy += sin4[i] * tangential_residual[i];
    sxx += sin4[i] * sin4[i];
  }
  const double amplitude_px = model.corner_turn_amplitude_px - sxy / sxx;
  std::cout << "rendered corner error over " << inward.size() << " corners: inward " << inward_mean
            << " +- " << inward_sd << " px (model " << model.corner_inward_bias_px << " +- "
            << model.corner_inward_sd_px << "), tangential amplitude " << amplitude_px
            << " px (model " << model.corner_turn_amplitude_px << "), residual " << tangential_mean
            << " +- " << tangential_sd << " px (model sd " << model.corner_tangential_sd_px
            << ")\n";
  // Means within 3 standard errors of 80 corners, widened by 1.15 for the residuals' +0.10
  // correlation within a view (4 corners: variance x 1.3), plus 0.01 px for the procedure's
  // captures against all the measured views (0.131 against 0.122 px inward): 0.04 px.
  const double se_inward = model.corner_inward_sd_px / std::sqrt(double(inward.size()));
  EXPECT_NEAR(inward_mean, model.corner_inward_bias_px, 3 * 1.15 * se_inward + 0.01);
  const double se_tangential = model.corner_tangential_sd_px / std::sqrt(double(inward.size()));
  EXPECT_NEAR(tangential_mean, 0, 3 * 1.15 * se_tangential + 0.01);
  EXPECT_NEAR(amplitude_px, model.corner_turn_amplitude_px,
              3 * 1.15 * model.corner_tangential_sd_px / std::sqrt(sxx));
  // Spreads: a sample sd of 80 values is within 24 % of the true one at 3 sigma (1 / sqrt(160) =
  // 8 % relative sd); the procedure's captures spread 9 % less than all the views inward: 35 %.
  EXPECT_NEAR(inward_sd, model.corner_inward_sd_px, 0.35 * model.corner_inward_sd_px);
  EXPECT_NEAR(tangential_sd, model.corner_tangential_sd_px, 0.35 * model.corner_tangential_sd_px);
}

}  // namespace
}  // namespace rigidcal::sim
