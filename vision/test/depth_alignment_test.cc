#include "vision/depth_alignment.h"

#include <gtest/gtest.h>

#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calib/test/testing.h"
#include "calib/units.h"
#include "vision/test/synthetic_rgbd.h"

namespace rigidcal::vision {
namespace {

bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

Eigen::Isometry3d Perturbed(const Eigen::Isometry3d& X_CM, double tilt_rad, double range_m,
                            double in_plane_rad) {
  Eigen::Isometry3d X = X_CM;
  X.linear() = X_CM.linear() * Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()) *
               Eigen::AngleAxisd(in_plane_rad, Eigen::Vector3d::UnitZ());
  X.translation() += range_m * X_CM.translation().normalized();
  return X;
}

TEST(AlignPoseOnPlaneTest, CentreOnRayAndPlaneNormalAsZAndXProjected) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
    X_CM.linear() =
        rigidcal::testing::RandomRotationByAngle(rng, 0.5) *
        Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    X_CM.translation() = Eigen::Vector3d(0.03, -0.02, 0.4);
    const Eigen::Vector3d p_CP(0.01, 0.0, 0.41);
    Eigen::Vector3d n_C = Eigen::Vector3d(0.1, -0.2, 1.0).normalized();
    if (trial % 2) n_C = -n_C;  // either sign: the result faces the camera
    const Eigen::Isometry3d X_CM_aligned = AlignPoseOnPlane(X_CM, p_CP, n_C);
    const Eigen::Vector3d p = X_CM_aligned.translation();
    const Eigen::Vector3d z = X_CM_aligned.linear().col(2);
    EXPECT_NEAR((p - p_CP).dot(n_C), 0, 1e-15);                                  // on the plane
    EXPECT_NEAR(p.normalized().dot(X_CM.translation().normalized()), 1, 1e-15);  // on the ray
    EXPECT_NEAR(std::abs(z.dot(n_C)), 1, 1e-15);
    EXPECT_LT(z.dot(p), 0);  // faces the camera
    const Eigen::Vector3d x_old = X_CM.linear().col(0);
    EXPECT_TRUE(rigidcal::testing::CompareMatrices(X_CM_aligned.linear().col(0),
                                                   (x_old - x_old.dot(z) * z).normalized(), 1e-15));
    EXPECT_NEAR(X_CM_aligned.linear().determinant(), 1, 1e-12);
  }
}

class DepthAlignmentTest : public ::testing::Test {
 protected:
  // A frontal board at exactly 350 mm: no quantisation error, the plane is z = 0.35 exactly.
  void SetUp() override { X_CW_ = testing::CameraLookingAtBoard(0.35, 0, 0, 10 * kRadPerDeg); }
  RgbdImages Render(const testing::SyntheticBoardOptions& options = {}) const {
    testing::SyntheticBoardOptions fast = options;
    fast.supersampling = 1;  // the colour image is not used here
    return testing::RenderBoard(board_, camera_, X_CW_, fast);
  }
  Board board_;
  CameraIntrinsics camera_ = testing::D435ColourCamera();
  Eigen::Isometry3d X_CW_;
};

// Exact depth of an exact plane: the aligned pose undoes a tilt of 3 degrees and a range error of
// 4 mm of the colour pose to round-off (the plane is fitted to 80000 exact points; 1e-9).
TEST_F(DepthAlignmentTest, ExactPlaneRemovesTiltAndRangeErrors) {
  const Eigen::Isometry3d X_CM_colour = Perturbed(X_CW_, 3 * kRadPerDeg, 4e-3, 0);
  const DepthAlignment alignment =
      AlignMarkerOnDepth(Render().depth_mm, camera_, board_, X_CM_colour);
  ASSERT_TRUE(alignment.usable) << alignment.reason;
  // The centre moves along the colour ray, which misses the true centre by 4 mm x tan(0) = 0 here
  // (the range error is along the true ray); the tilt is removed about the marker's x axis, so x
  // projected onto the plane is the true x.
  EXPECT_TRUE(rigidcal::testing::CompareTransforms(alignment.X_CM, X_CW_, 1e-9, 1e-9));
  EXPECT_NEAR(alignment.correction_rotation_rad, 3 * kRadPerDeg, 1e-9);
  EXPECT_NEAR(alignment.correction_translation_m, 4e-3, 1e-9);
  EXPECT_NEAR(alignment.valid_fraction, 1.0, 1e-12);
  EXPECT_EQ(alignment.plane_inliers, alignment.valid_points);
  EXPECT_LT(alignment.plane_rms_m, 1e-12);
  EXPECT_NEAR(alignment.median_depth_m, 0.35, 1e-12);
  // The region: a circle of 55 mm radius on the colour pose's plane, 354 mm away, fx 920:
  // pi (920 x 55 / 354)^2 = 64190 px (the 3 degree tilt changes it by 1 - cos(3 deg), 0.1 %),
  // plus the boundary pixels fillPoly includes, about half the 900 px perimeter: 1 %.
  EXPECT_NEAR(alignment.region_pixels, std::numbers::pi * std::pow(920 * 0.055 / 0.354, 2), 640);
}

TEST_F(DepthAlignmentTest, ColourRangeOptionKeepsTheColourCentre) {
  const Eigen::Isometry3d X_CM_colour = Perturbed(X_CW_, 3 * kRadPerDeg, 4e-3, 0);
  AlignmentOptions options;
  options.centre = MarkerCentre::kColourRange;
  const DepthAlignment alignment =
      AlignMarkerOnDepth(Render().depth_mm, camera_, board_, X_CM_colour, options);
  ASSERT_TRUE(alignment.usable) << alignment.reason;
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(alignment.X_CM.translation(),
                                                 X_CM_colour.translation(), 1e-12));
  EXPECT_TRUE(rigidcal::testing::CompareMatrices(alignment.X_CM.linear(), X_CW_.linear(), 1e-9));
}

