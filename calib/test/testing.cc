#include "calib/test/testing.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "calib/camera_registration.h"
#include "calib/metrics.h"
#include "calib/transform.h"
#include "calib/units.h"

namespace rigidcal::testing {

::testing::AssertionResult CompareMatrices(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                           double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << "sizes differ: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  }
  const double error = (a - b).cwiseAbs().maxCoeff();
  if (error <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max |a - b| = " << error << " > " << tolerance << "\na =\n"
         << a << "\nb =\n"
         << b;
}

::testing::AssertionResult CompareTransforms(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                             double rotation_tolerance_rad,
                                             double translation_tolerance_m) {
  const TransformError error = rigidcal::CompareTransforms(a, b);
  if (error.rotation_rad <= rotation_tolerance_rad &&
      error.translation_m <= translation_tolerance_m) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "rotation error " << error.rotation_rad << " rad (tolerance " << rotation_tolerance_rad
         << "), translation error " << error.translation_m << " m (tolerance "
         << translation_tolerance_m << ")\na =\n"
         << a.matrix() << "\nb =\n"
         << b.matrix();
}

std::filesystem::path TestTempPath(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string unique = "rigidcal_";
  if (info != nullptr)
    unique.append(info->test_suite_name()).append("_").append(info->name()).append("_");
  unique.append(name);
  for (char& c : unique) {
    if (c == '/') c = '_';  // parameterised test names contain '/'
  }
  return std::filesystem::temp_directory_path() / unique;
}

Eigen::Matrix3d RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

Eigen::Matrix3d RandomRotationByAngle(std::mt19937& rng, double angle_rad) {
  std::normal_distribution<double> normal;
  const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
}

Eigen::Isometry3d RandomTransform(std::mt19937& rng, double extent_m) {
  std::uniform_real_distribution<double> uniform(-extent_m, extent_m);
  return MakeTransform(RandomRotation(rng), {uniform(rng), uniform(rng), uniform(rng)});
}

HandEyeMotions MakeHandEyeMotions(std::mt19937& rng, int m, const Eigen::Isometry3d& X_KC,
                                  const Eigen::Isometry3d& X_BkM, double max_angle_rad) {
  std::uniform_real_distribution<double> angle(0.3 * max_angle_rad, max_angle_rad);
  const Eigen::Isometry3d X_BkK0 = MakeTransform(Eigen::Matrix3d::Identity(), {0, 0, -0.1});
  HandEyeMotions motions;
  for (int j = 0; j < m; ++j) {
    // Rotations about the base origin (the ECM's RCM): the tip swings as an ECM's does.
    const Eigen::Isometry3d turn =
        j == 0 ? Eigen::Isometry3d::Identity()
               : MakeTransform(RandomRotationByAngle(rng, angle(rng)), Eigen::Vector3d::Zero());
    const Eigen::Isometry3d X_BkK = turn * X_BkK0;
    motions.X_BkK.push_back(X_BkK);
    // X_BkM = X_BkK X_KC X_CM.
    motions.X_CM.push_back((X_BkK * X_KC).inverse() * X_BkM);
  }
  return motions;
}

RectifiedStereo XiScope() {
  RectifiedStereo stereo;
  stereo.left.width = 1280;
  stereo.left.height = 1024;
  stereo.left.fx = stereo.left.fy = 1035;
  stereo.left.cx = 639.5;
  stereo.left.cy = 511.5;
  stereo.right_cx_px = 641.25;
  stereo.baseline_m = 0.0043;
  return stereo;
}

Board EndoscopeBoard() {
  Board board;
  board.marker_size_m = 0.015;
  board.dot_radius_m = 0.035;
  board.above_height_m = 0.02;
  return board;
}

Eigen::Isometry3d EndoscopeMarkerAt120mm() {
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  X_CM.linear() = (Eigen::AngleAxisd(0.26, Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()) *
                   Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitZ()))
                      .toRotationMatrix();
  X_CM.translation() = Eigen::Vector3d(0.004, -0.003, 0.12);
  return X_CM;
}

namespace {

Eigen::Matrix3Xd GeneratedPoints(const Eigen::Isometry3d& X_CM, const Board& board) {
  const BoardPoints points = BoardPointsInCamera(X_CM, board);
  Eigen::Matrix3Xd p_C(3, board.dot_count() + 1);
  p_C << points.p_FD, points.p_FAbove;
  return p_C;
}

}  // namespace

MarkerPoseErrors::MarkerPoseErrors(const Eigen::Isometry3d& X_CM_true, const Board& board)
    : X_CM_true_(X_CM_true), board_(board), p_C_true_(GeneratedPoints(X_CM_true, board)) {}

void MarkerPoseErrors::Add(const Eigen::Isometry3d& X_CM) {
  centre_ += (X_CM.translation() - X_CM_true_.translation()).squaredNorm();
  rotation_ +=
      std::pow(Eigen::AngleAxisd(X_CM.linear() * X_CM_true_.linear().transpose()).angle(), 2);
  points_ += (GeneratedPoints(X_CM, board_) - p_C_true_).squaredNorm();
  ++trials_;
}

MarkerPosePrediction MarkerPoseErrors::Rms() const {
  MarkerPosePrediction rms;
  if (trials_ == 0) return rms;
  rms.centre_m = std::sqrt(centre_ / trials_);
  rms.rotation_rad = std::sqrt(rotation_ / trials_);
  rms.dots_m = std::sqrt(points_ / (trials_ * static_cast<double>(p_C_true_.cols())));
  return rms;
}

::testing::AssertionResult MarkerPoseErrors::Match(const MarkerPosePrediction& predicted,
                                                   double relative_tolerance,
                                                   const std::string& label) const {
  const MarkerPosePrediction measured = Rms();
  char text[256];
  std::snprintf(text, sizeof text,
                "%s over %d trials: centre %.4f mm (predicted %.4f), rotation %.4f deg (%.4f), "
                "dots %.4f mm (%.4f)",
                label.c_str(), trials_, measured.centre_m * kMmPerM, predicted.centre_m * kMmPerM,
                measured.rotation_rad * kDegPerRad, predicted.rotation_rad * kDegPerRad,
                measured.dots_m * kMmPerM, predicted.dots_m * kMmPerM);
  auto within = [&](double a, double b) { return std::abs(a / b - 1) <= relative_tolerance; };
  if (within(measured.centre_m, predicted.centre_m) &&
      within(measured.rotation_rad, predicted.rotation_rad) &&
      within(measured.dots_m, predicted.dots_m)) {
    return ::testing::AssertionSuccess() << text;
  }
  return ::testing::AssertionFailure()
         << text << ": not within " << relative_tolerance * 100 << " % of each";
}

}  // namespace rigidcal::testing
