#include "sim/analytic_sensor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "calib/test/testing.h"
#include "calib/units.h"

namespace rigidcal::sim {
namespace {

// The camera 0.37 m above the board, looking down at it, tilted 10 degrees about its x axis.
Eigen::Isometry3d MarkerSeenFromAbove(double range_m = 0.37) {
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  // C looks along +z; the marker faces the camera: M's z towards -C z.
  X_CM.linear() = (Eigen::AngleAxisd(10 * kRadPerDeg, Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  X_CM.translation() = Eigen::Vector3d(0.01, -0.02, range_m);
  return X_CM;
}

SimulationConfig NoiseFree() {
  SimulationConfig config = DefaultSimulationConfig();
  config.noise = NoiseConfig::Zero();
  return config;
}

// The model without the rendered pipeline's corner error (which is the renderer's and OpenCV's,
// present whatever the noise knobs), so that only the configured noise remains.
AnalyticSensorModel WithoutRenderedCornerError(AnalyticSensorModel model) {
  model.corner_inward_bias_px = model.corner_inward_sd_px = 0;
  model.corner_turn_amplitude_px = model.corner_tangential_sd_px = 0;
  return model;
}

TEST(AnalyticSensorTest, WithoutNoiseEveryPoseIsTheTruthAndTheDrawsArePaced) {
  AnalyticSensorModel model = WithoutRenderedCornerError(AnalyticSensorModelOf(NoiseFree()));
  EXPECT_EQ(model.corner_sigma_px, 0);
  // The 16UC1 stream's 1 mm step stays with every knob at zero (the rendered mode rounds too); the
  // model counts it as white noise over the region's pixels. Without it the data are exact.
  EXPECT_EQ(model.depth_step_m, 1e-3);
  model.depth_step_m = 0;
  std::mt19937_64 rng(1), reference(1);
  const Eigen::Isometry3d X_CM = MarkerSeenFromAbove();
  const AnalyticMarkerObservation o = ObserveMarker(model, X_CM, rng);
  ASSERT_TRUE(o.colour_only.usable) << o.colour_only.reason;
  ASSERT_TRUE(o.depth_plane.usable) << o.depth_plane.reason;
  ASSERT_TRUE(o.colour_range.usable) << o.colour_range.reason;
  // IPPE and LM on exact corners recover the pose to round-off.
  EXPECT_TRUE(testing::CompareTransforms(o.colour_only.X_CM, X_CM, 1e-7, 1e-9));
  EXPECT_TRUE(testing::CompareTransforms(o.depth_plane.X_CM, X_CM, 1e-7, 1e-9));
  EXPECT_TRUE(testing::CompareTransforms(o.colour_range.X_CM, X_CM, 1e-7, 1e-9));
  // 19 normals (8 corner coordinates, the plane's offset and 2 tilts, the rendered corner error's
  // 8 residuals), whatever the outcome.
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 19; ++i) gauss(reference);
  EXPECT_EQ(rng(), reference());
}

TEST(AnalyticSensorTest, TheDepthBiasMovesTheMarkerAlongItsRayAndLeavesItsOrientation) {
  SimulationConfig config = NoiseFree();
  config.noise.depth_scale_bias = -0.0193;  // facts.md
  AnalyticSensorModel model = WithoutRenderedCornerError(AnalyticSensorModelOf(config));
  model.depth_step_m = 0;  // no white noise at all: the bias alone
  std::mt19937_64 rng(2);
  const Eigen::Isometry3d X_CM = MarkerSeenFromAbove();
  const AnalyticMarkerObservation o = ObserveMarker(model, X_CM, rng);
  ASSERT_TRUE(o.depth_plane.usable) << o.depth_plane.reason;
  // A uniform scale of every back-projected point about the camera centre: the plane's normal is
  // unchanged and the ray meets it at (1 + bias) times the true centre.
  EXPECT_TRUE(testing::CompareMatrices(o.depth_plane.X_CM.translation(),
                                       (1 + config.noise.depth_scale_bias) * X_CM.translation(),
                                       1e-9));
  EXPECT_TRUE(testing::CompareMatrices(o.depth_plane.X_CM.linear(), X_CM.linear(), 1e-9));
  // The colour range is immune to it.
  EXPECT_TRUE(testing::CompareTransforms(o.colour_range.X_CM, X_CM, 1e-7, 1e-9));
  // Finders: the surface scales, the known offset (half a tube, a radius) does not.
  const Eigen::Vector3d p_C(0.02, 0.01, 0.36), n_C(0, 0, -1);
  const AnalyticPoint ring = ObserveRingCentre(model, p_C, n_C, rng);
  ASSERT_TRUE(ring.found) << ring.reason;
  const double b = config.noise.depth_scale_bias, t = config.cell.ring_tube_diameter_m / 2;
  EXPECT_TRUE(testing::CompareMatrices(ring.p_C, (1 + b) * (p_C - t * n_C) + t * n_C, 1e-12));
  const AnalyticPoint sphere = ObserveSphereCentre(model, p_C, rng);
  ASSERT_TRUE(sphere.found) << sphere.reason;
  const double r = config.cell.psm1_marker_diameter_m / 2;
  const Eigen::Vector3d u = p_C.normalized();
  EXPECT_TRUE(testing::CompareMatrices(sphere.p_C, (1 + b) * (p_C - r * u) + r * u, 1e-12));
}

TEST(AnalyticSensorTest, ThePrintScaleMovesTheColourPoseAlongItsRayAndNotTheDepthPlanes) {
  SimulationConfig config = NoiseFree();
  config.noise.board_print_scale = 0.01;
  AnalyticSensorModel model = WithoutRenderedCornerError(AnalyticSensorModelOf(config));
  model.depth_step_m = 0;
  EXPECT_DOUBLE_EQ(model.true_marker_size_m, 1.01 * config.cell.board.marker_size_m);
  EXPECT_EQ(model.board.marker_size_m, config.cell.board.marker_size_m) << "solved as nominal";
  std::mt19937_64 rng(3);
  const Eigen::Isometry3d X_CM = MarkerSeenFromAbove();
  const AnalyticMarkerObservation o = ObserveMarker(model, X_CM, rng);
  ASSERT_TRUE(o.colour_only.usable) << o.colour_only.reason;
  ASSERT_TRUE(o.depth_plane.usable) << o.depth_plane.reason;
  // A printed marker 1 % larger looks like the nominal one 1 % nearer: the same image, so the
  // colour pose is the truth scaled about the camera by 1 / (1 + s), its orientation unchanged.
  EXPECT_TRUE(
      testing::CompareMatrices(o.colour_only.X_CM.translation(), X_CM.translation() / 1.01, 1e-9));
  EXPECT_TRUE(testing::CompareMatrices(o.colour_only.X_CM.linear(), X_CM.linear(), 1e-9));
  // The depth plane puts the centre where that ray meets the true board: the truth.
  EXPECT_TRUE(testing::CompareTransforms(o.depth_plane.X_CM, X_CM, 1e-7, 1e-9));
}

TEST(AnalyticSensorTest, NoiseStatisticsFollowTheModel) {
  // The colour pose's corner noise and the finders' white noise, over 2000 draws, against the
  // model's sigmas: the sample standard deviation of 2000 Gaussian draws is within 5 % of sigma
  // with probability 0.998 (its relative sd is 1 / sqrt(2 n) = 1.6 %, 3 sigma = 4.7 %).
  SimulationConfig config = DefaultSimulationConfig();
  config.noise.color_noise_sigma = 40;  // corners noisy enough to see
  const AnalyticSensorModel model = WithoutRenderedCornerError(AnalyticSensorModelOf(config));
  ASSERT_GT(model.corner_sigma_px, 0.01);
  std::mt19937_64 rng(3);
  const Eigen::Isometry3d X_CM = MarkerSeenFromAbove();
  const Eigen::Matrix<double, 3, 4> p_C_corner =
      X_CM * (Eigen::Matrix<double, 3, 4>() << -0.015, 0.015, 0.015, -0.015, 0.015, 0.015, -0.015,
              -0.015, 0, 0, 0, 0)
                 .finished();
  constexpr int kDraws = 2000;
  double corner_sum2 = 0, ring_sum2 = 0;
  const Eigen::Vector3d p_ring(0.0, 0.0, 0.37);
  AnalyticPoint ring;
  for (int i = 0; i < kDraws; ++i) {
    const AnalyticMarkerObservation o = ObserveMarker(model, X_CM, rng);
    ASSERT_TRUE(o.marker_found);
    corner_sum2 +=
        (o.corners_px[0] - ProjectToPixel(model.camera, p_C_corner.col(0))).squaredNorm();
    ring = ObserveRingCentre(model, p_ring, Eigen::Vector3d(0, 0, -1), rng);
    const double t = config.cell.ring_tube_diameter_m / 2;
    const Eigen::Vector3d expected =
        (1 + model.depth_scale_bias) * (p_ring - t * Eigen::Vector3d(0, 0, -1)) +
        t * Eigen::Vector3d(0, 0, -1);
    ring_sum2 += (ring.p_C - expected).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(corner_sum2 / (2 * kDraws)), model.corner_sigma_px,
              0.05 * model.corner_sigma_px);
  const double ring_sigma = model.DepthReadingRms_m(0.37) / std::sqrt(double(ring.points));
  EXPECT_NEAR(std::sqrt(ring_sum2 / (3 * kDraws)), ring_sigma, 0.05 * ring_sigma);
}

TEST(AnalyticSensorTest, TheRenderedCornerErrorFollowsItsMeasuredTerms) {
  // With every noise knob at zero the corners carry the rendered pipeline's error alone: over 2000
  // draws, in each corner's own frame, the inward mean is b and the tangential mean
  // -a sin(4 theta), each with its residual sd (the mean of 2000 draws is within 3 sd / sqrt(2000)
  // = 0.07 sd of its expectation, the sample sd within 5 % as above). The marker turned 15 degrees
  // against the pixel grid, where sin(4 theta) = 0.87.
  const AnalyticSensorModel model = AnalyticSensorModelOf(NoiseFree());
  EXPECT_EQ(model.corner_sigma_px, 0);
  EXPECT_GT(model.corner_inward_bias_px, 0);  // present at zero noise, as in the rendered mode
  Eigen::Isometry3d X_CM = MarkerSeenFromAbove();
  X_CM.linear() = Eigen::AngleAxisd(15 * kRadPerDeg, Eigen::Vector3d::UnitZ()) * X_CM.linear();
  std::array<Eigen::Vector2d, 4> true_px;
  const Eigen::Matrix<double, 3, 4> p_C_corner =
      X_CM * (Eigen::Matrix<double, 3, 4>() << -0.015, 0.015, 0.015, -0.015, 0.015, 0.015, -0.015,
              -0.015, 0, 0, 0, 0)
                 .finished();
  for (int k = 0; k < 4; ++k) true_px[k] = ProjectToPixel(model.camera, p_C_corner.col(k));
  constexpr int kDraws = 2000;
  std::mt19937_64 rng(5);
  std::array<double, 4> inward{}, tangential{}, inward2{}, tangential2{};
  for (int i = 0; i < kDraws; ++i) {
    const AnalyticMarkerObservation o = ObserveMarker(model, X_CM, rng);
    ASSERT_TRUE(o.colour_only.usable) << o.colour_only.reason;
    for (int k = 0; k < 4; ++k) {
      const CornerFrame frame = CornerFrameOf(true_px, k);
      const Eigen::Vector2d e = o.corners_px[k] - true_px[k];
      inward[k] += e.dot(frame.inward) / kDraws;
      tangential[k] += e.dot(frame.tangential) / kDraws;
      inward2[k] += std::pow(e.dot(frame.inward), 2) / kDraws;
      tangential2[k] += std::pow(e.dot(frame.tangential), 2) / kDraws;
    }
  }
  for (int k = 0; k < 4; ++k) {
    const CornerFrame frame = CornerFrameOf(true_px, k);
    EXPECT_NEAR(std::abs(frame.grid_turn_rad), 15 * kRadPerDeg, 1 * kRadPerDeg)
        << k;  // the perspective's
    const double expected_tangential =
        -model.corner_turn_amplitude_px * std::sin(4 * frame.grid_turn_rad);
    EXPECT_NEAR(inward[k], model.corner_inward_bias_px, 0.07 * model.corner_inward_sd_px) << k;
    EXPECT_NEAR(tangential[k], expected_tangential, 0.07 * model.corner_tangential_sd_px) << k;
    EXPECT_NEAR(std::sqrt(inward2[k] - inward[k] * inward[k]), model.corner_inward_sd_px,
                0.05 * model.corner_inward_sd_px)
        << k;
    EXPECT_NEAR(std::sqrt(tangential2[k] - tangential[k] * tangential[k]),
                model.corner_tangential_sd_px, 0.05 * model.corner_tangential_sd_px)
        << k;
  }
}

TEST(AnalyticSensorTest, TheCornerFrameFollowsTheOutline) {
  // An upright square (x right, y down, corners clockwise on screen, OpenCV's order): corner 0's
  // bisector points down-right into the square, its tangential direction down-left, no grid turn;
  // turned by 10 degrees, every corner reports the same turn.
  const std::array<Eigen::Vector2d, 4> square = {Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0),
                                                 Eigen::Vector2d(10, 10), Eigen::Vector2d(0, 10)};
  const CornerFrame frame = CornerFrameOf(square, 0);
  EXPECT_TRUE(testing::CompareMatrices(frame.inward, Eigen::Vector2d(1, 1).normalized(), 1e-12));
  EXPECT_TRUE(
      testing::CompareMatrices(frame.tangential, Eigen::Vector2d(-1, 1).normalized(), 1e-12));
  EXPECT_NEAR(frame.grid_turn_rad, 0, 1e-12);
  const Eigen::Rotation2Dd turn(10 * kRadPerDeg);
  std::array<Eigen::Vector2d, 4> turned;
  for (int k = 0; k < 4; ++k) turned[k] = turn * square[k];
  for (int k = 0; k < 4; ++k) {
    const CornerFrame f = CornerFrameOf(turned, k);
    EXPECT_NEAR(f.grid_turn_rad, 10 * kRadPerDeg, 1e-12) << k;
    // The tangential directions run the same way round the outline: each is the inward one turned
    // +90 degrees.
    EXPECT_NEAR(f.tangential.dot(f.inward), 0, 1e-12);
    EXPECT_NEAR(f.inward.x() * f.tangential.y() - f.inward.y() * f.tangential.x(), 1, 1e-12);
  }
}

TEST(AnalyticSensorTest, WhatTheCameraCannotSeeIsNotFoundWithTheReason) {
  const AnalyticSensorModel model = AnalyticSensorModelOf(DefaultSimulationConfig());
  std::mt19937_64 rng(4);
  Eigen::Isometry3d behind = MarkerSeenFromAbove();
  behind.translation().z() = -0.3;
  AnalyticMarkerObservation o = ObserveMarker(model, behind, rng);
  EXPECT_FALSE(o.colour_only.usable);
  EXPECT_NE(o.colour_only.reason.find("behind the camera"), std::string::npos)
      << o.colour_only.reason;
  Eigen::Isometry3d aside = MarkerSeenFromAbove();
  aside.translation().x() = 0.3;  // 0.3 m aside at 0.37 m: 750 px off the centre
  o = ObserveMarker(model, aside, rng);
  EXPECT_FALSE(o.colour_only.usable);
  EXPECT_NE(o.colour_only.reason.find("outside the colour image"), std::string::npos);
  // Nearer than the D435's minimum range (0.254 m): the colour pose, but no depth.
  o = ObserveMarker(model, MarkerSeenFromAbove(0.2), rng);
  EXPECT_TRUE(o.colour_only.usable) << o.colour_only.reason;
  EXPECT_FALSE(o.depth_plane.usable);
  EXPECT_NE(o.depth_plane.reason.find("too little valid depth"), std::string::npos)
      << o.depth_plane.reason;
  // Too far: the marker too small to trust (vision's limit of 30 px).
  o = ObserveMarker(model, MarkerSeenFromAbove(1.2), rng);
  EXPECT_FALSE(o.colour_only.usable);
  EXPECT_NE(o.colour_only.reason.find("too small"), std::string::npos) << o.colour_only.reason;
  EXPECT_FALSE(
      ObserveRingCentre(model, Eigen::Vector3d(0.5, 0, 0.37), Eigen::Vector3d(0, 0, -1), rng)
          .found);
  EXPECT_FALSE(ObserveSphereCentre(model, Eigen::Vector3d(0, 0, -0.1), rng).found);
  EXPECT_FALSE(ObserveSphereCentre(model, Eigen::Vector3d(0, 0, 0.2), rng).found);
}

TEST(AnalyticSensorTest, TheKnobsWithoutEffectAreNoiseConfigKeys) {
  const std::vector<std::string> knobs = KnobsWithoutEffectInAnalyticMode();
  EXPECT_FALSE(knobs.empty());
  const std::string yaml = SimulationConfigYaml(DefaultSimulationConfig());
  for (const std::string& knob : knobs) {
    EXPECT_NE(yaml.find("  " + knob + ":"), std::string::npos) << knob;
  }
}

}  // namespace
}  // namespace rigidcal::sim
