#pragma once
// The analytic sensor model of the fast mode: a STAND-IN for rendering the D435 and
// running the vision pipeline on its images. Camera measurements are drawn from the true geometry
// (the marker, the ring, PSM1's tip sphere, seen from the camera's true pose), projected with the
// camera's intrinsics, plus the configured noise carried through to what the pipeline measures:
//
//   colour-only marker pose   the true corners projected, plus the rendered pipeline's measured
//                             corner localisation error (an inward bias, a tangential error that
//                             follows the marker's turn against the pixel grid, and a per-corner
//                             residual: RenderedCornerError), plus Gaussian corner noise of
//                             corner_sigma_px from the colour noise, solved exactly as vision/ does
//                             (OpenCV IPPE_SQUARE, Levenberg-Marquardt refinement, the same limits:
//                             vision::EstimateMarkerPoseFromCorners)
//   depth-plane marker pose   method.md Step 2.2 on the board plane as the depth would give it:
//                             every back-projected point is scaled by (1 + depth_scale_bias), so
//                             the plane's point moves along its ray by the bias and its normal is
//                             unchanged; the least-squares plane's offset and tilt carry the white
//                             reading noise (stereo RMS and quantisation) over the board region's
//                             pixels; then vision::AlignPoseOnPlane, as the pipeline
//   colour-range marker pose  the same plane's normal through the colour pose's centre
//   ring, tip-sphere centres  the surface as the biased depth sees it (scaled by 1 + bias about the
//                             camera), the centre at the object's known offset behind it, plus the
//                             fit's white noise over the object's pixels
//
// Visibility as the pipeline reports it: a marker, ring or sphere behind the camera or outside the
// image is "not found" with the reason; so is a board region with too little valid depth (nearer
// than the D435's minimum range).
//
// What it leaves out (docs/fast-mode.md measures it): the renderer's own depth floor (MuJoCo's
// multisampled depth read off the pixel centre, the print's thickness), the corner error's finer
// dependence on the sub-pixel phase and the apparent size (drawn as a residual instead),
// per-pixel invalidation at grazing incidence and at depth edges and the matching window's
// foreground fattening (KnobsWithoutEffectInAnalyticMode), occlusion by the arms, and the spatial
// correlation of the white noise. The camera unit's systematic errors (sim/camera_error.h: the
// depth ripple, the drift, the colour-to-depth extrinsic, the true intrinsics) it does model: the
// corners through the true camera, every depth point through sim::PipelinePoint, the board plane
// a least-squares fit to the region's points so moved.
//
// Frames (calib/frames.h): C the camera's optical frame (OpenCV axes), M the marker, W the board.
// Metres, radians, pixels.

#include <Eigen/Geometry>
#include <array>
#include <random>
#include <string>
#include <vector>

#include "calib/board.h"
#include "calib/camera_model.h"
#include "sim/camera_error.h"
#include "sim/config.h"

