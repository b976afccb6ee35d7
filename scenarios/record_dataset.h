#pragma once
// A touching record (rig/touching.h) as a dataset: the one place that turns a run of the touching
// procedure into dataset rows and image files, for every source of records (the simulator's
// `rigidcal simulate`, the ROS backend's `rigidcal record`, a recorded bag's import).
//
//   DatasetHeader header;                  // what the source knows of its cell
//   header.arms = {"PSM1", "PSM2", "ECM"};
//   ...
//   dataset::Dataset dataset = DatasetOfRecord(record, header, staging_dir);
//   dataset::WriteDatasetFiles(dataset, staging_dir);

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "calib/board.h"
#include "calib/camera_model.h"
#include "calib/charuco_target.h"
#include "dataset/dataset.h"
#include "rig/rig.h"
#include "rig/touching.h"
#include "vision/images.h"

namespace rigidcal::scenarios {

/// What a dataset says of its cell besides the record itself.
struct DatasetHeader {
  std::vector<std::string> arms;  ///< Of "PSM1", "PSM2", "ECM", in the order the file lists them.
  Board board;
  /// The ECM adapter's tip A in the ECM tip frame K, as designed: what the calibration knows.
  Eigen::Isometry3d X_KA = Eigen::Isometry3d::Identity();
  /// The endoscope type the ECM's poses are reported for (kinematics::EndoscopeTypeName); empty
  /// where the source does not say (the simulator's straight ECM).
  std::optional<std::string> ecm_endoscope;
  CameraIntrinsics camera;
  /// A stereo camera's right eye (dataset/stereo_camera.h; `camera` is then the left): the
  /// captures' frames carry both eyes (rig::RgbdFrame::right_rgb) and no depth.
  std::optional<dataset::StereoRight> camera_right;
  dataset::Provenance provenance;
};

/// The dataset of `record`: the header's fields, a touch row per recorded touch (arm, dot, the
/// arm's measured_cp) and a capture row per recorded capture (id, the ECM's measured_cp). With a
/// non-empty `image_dir`, each capture's frame is written to image_dir/ImageName("color", id) and
/// image_dir/ImageName("depth", id) (a stereo frame: its eyes to ImageName("color", id) and
/// ImageName("right", id)), and its row names them (relative to image_dir); with an empty
/// one (a source whose captures hold no pixels) no file is written and no image named.
dataset::Dataset DatasetOfRecord(const rig::TouchingRecord& record, const DatasetHeader& header,
                                 const std::filesystem::path& image_dir);

/// One capture of the ChArUco session (the practitioner's AX = XB baseline): the ECM's measured_cp
/// once it was still at the pose, and the frame taken there (its colour image is what is kept).
struct CharucoFrame {
  Eigen::Isometry3d X_BkK = Eigen::Isometry3d::Identity();
  rig::RgbdFrame frame;
};

/// Adds a ChArUco session to `dataset`, for every source that records one (`rigidcal simulate`,
/// `rigidcal record`): the target's geometry (dataset.yaml's charuco_target) and a
/// charuco_captures.csv row per frame, ids 0.., each frame's colour image written to
/// image_dir/ImageName("charuco", id) and named in its row. No frames: nothing added (no session).
void AddCharucoSession(const CharucoTarget& target, const std::vector<CharucoFrame>& session,
                       const std::filesystem::path& image_dir, dataset::Dataset* dataset);

/// A capture's image file, relative to the dataset folder: "images/KIND_NNN.png".
std::string ImageName(std::string_view kind, int id);

/// A rig's frame as vision's images: views of its buffers (no copy; valid while `frame` lives and
/// is not changed). A buffer whose size does not match the intrinsics gives an empty image, which
/// vision's checks name.
vision::RgbdImages ImagesOf(const rig::RgbdFrame& frame);

/// A view (no copy) of a stereo frame's right eye, rgb8 CV_8UC3; empty when the frame has none.
cv::Mat RightEyeOf(const rig::RgbdFrame& frame);

/// A frame in the dataset's image conventions: rgb8 as a PNG, depth as a 16-bit PNG in millimetres
/// (vision/images.h's writers, the one place that encodes the project's images).
void WriteRgbdFrame(const rig::RgbdFrame& frame, const std::filesystem::path& color_file,
                    const std::filesystem::path& depth_file);
/// A stereo frame's two eyes: the left (`rgb`) and the right (`right_rgb`), each rgb8 as a PNG.
void WriteStereoFrame(const rig::RgbdFrame& frame, const std::filesystem::path& left_file,
                      const std::filesystem::path& right_file);
/// The colour image alone (the ChArUco session's captures).
void WriteColorFrame(const rig::RgbdFrame& frame, const std::filesystem::path& color_file);

}  // namespace rigidcal::scenarios
