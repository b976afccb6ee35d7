#pragma once
// Dense stereo depth from the stereo endoscope's rectified pair, method (b) (facts.md, "Stereo
// endoscopes"; the paper's future work: "computing depth maps" from the endoscope): OpenCV's
// semi-global block matching (StereoSGBM) on the two eyes' grey images, its disparity turned into
// depth along the left eye's optical axis, Z = fx B / d with d = (u_L - cx_L) - (u_R - cx_R)
// (calib/stereo_marker.h). The depth image then takes the RGB-D camera's place in the paper's
// depth alignment (vision/depth_alignment.h), with the noise model of stereo matching
// (StereoDepthNoise).
//
// On the simulated board (models/cell_endoscope.yaml at 120 mm) the board's white is textureless:
// its depth comes from SGBM's smoothness terms between the dots' and the marker's edges (without
// colour noise, steps of whole pixels of disparity, 3.2 mm each), or from matches on the colour
// noise, of which the uniqueness and speckle tests drop about half. The plane the alignment fits
// is still good (tests/stereo_end_to_end_test.cc: 0.5-1.1 mm at the dots noise-free). A real
// board for dense matching should be printed with texture (a random speckle); the marker's
// triangulated corners (stereo_aruco) need none.

#include <opencv2/core.hpp>

#include "calib/stereo_marker.h"
#include "vision/depth_points.h"

namespace rigidcal::vision {

struct StereoMatchingOptions {
  /// The depths searched: from the disparity range they span (with the pair's cx offset), rounded
  /// out to StereoSGBM's multiple of 16. 50-300 mm covers the endoscope's 100-200 mm working
  /// distance (facts.md) with room on both sides: 15-89 px at fx 1035 px, B 4.3 mm.
  double min_depth_m = 0.05;
  double max_depth_m = 0.30;
  /// StereoSGBM's matching block (odd, pixels) and smoothness penalties P1 = 8 b^2, P2 = 32 b^2
  /// (OpenCV's suggested values for one channel). Of 5 and 9 px, 9 gave the smaller tilt error of
  /// the plane on one rendered pair (a probe of session 9, not a sweep).
  int block_px = 9;
  /// Matches whose best cost is not this many percent below the second best are dropped.
  int uniqueness_percent = 10;
  /// Connected regions of disparity varying by at most 2 px with fewer than this many pixels are
  /// dropped as speckles (0: none dropped).
  int speckle_window_px = 200;
  /// The disparity error, 1 sigma, that the noise model assumes for a match: facts.md's 1 px
  /// for dense matching of an endoscope pair (3.2 mm at 120 mm); the residual about the plane on
  /// the simulated board was 0.7-0.9 px (2.3-2.8 mm) with its default colour noise.
  double disparity_sigma_px = 1.0;
};

/// The depth of the left eye's pixels from the rectified pair (CV_8UC3, RGB, both of the left's
/// size): CV_16UC1 millimetres (0 = no match), the RGB-D camera's depth format, so that
/// AlignMarkerOnDepth takes it as it is. Throws std::invalid_argument for images of the wrong
/// type or size, an invalid pair or options.
cv::Mat DepthFromRectifiedPair(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                               const RectifiedStereo& stereo,
                               const StereoMatchingOptions& options = {});

/// The depth noise of DepthFromRectifiedPair's images for the alignment's thresholds: the
/// stereo term Z^2 sigma_d / (fx B) with the pair's fx and B and options.disparity_sigma_px, and
/// the 1 mm quantisation of the image.
DepthNoiseModel StereoDepthNoise(const RectifiedStereo& stereo,
                                 const StereoMatchingOptions& options = {});

}  // namespace rigidcal::vision
