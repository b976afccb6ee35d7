#pragma once
// The benchmarks' object finders (vision/object_finders.h) for a rectified stereo pair, which has
// no depth image (the stereo endoscope; calib/stereo_marker.h has the pair's geometry): the ring
// and PSM1's tip sphere segmented by colour in each eye (SegmentColour, the RGB-D finders'
// ranges), the largest component kept, the centroid of its coverage (a sub-pixel silhouette: the
// component's interior, and its edge pixels by their share of the object's colour), and the point
// seen at the two eyes' centroids triangulated (TriangulateRectified).
//
// Why the centroids: the ring (a torus) and the sphere are centrally symmetric bodies, so under an
// orthographic projection each one's silhouette is symmetric about the image of its centre, and
// the silhouette's centroid is that image; shading does not move a silhouette. Under the real
// perspective the nearer half looks larger: the centroid moves off the centre's image by about
// (size / depth)^2 of its distance from the principal point. Each centroid averages thousands of
// pixels, so its noise is far below a pixel (at 120 mm a disparity error of 0.01 px is 0.03 mm of
// depth). The thresholded component's own centroid is not used: which edge pixels pass the
// thresholds depends on the background under them, and moved it by up to 0.2 px between the eyes.
//
// Measured on MuJoCo's noise-free pairs (bench/test/stereo_measurements_test.cc): the ring to
// 0.09 mm across the line of sight at every location and 88-168 mm, and 0.17-0.46 mm nearer the
// camera along it, a bias that hardly changes with distance, so that it is a point on the ring's
// axis about 0.4 mm above its centre that both eyes see, not a disparity error (which would grow
// as Z^2); its cause in the torus's image is not established. The benchmarks count it in every
// method alike, and report it ("the camera's finders against the truth").
//
// Refused, with the reason, where the centroids would not be the centre's images: too few pixels
// in either eye, the object cut by an image border, areas in the two eyes differing by more than
// kMaxAreaMismatch (one eye sees it partly hidden), rows disagreeing by more than kMaxRowsPx, no
// positive disparity; and for the sphere, an image whose size is not a whole sphere's at the
// triangulated depth (partly hidden, or another green object).

#include <opencv2/core.hpp>

#include "calib/stereo_marker.h"
#include "vision/object_finders.h"

namespace rigidcal::vision {

/// The two eyes' areas may differ by this fraction of the larger: a body fully in view in both
/// eyes differs by its slightly different distance from each (under 1 % at the endoscope's 4 mm
/// baseline); a quarter means a part of it is hidden in one eye.
inline constexpr double kMaxAreaMismatch = 0.25;
/// The centroids' rows may differ by this (px): a rectified pair's epipolar error is below 0.1 px
/// when ideal and about 1.3 px on an old scope (facts.md), as for the marker's corners.
inline constexpr double kMaxRowsPx = 2.0;

/// The ring in a rectified pair (rgb8 CV_8UC3, each eye of stereo.left's size). p_C is the
/// triangulated centre; n_C is not measured (the line of sight towards the camera, -p_C / |p_C|);
/// ring_points counts the left eye's ring pixels; board_points and fit_rms_m are 0 (no surface is
/// fitted). Throws std::invalid_argument for an invalid pair (RectifiedStereo::WhyInvalid).
RingDetection FindRingStereo(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                             const RectifiedStereo& stereo);

/// PSM1's tip sphere, of radius `radius_m`, in a rectified pair: p_C its triangulated centre,
/// pixel the left eye's centroid, points the left eye's sphere pixels, fit_rms_m 0. Refused also
/// when the left image's area is not within 15 % of a whole sphere's of that radius at the
/// triangulated depth, pi (fx radius / Z)^2: in most of the endoscope's close views the
/// instrument hides a part of the sphere, whose silhouette's centroid is then not the centre's
/// image (it moved 0.8-1.2 mm). Throws as FindRingStereo.
TipMarkerDetection FindTipMarkerStereo(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                                       const RectifiedStereo& stereo, double radius_m);

}  // namespace rigidcal::vision
