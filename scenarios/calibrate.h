#pragma once
// The calibration job (`rigidcal calibrate`): every method of ../shared/method.md run on one
// dataset, with each estimate's diagnostics. Library code: it returns what it found, the command line
// decides what to print and whether to write.

#include <optional>
#include <string>
#include <vector>

#include "dataset/calibration_file.h"
#include "dataset/dataset.h"

namespace rigidcal::scenarios {

/// Arm registration methods: the paper's construction and the all-dots variant.
inline constexpr const char* kArmMethodDotOne = "rigidcal";
inline constexpr const char* kArmMethodProcrustes = "rigidcal_procrustes";

/// Hand-eye methods, in table order: the paper's chain through each arm method, the project's
/// Tsai-Lenz, then OpenCV 4.6's solvers.
const std::vector<std::string>& HandEyeMethods();

struct CalibrateOptions {
  std::string arm_method = kArmMethodDotOne;  ///< Whose estimate becomes each arm's X_WB.
};

/// Where the camera's marker poses come from. The dataset's captures.csv may give them directly;
/// with images, the image pipeline measures them (issue 4).
struct MarkerPoses {
  /// The marker pose used for the paper's camera registration at capture 0 (depth-aligned when
  /// images are available), and its source in words.
  std::optional<Eigen::Isometry3d> X_CM_calibration;
  std::string source;
  dataset::Diagnostics diagnostics;
  std::string reason;  ///< Why there is no usable pose at capture 0, when there is none.
  /// For AX = XB: one marker pose per capture (colour only, as those methods are used in practice).
  std::vector<std::optional<Eigen::Isometry3d>> X_CM_per_capture;
};

/// The marker poses given in captures.csv.
MarkerPoses MarkerPosesFromCaptures(const dataset::Dataset& dataset);

struct CalibrationOutcome {
  dataset::CalibrationFile file;
  /// What makes the calibration unusable (the selected arm method on some arm, the camera, a
  /// degenerate AX = XB data set); empty when the result may be used and written.
  std::vector<std::string> failures;
};

/// Runs every method on the dataset. Throws std::invalid_argument for an unknown arm method.
CalibrationOutcome Calibrate(const dataset::Dataset& dataset, const MarkerPoses& marker_poses,
                             const CalibrateOptions& options);

}  // namespace rigidcal::scenarios
