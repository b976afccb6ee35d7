#include "vision/camera_pipeline.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "calib/test/testing.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The points whose mapping the benchmarks depend on: the dots and the 9 ring locations (a 3 x 3
// grid 40 mm apart on the board), in W.
Eigen::Matrix3Xd CheckPoints(const Board& board) {
  const Eigen::Matrix3Xd dots = board.DotsInBoard();
  Eigen::Matrix3Xd points(3, dots.cols() + 9);
  points.leftCols(dots.cols()) = dots;
  int column = static_cast<int>(dots.cols());
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) points.col(column++) = Eigen::Vector3d(0.04 * i, 0.04 * j, 0);
  }
  return points;
}

double MaxPointError(const Eigen::Isometry3d& X_CW_estimate, const Eigen::Isometry3d& X_CW_true,
                     const Eigen::Matrix3Xd& p_WQ) {
  return ((X_CW_estimate * p_WQ) - (X_CW_true * p_WQ)).colwise().norm().maxCoeff();
}

struct PoseErrors {
  double max_point_m, tilt_rad, range_m, in_plane_rad;
};

PoseErrors Errors(const Eigen::Isometry3d& X_CM, const Eigen::Isometry3d& X_CW_true,
                  const Board& board) {
  PoseErrors errors;
  errors.max_point_m = MaxPointError(X_CM, X_CW_true, CheckPoints(board));
  errors.tilt_rad = std::acos(std::clamp(
      X_CM.linear().col(2).dot(X_CW_true.linear().col(2)), -1.0, 1.0));
  const Eigen::Vector3d ray = X_CW_true.translation().normalized();
  errors.range_m = (X_CM.translation() - X_CW_true.translation()).dot(ray);
  const Eigen::Matrix3d R_error = X_CW_true.linear().transpose() * X_CM.linear();
  errors.in_plane_rad = std::atan2(R_error(1, 0), R_error(0, 0));
  return errors;
}

TEST(CameraPipelineTest, MeasureColourVersusDepth) {
  const Board board;
  const CameraIntrinsics camera = testing::D435ColourCamera();
  std::printf("%6s %6s %6s | %9s %9s %9s %9s | %9s %9s %9s %9s\n", "dist", "tilt", "az",
              "col max", "col tilt", "col rng", "col inpl", "dep max", "dep tilt", "dep rng",
              "dep inpl");
  for (double distance : {0.30, 0.35, 0.45}) {
    for (double tilt_deg : {0.0, 15.0, 30.0, 45.0}) {
      for (double az_deg : {0.0, 70.0}) {
        const Eigen::Isometry3d X_CW =
            testing::CameraLookingAtBoard(distance, tilt_deg * kDeg, az_deg * kDeg, 5 * kDeg);
        const RgbdFrame frame = testing::RenderBoard(board, camera, X_CW);
        const CameraEstimate estimate = EstimateCameraFromRgbd(frame, camera, board);
        ASSERT_TRUE(estimate.usable) << estimate.reason;
        const PoseErrors colour = Errors(estimate.marker.detection.X_CM, X_CW, board);
        const PoseErrors depth = Errors(estimate.X_CW, X_CW, board);
        std::printf("%6.2f %6.1f %6.1f | %9.3f %9.3f %9.3f %9.3f | %9.3f %9.3f %9.3f %9.3f\n",
                    distance, tilt_deg, az_deg, colour.max_point_m * 1e3, colour.tilt_rad / kDeg,
                    colour.range_m * 1e3, colour.in_plane_rad / kDeg, depth.max_point_m * 1e3,
                    depth.tilt_rad / kDeg, depth.range_m * 1e3, depth.in_plane_rad / kDeg);
      }
    }
  }
}

}  // namespace
}  // namespace rigidcal::vision
