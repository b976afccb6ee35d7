#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "calib/test/testing.h"
#include "kinematics/inverse_kinematics.h"
#include "rig/touching.h"
#include "sim/mjcf.h"
#include "sim/test/mujoco_fixture.h"

namespace rigidcal::sim {
namespace {

using rigidcal::testing::CompareTransforms;

SimulationConfig ExactConfig() {
  SimulationConfig config = DefaultSimulationConfig();
  config.noise = NoiseConfig::Zero();
  return config;
}

// One exact rendering of the calibration pose, shared by the image tests (rendering is the slow
// part).
class CalibrationView : public testing::MujocoTest {
 protected:
  static void SetUpTestSuite() {
    simulator_ = std::make_unique<Simulator>(ExactConfig(), 7, Context());
    frame_ = std::make_unique<RenderedFrame>(simulator_->RenderExact());
  }
  static void TearDownTestSuite() {
    frame_.reset();
    simulator_.reset();
  }
  static std::unique_ptr<Simulator> simulator_;
  static std::unique_ptr<RenderedFrame> frame_;
};
std::unique_ptr<Simulator> CalibrationView::simulator_;
std::unique_ptr<RenderedFrame> CalibrationView::frame_;

TEST_F(CalibrationView, BoardDepthMatchesTheAnalyticDepthFromTheTrueCameraPose) {
  const CameraIntrinsics camera = simulator_->intrinsics();
  const Eigen::Isometry3d X_WC = simulator_->true_X_WC();
  const CellConfig& cell = simulator_->config().cell;
  const Eigen::Matrix3Xd p_WD = cell.board.DotsInBoard();
  double worst_m = 0;
  int board_pixels = 0, marker_pixels = 0;
  for (int v = 0; v < camera.height; v += 2) {
    for (int u = 0; u < camera.width; u += 2) {
      const Eigen::Vector3d ray_W =
          X_WC.linear() * BackProjectPixel(camera, Eigen::Vector2d(u, v), 1.0);
      // Where the ray meets W's plane z = 0: the board's top and the marker's, flush (sim/mjcf.h).
      const double t0 = -X_WC.translation().z() / ray_W.z();
      const Eigen::Vector3d p_W = X_WC.translation() + t0 * ray_W;
      const double half = cell.board_size_m / 2 - 0.002;  // 2 mm in from the edges
      if (std::abs(p_W.x()) > half || std::abs(p_W.y()) > half) continue;
      const double marker_half = cell.board.marker_size_m / 2;
      const bool on_marker = std::abs(p_W.x()) < marker_half && std::abs(p_W.y()) < marker_half;
      bool near_dot = false;  // the dots are printed on top, kPrintThickness_m above
      for (int i = 0; i < p_WD.cols(); ++i) {
        const double r = (p_W.head<2>() - p_WD.col(i).head<2>()).norm();
        near_dot = near_dot || r < cell.dot_diameter_m / 2 + 5e-4;
      }
      if (near_dot) continue;
      // BackProjectPixel at depth 1 gives a ray with C-z = 1, so t0 is the depth along C's z.
      const double rendered = frame_->depth_m[static_cast<size_t>(v) * camera.width + u];
      ASSERT_GT(rendered, 0) << "board pixel (" << u << ", " << v << ") has no depth: occluded?";
      worst_m = std::max(worst_m, std::abs(rendered - t0));
      ++(on_marker ? marker_pixels : board_pixels);
    }
  }
  EXPECT_GT(board_pixels, 20000) << "the whole board is in view";
  EXPECT_GT(marker_pixels, 500);
  // The depth pass is single-sampled (sim/renderer.h), so every pixel's depth is the plane's at
  // the pixel centre's ray, to the 24-bit depth buffer's step, z^2 / near * 2^-24 = 1 um at 0.4 m:
  // 1.2 um measured, bound 5 um (4 steps). The multisampled depth read before was one sample's,
  // (-1/8, -3/8) px off the centre: 12 um worst then.
  EXPECT_LT(worst_m, 5e-6);
  RecordProperty("worst_depth_error_um", std::to_string(worst_m * 1e6));
}

TEST_F(CalibrationView, MarkerCornersAndDotsProjectWhereOpenCvDetectsThem) {
  const CameraIntrinsics camera = simulator_->intrinsics();
  const Eigen::Isometry3d X_CW = simulator_->true_X_WC().inverse();
  cv::Mat rgb(camera.height, camera.width, CV_8UC3, frame_->rgb.data());
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::aruco::detectMarkers(gray, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50),
                           corners, ids, parameters);
  ASSERT_EQ(ids.size(), 1u)
      << "the marker is seen, once, and decodes (so the texture is not mirrored)";
  EXPECT_EQ(ids[0], 0);
  // OpenCV's corner order: top-left, top-right, bottom-right, bottom-left of the marker image, i.e.
  // (-s/2, s/2), (s/2, s/2), (s/2, -s/2), (-s/2, -s/2) in M, whose axes are W's.
  const double s = simulator_->config().cell.board.marker_size_m / 2;
  const Eigen::Vector3d p_WCorner[4] = {{-s, s, 0}, {s, s, 0}, {s, -s, 0}, {-s, -s, 0}};
  double worst_px = 0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d projected = ProjectToPixel(camera, X_CW * p_WCorner[k]);
    const Eigen::Vector2d detected(corners[0][static_cast<size_t>(k)].x,
                                   corners[0][static_cast<size_t>(k)].y);
    worst_px = std::max(worst_px, (projected - detected).norm());
    EXPECT_LT((projected - detected).norm(), 0.5)
        << "corner " << k << ": projected " << projected.transpose() << ", detected "
        << detected.transpose();
  }
  RecordProperty("worst_corner_error_px", std::to_string(worst_px));
  // The dots: dark blobs' centroids. A 5 mm disc seen at 0.37 m under a few degrees of tilt
  // projects to an ellipse whose centroid is within 0.01 px of the projected centre.
  cv::Mat dark = gray < 100;
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(dark, labels, stats, centroids);
  const Eigen::Matrix3Xd p_WD = simulator_->config().cell.board.DotsInBoard();
  double worst_dot_px = 0;
  for (int i = 0; i < p_WD.cols(); ++i) {
    const Eigen::Vector2d projected = ProjectToPixel(camera, X_CW * Eigen::Vector3d(p_WD.col(i)));
    double nearest = 1e9;
    for (int c = 1; c < count; ++c) {
      if (stats.at<int>(c, cv::CC_STAT_AREA) > 400) continue;  // the marker, the arms
      nearest = std::min(
          nearest,
          (Eigen::Vector2d(centroids.at<double>(c, 0), centroids.at<double>(c, 1)) - projected)
              .norm());
    }
    EXPECT_LT(nearest, 0.5) << "dot " << i + 1;
    worst_dot_px = std::max(worst_dot_px, nearest);
  }
  RecordProperty("worst_dot_error_px", std::to_string(worst_dot_px));
}

