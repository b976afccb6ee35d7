#include "calib/hand_eye_refinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calib/charuco_target.h"
#include "calib/metrics.h"
#include "calib/test/testing.h"
#include "calib/transform.h"
#include "calib/units.h"

namespace rigidcal {
namespace {

CameraIntrinsics D435Colour() {
  CameraIntrinsics camera;
  camera.width = 1280;
  camera.height = 720;
  camera.fx = camera.fy = 920;
  camera.cx = 639.5;
  camera.cy = 359.5;
  return camera;
}

// A camera pose looking at p_target from `distance_m` along the unit `from` direction, turned by
// `roll_rad` about its optical axis.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& p_target, const Eigen::Vector3d& from,
                         double distance_m, double roll_rad) {
  const Eigen::Vector3d z = -from.normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitY());
  if (x.norm() < 1e-6) x = z.cross(Eigen::Vector3d::UnitX());
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  R = R * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return MakeTransform(R, p_target + distance_m * from.normalized());
}

struct Session {
  Eigen::Isometry3d X_KC, X_BkT;
  std::vector<CornerCapture> captures;
  HandEyeMotions motions;  // with exact X_CT
};

// m captures of the ChArUco target (8 x 6 squares of 25 mm) from 0.3 to 0.4 m, the view direction
// within 25 degrees of the target's normal and the camera rolled by up to 60 degrees; corners
// with Gaussian noise of sigma_px per coordinate.
Session MakeSession(std::mt19937& rng, int m, double sigma_px) {
  const CharucoTarget target;
  const CameraIntrinsics camera = D435Colour();
  Session s;
  s.X_KC = MakeTransform(
      Eigen::AngleAxisd(-10 * kRadPerDeg, Eigen::Vector3d::UnitY()).toRotationMatrix(),
      {0.1, 0.0, -0.12});
  s.X_BkT = MakeTransform(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                          {-0.1, -0.07, -0.25});
  const Eigen::Vector3d p_BkCentre =
      s.X_BkT * Eigen::Vector3d(target.size_m().x() / 2, target.size_m().y() / 2, 0);
  const Eigen::Vector3d normal = s.X_BkT.linear().col(2);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::normal_distribution<double> noise(0, 1);
  const Eigen::Matrix3Xd p_TQ = target.CornersInTarget();
  while (static_cast<int>(s.captures.size()) < m) {
    const Eigen::Vector3d tilt_axis = Eigen::Vector3d(unit(rng), unit(rng), 0).normalized();
    const Eigen::Vector3d from =
        Eigen::AngleAxisd(25 * kRadPerDeg * std::abs(unit(rng)), tilt_axis) * normal;
    const Eigen::Isometry3d X_BkC =
        LookAt(p_BkCentre, from, 0.35 + 0.05 * unit(rng), 60 * kRadPerDeg * unit(rng));
    const Eigen::Isometry3d X_CT = X_BkC.inverse() * s.X_BkT;
    CornerCapture capture;
    capture.X_BkK = X_BkC * s.X_KC.inverse();
    capture.p_TQ = p_TQ;
    capture.uv.resize(2, p_TQ.cols());
    bool inside = true;
    for (Eigen::Index q = 0; q < p_TQ.cols(); ++q) {
      const Eigen::Vector2d uv = ProjectToPixel(camera, X_CT * Eigen::Vector3d(p_TQ.col(q)));
      inside =
          inside && uv.x() > 0 && uv.y() > 0 && uv.x() < camera.width && uv.y() < camera.height;
      capture.uv.col(q) = uv + sigma_px * Eigen::Vector2d(noise(rng), noise(rng));
    }
    if (!inside) continue;
    s.captures.push_back(capture);
    s.motions.X_BkK.push_back(capture.X_BkK);
    s.motions.X_CM.push_back(X_CT);
  }
  return s;
}

TEST(HandEyeRefinementTest, ExactCornersRecoverTheTruthFromTsaiLenz) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Session s = MakeSession(rng, 15, 0.0);
    // A start off the truth as a noisy Tsai-Lenz would be: 5 mm and 1 degree.
    Eigen::Isometry3d X_KC0 = s.X_KC;
    X_KC0.translation() += Eigen::Vector3d(0.003, -0.004, 0.0);
    X_KC0.linear() =
        X_KC0.linear() * Eigen::AngleAxisd(kRadPerDeg, Eigen::Vector3d(1, 1, 0).normalized());
    const Eigen::Isometry3d X_BkT0 = MeanTargetInBase(s.motions.X_BkK, s.motions.X_CM, X_KC0);
    const RefinedHandEye refined = RefineHandEyeOnCorners(D435Colour(), s.captures, X_KC0, X_BkT0);
    ASSERT_TRUE(refined.summary.usable) << refined.summary.reason;
    // Round-off of double precision over 15 x 35 corners: far below 1e-9.
    EXPECT_TRUE(testing::CompareTransforms(refined.X_KC, s.X_KC, 1e-9, 1e-9));
    EXPECT_TRUE(testing::CompareTransforms(refined.X_BkT, s.X_BkT, 1e-9, 1e-9));
    EXPECT_LT(refined.summary.final_rms_px, 1e-6);
    EXPECT_EQ(refined.summary.captures_used, 15);
    EXPECT_EQ(refined.summary.corners_used, 15 * 35);
  }
}

