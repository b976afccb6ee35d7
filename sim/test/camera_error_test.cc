// The camera unit's systematic errors (sim/camera_error.h) on synthetic frames and in the fast
// mode's model: each knob moves what it should and nothing else, and at zero changes nothing.
#include "sim/camera_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "calib/error_theory.h"
#include "sim/analytic_sensor.h"
#include "sim/renderer.h"
#include "sim/true_cell.h"
#include "vision/aruco_detection.h"

namespace rigidcal::sim {
namespace {

CameraIntrinsics Nominal() { return PinholeIntrinsicsFromFovy("camera", 1280, 720, 42.76); }

NoiseConfig CameraKnobs() {
  NoiseConfig noise = NoiseConfig::Zero();
  noise.depth_ripple_mm = 0.5;
  noise.depth_drift_mm = 0.3;
  noise.color_depth_extrinsic_mm = 0.5;
  noise.color_depth_extrinsic_deg = 0.1;
  noise.intrinsics_focal_px = 5;
  noise.intrinsics_principal_px = 3;
  noise.intrinsics_k1 = 0.05;
  return noise;
}

// A frame of a plane z = z0 + slope * x (C's x) seen by `camera`, with a textured colour.
RenderedFrame PlaneFrame(const CameraIntrinsics& camera, double z0, double slope) {
  RenderedFrame frame;
  frame.width = camera.width;
  frame.height = camera.height;
  frame.rgb.resize(static_cast<size_t>(3 * camera.width * camera.height));
  frame.depth_m.resize(static_cast<size_t>(camera.width * camera.height));
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const size_t i = static_cast<size_t>(v) * camera.width + u;
      const double rx = (u - camera.cx) / camera.fx;  // the plane along the ray (rx, ry, 1) z
      frame.depth_m[i] = static_cast<float>(z0 / (1 - slope * rx));
      for (int c = 0; c < 3; ++c)
        frame.rgb[3 * i + c] = static_cast<std::uint8_t>((u + v + c) % 256);
    }
  }
  return frame;
}

TEST(CameraErrorTest, AtZeroEveryKnobLeavesTheFrameAsItWas) {
  std::mt19937_64 rng(5);
  const CameraUnitError unit = DrawCameraUnitError(NoiseConfig::Zero(), Nominal(), rng);
  EXPECT_FALSE(unit.any());
  EXPECT_TRUE(unit.X_CD.isApprox(Eigen::Isometry3d::Identity(), 0.0));
  EXPECT_EQ(unit.true_camera.fx, Nominal().fx);
  EXPECT_EQ(unit.true_camera.cx, Nominal().cx);
  EXPECT_EQ(unit.Ripple_m(100, 200), 0.0);
  std::mt19937_64 drift_rng(3);
  EXPECT_EQ(DrawDepthDrift(0.0, drift_rng), 0.0);
  const RenderedFrame before = PlaneFrame(Nominal(), 0.37, 0.3);
  RenderedFrame after = before;
  RemapToTrueCamera(unit, after);
  FattenDepthEdges(0, after);
  AddDepthErrors(unit, 0.0, after);
  EXPECT_EQ(after.rgb, before.rgb);
  EXPECT_EQ(after.depth_m, before.depth_m);
}

TEST(CameraErrorTest, TheDrawsOfOneKnobDoNotDependOnAnother) {
  // Every draw is made whatever the knobs: the extrinsic of a unit is the same with or without
  // intrinsics error.
  NoiseConfig a = NoiseConfig::Zero(), b = CameraKnobs();
  a.color_depth_extrinsic_mm = b.color_depth_extrinsic_mm;
  a.color_depth_extrinsic_deg = b.color_depth_extrinsic_deg;
  std::mt19937_64 rng_a(11), rng_b(11);
  const CameraUnitError ua = DrawCameraUnitError(a, Nominal(), rng_a);
  const CameraUnitError ub = DrawCameraUnitError(b, Nominal(), rng_b);
  EXPECT_TRUE(ua.X_CD.isApprox(ub.X_CD, 0.0));
  EXPECT_FALSE(ua.intrinsics_error);
  EXPECT_TRUE(ub.intrinsics_error);
}

