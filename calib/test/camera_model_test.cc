#include "calib/camera_model.h"

#include <gtest/gtest.h>

#include "calib/test/testing.h"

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

TEST(CameraModelTest, ProjectsTheOpticalAxisToThePrincipalPoint) {
  const CameraIntrinsics camera = D435Colour();
  EXPECT_TRUE(testing::CompareMatrices(ProjectToPixel(camera, {0, 0, 0.4}),
                                       Eigen::Vector2d(639.5, 359.5), 1e-12));
  // x right, y down: a point right of and below the axis lands right of and below the centre.
  const Eigen::Vector2d pixel = ProjectToPixel(camera, {0.01, 0.02, 0.4});
  EXPECT_NEAR(pixel.x(), 639.5 + 920 * 0.025, 1e-9);
  EXPECT_NEAR(pixel.y(), 359.5 + 920 * 0.05, 1e-9);
}

TEST(CameraModelTest, BackProjectionInvertsProjectionWithDistortion) {
  CameraIntrinsics camera = D435Colour();
  camera.distortion = {0.05, -0.1, 0.001, -0.0005, 0.02};
  for (const Eigen::Vector3d& p_CQ :
       {Eigen::Vector3d(0.1, -0.05, 0.4), Eigen::Vector3d(-0.15, 0.08, 0.35)}) {
    const Eigen::Vector2d pixel = ProjectToPixel(camera, p_CQ);
    EXPECT_TRUE(testing::CompareMatrices(BackProjectPixel(camera, pixel, p_CQ.z()), p_CQ, 1e-9));
  }
}

TEST(CameraModelTest, InvalidIntrinsicsAreNamed) {
  CameraIntrinsics camera = D435Colour();
  EXPECT_EQ(camera.WhyInvalid(), "");
  camera.distortion = {0.1, 0.2};
  EXPECT_NE(camera.WhyInvalid().find("5 distortion"), std::string::npos);
  camera = D435Colour();
  camera.fx = 0;
  EXPECT_NE(camera.WhyInvalid().find("focal"), std::string::npos);
}

}  // namespace
}  // namespace rigidcal
