#include "vision/cv_conversions.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <vector>

#include "calib/test/testing.h"

namespace rigidcal::vision {
namespace {

CameraIntrinsics DistortedCamera() {
  CameraIntrinsics camera;
  camera.width = 1280;
  camera.height = 720;
  camera.fx = 921;
  camera.fy = 919;
  camera.cx = 641.2;
  camera.cy = 358.7;
  camera.distortion = {0.05, -0.1, 0.001, -0.0005, 0.02};
  return camera;
}

// The conversion agrees with OpenCV's own use of (rvec, tvec): a known marker point projected by
// cv::projectPoints lands where rigidcal's camera model puts X_CM * p_MQ. Exact arithmetic on both
// sides, so 1e-9 px.
TEST(CvConversionsTest, RvecTvecMapsMarkerPointsLikeOpenCvProjects) {
  const CameraIntrinsics camera = DistortedCamera();
  const cv::Vec3d rvec(0.3, -0.2, 0.1), tvec(0.02, -0.01, 0.35);
  const Eigen::Isometry3d X_CM = TransformFromRvecTvec(rvec, tvec);
  const std::vector<cv::Point3d> p_MQ = {{0.015, 0.015, 0}, {-0.04, 0.02, 0.01}};
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(p_MQ, rvec, tvec, CameraMatrixCv(camera), DistortionCv(camera), pixels);
  for (size_t i = 0; i < p_MQ.size(); ++i) {
    const Eigen::Vector2d ours =
        ProjectToPixel(camera, X_CM * Eigen::Vector3d(p_MQ[i].x, p_MQ[i].y, p_MQ[i].z));
    EXPECT_TRUE(testing::CompareMatrices(ours, Eigen::Vector2d(pixels[i].x, pixels[i].y), 1e-9));
  }
  // The translation is the marker origin in C.
  EXPECT_TRUE(testing::CompareMatrices(X_CM.translation(), Eigen::Vector3d(0.02, -0.01, 0.35), 0));
}

TEST(CvConversionsTest, RoundTripIsExact) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Isometry3d X_CM = testing::RandomTransform(rng, 0.5);
    cv::Vec3d rvec, tvec;
    RvecTvecFromTransform(X_CM, rvec, tvec);
    EXPECT_TRUE(testing::CompareTransforms(TransformFromRvecTvec(rvec, tvec), X_CM, 1e-9, 1e-15));
  }
}

TEST(CvConversionsTest, NoDistortionIsFiveZeros) {
  CameraIntrinsics camera = DistortedCamera();
  camera.distortion.clear();
  const cv::Mat distortion = DistortionCv(camera);
  EXPECT_EQ(distortion.total(), 5u);
  EXPECT_EQ(cv::countNonZero(distortion), 0);
  EXPECT_EQ(CameraMatrixCv(camera).at<double>(0, 2), 641.2);
}

}  // namespace
}  // namespace rigidcal::vision