namespace rigidcal::sim {

/// The sensor model's parameters, each derived from NoiseConfig and CameraConfig
/// (AnalyticSensorModelOf says how).
struct AnalyticSensorModel {
  CameraIntrinsics camera;  ///< The colour camera (depth aligned to it): pinhole, no distortion.
  Board board;              ///< The nominal board, as the pipeline knows it.
  /// The marker's side as printed (TrueBoardOf with NoiseConfig::board_print_scale): the true
  /// corners are this square's, the pose is solved with board.marker_size_m. Metres.
  double true_marker_size_m = 0.03;
  /// ArUco corner localisation noise from the colour noise, 1 sigma per image coordinate, pixels.
  double corner_sigma_px = 0;
  /// The rendered pipeline's corner localisation error (RenderedCornerError): OpenCV's
  /// cornerSubPix on MuJoCo's anti-aliased marker edges, measured once on rendered frames
  /// (sim/tools/corner_error.cc, docs/fast-mode.md: 1260 corners of 315 views, seeds 1..40 of the
  /// default cell, each with the procedure's 5 captures and 5 further views, colour noise off).
  /// The rendered mode's reference; a real camera has its own corner error of this kind. It is a
  /// property of the renderer and OpenCV, not of a noise knob: present at NoiseConfig::Zero() too
  /// (as in the rendered mode). Pixels.
  double corner_inward_bias_px = 0.122;     ///< b: mean, along the bisector, inwards.
  double corner_inward_sd_px = 0.079;       ///< The inward residual's sd per corner.
  double corner_turn_amplitude_px = 0.204;  ///< a: the tangential error -a sin(4 theta).
  double corner_tangential_sd_px = 0.097;   ///< The tangential residual's sd per corner.
  /// Relative depth scale error (NoiseConfig::depth_scale_bias).
  double depth_scale_bias = 0;
  /// Stereo RMS_z = Z^2 s / (f B) at 1 m (the coefficient of Z^2), metres^-1.
  double depth_stereo_rms_per_m2 = 0;
  /// The depth stream's step where the camera registration reads it, the dataset's 16UC1 images:
  /// their 1 mm, or the configured quantisation if coarser.
  double depth_step_m = 1e-3;
  /// The step where the finders read it, the benchmark's in-memory frames (rig::RgbdFrame::depth_m):
  /// the configured quantisation alone (0: none).
  double finder_depth_step_m = 1e-3;
  /// Z_min = f B / disparity search (0 = none), metres.
  double min_range_m = 0;
  /// The board region of the depth alignment: within this radius of the marker centre
  /// (vision::AlignmentOptions: dot radius + 5 mm).
  double region_radius_m = 0.055;
  /// The alignment's limits (vision::AlignmentOptions' defaults).
  double min_valid_fraction = 0.5;
  int min_points = 500;
  double max_correction_fraction = 0.05;
  /// The ring (outer and tube diameters) and PSM1's tip sphere radius, as the finders know them.
  double ring_outer_diameter_m = 0.015, ring_tube_diameter_m = 0.003;
  double tip_sphere_radius_m = 0.003;
  /// The camera unit's systematic errors (sim/camera_error.h): the cell's, which the caller sets
  /// from TrueCell::camera_error() (AnalyticSensorModelOf leaves none). With any, the corners are
  /// projected with the true camera and every depth point goes through PipelinePoint.
  CameraUnitError camera_error;
  /// The depth drift per capture, 1 sigma (NoiseConfig::depth_drift_mm), metres.
  double depth_drift_sigma_m = 0;

