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

}  // namespace
}  // namespace rigidcal::sim
