#pragma once
// Step 2.1 of ../shared/method.md: the board's ArUco marker in the colour image and its pose X_CM
// from the corners and the intrinsics (OpenCV 4.6 contrib aruco, sub-pixel corner refinement).
//
// M is OpenCV's marker frame (calib/frames.h): origin at the marker centre, x to the right of the
// marker image, y up, z out of the marker towards the viewer; corner k of a detection is, in M,
//   0 (-s/2, +s/2, 0)  1 (+s/2, +s/2, 0)  2 (+s/2, -s/2, 0)  3 (-s/2, -s/2, 0),  s = marker side,
// i.e. top-left, top-right, bottom-right, bottom-left of the marker as printed.

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <numbers>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calib/board.h"
#include "calib/camera_model.h"

namespace rigidcal::vision {

/// OpenCV's corner refinement. Measured on the synthetic board (vision/test): kSubpix (cornerSubPix)
/// leaves every corner 0.03 to 0.19 px inside the true one, which the colour pose reads as a range
/// 0.2 to 1.6 mm too far, and, on a marker turned against the pixel grid, 0.2 px along the outline
/// in the same sense at all four corners, which turns the pose by up to 0.33 degrees about its
/// normal. kContour (line fits to the outline) has a 0.6 to 1 px inward bias (colour range up to
/// 8 mm off) but turns the pose by at most 0.16 degrees: worse for the colour-only pose, better
/// once the depth has replaced the range. kEdgeFit refines kSubpix's corners by fitting the
/// marker's outline to the intensities near its four edges (vision/corner_edge_fit.h): on an
/// ideal pixel-integrating camera it leaves 0.001 px of kSubpix's 0.12 px inward and 0.22 px
/// tangential error; it needs an undistorted image (a rectified pair's, or intrinsics without
/// distortion), as its edges are straight.
enum class CornerRefinement { kSubpix, kContour, kEdgeFit };

struct MarkerDetectionOptions {
  /// Sub-pixel refinement by cornerSubPix, as the classic AX = XB methods use ArUco in practice.
  CornerRefinement corner_refinement = CornerRefinement::kSubpix;
  /// The marker's shortest side in the image must be at least this long. Below it the pose is not
  /// worth trusting: corner refinement is good to about 0.1 px, so the apparent size (which gives
  /// the range, Z = f s_m / s_px) is uncertain by about 0.14 px / s_px = 0.5 % at 30 px, and the
  /// 4x4 code's cells are 5 px wide there (6 cells with the border), the least at which the
  /// detector decodes reliably through blur and JPEG-like loss. A 30 mm marker at 0.35 m on a D435
  /// (fx 920) spans 79 px.
  double min_side_px = 30;
  /// The angle between the marker's normal and the viewing ray to its centre must not exceed this.
  /// At 60 degrees the marker is foreshortened to half its width across the tilt, and the D435's
  /// stereo matching on a surface this oblique degrades (Intel's tuning guide advises against
  /// grazing views); the paper's set-up looks at the board within about 45 degrees.
  double max_viewing_angle_rad = 60.0 * std::numbers::pi / 180.0;
  /// The four refined corners must fit the square's projection this well (RMS over the 8
  /// coordinates). A flat printed square seen by a calibrated camera fits to about 0.1 px; a pose
  /// fitted to 2 px residuals means a bent print, wrong intrinsics or a mis-detected corner.
  double max_reprojection_rms_px = 1.5;
  /// When the board's dictionary finds nothing, look for markers of the other predefined
  /// dictionaries so that the reason can say "wrong dictionary" (costs one detection per
  /// dictionary, on the failure path only).
  bool diagnose_other_dictionaries = true;
};

/// What the detector found and the pose of the board's marker. Diagnostics are filled as far as the
/// detection got: the corners and pose of a marker that is found but too small or too oblique are
/// reported (with usable = false).
struct MarkerDetection {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool found = false;  ///< The board's marker (dictionary and id) was detected exactly once.
  /// corners_px holds the refined corners: found and, for kEdgeFit, its outline fit converged.
  /// The one-image pose's checks (viewing angle, reprojection) may still have failed.
  bool has_corners = false;
  bool usable = false;        ///< Found and within every limit of MarkerDetectionOptions.
  std::string reason;         ///< Why it is not usable; empty when it is.
  std::vector<int> ids_seen;  ///< All ids of the board's dictionary in the image, ascending.
  std::array<Eigen::Vector2d, 4> corners_px{};  ///< Refined corners, OpenCV order (see above).
  /// The marker pose from the colour image alone (IPPE for squares, refined by Levenberg-Marquardt
  /// on the corners' reprojection error), distortion from camera.yaml included. Metres.
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  double reprojection_rms_px = kNaN;  ///< RMS over the 8 corner coordinates of the pose above.
  /// The reprojection RMS of IPPE's other solution (the mirror pose tilted the other way) over
  /// that of its chosen one, both as IPPE gives them (unrefined): near 1 the colour image cannot
  /// tell the two tilts apart. calib/marker_pose_error.h's PredictMirrorTiltChance says how
  /// likely the wrong tilt is for a corner error.
  double ambiguity_ratio = kNaN;
  /// kEdgeFit's: the RMS of the outline fit's residuals (grey levels), and how far it moved the
  /// corners from cornerSubPix's (the largest, px). NaN for the other refinements.
  double edge_fit_residual_rms = kNaN;
  double edge_fit_shift_px = kNaN;
  double min_side_px = kNaN;        ///< The shortest of the four sides in the image.
  double viewing_angle_rad = kNaN;  ///< Between the marker normal and the ray to its centre.
};

/// Detects the board's marker in `color_rgb8` (CV_8UC3, RGB order, the camera's size) and estimates
/// X_CM from its corners. Degenerate but valid images (no marker, another id or dictionary, a marker
/// too small or too oblique, an edge fit that fails) come back with usable = false and the reason.
/// Throws std::invalid_argument for an image of the wrong type or size, invalid intrinsics, a
/// board whose dictionary OpenCV does not know, or kEdgeFit with intrinsics that have distortion.
MarkerDetection DetectMarker(const cv::Mat& color_rgb8, const CameraIntrinsics& camera,
                             const Board& board, const MarkerDetectionOptions& options = {});

/// DetectMarker's second half: the pose X_CM of the board's marker from its four corners (pixels,
/// OpenCV's order, see above) and every check of `options`, written into `detection` (corners_px,
/// X_CM, reprojection RMS, ambiguity ratio, side, viewing angle, usable, reason; found, ids_seen
/// untouched). DetectMarker calls it on the refined corners; the analytic sensor model of the fast
/// mode (sim/analytic_sensor.h) on projected corners plus noise, so that both solve the pose alike.
void EstimateMarkerPoseFromCorners(const std::array<Eigen::Vector2d, 4>& corners_px,
                                   const CameraIntrinsics& camera, const Board& board,
                                   const MarkerDetectionOptions& options,
                                   MarkerDetection* detection);

/// The planar pose ambiguity's other tilt of X_CM: the marker's normal reflected about the ray
/// from its centre to the camera, the centre kept. A square seen face-on is its own mirror; seen
/// at angle a from face-on its mirror is turned by 2 a.
Eigen::Isometry3d MirrorTilt(const Eigen::Isometry3d& X_CM);

/// The angle between the marker's normal (M's z) and the ray from the marker centre to the camera.
double ViewingAngleRad(const Eigen::Isometry3d& X_CM);

/// Why a pose seen at `viewing_angle_rad` is refused by `options` ("marker seen too obliquely:
/// ..."), or empty when it is not.
std::string WhyTooOblique(double viewing_angle_rad, const MarkerDetectionOptions& options);

/// Why a marker whose shortest side in the image is `min_side_px` is refused by `options`
/// ("marker too small to trust: ..."), or empty when it is not.
std::string WhyTooSmall(double min_side_px, const MarkerDetectionOptions& options);

/// OpenCV's predefined dictionary id (cv::aruco::PREDEFINED_DICTIONARY_NAME) for a name such as
/// "DICT_4X4_50". Throws std::invalid_argument for an unknown name, listing the known ones.
int ArucoDictionaryId(const std::string& name);

/// The names of OpenCV 4.6's predefined dictionaries, in enum order.
const std::vector<std::string>& ArucoDictionaryNames();

}  // namespace rigidcal::vision