TEST(CameraErrorTest, TheRippleHasItsRmsAndCorrelationLength) {
  // Over units, the field at a pixel has variance RMS^2 and the correlation exp(-r^2 / (2 L^2))
  // at separation r (random Fourier features: exact in expectation).
  NoiseConfig noise = NoiseConfig::Zero();
  noise.depth_ripple_mm = 1;
  noise.depth_ripple_length_px = 100;
  constexpr int kUnits = 2000;
  double s00 = 0, s11 = 0, s01 = 0, s02 = 0;
  for (int n = 0; n < kUnits; ++n) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(n + 1));
    const CameraUnitError unit = DrawCameraUnitError(noise, Nominal(), rng);
    const double a = unit.Ripple_m(640, 360), b = unit.Ripple_m(740, 360),
                 c = unit.Ripple_m(640, 560);
    s00 += a * a;
    s11 += b * b;
    s01 += a * b;
    s02 += a * c;
  }
  const double rms_mm = std::sqrt(s00 / kUnits) * 1e3;
  // 2000 units: the sample RMS has a relative sd of about 1 / sqrt(2 x 2000) = 1.6 %; 6 % is
  // nearly 4 sd. The correlations' sd is about (1 - rho^2) / sqrt(2000) = 0.014 (0.022 at rho 0).
  EXPECT_NEAR(rms_mm, 1.0, 0.06);
  EXPECT_NEAR(std::sqrt(s11 / kUnits) * 1e3, 1.0, 0.06);
  EXPECT_NEAR(s01 / std::sqrt(s00 * s11), std::exp(-0.5), 0.06);  // r = L
  EXPECT_NEAR(s02 / s00, std::exp(-2.0), 0.08);                   // r = 2 L
  // Within one unit the field is smooth: over 5 px at L = 100 px it changes by under 10 % of its RMS.
  std::mt19937_64 rng(99);
  const CameraUnitError unit = DrawCameraUnitError(noise, Nominal(), rng);
  EXPECT_LT(std::abs(unit.Ripple_m(300, 300) - unit.Ripple_m(305, 300)), 0.1e-3 * 1.5);
}

TEST(CameraErrorTest, AddDepthErrorsAddsTheRippleAndTheDriftToDepthAlone) {
  NoiseConfig noise = NoiseConfig::Zero();
  noise.depth_ripple_mm = 0.5;
  std::mt19937_64 rng(4);
  const CameraUnitError unit = DrawCameraUnitError(noise, Nominal(), rng);
  const RenderedFrame before = PlaneFrame(Nominal(), 0.37, 0.2);
  RenderedFrame after = before;
  after.depth_m[7] = 0;  // no data stays no data
  RenderedFrame holed = after;
  AddDepthErrors(unit, 0.4e-3, after);
  EXPECT_EQ(after.rgb, before.rgb);
  EXPECT_EQ(after.depth_m[7], 0.0f);
  for (const auto& [u, v] : {std::pair{10, 10}, std::pair{640, 360}, std::pair{1270, 700}}) {
    const size_t i = static_cast<size_t>(v) * 1280 + u;
    // The separable sum against Ripple_m's direct one: float depth, so 1e-7 m.
    EXPECT_NEAR(after.depth_m[i] - holed.depth_m[i], unit.Ripple_m(u, v) + 0.4e-3, 1e-7);
  }
}

