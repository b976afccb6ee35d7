// The stereo finders (vision/stereo_object_finders.h) on constructed pairs: a flat disc of the
// ring's orange or the marker's green, drawn at 16 x supersampling (an exact coverage of each
// pixel to 1/256) on a grey board, at a known disparity. MuJoCo's frames: bench's
// stereo_measurements_test.
#include "vision/stereo_object_finders.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace rigidcal::vision {
namespace {

constexpr int kWidth = 320, kHeight = 240, kSuper = 16;

RectifiedStereo Pair() {
  RectifiedStereo stereo;
  stereo.left.width = kWidth, stereo.left.height = kHeight;
  stereo.left.fx = stereo.left.fy = 400;
  stereo.left.cx = 159.5, stereo.left.cy = 119.5;
  stereo.right_cx_px = 159.5;
  stereo.baseline_m = 0.005;
  return stereo;
}

// A disc of radius r_px centred at (u, v) (pixel centres at integers) in `colour` over grey 200.
cv::Mat Disc(double u, double v, double r_px, const cv::Scalar& colour) {
  cv::Mat big(kHeight * kSuper, kWidth * kSuper, CV_8UC3, cv::Scalar(200, 200, 200));
  // Supersampled pixel k covers [k, k + 1) / kSuper - 0.5 in the image's pixel-centre coordinates.
  const cv::Point centre(static_cast<int>(std::lround((u + 0.5) * kSuper * 16 - 8)),
                         static_cast<int>(std::lround((v + 0.5) * kSuper * 16 - 8)));
  cv::circle(big, centre, static_cast<int>(std::lround(r_px * kSuper * 16)), colour, cv::FILLED,
             cv::LINE_8, 4);
  cv::Mat image;
  cv::resize(big, image, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_AREA);
  return image;
}

const cv::Scalar kOrange(242, 89, 25), kGreen(25, 217, 51);

TEST(StereoObjectFinders, ADiscAtAKnownDisparityIsTriangulatedWhereItIs) {
  const RectifiedStereo stereo = Pair();
  const Eigen::Vector3d p_C(0.004, -0.003, 0.08);  // disparity 400 * 0.005 / 0.08 = 25 px
  const double u_L = 400 * p_C.x() / p_C.z() + 159.5, v = 400 * p_C.y() / p_C.z() + 119.5;
  const double u_R = u_L - 25;
  const RingDetection ring =
      FindRingStereo(Disc(u_L, v, 20, kOrange), Disc(u_R, v, 20, kOrange), stereo);
  ASSERT_TRUE(ring.found) << ring.reason;
  // 16 x supersampling leaves each centroid within about 0.005 px: 0.02 px of disparity is
  // 0.064 mm at 80 mm (Z^2 / (f B) = 3.2 mm per px).
  EXPECT_LT((ring.p_C - p_C).norm(), 0.07e-3) << (ring.p_C - p_C).transpose() * 1e3;
  // The sphere: a disc of the radius a 1.5 mm sphere has at 80 mm (7.5 px; the area check).
  const TipMarkerDetection sphere =
      FindTipMarkerStereo(Disc(u_L, v, 7.5, kGreen), Disc(u_R, v, 7.5, kGreen), stereo, 1.5e-3);
  ASSERT_TRUE(sphere.found) << sphere.reason;
  EXPECT_LT((sphere.p_C - p_C).norm(), 0.07e-3);
}

// The instrument in front of the sphere: a grey bar over the disc's upper part in both eyes. The
// limb that shows is fitted; the silhouette's centroid would be 0.4 of the radius off.
TEST(StereoObjectFinders, APartlyHiddenSphereIsFittedByTheLimbThatShows) {
  const RectifiedStereo stereo = Pair();
  const Eigen::Vector3d p_C(0.004, -0.003, 0.04);  // disparity 50 px, 1.5 mm: 15 px
  const double u_L = 400 * p_C.x() / p_C.z() + 159.5, v = 400 * p_C.y() / p_C.z() + 119.5;
  cv::Mat left = Disc(u_L, v, 15, kGreen), right = Disc(u_L - 50, v, 15, kGreen);
  for (cv::Mat* eye : {&left, &right}) {
    cv::rectangle(*eye, cv::Rect(0, 0, kWidth, static_cast<int>(v) - 3), cv::Scalar(90, 90, 90),
                  cv::FILLED);
  }
  const TipMarkerDetection sphere = FindTipMarkerStereo(left, right, stereo, 1.5e-3);
  ASSERT_TRUE(sphere.found) << sphere.reason;
  // 0.05 px of disparity is 0.04 mm at 40 mm (Z^2 / (f B) = 0.8 mm per px).
  EXPECT_LT((sphere.p_C - p_C).norm(), 0.05e-3) << (sphere.p_C - p_C).transpose() * 1e3;
}

TEST(StereoObjectFinders, WhatWouldNotBeTheCentresImageIsRefusedWithItsReason) {
  const RectifiedStereo stereo = Pair();
  const cv::Mat left = Disc(160, 120, 20, kOrange);
  const auto reason = [&](const cv::Mat& l, const cv::Mat& r) {
    const RingDetection ring = FindRingStereo(l, r, stereo);
    EXPECT_FALSE(ring.found);
    return ring.reason;
  };
  EXPECT_NE(reason(left, Disc(135, 120, 20, kGreen)).find("no ring in the right eye"),
            std::string::npos);
  EXPECT_NE(reason(Disc(12, 120, 20, kOrange), Disc(-13, 120, 20, kOrange)).find("border"),
            std::string::npos);
  EXPECT_NE(reason(left, Disc(135, 120, 14, kOrange)).find("partly hidden in one eye"),
            std::string::npos);
  EXPECT_NE(reason(left, Disc(135, 124, 20, kOrange)).find("rows differ"), std::string::npos);
  EXPECT_NE(reason(left, Disc(165, 120, 20, kOrange)).find("disparity"), std::string::npos);
  // A green disc twice the size a 1.5 mm sphere would have at its triangulated depth.
  const TipMarkerDetection sphere =
      FindTipMarkerStereo(Disc(160, 120, 15, kGreen), Disc(135, 120, 15, kGreen), stereo, 1.5e-3);
  EXPECT_FALSE(sphere.found);
  EXPECT_NE(sphere.reason.find("is not a 1.5 mm sphere's"), std::string::npos) << sphere.reason;
  RectifiedStereo no_baseline = stereo;
  no_baseline.baseline_m = 0;
  EXPECT_THROW(FindRingStereo(left, left, no_baseline), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::vision
