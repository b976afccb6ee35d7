#pragma once
// The dataset: the one interchange between the simulator, the hardware and the calibration
// (docs/dataset-format.md). A dataset is a folder:
//   dataset.yaml   format, version, arms, board, ECM adapter X_KA, camera file, provenance
//   touches.csv    arm,target,x,y,z,qx,qy,qz,qw      (measured_cp of the tip, metres, ROS
//   quaternion) captures.csv   id,ecm_*,color,depth,marker_*     (ECM measured_cp, image files,
//   marker pose X_CM) camera.yaml    intrinsics, ROS camera_calibration YAML truth.yaml     ground
//   truth, simulated datasets only
// Readers check everything and throw InputError naming the file, the line and what is wrong.

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/board.h"
#include "calib/camera_model.h"
#include "calib/charuco_target.h"
#include "dataset/outputs.h"
#include "dataset/stereo_camera.h"

namespace rigidcal::dataset {

inline constexpr const char* kFormatName = "rigidcal-dataset";
inline constexpr int kFormatVersion = 1;

/// Bad input: a file that is missing, malformed or inconsistent. `what()` reads
/// "FILE:LINE: MESSAGE" (LINE omitted when the problem is not on one line).
class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, int line, const std::string& message);
  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::filesystem::path file_;
  int line_;
};

/// One touch as the arm reported it: its tip's measured_cp in its own base frame.
struct Touch {
  std::string arm;
  int dot = 0;  ///< 1..n, or 0 for the point above the board ("above" in the file).
  Eigen::Isometry3d X_BTip = Eigen::Isometry3d::Identity();
  int line = 0;  ///< Line in touches.csv (1 is the header), for messages.
};

/// One camera capture.
struct Capture {
  int id = 0;
  Eigen::Isometry3d X_BkK = Eigen::Isometry3d::Identity();  ///< ECM measured_cp at the capture.
  std::string color_file;  ///< Relative to the dataset folder; empty when absent.
  std::string depth_file;
  /// A stereo dataset's right eye (captures.csv's `right` column), rectified with color_file,
  /// the left eye; empty when absent (an RGB-D dataset: color_file and depth_file).
  std::string right_file;
  std::optional<Eigen::Isometry3d> X_CM;  ///< An externally measured marker pose, when given.
  int line = 0;
};

/// One capture of the ChArUco session (the practitioner's AX = XB baseline): the ECM's
/// reading and the colour image of the target (charuco_captures.csv, docs/dataset-format.md).
struct CharucoCapture {
  int id = 0;
  Eigen::Isometry3d X_BkK = Eigen::Isometry3d::Identity();  ///< ECM measured_cp at the capture.
  std::string color_file;                 ///< Relative to the dataset folder; empty when absent.
  std::optional<Eigen::Isometry3d> X_CT;  ///< An externally measured target pose, when given.
  int line = 0;
};

/// Ground truth, present only in simulated datasets.
struct Truth {
  std::map<std::string, Eigen::Isometry3d> X_WB;  ///< Each arm's base in W.
  std::optional<Eigen::Isometry3d> X_WC;          ///< The camera in W at capture 0.
  std::optional<Eigen::Isometry3d> X_KC;          ///< The camera on the ECM tip.
};

/// Free-form provenance: generator, version, seed, noise settings with units, source revision.
/// Kept in file order as text, so that what the generator wrote is what the reader sees.
using Provenance = std::vector<std::pair<std::string, std::string>>;

struct Dataset {
  std::filesystem::path folder;
  int version = kFormatVersion;
  std::vector<std::string> arms;  ///< Of "PSM1", "PSM2", "ECM".
  Board board;
  Eigen::Isometry3d X_KA = Eigen::Isometry3d::Identity();  ///< ECM adapter tip on the ECM tip.
  /// The endoscope on the ECM when it was recorded (kinematics::EndoscopeTypeName: "straight",
  /// "30_up", "30_down"): it sets the tip frame K that the captures' ECM poses and X_KA are in.
  /// Absent when not recorded (the simulated cells are straight).
  std::optional<std::string> ecm_endoscope;
  std::string board_file;   ///< The board's own file, relative; empty when dataset.yaml holds it.
  std::string camera_file;  ///< Relative; empty when absent.
  std::optional<CameraIntrinsics> camera;
  /// A stereo camera's right eye (dataset.yaml's `camera_right: camera_right.yaml`,
  /// dataset/stereo_camera.h): its presence makes the dataset a stereo one, whose captures.csv
  /// has the `right` column and no depth images; `camera` is then the left eye, the frame C.
  std::string camera_right_file;
  std::optional<StereoRight> camera_right;
  Provenance provenance;
  std::vector<Touch> touches;     ///< In file order.
  std::vector<Capture> captures;  ///< Row 0 is the calibration pose.
  /// The ChArUco target and its session, when the dataset has one (dataset.yaml's charuco_target
  /// and charuco_captures.csv); independent of `captures` (the paper's protocol).
  std::optional<CharucoTarget> charuco_target;
  std::vector<CharucoCapture> charuco_captures;
  std::optional<Truth> truth;

  /// The touches of one arm, sorted by dot (1..n, then above); empty if the arm has none.
  std::vector<Touch> TouchesOf(const std::string& arm) const;
};

/// Reads and checks a dataset folder. Throws InputError for anything missing, malformed or
/// inconsistent: unknown arms, a touch set that is not dots 1..n plus one `above`, NaN or non-unit
/// quaternions, malformed CSV or YAML, image files that do not exist, captures without ids in
/// order.
Dataset ReadDataset(const std::filesystem::path& folder);

/// Every file a dataset was read from (dataset.yaml, the board file, touches.csv, captures.csv,
/// camera.yaml, truth.yaml, the images): the inputs a command must never write over.
std::vector<std::filesystem::path> DatasetFiles(const Dataset& dataset);

/// Writes the dataset's own files (dataset.yaml, touches.csv, captures.csv, camera.yaml,
/// truth.yaml) into an existing folder, normally a staging folder (dataset/outputs.h) that already
/// holds the images the captures name.
void WriteDatasetFiles(const Dataset& dataset, const std::filesystem::path& folder);

/// Writes a dataset folder as one step under the output policy (dataset/outputs.h): everything goes
/// to a staging sibling that then replaces `folder` (an existing folder is replaced only when it
/// holds nothing but a rigidcal output's files, or with `options.force`). Image files named by
/// captures must already be in `staged_images` (a folder whose `images/` is moved in), or be empty.
void WriteDataset(const Dataset& dataset, const std::filesystem::path& folder,
                  const std::optional<std::filesystem::path>& staged_images = std::nullopt,
                  const OutputOptions& options = {});

/// Reads camera.yaml (ROS camera_calibration format). Throws InputError.
CameraIntrinsics ReadCameraYaml(const std::filesystem::path& file);

/// Writes camera.yaml text (ROS camera_calibration format, with projection_matrix and an identity
/// rectification_matrix). `projection_tx` is the projection matrix's Tx, P(0, 3): 0 for a
/// monocular camera or a stereo pair's left eye, -fx B for its right eye (baseline B in metres).
std::string CameraYamlText(const CameraIntrinsics& camera, double projection_tx = 0);

/// Reads truth.yaml. Throws InputError.
Truth ReadTruth(const std::filesystem::path& file);

/// The text of truth.yaml for `truth`.
std::string TruthYamlText(const Truth& truth);

}  // namespace rigidcal::dataset