TEST(HandEyeRefinementTest, NoisyCornersErrIsWhatTheCramerRaoBoundPredicts) {
  // Gaussian corner noise of 0.2 px: over 100 seeded sessions the RMS of X_KC's error must match
  // the refinement's own first-order prediction sigma^2 (J^T J)^-1 (the Cramer-Rao bound of this
  // least-squares problem). With 100 trials of a 3-D error the RMS is known to about 4 % (1 sigma;
  // 1 / sqrt(2 * 300)), so 0.8 .. 1.2 is a 5-sigma band.
  std::mt19937 rng(11);
  constexpr int kTrials = 100;
  double sum_t2 = 0, sum_r2 = 0, sum_pred_t2 = 0, sum_pred_r2 = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Session s = MakeSession(rng, 15, 0.2);
    const HandEyeEstimate tsai = SolveHandEyeTsaiLenz(s.motions);
    ASSERT_TRUE(tsai.summary.usable) << tsai.summary.reason;
    const RefinedHandEye refined =
        RefineHandEyeOnCorners(D435Colour(), s.captures, tsai.X_KC,
                               MeanTargetInBase(s.motions.X_BkK, s.motions.X_CM, tsai.X_KC));
    ASSERT_TRUE(refined.summary.usable) << refined.summary.reason;
    sum_t2 += (refined.X_KC.translation() - s.X_KC.translation()).squaredNorm();
    const double angle = RotationAngleBetween(refined.X_KC.linear(), s.X_KC.linear());
    sum_r2 += angle * angle;
    sum_pred_t2 += std::pow(refined.summary.predicted_translation_sd_m, 2);
    sum_pred_r2 += std::pow(refined.summary.predicted_rotation_sd_rad, 2);
    // The corners' residual RMS estimates the noise: sqrt((n - 12) / n) * 0.2 px.
    EXPECT_NEAR(refined.summary.final_rms_px, 0.2, 0.03);
  }
  const double t_ratio = std::sqrt(sum_t2 / sum_pred_t2), r_ratio = std::sqrt(sum_r2 / sum_pred_r2);
  EXPECT_GT(t_ratio, 0.8);
  EXPECT_LT(t_ratio, 1.2);
  EXPECT_GT(r_ratio, 0.8);
  EXPECT_LT(r_ratio, 1.2);
}

TEST(HandEyeRefinementTest, TooFewCapturesIsUnusable) {
  std::mt19937 rng(12);
  const Session s = MakeSession(rng, 2, 0.0);
  const RefinedHandEye refined = RefineHandEyeOnCorners(D435Colour(), s.captures, s.X_KC, s.X_BkT);
  EXPECT_FALSE(refined.summary.usable);
  EXPECT_NE(refined.summary.reason.find("at least 3 captures"), std::string::npos);
}

TEST(HandEyeOutlierRejectionTest, ExactDataRejectsNothingAndABadCaptureIsRejected) {
  std::mt19937 rng(13);
  Session s = MakeSession(rng, 15, 0.0);
  const OutlierRejection clean = RejectHandEyeOutliers(s.motions, s.X_KC);
  EXPECT_TRUE(clean.rejected.empty());
  EXPECT_EQ(clean.inliers.size(), 15u);
  // Capture 6's target pose off by 5 mm (a mis-detected corner pulling the pose): only it goes.
  s.motions.X_CM[6].translation() += Eigen::Vector3d(0.004, 0.003, 0.0);
  const OutlierRejection dirty = RejectHandEyeOutliers(s.motions, s.X_KC);
  ASSERT_EQ(dirty.rejected.size(), 1u);
  EXPECT_EQ(dirty.rejected[0], 6);
  EXPECT_EQ(dirty.inliers.size(), 14u);
}

TEST(CharucoTargetTest, CornersFollowOpenCvsOrder) {
  const CharucoTarget target;
  ASSERT_EQ(target.WhyInvalid(), "");
  const Eigen::Matrix3Xd p = target.CornersInTarget();
  ASSERT_EQ(p.cols(), 35);
  EXPECT_TRUE(testing::CompareMatrices(p.col(0), Eigen::Vector3d(0.025, 0.025, 0), 1e-15));
  EXPECT_TRUE(testing::CompareMatrices(p.col(6), Eigen::Vector3d(0.175, 0.025, 0), 1e-15));
  EXPECT_TRUE(testing::CompareMatrices(p.col(7), Eigen::Vector3d(0.025, 0.05, 0), 1e-15));
  CharucoTarget bad = target;
  bad.marker_length_m = 0.03;
  EXPECT_NE(bad.WhyInvalid(), "");
}

}  // namespace
}  // namespace rigidcal
