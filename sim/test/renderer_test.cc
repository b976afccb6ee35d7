#include "sim/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calib/test/testing.h"
#include "sim/test/mujoco_fixture.h"

namespace rigidcal::sim {
namespace {

using rigidcal::testing::CompareMatrices;

class RendererTest : public testing::MujocoTest {};

TEST_F(RendererTest, CameraFrameConversionProjectsAKnownPoint) {
  // A point 1 m in front of a MuJoCo camera is at -z in G; in C (OpenCV) it is at +z, and a point
  // above the view centre (+y in G) is up in the image, -y in C.
  EXPECT_TRUE(CompareMatrices(X_GC().inverse() * Eigen::Vector3d(0.1, 0.2, -1.0),
                              Eigen::Vector3d(0.1, -0.2, 1.0), 1e-15));
}

TEST_F(RendererTest, LinearDepthInvertsThePerspectiveDepthBuffer) {
  const double near_m = 0.01, far_m = 5;
  for (double z : {0.02, 0.3, 0.37, 2.0}) {
    const double d = (1 / near_m - 1 / z) / (1 / near_m - 1 / far_m);
    EXPECT_NEAR(LinearDepth(d, near_m, far_m), z, 1e-12 * z);
  }
  EXPECT_NEAR(LinearDepth(0, near_m, far_m), near_m, 1e-15);
  EXPECT_NEAR(LinearDepth(1, near_m, far_m), far_m, 1e-12);
}

// A camera 0.5 m above a grey plane, looking down, with a black half-plane whose edge is offset so
// that it crosses a quarter pixel right of and below the image centre. Without multisampling
// each pixel shows what its centre sees, which settles MuJoCo's pixel-centre convention.
std::string EdgeScene(double x_edge_m, double y_edge_m, double depth_m) {
  auto n = [](double v) { return std::to_string(v); };
  return "<mujoco><statistic extent='1' center='0 0 0'/>"
         "<visual><global offwidth='64' offheight='48'/><map znear='0.01' zfar='5'/>"
         "<quality offsamples='0'/><headlight ambient='1 1 1' diffuse='0 0 0' specular='0 0 "
         "0'/></visual>"
         "<worldbody>"
         "<geom type='box' size='1 1 0.001' pos='0 0 -0.001' rgba='1 1 1 1'/>"
         "<geom type='box' size='0.5 0.5 0.0005' pos='" +
         n(x_edge_m - 0.5) + " " + n(y_edge_m + 0.5) +
         " 0.0005' rgba='0 0 0 1'/>"
         "<camera name='down' pos='0 0 " +
         n(depth_m) +
         "' fovy='40'/>"
         "</worldbody></mujoco>";
}

TEST_F(RendererTest, PrincipalPointIsAtTheImageCentreOfPixelCentres) {
  const int W = 64, H = 48;
  const double depth_m = 0.5;
  const double f = 0.5 * H / std::tan(20 * std::numbers::pi / 180);
  // The edges a quarter pixel right of and a quarter pixel below the principal axis (the camera
  // looks down with G = W: image x is W's x, image y is W's -y).
  const double quarter_m = 0.25 * depth_m / f;
  const mjModel& model = Load(EdgeScene(quarter_m, -quarter_m, depth_m));
  Renderer renderer(model, Context(), W, H);
  const RenderedFrame frame = renderer.Render(data(), 0);
  auto dark = [&](int u, int v) { return frame.rgb[(static_cast<size_t>(v) * W + u) * 3] < 128; };
  // The black half-plane is x < edge, y > edge (up in the image: rows above the edge).
  // With cx = (W-1)/2 = 31.5 the edge sits at u = 31.75: pixel 31 (centre 31) is black, 32 is not.
  // With cx = W/2 = 32 it would sit at 32.25 and pixel 32 would be black too.
  const int v_dark = 5, u_dark = 5;
  EXPECT_TRUE(dark(31, v_dark));
  EXPECT_FALSE(dark(32, v_dark)) << "cx is (W-1)/2";
  // Vertically the edge sits at v = cy + 0.25 = 23.75 for cy = (H-1)/2: row 23 (centre 23) is above
  // it, black; row 24 is not. With cy = H/2 = 24 it would sit at 24.25 and row 24 would be black.
  EXPECT_TRUE(dark(u_dark, 23));
  EXPECT_FALSE(dark(u_dark, 24)) << "cy is (H-1)/2";
  const CameraIntrinsics camera = MujocoCameraIntrinsics(model, 0, W, H);
  EXPECT_DOUBLE_EQ(camera.cx, 31.5);
  EXPECT_DOUBLE_EQ(camera.cy, 23.5);
  EXPECT_NEAR(camera.fy, f, 1e-9);
  // The plane's linear depth: 0.5 m on the white part, 0.499 m on the black box's top. 24-bit
  // depth with near 0.01 m resolves z^2 / near * 2^-24 = 1.5 um here.
  EXPECT_NEAR(frame.depth_m[static_cast<size_t>(40) * W + 60], depth_m, 5e-6);
  EXPECT_NEAR(frame.depth_m[static_cast<size_t>(5) * W + 5], depth_m - 0.001, 5e-6);
}

TEST_F(RendererTest, TooSmallAnOffscreenBufferIsRefused) {
  const mjModel& model = Load(EdgeScene(0, 0, 0.5));
  EXPECT_THROW(Renderer(model, Context(), 1280, 720), MujocoError);
}

}  // namespace
}  // namespace rigidcal::sim