TEST_F(DepthAlignmentTest, NoDepthIsTooLittleValidDepth) {
  const cv::Mat zero = cv::Mat::zeros(camera_.height, camera_.width, CV_16UC1);
  const DepthAlignment alignment = AlignMarkerOnDepth(zero, camera_, board_, X_CW_);
  EXPECT_FALSE(alignment.usable);
  EXPECT_EQ(alignment.valid_points, 0);
  EXPECT_TRUE(Contains(alignment.reason, "too little valid depth")) << alignment.reason;
  // Depth for 40 % of the region only (every pixel row with v % 5 < 2): still too little.
  cv::Mat sparse = Render().depth_mm.clone();
  for (int v = 0; v < sparse.rows; ++v) {
    if (v % 5 >= 2) sparse.row(v).setTo(0);
  }
  const DepthAlignment partial = AlignMarkerOnDepth(sparse, camera_, board_, X_CW_);
  EXPECT_FALSE(partial.usable);
  EXPECT_NEAR(partial.valid_fraction, 0.4, 0.01);
  EXPECT_TRUE(Contains(partial.reason, "too little valid depth")) << partial.reason;
}

// Depth readings with 5 mm RMS noise: 17 times the 0.29 mm a D435 gives at 0.35 m (quantisation
// included), far over the 3x limit.
TEST_F(DepthAlignmentTest, HeavyNoiseIsImplausibleForTheSensor) {
  cv::Mat noisy = Render().depth_mm.clone();
  std::mt19937 rng(11);
  std::normal_distribution<double> noise_mm(0, 5);
  for (auto it = noisy.begin<uint16_t>(); it != noisy.end<uint16_t>(); ++it) {
    if (*it) *it = static_cast<uint16_t>(std::lround(*it + noise_mm(rng)));
  }
  const DepthAlignment alignment = AlignMarkerOnDepth(noisy, camera_, board_, X_CW_);
  EXPECT_FALSE(alignment.usable);
  // 1.4826 x the median |distance|: the distances of a frontal plane are whole millimetres, and
  // P(|N(0, 5)| < 3.5) = 0.52 puts the median at 3 mm, so the scale reads 4.45 mm, not 5.
  EXPECT_NEAR(alignment.residual_scale_m, 1.4826 * 3e-3, 0.1e-3);
  EXPECT_TRUE(Contains(alignment.reason, "implausible for the sensor")) << alignment.reason;
}

// Something 20 mm above 40 % of the region (an instrument over the board): RANSAC and the robust
// residual ignore it, and the pose is still the board's (1e-9: the rest is exact).
TEST_F(DepthAlignmentTest, OccluderOverLessThanHalfTheRegionIsIgnored) {
  cv::Mat occluded = Render().depth_mm.clone();
  const cv::Mat region = BoardRegionMask(camera_, X_CW_, board_.dot_radius_m + 0.005);
  const cv::Rect box = cv::boundingRect(region);
  occluded(cv::Rect(box.x, box.y, box.width * 2 / 5, box.height)) -= 20;
  const DepthAlignment alignment = AlignMarkerOnDepth(occluded, camera_, board_, X_CW_);
  ASSERT_TRUE(alignment.usable) << alignment.reason;
  EXPECT_LT(alignment.inlier_fraction, 0.75);
  EXPECT_TRUE(rigidcal::testing::CompareTransforms(alignment.X_CM, X_CW_, 1e-9, 1e-9));
}

// The same 30 mm higher over 70 % of the region: the dominant plane is not the board's and moves
// the marker by 30 mm (8.6 % of 350 mm, over the 5 % limit).
TEST_F(DepthAlignmentTest, DominantOtherSurfaceDisagreesWithColour) {
  cv::Mat occluded = Render().depth_mm.clone();
  const cv::Mat region = BoardRegionMask(camera_, X_CW_, board_.dot_radius_m + 0.005);
  const cv::Rect box = cv::boundingRect(region);
  occluded(cv::Rect(box.x, box.y, box.width * 3 / 4, box.height)) -= 30;
  const DepthAlignment alignment = AlignMarkerOnDepth(occluded, camera_, board_, X_CW_);
  EXPECT_FALSE(alignment.usable);
  EXPECT_TRUE(Contains(alignment.reason, "depth and colour disagree")) << alignment.reason;
}

TEST_F(DepthAlignmentTest, RegionMaskIsTheProjectedCircle) {
  const cv::Mat mask = BoardRegionMask(camera_, X_CW_, 0.05);
  const Eigen::Vector2d centre = ProjectToPixel(camera_, X_CW_.translation());
  EXPECT_EQ(mask.at<uint8_t>(int(centre.y()), int(centre.x())), 255);
  // 50 mm at 350 mm is 131.4 px: 128 px from the centre is inside, 135 px outside.
  EXPECT_EQ(mask.at<uint8_t>(int(centre.y()), int(centre.x()) + 128), 255);
  EXPECT_EQ(mask.at<uint8_t>(int(centre.y()), int(centre.x()) + 135), 0);
}

TEST_F(DepthAlignmentTest, PreconditionsThrow) {
  EXPECT_THROW(
      AlignMarkerOnDepth(cv::Mat(camera_.height, camera_.width, CV_8UC1), camera_, board_, X_CW_),
      std::invalid_argument);
  EXPECT_THROW(AlignMarkerOnDepth(cv::Mat(10, 10, CV_16UC1), camera_, board_, X_CW_),
               std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::vision