class SimulatorTest : public testing::MujocoTest {};

TEST_F(SimulatorTest, MujocoAndNominalKinematicsAgreeWithoutPerturbation) {
  Simulator simulator(ExactConfig(), 3);
  std::mt19937 rng(9);
  for (const std::string arm : {"PSM1", "PSM2", "ECM"}) {
    const kinematics::ArmModel& nominal = simulator.nominal_arm(arm);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q(nominal.dof());
      for (int i = 0; i < nominal.dof(); ++i) {
        const auto& joint = nominal.joints[static_cast<size_t>(i)];
        q[i] = std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng);
      }
      simulator.SetTrueJoints(arm, q);
      // 17-digit MJCF and MuJoCo's double arithmetic: round-off, far below the 1e-9.
      EXPECT_TRUE(CompareTransforms(simulator.true_X_WB(arm).inverse() * simulator.true_X_WTip(arm),
                                    kinematics::ForwardKinematics(nominal, q), 1e-9, 1e-9))
          << arm;
      EXPECT_TRUE(CompareTransforms(simulator.arm(arm).measured_cp().X_BTip,
                                    kinematics::ForwardKinematics(nominal, q), 1e-12, 1e-12))
          << "exact readings report the nominal kinematics";
      if (arm == "ECM") {
        EXPECT_TRUE(
            CompareTransforms(simulator.true_X_WC(), simulator.TrueCameraPoseAt(q), 1e-9, 1e-9));
      }
    }
  }
}

TEST_F(SimulatorTest, ThePerturbedArmReportsNominalKinematicsWhileMujocoFollowsTheTruth) {
  Simulator simulator(DefaultSimulationConfig(), 3);
  Eigen::VectorXd q(6);
  q << 0.1, 0.2, 0.15, 0.3, -0.2, 0.1;
  simulator.SetTrueJoints("PSM1", q);
  const TrueArm& truth = simulator.true_arm("PSM1");
  EXPECT_TRUE(
      CompareTransforms(simulator.true_X_WB("PSM1").inverse() * simulator.true_X_WTip("PSM1"),
                        kinematics::ForwardKinematics(truth.model, q), 1e-9, 1e-9));
  const double error_m = (kinematics::ForwardKinematics(truth.model, q).translation() -
                          simulator.arm("PSM1").measured_cp().X_BTip.translation())
                             .norm();
  EXPECT_GT(error_m, 1e-5) << "the true arm differs from the nominal";
  EXPECT_LT(error_m, 1e-2);
}

