#pragma once
// The D435's systematic errors beyond its white noise (../shared/facts.md, "RealSense D435"; the
// knobs of NoiseConfig after color_noise_sigma, each documented in models/cell.yaml), in both the
// rendered mode (applied to a rendered frame before rgbd_noise.h's model) and the fast mode
// (analytic_sensor.h, through PipelinePoint and the true camera's projection).
//
//   depth ripple       a spatially correlated depth error field over the image: a sum of kRippleWaves
//                      plane waves with random directions, wave numbers and phases (random Fourier
//                      features), whose covariance is RMS^2 exp(-r^2 / (2 L^2)) over the unit's
//                      draws (r in colour pixels, L depth_ripple_length_px). Fixed per unit: drawn
//                      with the true cell, the same in every capture (a stereo pair's calibration
//                      residual does not change from one frame to the next; what does is
//                      depth_drift_mm).
//   edge fattening     the stereo matching window (depth_edge_window_px wide) straddling a depth
//                      step matches the nearer, textured side: a pixel within half a window of a
//                      pixel on the near side of a step (a 4-neighbour farther by more than
//                      kFatteningStep_m) takes that nearer depth. Before rgbd_noise.h's masks, which
//                      then work on the depth the sensor made (depth_edge_jump_mm unchanged).
//   depth drift        one depth offset per capture, drawn from the capture's stream
//                      (RandomStream::kDepthDrift), added to every valid pixel.
//   colour-to-depth    the aligned depth is registered to colour through a factory extrinsic that
//   extrinsic          is off: the point cloud the aligned depth gives is the true one moved by
//                      X_CD = (R, t), p_aligned = R p + t in C, fixed per unit. The rendered mode
//                      renders the depth pass from the view X_WC X_CD^-1 (Renderer::
//                      SetDepthViewOffset), which sees every point at X_CD p.
//   intrinsics         the true colour camera (what makes the pixels) is camera.yaml's (the
//                      nominal pinhole MuJoCo renders) with fx, fy, cx, cy off and a radial k1,
//                      fixed per unit. The rendered mode remaps the rendered frame onto the true
//                      camera's pixel grid (RemapToTrueCamera); the calibration is still given the
//                      nominal camera.
//
// Every knob at zero leaves a frame byte for byte as it was (each step is skipped), and draws
// nothing from any other stream: the unit's errors come from RandomStream::kCameraUnit, the drift
// from kDepthDrift.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <random>

#include "calib/camera_model.h"
#include "calib/error_theory.h"
#include "sim/config.h"
#include "sim/renderer.h"

namespace rigidcal::sim {

/// The ripple field's plane waves.
inline constexpr int kRippleWaves = 32;
/// A depth step, as edge fattening sees one: 4-neighbours this much apart (at 0.37 m a continuous
/// surface needs a slope of 68 degrees to part its neighbours by 1 mm).
inline constexpr double kFatteningStep_m = 1e-3;

/// One unit's systematic camera errors, drawn once per true cell.
struct CameraUnitError {
  /// The aligned depth's point cloud in C: p_aligned = X_CD p_true (identity: no error).
  Eigen::Isometry3d X_CD = Eigen::Isometry3d::Identity();
  bool extrinsic_error = false;
  /// The true colour camera; nominal plus the drawn errors (distortion [k1, 0, 0, 0, 0]).
  CameraIntrinsics nominal, true_camera;
  bool intrinsics_error = false;
  /// The ripple: RMS (metres) sqrt(2 / kRippleWaves) sum cos(k . (u, v) + phase).
  double ripple_rms_m = 0;
  std::array<Eigen::Vector2d, kRippleWaves> ripple_k{};  ///< Radians per pixel.
  std::array<double, kRippleWaves> ripple_phase{};

  bool any() const { return extrinsic_error || intrinsics_error || ripple_rms_m > 0; }
  /// The ripple's depth error at colour pixel (u, v), metres.
  double Ripple_m(double u, double v) const;
};

/// Draws a unit's errors from `rng` (a fixed number of draws whatever the knobs), for the nominal
/// camera `nominal` (camera.yaml's).
CameraUnitError DrawCameraUnitError(const NoiseConfig& noise, const CameraIntrinsics& nominal,
                                    std::mt19937_64& rng);

/// Draws one capture's depth offset (metres), of sd `sigma_m` (depth_drift_mm in metres), from the
/// drift stream: one normal draw whatever sigma_m.
double DrawDepthDrift(double sigma_m, std::mt19937_64& rng);

/// Remaps a frame rendered with the nominal pinhole onto the true camera's pixel grid: each true
/// pixel's ray (distortion removed) sampled in the rendered image, colour bilinearly, depth
/// bilinearly in 1/z where the four neighbours have data and nearest otherwise (1/z is linear
/// across a plane's image). Pixels whose ray leaves the rendered image get black and no depth.
void RemapToTrueCamera(const CameraUnitError& unit, RenderedFrame& frame);

/// Foreground fattening with a matching window `window_px` wide (0: nothing), as the header says.
void FattenDepthEdges(double window_px, RenderedFrame& frame);

/// Adds the ripple and the capture's drift to every pixel with depth.
void AddDepthErrors(const CameraUnitError& unit, double drift_m, RenderedFrame& frame);

/// The fast mode: where the pipeline's back-projection of the aligned depth puts the true surface
/// point p_C (in C): moved by the extrinsic error, seen at the true camera's pixel, its depth scaled
/// by 1 + scale_bias, the ripple there and the drift added, and back-projected with the nominal
/// camera. `pixel`, when given, receives the true pixel it is seen at.
Eigen::Vector3d PipelinePoint(const CameraUnitError& unit, const Eigen::Vector3d& p_C,
                              double scale_bias, double drift_m, Eigen::Vector2d* pixel = nullptr);

/// The true colour camera's pixel of p_C (z > 0).
Eigen::Vector2d ProjectWithTrueCamera(const CameraUnitError& unit, const Eigen::Vector3d& p_C);

/// The cell's camera error knobs in the error theory's units (calib/error_theory.h: metres,
/// radians, pixels), for its prediction of the paper's camera registration.
CameraErrorLevels CameraErrorLevelsOf(const NoiseConfig& noise);

}  // namespace rigidcal::sim
