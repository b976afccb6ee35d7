// The camera unit's systematic errors (sim/camera_error.h) in the rendered cell: each knob moves
// the measurement it should and nothing else (the colour image stays byte for byte where only depth
// errors act), and where the fast mode models a term, the rendered effect agrees with the model's
// on a few seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <opencv2/core.hpp>

#include "sim/analytic_sensor.h"
#include "sim/camera_error.h"
#include "sim/simulator.h"
#include "sim/test/mujoco_fixture.h"
#include "vision/aruco_detection.h"
#include "vision/depth_alignment.h"

namespace rigidcal::sim {
namespace {

class CameraErrorRenderedTest : public testing::MujocoTest {
 protected:
  struct Shot {
    rig::RgbdFrame frame;
    Eigen::Isometry3d X_CM_true;  // M = W
    CameraUnitError unit;
  };
  // One capture at the calibration pose (the simulator starts there, the PSMs parked).
  Shot Capture(const NoiseConfig& noise, std::uint64_t seed) {
    SimulationConfig config = DefaultSimulationConfig();
    config.noise = noise;
    Simulator simulator(config, seed, Context());
    Shot shot{simulator.camera().capture(), simulator.true_X_WC().inverse(),
              simulator.cell().camera_error()};
    return shot;
  }
  static vision::MarkerDetection Detect(const rig::RgbdFrame& frame) {
    const cv::Mat rgb(frame.camera.height, frame.camera.width, CV_8UC3,
                      const_cast<std::uint8_t*>(frame.rgb.data()));
    return vision::DetectMarker(rgb, frame.camera, DefaultSimulationConfig().cell.board);
  }
  static vision::DepthAlignment Align(const rig::RgbdFrame& frame, const Eigen::Isometry3d& X_CM) {
    const cv::Mat depth(frame.camera.height, frame.camera.width, CV_16UC1,
                        const_cast<std::uint16_t*>(frame.depth_mm.data()));
    return vision::AlignMarkerOnDepth(depth, frame.camera, DefaultSimulationConfig().cell.board,
                                      X_CM);
  }
  // The fast mode's depth-plane marker position with the shot's unit error minus without it.
  static Eigen::Vector3d AnalyticShift(const Shot& shot, double drift_m) {
    SimulationConfig config = DefaultSimulationConfig();
    config.noise = NoiseConfig::Zero();
    AnalyticSensorModel model = AnalyticSensorModelOf(config);
    std::mt19937_64 rng_a(1), rng_b(1);
    const AnalyticMarkerObservation plain = ObserveMarker(model, shot.X_CM_true, rng_a);
    model.camera_error = shot.unit;
    const AnalyticMarkerObservation moved = ObserveMarker(model, shot.X_CM_true, rng_b, drift_m);
    EXPECT_TRUE(plain.depth_plane.usable && moved.depth_plane.usable);
    return moved.depth_plane.X_CM.translation() - plain.depth_plane.X_CM.translation();
  }
};

TEST_F(CameraErrorRenderedTest, AtZeroTheKnobsChangeNothing) {
  // The correlation length is a parameter: with the ripple at 0 it changes no byte (the default
  // cell's other knobs as they are).
  NoiseConfig a = DefaultSimulationConfig().noise;
  a.depth_ripple_mm = 0;
  NoiseConfig b = a;
  b.depth_ripple_length_px = 37;
  const Shot first = Capture(a, 4), second = Capture(b, 4);
  EXPECT_EQ(first.frame.rgb, second.frame.rgb);
  EXPECT_EQ(first.frame.depth_mm, second.frame.depth_mm);
  EXPECT_EQ(first.frame.depth_m, second.frame.depth_m);
}

TEST_F(CameraErrorRenderedTest, ExtrinsicErrorMovesTheDepthPlaneAgainstTheColourMarker) {
  NoiseConfig noise = NoiseConfig::Zero();
  NoiseConfig with_error = noise;
  with_error.color_depth_extrinsic_mm = 2;
  for (std::uint64_t seed : {1, 2, 3}) {
    const Shot plain = Capture(noise, seed), moved = Capture(with_error, seed);
    // The colour image is the same to the byte: the marker located in colour does not move.
    EXPECT_EQ(plain.frame.rgb, moved.frame.rgb);
    const vision::MarkerDetection marker = Detect(plain.frame);
    ASSERT_TRUE(marker.usable) << marker.reason;
    const vision::DepthAlignment a = Align(plain.frame, marker.X_CM),
                                 b = Align(moved.frame, marker.X_CM);
    ASSERT_TRUE(a.usable && b.usable) << a.reason << b.reason;
    // The plane n . x = d moves by n . t (a translation t, the rotation knob at 0).
    const Eigen::Vector3d n = a.plane_normal_C, t = moved.unit.X_CD.translation();
    const double rendered = n.dot(b.plane_point_C) - n.dot(a.plane_point_C);
    const double analytic = n.dot(AnalyticShift(moved, 0));
    std::cout << "seed " << seed << ": n.t " << n.dot(t) * 1e3 << " mm, rendered " << rendered * 1e3
              << " mm, fast mode " << analytic * 1e3 << " mm\n";
    // The depth is read as 16UC1 millimetres: each pixel's rounding (RMS 0.29 mm) averages over
    // the region's ~9000 pixels to about 3 um if independent (measured: at most 3 um over seeds
    // 1 to 3); 20 um is 1 % of the 2 mm sigma. The fast mode's plane moves by n . t exactly, to
    // the fit's rounding and the float depth's (measured 0.5 um).
    EXPECT_NEAR(rendered, n.dot(t), 20e-6);
    EXPECT_NEAR(analytic, n.dot(t), 5e-6);
  }
}

TEST_F(CameraErrorRenderedTest, IntrinsicsErrorMovesTheCornersAgainstTheNominalProjection) {
  NoiseConfig noise = NoiseConfig::Zero();
  NoiseConfig with_error = noise;
  with_error.intrinsics_focal_px = 5;
  with_error.intrinsics_principal_px = 3;
  with_error.intrinsics_k1 = 0.02;
  for (std::uint64_t seed : {1, 2, 3}) {
    const Shot plain = Capture(noise, seed), moved = Capture(with_error, seed);
    EXPECT_NE(plain.frame.rgb, moved.frame.rgb);
    // camera.yaml's intrinsics are still the nominal ones.
    EXPECT_EQ(moved.frame.camera.cx, plain.frame.camera.cx);
    const vision::MarkerDetection a = Detect(plain.frame), b = Detect(moved.frame);
    ASSERT_TRUE(a.usable && b.usable) << a.reason << b.reason;
    const Eigen::Matrix<double, 3, 4> corners =
        plain.X_CM_true * MarkerCornersInMarker(DefaultSimulationConfig().cell.board.marker_size_m);
    double worst = 0, smallest = 1e9;
    Eigen::Vector2d mean_off = Eigen::Vector2d::Zero();
    for (int k = 0; k < 4; ++k) {
      // The fast mode's shift of corner k: the true camera's projection minus the nominal one.
      const Eigen::Vector2d expected = ProjectWithTrueCamera(moved.unit, corners.col(k)) -
                                       ProjectToPixel(moved.unit.nominal, corners.col(k));
      const Eigen::Vector2d shift =
          b.corners_px[static_cast<size_t>(k)] - a.corners_px[static_cast<size_t>(k)];
      worst = std::max(worst, (shift - expected).norm());
      smallest = std::min(smallest, expected.norm());
      mean_off += (shift - expected) / 4;
    }
    std::cout << "seed " << seed << ": corners moved " << smallest
              << " px or more; off the model's shift by at most " << worst << " px, their mean by "
              << mean_off.norm() << " px\n";
    // Every corner moves by more than twice the tolerance below (measured: 0.54, 5.1 and 2.1 px,
    // the least-moved corner of seeds 1 to 3), so the test sees the shift and its direction.
    EXPECT_GT(smallest, 0.4);
    // cornerSubPix's own error depends on the corner's sub-pixel phase (inward 0.16 px near a
    // pixel centre to 0.09 px half a pixel off, docs/fast-mode.md), which the shift changes, and
    // the bilinear remap blurs the edges a little: per corner 0.2 px, the 4-corner mean (the
    // marker's position in the image) 0.1 px. Measured: at most 0.12 px and 0.05 px, seeds 1 to 3.
    EXPECT_LT(worst, 0.2);
    EXPECT_LT(mean_off.norm(), 0.1);
  }
}

TEST_F(CameraErrorRenderedTest, RippleAndDriftMoveDepthAloneAsTheFastModeDoes) {
  NoiseConfig noise = NoiseConfig::Zero();
  NoiseConfig with_error = noise;
  with_error.depth_ripple_mm = 1;
  with_error.depth_drift_mm = 1;
  for (std::uint64_t seed : {1, 2, 3}) {
    const Shot plain = Capture(noise, seed), moved = Capture(with_error, seed);
    EXPECT_EQ(plain.frame.rgb, moved.frame.rgb);
    // The capture's drift is the first draw of the seed's drift stream (run 0).
    std::mt19937_64 drift_rng = MakeRandom(seed, RandomStream::kDepthDrift);
    const double drift_m = DrawDepthDrift(1e-3, drift_rng);
    const int W = plain.frame.camera.width;
    for (const auto& [u, v] : {std::pair{640, 360}, std::pair{500, 300}, std::pair{800, 450}}) {
      const size_t i = static_cast<size_t>(v) * W + u;
      ASSERT_GT(plain.frame.depth_m[i], 0);
      // float depth at 0.37 m: 3e-8 m a step.
      EXPECT_NEAR(moved.frame.depth_m[i] - plain.frame.depth_m[i],
                  moved.unit.Ripple_m(u, v) + drift_m, 1e-7);
    }
    const vision::MarkerDetection marker = Detect(plain.frame);
    ASSERT_TRUE(marker.usable) << marker.reason;
    const vision::DepthAlignment a = Align(plain.frame, marker.X_CM),
                                 b = Align(moved.frame, marker.X_CM);
    ASSERT_TRUE(a.usable && b.usable) << a.reason << b.reason;
    const Eigen::Vector3d rendered = b.X_CM.translation() - a.X_CM.translation();
    const Eigen::Vector3d analytic = AnalyticShift(moved, drift_m);
    std::cout << "seed " << seed << ": drift " << drift_m * 1e3 << " mm, marker moved "
              << rendered.norm() * 1e3 << " mm rendered, " << analytic.norm() * 1e3
              << " mm fast mode, apart " << (rendered - analytic).norm() * 1e3 << " mm\n";
    // The fast mode fits 240 points spread evenly over the region, the pipeline its ~9000 pixels
    // (denser where the board is nearer) by RANSAC and least squares, both from 16UC1 millimetres
    // (see the extrinsic test). Measured at most 5 um apart on seeds 1 to 3, against shifts of
    // 1.4 to 1.6 mm; 30 um allowed (2 % of the shift).
    EXPECT_LT((rendered - analytic).norm(), 30e-6);
  }
}

TEST_F(CameraErrorRenderedTest, FatteningSpreadsNearerDepthHalfAWindowAndMovesNoColour) {
  NoiseConfig noise = NoiseConfig::Zero();
  NoiseConfig with_error = noise;
  with_error.depth_edge_window_px = 10;
  SimulationConfig config = DefaultSimulationConfig();
  auto capture = [&](const NoiseConfig& n) {
    config.noise = n;
    Simulator simulator(config, 1, Context());
    simulator.PlaceRing(1);  // a ring on the board: a 3 mm step round it
    return simulator.camera().capture();
  };
  const rig::RgbdFrame plain = capture(noise), moved = capture(with_error);
  EXPECT_EQ(plain.rgb, moved.rgb);
  const int W = plain.camera.width, H = plain.camera.height;
  int changed = 0;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      const float before = plain.depth_m[i], after = moved.depth_m[i];
      ASSERT_LE(after, before);
      if (after == before) continue;
      ++changed;
      // It took the depth of a pixel within half a window (5 px), nearer by more than the step.
      bool found = false;
      for (int dv = -5; dv <= 5 && !found; ++dv) {
        for (int du = -5; du <= 5 && !found; ++du) {
          const int nu = u + du, nv = v + dv;
          if (nu < 0 || nv < 0 || nu >= W || nv >= H) continue;
          found = plain.depth_m[static_cast<size_t>(nv) * W + nu] == after;
        }
      }
      ASSERT_TRUE(found) << u << ", " << v;
      ASSERT_GT(before - after, kFatteningStep_m * 0.999);
    }
  }
  std::cout << changed << " pixels fattened\n";
  EXPECT_GT(changed, 100);  // round the ring, the marker's print and the arms' silhouettes
}

}  // namespace
}  // namespace rigidcal::sim
