#pragma once
// Exports of a calibration into the formats real users load (`rigidcal export`):
//   dvrk-2.4     dVRK system JSON, per arm "base_frame": {"reference_frame", "transform": 4x4}
//   dvrk-2.3     the same with the older keys "base-frame": {"reference-frame", "transform"}
//   suj-fixed    suj-fixed.json: {"arms": [{"name": "PSM1", "measured_cp": 4x4}, ...]}
//   easy-handeye easy_handeye-style YAML of the camera on the ECM tip (eye on hand)
//   camera-info  a ROS sensor_msgs/CameraInfo as YAML, from the dataset's camera.yaml
// Matrices are 4 x 4 row-major in metres (../shared/facts.md, "dVRK software interfaces").

#include <optional>
#include <string>
#include <vector>

#include "calib/camera_model.h"
#include "dataset/calibration_file.h"

namespace rigidcal::scenarios {

/// The export format names, as `--format` takes them.
const std::vector<std::string>& ExportFormats();

/// Which frame the arms' base frames are expressed in.
enum class ExportReference {
  kBoard,  ///< W: X_WB as calibrated
  kEcm,    ///< the ECM's base Bk: X_BkB = inverse(X_WBk) X_WB (the ECM itself is then omitted)
};

struct ExportOptions {
  std::string format;
  ExportReference reference = ExportReference::kBoard;
  std::string reference_frame_name = "board";  ///< Written as the dVRK's reference_frame.
  std::string hand_eye_method = "rigidcal";    ///< Whose X_KC easy-handeye exports.
  std::optional<CameraIntrinsics> camera;      ///< Needed by camera-info.
};

/// The text of the export. Throws std::invalid_argument naming what is missing: an unknown format,
/// an arm or method without a usable estimate, no ECM for --relative-to ecm, no camera for
/// camera-info.
std::string ExportCalibration(const dataset::CalibrationFile& calibration, const ExportOptions& options);

}  // namespace rigidcal::scenarios