TEST(CameraErrorTest, FatteningSpreadsTheNearerSideHalfAWindowAndNoFurther) {
  const CameraIntrinsics camera = Nominal();
  RenderedFrame frame = PlaneFrame(camera, 0.37, 0.0);
  // A slanted plane has no step: nothing changes.
  RenderedFrame slanted = PlaneFrame(camera, 0.37, 0.6);
  const std::vector<float> slanted_before = slanted.depth_m;
  FattenDepthEdges(10, slanted);
  EXPECT_EQ(slanted.depth_m, slanted_before);
  // A square 20 mm nearer, columns and rows 600..679.
  for (int v = 600 - 300; v < 680 - 300; ++v) {
    for (int u = 600; u < 680; ++u) frame.depth_m[static_cast<size_t>(v) * 1280 + u] = 0.35f;
  }
  const RenderedFrame before = frame;
  FattenDepthEdges(10, frame);  // half a window: 5 px
  auto z = [&](int u, int v) { return frame.depth_m[static_cast<size_t>(v) * 1280 + u]; };
  EXPECT_EQ(z(640, 340), 0.35f);  // the square itself
  EXPECT_EQ(z(595, 340), 0.35f);  // 5 px left of it: fattened
  EXPECT_EQ(z(684, 340), 0.35f);  // 5 px right
  EXPECT_EQ(z(640, 295), 0.35f);  // 5 px above
  EXPECT_EQ(z(594, 340), 0.37f);  // 6 px: untouched
  EXPECT_EQ(z(685, 340), 0.37f);
  EXPECT_EQ(z(640, 385), 0.37f);
  EXPECT_EQ(frame.rgb, before.rgb);
  for (size_t i = 0; i < frame.depth_m.size(); ++i) ASSERT_LE(frame.depth_m[i], before.depth_m[i]);
}

TEST(CameraErrorTest, RemapPutsWhatTheNominalCameraSawWhereTheTrueCameraSeesIt) {
  NoiseConfig noise = NoiseConfig::Zero();
  noise.intrinsics_focal_px = 5;
  noise.intrinsics_principal_px = 3;
  noise.intrinsics_k1 = 0.05;
  std::mt19937_64 rng(21);
  const CameraUnitError unit = DrawCameraUnitError(noise, Nominal(), rng);
  ASSERT_TRUE(unit.intrinsics_error);
  const CameraIntrinsics& nominal = unit.nominal;
  // A slanted plane: its depth along each true pixel's ray is the plane's there (1/z is linear in
  // the image, so the interpolation is exact to float rounding).
  const double z0 = 0.37, slope = 0.4;
  RenderedFrame frame = PlaneFrame(nominal, z0, slope);
  RemapToTrueCamera(unit, frame);
  for (const auto& [u, v] : {std::pair{640, 360}, std::pair{200, 150}, std::pair{1100, 600}}) {
    const Eigen::Vector3d ray = BackProjectPixel(unit.true_camera, Eigen::Vector2d(u, v), 1.0);
    const double expected = z0 / (1 - slope * ray.x());
    EXPECT_NEAR(frame.depth_m[static_cast<size_t>(v) * 1280 + u], expected, 1e-6) << u << ", " << v;
  }
  // A point projects with the true camera where the remapped image shows what the nominal camera
  // rendered at its nominal projection (the colour's texture is (u + v + c) mod 256, linear where it
  // does not wrap: its level is u_nominal + v_nominal rounded).
  const Eigen::Vector3d p_C(0.0, -0.005, 0.37);
  const Eigen::Vector2d nominal_px = ProjectToPixel(nominal, p_C);
  const Eigen::Vector2d true_px = ProjectWithTrueCamera(unit, p_C);
  const int u = static_cast<int>(std::lround(true_px.x())),
            v = static_cast<int>(std::lround(true_px.y()));
  const Eigen::Vector3d ray = BackProjectPixel(unit.true_camera, Eigen::Vector2d(u, v), 1.0);
  const double level =
      std::fmod(nominal.fx * ray.x() + nominal.cx + nominal.fy * ray.y() + nominal.cy, 256.0);
  ASSERT_GT(level, 5);  // away from the texture's wrap
  ASSERT_LT(level, 250);
  EXPECT_NEAR(frame.rgb[3 * (static_cast<size_t>(v) * 1280 + u)], level, 0.51);
  EXPECT_GT((true_px - nominal_px).norm(), 1.0);  // the error moved it
}

