#pragma once
// An analytic stand-in for the simulated cell: datasets made by plain geometry and Gaussian noise,
// with no rendering and no MuJoCo. It is named as a stand-in wherever it appears (the dataset's
// provenance says "analytic stand-in"); the MuJoCo cell in sim/ is the real harness. It serves the
// example dataset shipped in examples/ (`rigidcal synthesize`) and fast tests of the calibration
// job and the command line.
//
// The noise model (modelling choices, with facts.md figures where they exist):
//   touches      isotropic Gaussian on every recorded tip point, sigma per axis (facts.md: the
//                dVRK's tip error is about 1 mm mean; a hand-guided touch adds the operator's)
//   marker pose  Gaussian in the camera frame: position across the view, depth along it, tilt about
//                the image axes and roll about the optical axis (a small marker's 2-D pose is
//                weakest in depth and tilt, method.md Step 2.2)
//   ECM reading  Gaussian on the reported measured_cp at each capture, position and rotation

#include <cstdint>
#include <numbers>

#include "calib/board.h"
#include "dataset/dataset.h"

namespace rigidcal::scenarios {

struct SyntheticNoise {
  double touch_sigma_m = 0.5e-3;
  double marker_lateral_sigma_m = 0.1e-3;
  double marker_depth_sigma_m = 1.0e-3;
  double marker_tilt_sigma_rad = 0.5 * std::numbers::pi / 180;
  double marker_roll_sigma_rad = 0.1 * std::numbers::pi / 180;
  double ecm_position_sigma_m = 0.1e-3;
  double ecm_rotation_sigma_rad = 0.02 * std::numbers::pi / 180;

  /// Every knob at zero: exact data.
  static SyntheticNoise None() { return {0, 0, 0, 0, 0, 0, 0}; }
};

struct SyntheticCellConfig {
  Board board;
  SyntheticNoise noise;
  int ecm_motions = 4;                                  ///< Captures after capture 0.
  double ecm_motion_rad = 10 * std::numbers::pi / 180;  ///< Joint excursion per motion.
};

/// A complete dataset (dataset.yaml, touches, captures with marker poses, camera.yaml, truth) of
/// PSM1, PSM2 and the ECM, reproducible from `seed` (the same seed gives the same bytes with the
/// same standard library).
dataset::Dataset MakeSyntheticDataset(const SyntheticCellConfig& config, std::uint64_t seed);

}  // namespace rigidcal::scenarios