  /// The RMS of one depth reading at depth z_m: stereo noise and the step's uniform rounding
  /// (q / sqrt(12)), independent, in quadrature.
  double DepthReadingRms_m(double z_m) const;
  /// The same with the finders' step (finder_depth_step_m).
  double FinderDepthReadingRms_m(double z_m) const;
};

/// The model of a configuration:
///   corner_sigma_px = k sigma_gray sqrt(blur_px / edge_px) / contrast, the Cramer-Rao bound of a
///   blurred step edge's position scaled by cornerSubPix's measured efficiency (the .cc derives
///   and calibrates each factor against the rendered cell); depth terms straight from NoiseConfig.
AnalyticSensorModel AnalyticSensorModelOf(const SimulationConfig& config);

/// The frame of corner k of a marker's image corners (OpenCV's order, pixels): `inward` the unit
/// bisector of its two edges, towards the marker's inside; `tangential` that turned +90 degrees in
/// the image (x right, y down), which points the same way round the outline at all four corners;
/// `grid_turn_rad` the angle of the edge from corner k to k + 1 against the pixel grid, reduced to
/// (-pi/4, pi/4].
struct CornerFrame {
  Eigen::Vector2d inward = Eigen::Vector2d::Zero(), tangential = Eigen::Vector2d::Zero();
  double grid_turn_rad = 0;
};
CornerFrame CornerFrameOf(const std::array<Eigen::Vector2d, 4>& corners_px, int k);

/// The rendered pipeline's corner localisation error at corner k of the true projected corners,
/// detected minus true (pixels), given two standard normals for its residual:
///   e_k = (b + s_in g_in) inward_k + (-a sin(4 theta_k) + s_tan g_tan) tangential_k,
/// b, s_in, a, s_tan the model's corner_* terms, theta_k the corner's grid turn (CornerFrameOf).
/// The residuals are drawn independently per corner and per view: their measured correlation
/// between the corners of a view is at most +0.10 and between views at most +0.06.
Eigen::Vector2d RenderedCornerError(const AnalyticSensorModel& model,
                                    const std::array<Eigen::Vector2d, 4>& true_corners_px, int k,
                                    double g_inward, double g_tangential);

/// The NoiseConfig knobs that act only in the rendered mode, by name (as in models/cell.yaml), so
/// that a sweep over one of them in the fast mode can warn that it changes nothing.
std::vector<std::string> KnobsWithoutEffectInAnalyticMode();

/// One marker pose as a camera method measures it.
struct AnalyticMarkerPose {
  bool usable = false;
  std::string reason;  ///< Why not usable, in the pipeline's words; empty when usable.
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
};

/// The three marker poses of one capture, drawn together as the pipeline measures them in one pass
/// (one set of corners, one plane fit), and what the pipeline would report beside them.
struct AnalyticMarkerObservation {
  AnalyticMarkerPose colour_only;   ///< Step 2.1 alone (AX = XB's input).
  AnalyticMarkerPose depth_plane;   ///< Step 2.2, the paper's (camera method rigidcal).
  AnalyticMarkerPose colour_range;  ///< Step 2.2's normal, the colour range.
  bool marker_found = false;
  std::array<Eigen::Vector2d, 4> corners_px{};  ///< With their noise.
  double reprojection_rms_px = 0, min_side_px = 0, viewing_angle_rad = 0;
  int region_pixels = 0;                ///< The board region's pixels in the image (estimated).
  double valid_fraction = 0;            ///< Of them, with depth.
  double expected_rms_m = 0;            ///< DepthReadingRms_m at the marker's depth.
  double correction_translation_m = 0;  ///< |depth-plane centre - colour centre|.
};

/// Draws the marker's measurements at a capture where the marker truly is at X_CM_true (its frame
/// M; the board plane is M's x-y plane). Draws a fixed number of values from `rng` whatever the
/// outcome, so that one capture's visibility does not shift the next capture's noise.
/// `drift_m` is the capture's depth drift (sim::DrawDepthDrift, from its own stream).
AnalyticMarkerObservation ObserveMarker(const AnalyticSensorModel& model,
                                        const Eigen::Isometry3d& X_CM_true, std::mt19937_64& rng,
                                        double drift_m = 0);

/// A centre measured by a finder.
struct AnalyticPoint {
  bool found = false;
  std::string reason;                               ///< Why not found; empty when found.
  Eigen::Vector3d p_C = Eigen::Vector3d::Zero();    ///< Metres, in C.
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< The true centre's projection.
  int points = 0;  ///< The pixels the finder would fit (estimated from the projected area).
};

/// The ring finder (vision/object_finders.h FindRing): the ring's centre p_C_true lies half a tube above
/// the board, whose normal towards the camera is n_C. The biased depth scales the board and the
/// ring's surface about the camera; the fit keeps the known half-tube offset from the plane.
/// Draws a fixed number of values from `rng`.
AnalyticPoint ObserveRingCentre(const AnalyticSensorModel& model, const Eigen::Vector3d& p_C_true,
                                const Eigen::Vector3d& n_C, std::mt19937_64& rng,
                                double drift_m = 0);

/// The tip-marker finder (FindTipMarker): the sphere's near surface as the biased depth sees it and
/// its centre one radius behind it, along the ray. Draws a fixed number of values from `rng`.
AnalyticPoint ObserveSphereCentre(const AnalyticSensorModel& model, const Eigen::Vector3d& p_C_true,
                                  std::mt19937_64& rng, double drift_m = 0);

}  // namespace rigidcal::sim