TEST(CameraErrorTest, PipelinePointCarriesEachErrorIntoTheDepthPoint) {
  const Eigen::Vector3d p_C(0.03, -0.02, 0.37);
  // The extrinsic error alone moves the point by X_CD.
  CameraUnitError unit;
  unit.nominal = unit.true_camera = Nominal();
  unit.X_CD.translation() = Eigen::Vector3d(1e-3, -2e-3, 0.5e-3);
  unit.X_CD.linear() =
      Eigen::AngleAxisd(0.002, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  unit.extrinsic_error = true;
  EXPECT_LT((PipelinePoint(unit, p_C, 0, 0) - unit.X_CD * p_C).norm(), 1e-12);
  // The drift and the bias along the ray, as the depth scale.
  CameraUnitError none;
  none.nominal = none.true_camera = Nominal();
  EXPECT_LT((PipelinePoint(none, p_C, 0.01, 0.5e-3) - p_C * (0.37 + 0.5e-3) * 1.01 / 0.37).norm(),
            1e-12);
  // The intrinsics error: seen at the true pixel, back-projected with the nominal camera.
  CameraUnitError intrinsic = none;
  intrinsic.true_camera.cx += 4;
  intrinsic.intrinsics_error = true;
  const Eigen::Vector3d moved = PipelinePoint(intrinsic, p_C, 0, 0);
  EXPECT_NEAR(moved.x() - p_C.x(), 4 * 0.37 / Nominal().fx, 1e-12);
  EXPECT_NEAR(moved.y(), p_C.y(), 1e-12);
  EXPECT_NEAR(moved.z(), p_C.z(), 1e-12);
}

// The fast mode: each term moves the observation it should, and the colour-only pose stays where
// only depth errors act.
class AnalyticCameraErrorTest : public testing::Test {
 protected:
  AnalyticMarkerObservation Observe(const CameraUnitError& unit, double drift_m = 0) {
    AnalyticSensorModel model = AnalyticSensorModelOf(config_);
    model.camera_error = unit;
    std::mt19937_64 rng(17);  // the same draws each time: only the error differs
    return ObserveMarker(model, X_CM_, rng, drift_m);
  }
  CameraUnitError None() {
    CameraUnitError unit;
    unit.nominal = unit.true_camera = AnalyticSensorModelOf(config_).camera;
    return unit;
  }
  SimulationConfig config_ = [] {
    SimulationConfig c = DefaultSimulationConfig();
    c.noise = NoiseConfig::Zero();
    return c;
  }();
  // The marker 0.37 m ahead, tilted 15 degrees.
  Eigen::Isometry3d X_CM_ = [] {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(0.26, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                 Eigen::Vector3d(1, -1, -1).asDiagonal();
    X.translation() = Eigen::Vector3d(0.01, 0.02, 0.37);
    return X;
  }();
};

double OffsetAlongNormal(const AnalyticMarkerObservation& o, const AnalyticMarkerObservation& ref) {
  const Eigen::Vector3d n = ref.depth_plane.X_CM.linear().col(2);
  return n.dot(o.depth_plane.X_CM.translation() - ref.depth_plane.X_CM.translation());
}

TEST_F(AnalyticCameraErrorTest, DepthErrorsMoveTheDepthPlaneAndNotTheColourPose) {
  const AnalyticMarkerObservation reference = Observe(None());
  ASSERT_TRUE(reference.depth_plane.usable) << reference.depth_plane.reason;
  // The extrinsic's translation: the colour pose is the same to the bit, the depth-plane one moves
  // by the translation's component along the board's normal.
  CameraUnitError extrinsic = None();
  extrinsic.X_CD.translation() = Eigen::Vector3d(0.5e-3, -1e-3, 2e-3);
  extrinsic.extrinsic_error = true;
  const AnalyticMarkerObservation moved = Observe(extrinsic);
  ASSERT_TRUE(moved.depth_plane.usable);
  EXPECT_TRUE(moved.colour_only.X_CM.isApprox(reference.colour_only.X_CM, 0.0));
  const Eigen::Vector3d n = reference.depth_plane.X_CM.linear().col(2);
  // The plane point moves along the viewing ray; its component along n is n . t (a pure
  // translation moves the plane by exactly that): 1e-9 m for the fit's rounding.
  EXPECT_NEAR(OffsetAlongNormal(moved, reference), n.dot(extrinsic.X_CD.translation()), 1e-9);
  // The drift: the plane moves along the ray by drift (1 + bias) / ray_z, its component along n.
  const AnalyticMarkerObservation drifted = Observe(None(), 1e-3);
  EXPECT_TRUE(drifted.colour_only.X_CM.isApprox(reference.colour_only.X_CM, 0.0));
  EXPECT_GT(std::abs(OffsetAlongNormal(drifted, reference)), 0.5e-3);
  // The ripple: the colour pose stays, the depth-plane pose moves.
  NoiseConfig noise = NoiseConfig::Zero();
  noise.depth_ripple_mm = 1;
  std::mt19937_64 rng(3);
  CameraUnitError ripple = DrawCameraUnitError(noise, None().nominal, rng);
  const AnalyticMarkerObservation rippled = Observe(ripple);
  EXPECT_TRUE(rippled.colour_only.X_CM.isApprox(reference.colour_only.X_CM, 0.0));
  const double ripple_shift =
      (rippled.depth_plane.X_CM.translation() - reference.depth_plane.X_CM.translation()).norm();
  EXPECT_GT(ripple_shift, 1e-6);
  // Averaged over the region, it is under the field's RMS.
  EXPECT_LT(ripple_shift, 3e-3);
}

TEST_F(AnalyticCameraErrorTest, IntrinsicsErrorMovesTheCornersAgainstTheNominalProjection) {
  const AnalyticMarkerObservation reference = Observe(None());
  CameraUnitError intrinsic = None();
  intrinsic.true_camera.cx += 3;
  intrinsic.true_camera.fy -= 5;
  intrinsic.intrinsics_error = true;
  const AnalyticMarkerObservation moved = Observe(intrinsic);
  ASSERT_TRUE(moved.colour_only.usable);
  // Each corner moves by the true camera's projection minus the nominal one (the corner error's
  // draws are the same; its dependence on the turn changes by far under 0.01 px).
  const Eigen::Matrix<double, 3, 4> corners =
      X_CM_ * MarkerCornersInMarker(config_.cell.board.marker_size_m);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d expected = ProjectToPixel(intrinsic.true_camera, corners.col(k)) -
                                     ProjectToPixel(intrinsic.nominal, corners.col(k));
    EXPECT_LT((moved.corners_px[static_cast<size_t>(k)] -
               reference.corners_px[static_cast<size_t>(k)] - expected)
                  .norm(),
              0.01);
  }
  EXPECT_GT(
      (moved.colour_only.X_CM.translation() - reference.colour_only.X_CM.translation()).norm(),
      1e-4);
}

// The error theory of the depth-plane registration (calib/error_theory.h,
// PredictedDepthPlaneCameraError) against the fast mode's sensor model, source by source: over
// many drawn units (and drifts), the mean over the board points of the squared error of the
// aligned marker pose must be the term the theory predicts. The model's own error without any
// camera error (the corner error's in-plane turn) is measured on the same draws and added.
class CameraErrorTheoryTest : public AnalyticCameraErrorTest {
 protected:
  static constexpr int kDraws = 2000;
  struct Measured {
    double mean_m2 = 0, standard_error_m2 = 0;
  };
  // The mean-square board-point error over kDraws units drawn at `noise`'s camera knobs.
  Measured Measure(const NoiseConfig& noise, const Eigen::Isometry3d& X_CM, std::uint64_t seed,
                   int draws = kDraws) {
    std::mt19937_64 unit_rng(seed), drift_rng(seed + 1), sensor_rng(seed + 2);
    AnalyticSensorModel model = AnalyticSensorModelOf(config_);
    model.depth_scale_bias = noise.depth_scale_bias;
    Eigen::Matrix3Xd q(3, config_.cell.board.dot_count() + 1);
    q << Eigen::Vector3d::Zero(), config_.cell.board.DotsInBoard();
    std::vector<double> squares;
    for (int k = 0; k < draws; ++k) {
      model.camera_error = DrawCameraUnitError(noise, model.camera, unit_rng);
      const double drift_m = DrawDepthDrift(noise.depth_drift_mm * 1e-3, drift_rng);
      const AnalyticMarkerObservation o = ObserveMarker(model, X_CM, sensor_rng, drift_m);
      EXPECT_TRUE(o.depth_plane.usable) << o.depth_plane.reason;
      squares.push_back((o.depth_plane.X_CM * q - X_CM * q).colwise().squaredNorm().mean());
    }
    Measured m;
    for (double s : squares) m.mean_m2 += s / draws;
    double var = 0;
    for (double s : squares) var += (s - m.mean_m2) * (s - m.mean_m2) / (draws - 1);
    m.standard_error_m2 = std::sqrt(var / draws);
    return m;
  }
  CameraPlaneErrorPrediction Predict(const NoiseConfig& noise, const Eigen::Isometry3d& X_CM) {
    const CameraErrorLevels levels = CameraErrorLevelsOf(noise);
    const AnalyticSensorModel model = AnalyticSensorModelOf(config_);
    return PredictedDepthPlaneCameraError(config_.cell.board, model.camera, X_CM,
                                          model.region_radius_m, levels);
  }
  // Off the optical axis (about 12 and 8 degrees), where the focal length and k1 move the centre.
  Eigen::Isometry3d OffAxis() const {
    Eigen::Isometry3d X = X_CM_;
    X.translation() = Eigen::Vector3d(0.08, -0.05, 0.37);
    return X;
  }
};

TEST_F(CameraErrorTheoryTest, EachSourcesTermMatchesTheSensorModelOverManyUnits) {
  // Each knob alone at its default level (the untared bias, for a term well clear of the floor;
  // k1 at 0.05, the D435's worst, to be clear of it too), on the axis and off it. The bound: 4
  // standard errors of the measured mean over the draws (about 3 % of it at 2000 draws, so 12 %
  // in mean square, 6 % in RMS: a term wrong by a factor, or a source the model carries
  // differently, fails), and for the intrinsics 10 % of the term more: their colour-pose turn
  // comes from a weak-perspective model of the pose solver (calib/error_theory.h), first order in
  // the marker's angular size (0.08 rad); measured when written, the on-axis focal term is 11 %
  // over (4.2 standard errors: the theory errs on the cautious side), every other term within
  // 2 standard errors.
  struct Case {
    const char* knob;
    double level;
    double CameraPlaneErrorPrediction::*term;
  };
  const Case cases[] = {
      {"depth_scale_bias", -0.0193, &CameraPlaneErrorPrediction::bias_m2},
      {"depth_drift_mm", 0.3, &CameraPlaneErrorPrediction::drift_m2},
      {"depth_ripple_mm", 0.5, &CameraPlaneErrorPrediction::ripple_m2},
      {"color_depth_extrinsic_mm", 0.5, &CameraPlaneErrorPrediction::extrinsic_m2},
      {"color_depth_extrinsic_deg", 0.1, &CameraPlaneErrorPrediction::extrinsic_m2},
      {"intrinsics_focal_px", 5, &CameraPlaneErrorPrediction::intrinsics_m2},
      {"intrinsics_principal_px", 3, &CameraPlaneErrorPrediction::intrinsics_m2},
      {"intrinsics_k1", 0.05, &CameraPlaneErrorPrediction::intrinsics_m2},
  };
  for (const Eigen::Isometry3d& X_CM : {X_CM_, OffAxis()}) {
    // The model's own error with no camera error (the corner error's in-plane turn and the white
    // depth noise's fit, about 0.06 mm RMS), on the same sensor draws: it adds to each term.
    const Measured floor = Measure(NoiseConfig::Zero(), X_CM, 40);
    for (const Case& c : cases) {
      NoiseConfig noise = NoiseConfig::Zero();
      noise.*FindNoiseKnob(c.knob)->member = c.level;
      const Measured measured = Measure(noise, X_CM, 40);
      const double predicted_m2 = Predict(noise, X_CM).*c.term + floor.mean_m2;
      std::printf("%-26s at %5.3f %5.3f: measured %.5f +- %.5f mm^2, predicted %.5f mm^2\n", c.knob,
                  X_CM.translation().x(), X_CM.translation().y(), measured.mean_m2 * 1e6,
                  measured.standard_error_m2 * 1e6, predicted_m2 * 1e6);
      const bool intrinsics = c.term == &CameraPlaneErrorPrediction::intrinsics_m2;
      const double model_allowance_m2 = intrinsics ? 0.1 * (predicted_m2 - floor.mean_m2) : 0.0;
      EXPECT_NEAR(measured.mean_m2, predicted_m2,
                  4 * measured.standard_error_m2 + model_allowance_m2)
          << c.knob << " at " << X_CM.translation().transpose();
    }
  }
}

TEST_F(CameraErrorTheoryTest, EverySourceAtOnceAddsAsTheTheorySays) {
  // The default cell's camera knobs together (and its tared bias): the terms add (independent
  // draws, and the bias a fixed offset whose cross terms with them average out). Measured when
  // written: 4.49 mm^2 against 4.46 predicted (1.4 standard errors). Over groups of 8 units (as
  // AccuracyRegressionTest's 8 seeds), the mean of e^2 / p^2 fell between 0.29 and 2.32 in 5000
  // groups (40 000 units; 1 % and 99 % quantiles 0.46 and 1.80): the principal point's two
  // components dominate, so a mean over 8 units has about 16 degrees of freedom.
  NoiseConfig noise = NoiseConfig::Zero();
  const NoiseConfig defaults = DefaultSimulationConfig().noise;
  for (const char* knob :
       {"depth_scale_bias", "depth_ripple_mm", "depth_ripple_length_px", "depth_drift_mm",
        "color_depth_extrinsic_mm", "color_depth_extrinsic_deg", "intrinsics_focal_px",
        "intrinsics_principal_px", "intrinsics_k1"})
    noise.*FindNoiseKnob(knob)->member = defaults.*FindNoiseKnob(knob)->member;
  const Measured floor = Measure(NoiseConfig::Zero(), OffAxis(), 50);
  const Measured measured = Measure(noise, OffAxis(), 50);
  const double predicted_m2 = std::pow(Predict(noise, OffAxis()).rms_m, 2) + floor.mean_m2;
  EXPECT_NEAR(measured.mean_m2, predicted_m2, 4 * measured.standard_error_m2);
}

TEST(CameraErrorTrueCellTest, TheUnitIsTheSeedsAndDrawsNoOtherStream) {
  // A cell without camera unit errors, then with two of them.
  SimulationConfig config = DefaultSimulationConfig();
  for (const char* knob : {"depth_ripple_mm", "depth_drift_mm", "color_depth_extrinsic_mm",
                           "color_depth_extrinsic_deg", "intrinsics_focal_px",
                           "intrinsics_principal_px", "intrinsics_k1"})
    config.noise.*FindNoiseKnob(knob)->member = 0;
  const TrueCell plain(config, 3);
  config.noise.color_depth_extrinsic_mm = 1;
  config.noise.intrinsics_k1 = 0.05;
  const TrueCell with_errors(config, 3);
  // The rest of the cell is the same.
  EXPECT_TRUE(plain.true_X_KA().isApprox(with_errors.true_X_KA(), 0.0));
  EXPECT_TRUE(plain.true_X_WB("PSM1").isApprox(with_errors.true_X_WB("PSM1"), 0.0));
  EXPECT_EQ(plain.mjcf(), with_errors.mjcf());
  EXPECT_FALSE(plain.camera_error().any());
  EXPECT_TRUE(with_errors.camera_error().extrinsic_error);
  EXPECT_NE(with_errors.camera_error().true_camera.distortion[0], 0.0);
  // camera.yaml's intrinsics stay the nominal ones.
  EXPECT_EQ(with_errors.intrinsics().cx, plain.intrinsics().cx);
  const TrueCell again(config, 3);
  EXPECT_TRUE(again.camera_error().X_CD.isApprox(with_errors.camera_error().X_CD, 0.0));
}

}  // namespace
}  // namespace rigidcal::sim