TEST_F(SimulatorTest, UnreachableTargetsAreRefusedWithArmTargetAndResidual) {
  Simulator simulator(ExactConfig(), 3);
  rig::CartesianGoal goal;
  goal.X_BTip.translation() = Eigen::Vector3d(0, 0, -0.6);  // beyond the 0.2335 m insertion
  goal.constraint = rig::GoalConstraint::kPosition;
  try {
    simulator.arm("PSM2").move_cp(goal);
    FAIL() << "an unreachable goal was accepted";
  } catch (const rig::UnreachableError& e) {
    EXPECT_EQ(e.arm(), "PSM2");
    EXPECT_GT(e.position_residual_m(), 0.3);
    EXPECT_NE(std::string(e.what()).find("-600"), std::string::npos) << e.what();
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  q[1] = 2.0;  // pitch limit 1.134
  EXPECT_THROW(simulator.arm("ECM").move_jp(q), rig::UnreachableError);
  EXPECT_THROW(simulator.arm("PSM3"), std::invalid_argument);
  // A cell whose PSM1 stands 1 m away cannot touch: the operator says which arm and which dot.
  SimulationConfig far = ExactConfig();
  far.cell.arms["PSM1"].p_WB = Eigen::Vector3d(0, -1.0, 0.1);
  Simulator far_simulator(far, 3);
  SimulatedOperator touch_operator(far_simulator);
  try {
    touch_operator.PlaceTip(far_simulator.arm("PSM1"), rig::TouchTarget{1});
    FAIL();
  } catch (const rig::UnreachableError& e) {
    EXPECT_NE(std::string(e.what()).find("PSM1 cannot reach dot 1"), std::string::npos) << e.what();
  }
}

TEST_F(SimulatorTest, TheOperatorPutsTheTrueTipOnTheTrueDot) {
  Simulator simulator(DefaultSimulationConfig(), 5);
  SimulatedOperator touch_operator(simulator);
  const Board& board = simulator.config().cell.board;
  for (const std::string arm : {"PSM1", "PSM2", "ECM"}) {
    for (int dot = 1; dot <= board.dot_count(); ++dot) {
      touch_operator.PlaceTip(simulator.arm(arm), rig::TouchTarget{dot});
      Eigen::Vector3d p_WTip = simulator.true_X_WTip(arm).translation();
      if (arm == "ECM") p_WTip = simulator.true_X_WTip(arm) * simulator.true_X_KA().translation();
      // Off by the placement error only: 0.25 mm per in-plane axis, so 2 mm is 5.6 sigma (radial).
      EXPECT_LT((p_WTip - Eigen::Vector3d(board.DotsInBoard().col(dot - 1))).norm(), 2e-3)
          << arm << " dot " << dot;
      EXPECT_NEAR(p_WTip.z(), 0.0, 1e-9) << "on the board";
    }
  }
}

// The sweeps run trials in several threads at once, each with its own simulator: model loading is
// serialised (mujoco_support.cc), and each simulator creates its own OpenGL context in its own
// thread at its first capture (Mesa's llvmpipe through EGL here). Two simulators capturing in two
// threads must give the frames that each gives alone.
TEST(SimulatorThreadsTest, TwoSimulatorsCaptureInTwoThreadsAsEachDoesAlone) {
  InstallMujocoHandlers();
  SimulationConfig config = DefaultSimulationConfig();
  config.camera.width = 320;  // small frames: the threads are what is tested
  config.camera.height = 180;
  auto capture_two = [&](std::uint64_t seed) {
    Simulator simulator(config, seed);
    std::vector<rig::RgbdFrame> frames;
    frames.push_back(simulator.camera().capture());
    simulator.arm("ECM").move_jp(config.procedure.ecm_further_jp.at(0));
    frames.push_back(simulator.camera().capture());
    return frames;
  };
  std::vector<rig::RgbdFrame> alone[2], threaded[2];
  std::string errors[2];
  {
    std::vector<std::thread> threads;
    for (int k = 0; k < 2; ++k) {
      threads.emplace_back([&, k] {
        try {
          threaded[k] = capture_two(21 + static_cast<std::uint64_t>(k));
        } catch (const std::exception& e) {
          errors[k] = e.what();
        }
      });
    }
    for (std::thread& thread : threads) thread.join();
  }
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(errors[k].empty()) << "thread " << k << ": " << errors[k];
    alone[k] = capture_two(21 + static_cast<std::uint64_t>(k));
    ASSERT_EQ(threaded[k].size(), 2u);
    for (size_t j = 0; j < 2; ++j) {
      EXPECT_EQ(threaded[k][j].rgb, alone[k][j].rgb) << "seed " << 21 + k << " capture " << j;
      EXPECT_EQ(threaded[k][j].depth_mm, alone[k][j].depth_mm)
          << "seed " << 21 + k << " capture " << j;
    }
  }
  // And the two seeds' cells differ (the test would pass trivially on blank frames otherwise).
  EXPECT_NE(alone[0][0].depth_mm, alone[1][0].depth_mm);
}

}  // namespace
}  // namespace rigidcal::sim
