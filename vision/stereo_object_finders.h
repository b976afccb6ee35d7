#pragma once
// The benchmarks' object finders (vision/object_finders.h) for a rectified stereo pair, which has
// no depth image (the stereo endoscope; calib/stereo_marker.h has the pair's geometry): the ring
// and PSM1's tip sphere segmented by colour in each eye (SegmentColour, the RGB-D finders'
// ranges), the largest component kept, its coverage (a sub-pixel silhouette: the component's
// interior, and its edge pixels by their share of the object's colour), a centre found in each
// eye (the ring: the coverage's centroid; the sphere: a circle fitted to its limb), and the point
// seen at the two centres triangulated (TriangulateRectified).
//
// Why the ring's centroid: a torus is centrally symmetric, so under an orthographic projection
// its silhouette is symmetric about the image of its centre, and the silhouette's centroid is
// that image; shading does not move a silhouette. Under the real perspective the nearer half
// looks larger: the centroid moves off the centre's image by about (size / depth)^2 of its
// distance from the principal point. The centroid averages thousands of pixels, so its noise is
// far below a pixel (at 120 mm a disparity error of 0.01 px is 0.03 mm of depth). The
// thresholded component's own centroid is not used: which edge pixels pass the thresholds
// depends on the background under them, and moved it by up to 0.2 px between the eyes. The
// sphere's centroid is not used either: the instrument hides a part of it in most of the
// endoscope's close views.
//
// Measured on MuJoCo's noise-free pairs (bench/test/stereo_measurements_test.cc): the ring to
// 0.09 mm across the line of sight at every location and 88-168 mm, and 0.17-0.46 mm nearer the
// camera along it, a bias that hardly changes with distance, so that it is a point on the ring's
// axis about 0.4 mm above its centre that both eyes see, not a disparity error (which would grow
// as Z^2); its cause in the torus's image is not established. The benchmarks count it in every
// method alike, and report it ("the camera's finders against the truth").
//
// Refused, with the reason, where the centres' images cannot be measured: too few pixels in
// either eye, the object cut by an image border, for the ring areas in the two eyes differing by
// more than kMaxAreaMismatch (one eye sees it partly hidden), rows disagreeing by more than kMaxRowsPx, no
// positive disparity; and for the sphere, too little of its limb in view, or a limb whose size
// is not the sphere's at the triangulated depth (another green object).

#include <opencv2/core.hpp>

#include "calib/stereo_marker.h"
#include "vision/object_finders.h"

namespace rigidcal::vision {

/// The two eyes' areas may differ by this fraction of the larger: a body fully in view in both
/// eyes differs by its slightly different distance from each (under 1 % at the endoscope's 4 mm
/// baseline); a quarter means a part of it is hidden in one eye.
inline constexpr double kMaxAreaMismatch = 0.25;
/// The two eyes' centres' rows may differ by this (px): a rectified pair's epipolar error is below 0.1 px
/// when ideal and about 1.3 px on an old scope (facts.md), as for the marker's corners.
inline constexpr double kMaxRowsPx = 2.0;

/// The ring in a rectified pair (rgb8 CV_8UC3, each eye of stereo.left's size). p_C is the
/// triangulated centre; n_C is not measured (the line of sight towards the camera, -p_C / |p_C|);
/// ring_points counts the left eye's ring pixels; board_points and fit_rms_m are 0 (no surface is
/// fitted). Throws std::invalid_argument for an invalid pair (RectifiedStereo::WhyInvalid).
RingDetection FindRingStereo(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                             const RectifiedStereo& stereo);

/// PSM1's tip sphere, of radius `radius_m`, in a rectified pair: p_C the point triangulated from
/// the centres of the circles fitted to its limb in each eye (the instrument hides a part of the
/// sphere in most of the endoscope's close views: a partly hidden silhouette's centroid is not its
/// centre's image, 0.8-1.2 mm off, so the circle is fitted to the limb that shows), pixel the left
/// circle's centre, points the left eye's sphere pixels, fit_rms_m 0. Refused also where less
/// than 30 % of a circle shows, or a circle's radius is not within 10 % of f radius_m / Z at the
/// triangulated depth. Measured on MuJoCo's noise-free spiral: within 0.08 mm across the line of
/// sight, 0.47 mm nearer to 0.05 mm further along it. Throws as FindRingStereo.
TipMarkerDetection FindTipMarkerStereo(const cv::Mat& left_rgb8, const cv::Mat& right_rgb8,
                                       const RectifiedStereo& stereo, double radius_m);

}  // namespace rigidcal::vision
