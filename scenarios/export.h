#pragma once
// Exports of a calibration into the formats real users load (`rigidcal export`; docs/exports.md),
// each by the rules of the loader that reads it (../shared/facts.md, "Loading results into a
// dVRK"):
//   dvrk-2.4      fragment: per arm "base_frame": {"reference_frame", "transform": 4x4}, to paste
//   dvrk-2.3      the same with the older keys "base-frame": {"reference-frame", "transform"}
//                 (with a lab's own system / console file: scenarios/dvrk_config.h patches it)
//   suj-fixed     suj-fixed.json: exactly ECM, PSM1, PSM2, PSM3, each {"name", "measured_cp": 4x4}
//   easy-handeye  easy_handeye (ROS 1) YAML of the camera on the ECM tip (eye on hand): only the
//                 parameters HandeyeCalibrationParameters(**parameters) accepts
//   easy-handeye2 easy_handeye2 (ROS 2) .calib: the HandeyeCalibration message as YAML
//   camera-info   the camera_calibration_parsers YAML a camera_info_url loads
// Matrices are 4 x 4 row-major in metres.

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calib/camera_model.h"
#include "dataset/calibration_file.h"
#include "scenarios/dvrk_config.h"

namespace rigidcal::scenarios {

/// The export format names, as `--format` takes them.
const std::vector<std::string>& ExportFormats();

/// Which frame the arms' base frames are expressed in.
enum class ExportReference {
  kBoard,   ///< W: X_WB as calibrated
  kEcm,     ///< the ECM's base Bk: X_BkB = inverse(X_WBk) X_WB (the ECM's own is the identity)
  kCamera,  ///< the camera at capture 0 (a camera that does not move): inverse(X_WC X_C?) X_WB
};

/// The axes a camera frame is given in.
enum class CameraConvention {
  kOpenCv,  ///< C: x right, y down, z forward (the optical frame; calib/frames.h)
  kIsi,     ///< I: the dVRK's (Intuitive Surgical's) camera frame, x left, y up, z away from the
            ///< viewer
};

/// The ISI camera frame I in the OpenCV optical frame C: the rotation diag(-1, -1, 1) (a half turn
/// about the optical axis), no translation (facts.md, "Stereo endoscopes"). X_KI = X_KC * X_CI.
Eigen::Isometry3d X_CI();

/// The frame that `convention` names, in the OpenCV optical frame: identity or X_CI().
Eigen::Isometry3d CameraAxesInOpenCv(CameraConvention convention);

/// A camera calibration as sensor_msgs/CameraInfo holds it (K, D, R, P), so that a stereo
/// calibration's rectification R and projection P (with the right camera's Tx = -fx B) survive.
struct RosCameraCalibration {
  std::string camera_name = "camera";
  int width = 0, height = 0;  ///< Pixels.
  std::string distortion_model = "plumb_bob";
  std::vector<double> D;       ///< As many as the model has (plumb_bob: 5).
  std::array<double, 9> K{};   ///< 3 x 3 row-major, pixels.
  std::array<double, 9> R{};   ///< 3 x 3 row-major rectification rotation.
  std::array<double, 12> P{};  ///< 3 x 4 row-major projection, pixels (P[3] = Tx).
};

/// The calibration of a camera known only by its intrinsics: R = I, P = [K | 0].
RosCameraCalibration RosCameraCalibrationOf(const CameraIntrinsics& camera);

/// Reads a camera calibration from either layout: the camera_calibration YAML (image_width,
/// image_height, camera_name, camera_matrix {rows, cols, data}, distortion_model,
/// distortion_coefficients, rectification_matrix, projection_matrix; the dataset's camera.yaml) or
/// a sensor_msgs/CameraInfo message as `rostopic echo` / `ros2 topic echo` print it (width, height,
/// distortion_model, D, K, R, P, or lower case d, k, r, p). Without R and P (a hand-written
/// file), R = I and P = [K | 0]. Throws dataset::InputError naming the file, line and key.
RosCameraCalibration ReadRosCameraCalibration(const std::filesystem::path& file);

struct ExportOptions {
  std::string format;
  ExportReference reference = ExportReference::kBoard;
  std::string reference_frame_name = "board";  ///< Written as the dVRK's reference_frame.
  std::string hand_eye_method = "rigidcal";    ///< Whose X_KC easy-handeye(2) exports.
  /// The camera axes of easy-handeye(2)'s transform and of kCamera's reference frame.
  CameraConvention camera_convention = CameraConvention::kOpenCv;
  /// easy_handeye's namespace (its file name) and easy_handeye2's name.
  std::string calibration_name = "rigidcal_eye_on_hand";
  std::string robot_base_frame = "ECM_base";  ///< easy-handeye(2): the tf frames named.
  std::string robot_effector_frame = "ECM";
  std::string tracking_base_frame;  ///< Empty: camera_color_optical_frame (OpenCV) or camera_isi.
  std::string tracking_marker_frame = "aruco_marker";
  std::optional<RosCameraCalibration> camera;  ///< Needed by camera-info.
};

/// Each calibrated arm's base frame in the reference frame (ExportReference), in the calibration's
/// arm order: X_WB, X_BkB, or X_RB with R the capture-0 camera in `convention`'s axes. Throws
/// std::invalid_argument for an arm without a usable estimate, no ECM for kEcm, no usable camera
/// registration for kCamera.
std::vector<DvrkArmFrame> ExportBaseFrames(const dataset::CalibrationFile& calibration,
                                           ExportReference reference,
                                           CameraConvention convention = CameraConvention::kIsi);

/// The text of the export. Throws std::invalid_argument naming what is missing: an unknown format,
/// an arm or method without a usable estimate, no ECM for --relative-to ecm, no camera for
/// camera-info.
std::string ExportCalibration(const dataset::CalibrationFile& calibration,
                              const ExportOptions& options);

}  // namespace rigidcal::scenarios
