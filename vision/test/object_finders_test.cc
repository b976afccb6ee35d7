#include "vision/object_finders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "calib/test/testing.h"

namespace rigidcal::vision {
namespace {

using rigidcal::testing::CompareMatrices;

TEST(FitSphereCentre, ExactPointsOfTheVisibleHalfGiveTheCentre) {
  const Eigen::Vector3d centre(0.01, -0.02, 0.3);
  const double r = 0.003;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  Eigen::Matrix3Xd points(3, 200);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d d(unit(rng), unit(rng), -std::abs(unit(rng)));  // the half facing the camera
    points.col(i) = centre + r * d.normalized();
  }
  double rms = 1;
  const Eigen::Vector3d found =
      FitSphereCentre(points, r, centre + Eigen::Vector3d(0.001, -0.001, -0.002), &rms);
  EXPECT_TRUE(CompareMatrices(found, centre, 1e-9));
  EXPECT_LT(rms, 1e-9);
}

TEST(FitTorusCentre, ExactPointsOfTheUpperTubeGiveTheCentre) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.1, -0.2, -1).normalized();
  const Eigen::Vector3d centre(0.02, 0.01, 0.35);
  const double R = 0.006, r = 0.0015;
  const Eigen::Vector3d u = axis.cross(Eigen::Vector3d::UnitX()).normalized(), v = axis.cross(u);
  Eigen::Matrix3Xd points(3, 400);
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * std::numbers::pi * i / 400.0;
    const double b =
        std::numbers::pi * ((i * 7) % 100) / 100.0 - std::numbers::pi / 2;  // upper half
    const Eigen::Vector3d radial = std::cos(a) * u + std::sin(a) * v;
    points.col(i) = centre + (R + r * std::sin(b)) * radial + r * std::cos(b) * axis;
  }
  double rms = 1;
  const Eigen::Vector3d found = FitTorusCentre(points, R, r, axis, centre, &rms);
  EXPECT_TRUE(CompareMatrices(found, centre, 1e-9));
  EXPECT_LT(rms, 1e-9);
}

// A constructed RGB-D frame by sphere tracing: a white board (W's z = 0) and an orange torus
// (the ring, lying on it) or a green sphere, seen by a pinhole camera at X_WC; depth rounded to
// millimetres as the 16UC1 stream does.
struct Scene {
  CameraIntrinsics camera;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  Eigen::Vector3d ring_centre_W = Eigen::Vector3d(0.01, -0.02, 0.0015);
  Eigen::Vector3d sphere_centre_W = Eigen::Vector3d(-0.01, 0.015, 0.03);
  double R = 0.006, r = 0.0015, sphere_radius = 0.003;
  bool ring = true;
  bool metric_depth = false;  ///< Also fill RgbdImages::depth_m (unrounded), as the simulator does.

  Scene() {
    camera.width = 640, camera.height = 480;
    camera.fx = camera.fy = 700, camera.cx = 319.5, camera.cy = 239.5;
    const Eigen::Vector3d eye(0.06, 0.02, 0.30), target(0, 0, 0);
    const Eigen::Vector3d z = (target - eye).normalized();
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    X_WC.linear() << x, z.cross(x), z;
    X_WC.translation() = eye;
  }

  double Distance(const Eigen::Vector3d& p, int* what) const {
    double best = p.z() + 1e-4 * 0;  // the board
    *what = 0;
    double object;
    if (ring) {
      const Eigen::Vector3d d = p - ring_centre_W;
      object = std::hypot(d.head<2>().norm() - R, d.z()) - r;
    } else {
      object = (p - sphere_centre_W).norm() - sphere_radius;
    }
    if (object < best) best = object, *what = 1;
    return best;
  }

