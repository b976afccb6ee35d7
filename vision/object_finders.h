#pragma once
// Finders of the benchmarks' objects in one RGB-D frame (RgbdImages: rgb8 and depth aligned to it),
// independent of any calibration method: every method's chain is applied to the same measurement.
//
// The ring (benchmark 1): colour segmentation (the ring is orange, the board white), the ring's
// pixels back-projected with their depth, the largest Euclidean cluster kept (PCL, rejecting
// strays), the board plane fitted (PCL RANSAC, then least squares) to the depth around the ring,
// and a torus of the ring's known radii, its axis the board normal and its centre half a tube
// above the board, fitted to the ring's points by robust Gauss-Newton. A surface fit, not a
// centroid: from an oblique view the camera sees the near side of the tube only, and the centroid
// of the visible points sits towards the camera by a good part of the tube radius.
//
// PSM1's marker (benchmark 3): the green sphere's pixels back-projected, and a sphere of the known
// radius fitted to them (robust Gauss-Newton). The depth image holds the near surface; the fit puts
// the centre one radius behind it, along each ray.
//
// Points are in the camera frame C (OpenCV axes), metres.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "calib/camera_model.h"
#include "vision/images.h"

namespace rigidcal::vision {

/// The ring of benchmark 1 as the finder knows it (the object's design; metres).
struct RingGeometry {
  double outer_diameter_m = 0.015;
  double tube_diameter_m = 0.003;
  /// Radius of the tube's centre line about the ring's axis.
  double centre_line_radius_m() const { return outer_diameter_m / 2 - tube_diameter_m / 2; }
};

/// A segmentation by hue (OpenCV's H in [0, 180)), saturation and value (0..255). Hue intervals
/// may wrap (hue_low > hue_high means [hue_low, 180) and [0, hue_high]).
struct ColourRange {
  int hue_low = 0, hue_high = 0;
  int saturation_min = 0, value_min = 0;
};

/// The ring's orange (MJCF rgba 0.95 0.35 0.1) and the marker's green (0.1 0.85 0.2), with margins
/// for lighting and the colour noise.
ColourRange RingColour();
ColourRange MarkerColour();

/// CV_8UC1 mask (255 where the pixel's colour is in `range`) of an rgb8 image, eroded by one pixel
/// so that edge pixels blended by anti-aliasing are left out.
cv::Mat SegmentColour(const cv::Mat& color_rgb8, const ColourRange& range);

/// The largest 8-connected component of a CV_8UC1 mask: its own mask, the centroid of its pixels,
/// its area (0 when the mask is empty) and its bounding box.
struct MaskComponent {
  cv::Mat mask;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  int area = 0;
  cv::Rect box;
};
MaskComponent LargestComponent(const cv::Mat& mask);

struct RingDetection {
  bool found = false;
  std::string reason;                              ///< Why not found; empty when found.
  Eigen::Vector3d p_C = Eigen::Vector3d::Zero();   ///< The ring's centre in C.
  Eigen::Vector3d n_C = Eigen::Vector3d::UnitZ();  ///< The board normal in C, towards the camera.
  int ring_points = 0, board_points = 0;
  double fit_rms_m = 0;  ///< RMS distance of the ring's points from the fitted torus.
};

/// Finds the ring in one frame; `camera` are its intrinsics. The depth read is images.depth_m where
/// it is present (metres, not rounded to the stream's millimetres), else images.depth_mm.
RingDetection FindRing(const RgbdImages& images, const CameraIntrinsics& camera,
                       const RingGeometry& ring);

/// The coloured sphere on PSM1's tip (not an ArUco marker: that is MarkerDetection).
struct TipMarkerDetection {
  bool found = false;
  std::string reason;
  Eigen::Vector3d p_C = Eigen::Vector3d::Zero();    ///< The sphere's centre in C.
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< Centroid of its pixels.
  int points = 0;
  double fit_rms_m = 0;
};

/// Finds the coloured sphere of radius `radius_m` in one frame.
TipMarkerDetection FindTipMarker(const RgbdImages& images, const CameraIntrinsics& camera,
                                 double radius_m);

/// The paper's observable of the same marker (../shared/method.md, benchmark 3: "finds the marker
/// in the colour image, back-projects it with the depth value"): the centroid of the marker's
/// pixels (the segmentation FindTipMarker uses), back-projected with the depth of the pixel nearest
/// to it, and the centre one radius further along that ray. The depth holds the near surface; the
/// radius step puts the point at the centre (without it the observable sits `radius_m` in front of
/// the tip by construction). One pixel's depth, no averaging: its noise is a single reading's,
/// where the sphere fit averages every marker pixel. On exact images its error is the sphere's
/// perspective (the centroid of its image is not the projection of its centre), under 0.01 mm at
/// the cell's range.
TipMarkerDetection FindTipMarkerAtCentroid(const RgbdImages& images, const CameraIntrinsics& camera,
                                           double radius_m);

/// Least-squares centre of a sphere of known radius through `points` (3 x N, N >= 3), robust (Huber,
/// 0.5 mm), started from `initial`. Exact points give the centre to about 1e-9 m.
Eigen::Vector3d FitSphereCentre(const Eigen::Matrix3Xd& points, double radius_m,
                                const Eigen::Vector3d& initial, double* rms_m = nullptr);

/// Least-squares in-plane position of a torus (centre-line radius R, tube radius r) whose axis is
/// `axis` (unit) and whose centre lies on the plane through `plane_point` normal to `axis`, through
/// `points` (3 x N): returns the centre. Robust (Huber, 0.5 mm), started from the points' centroid
/// projected on the plane.
Eigen::Vector3d FitTorusCentre(const Eigen::Matrix3Xd& points, double centre_line_radius_m,
                               double tube_radius_m, const Eigen::Vector3d& axis,
                               const Eigen::Vector3d& plane_point, double* rms_m = nullptr);

}  // namespace rigidcal::vision