  RgbdImages Render() const {
    RgbdImages frame;
    frame.color_rgb8 = cv::Mat::zeros(camera.height, camera.width, CV_8UC3);
    frame.depth_mm = cv::Mat::zeros(camera.height, camera.width, CV_16UC1);
    if (metric_depth) frame.depth_m = cv::Mat::zeros(camera.height, camera.width, CV_32FC1);
    for (int v = 0; v < camera.height; ++v) {
      for (int u = 0; u < camera.width; ++u) {
        const Eigen::Vector3d ray_C((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1);
        const Eigen::Vector3d ray_W = X_WC.linear() * ray_C.normalized();
        double s = 0;
        int what = 0;
        for (int k = 0; k < 200; ++k) {
          const double d = Distance(X_WC.translation() + s * ray_W, &what);
          if (d < 1e-7) break;
          s += d;
        }
        const Eigen::Vector3d p_C = X_WC.inverse() * (X_WC.translation() + s * ray_W);
        const size_t i = static_cast<size_t>(v * camera.width + u);
        frame.depth_mm.ptr<std::uint16_t>()[i] =
            static_cast<std::uint16_t>(std::lround(p_C.z() * 1e3));
        if (metric_depth) frame.depth_m.ptr<float>()[i] = static_cast<float>(p_C.z());
        const std::array<std::uint8_t, 3> colour =
            what == 0 ? std::array<std::uint8_t, 3>{240, 240, 235}
                      : (ring ? std::array<std::uint8_t, 3>{242, 89, 25}
                              : std::array<std::uint8_t, 3>{25, 217, 51});
        for (int c = 0; c < 3; ++c)
          frame.color_rgb8.ptr<std::uint8_t>()[3 * i + static_cast<size_t>(c)] =
              colour[static_cast<size_t>(c)];
      }
    }
    return frame;
  }
};

// The only error left in these frames is the depth's 1 mm quantisation (uniform, RMS 0.29 mm per
// pixel, spatially correlated over the staircase it makes of the surface): averaged over the
// object's hundreds of pixels it stays well below 0.1 mm, which is what the tests ask.
constexpr double kQuantisationFloor_m = 0.1e-3;

TEST(FindRing, FindsTheRingCentreOnAConstructedFrame) {
  const Scene scene;
  const RingDetection found = FindRing(scene.Render(), scene.camera, RingGeometry{});
  ASSERT_TRUE(found.found) << found.reason;
  EXPECT_GT(found.ring_points, 300);
  EXPECT_LT((scene.X_WC * found.p_C - scene.ring_centre_W).norm(), kQuantisationFloor_m);
  EXPECT_LT((scene.X_WC.linear() * found.n_C - Eigen::Vector3d::UnitZ()).norm(), 0.01);
}

TEST(FindTipMarker, FindsTheSphereCentreBehindItsVisibleSurface) {
  Scene scene;
  scene.ring = false;
  scene.sphere_radius = 0.005;
  const TipMarkerDetection found = FindTipMarker(scene.Render(), scene.camera, scene.sphere_radius);
  ASSERT_TRUE(found.found) << found.reason;
  EXPECT_LT((scene.X_WC * found.p_C - scene.sphere_centre_W).norm(), kQuantisationFloor_m);
}

// The paper's observable on exact depth: what is left is the digitised disc's centroid (a fraction
// of a pixel: one pixel is 0.43 mm at 0.3 m with fx 700) and the sphere's perspective (the centroid
// of its image is not the projection of its centre; micrometres at this size and range).
TEST(FindTipMarkerAtCentroid, OnExactDepthFindsTheCentreToAFractionOfAPixel) {
  Scene scene;
  scene.ring = false;
  scene.sphere_radius = 0.005;
  scene.metric_depth = true;
  const TipMarkerDetection found =
      FindTipMarkerAtCentroid(scene.Render(), scene.camera, scene.sphere_radius);
  ASSERT_TRUE(found.found) << found.reason;
  EXPECT_EQ(found.points, 1);
  EXPECT_LT((scene.X_WC * found.p_C - scene.sphere_centre_W).norm(), 0.05e-3);
}

// On the 16UC1 stream the one pixel's depth is rounded to the millimetre: the error along the ray
// is up to half of it, plus the floor above.
TEST(FindTipMarkerAtCentroid, OnMillimetreDepthIsOffByAtMostHalfAQuantum) {
  Scene scene;
  scene.ring = false;
  scene.sphere_radius = 0.005;
  const TipMarkerDetection found =
      FindTipMarkerAtCentroid(scene.Render(), scene.camera, scene.sphere_radius);
  ASSERT_TRUE(found.found) << found.reason;
  EXPECT_LT((scene.X_WC * found.p_C - scene.sphere_centre_W).norm(), 0.5e-3 + 0.05e-3);
}

TEST(Finders, SayWhyWhenNothingIsInView) {
  Scene scene;
  scene.ring_centre_W = Eigen::Vector3d(0, 0, -1);  // under the board
  const RingDetection ring = FindRing(scene.Render(), scene.camera, RingGeometry{});
  EXPECT_FALSE(ring.found);
  EXPECT_NE(ring.reason.find("no ring in view"), std::string::npos);
  const TipMarkerDetection marker = FindTipMarker(scene.Render(), scene.camera, 0.003);
  EXPECT_FALSE(marker.found);
  const TipMarkerDetection centroid = FindTipMarkerAtCentroid(scene.Render(), scene.camera, 0.003);
  EXPECT_FALSE(centroid.found);
  EXPECT_NE(centroid.reason.find("not in view"), std::string::npos);
  EXPECT_FALSE(FindTipMarkerAtCentroid(RgbdImages{}, CameraIntrinsics{}, 0.003).found);
  EXPECT_FALSE(FindRing(RgbdImages{}, CameraIntrinsics{}, RingGeometry{}).found);
}

}  // namespace
}  // namespace rigidcal::vision
