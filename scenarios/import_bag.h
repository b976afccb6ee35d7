#pragma once
// `rigidcal import`: a recorded bag (ROS 1 bag or MCAP; bag/recording.h) of the touching procedure
// (rig/touching.h) turned into a dataset, offline, with nothing of rigidcal on the robot's
// computer. There is no person pressing Enter in a bag, so the touches and the captures are found
// in the arms' pose streams:
//   - a still window is a run of an arm's measured_cp readings none farther than
//     timing.still_position_m nor turned more than timing.still_rotation_rad from the run's mean,
//     of at least timing.still_min_samples readings covering timing.still_window_s from the
//     reading before the run (where the tip was last seen elsewhere) to the run's last: the same
//     thresholds as `record`'s still window (rig/ros/record_config.h), whose window for a tip
//     placed by hand starts when it asks, which may be in a stall of the publisher just after the
//     tip arrived;
//   - the procedure's order: PSM1's touches (dots 1..n, then the point above), then PSM2's, then
//     the ECM's (its adapter), then the ECM's m + 1 capture poses (capture 0 the calibration
//     pose). Each arm's windows are taken after the previous arm's last touch; the window in which
//     an arm rests from before then (or from the bag's start) until it first moves is not a touch.
//     Windows after the last ones needed (a PSM parked out of the camera's view) are not used;
//   - a touch is the mean pose over its whole window; a capture's ECM pose the mean over its
//     first still_window_s (what `record` averages after the ECM arrives), and its frame the first
//     colour and depth pair (the stereo endoscope's: left and right, rectified from each eye's
//     camera_info) stamped within camera.sync_tolerance_s of each other, both at or after
//     the reading that completed that window and inside the window, as `record` takes it
//     (Camera::capture_after). When the bag holds the ECM's move_jp commands (a commanded
//     procedure, `rosbag record -a`), a capture's window is `record`'s exactly, by the stamps
//     alone: it starts after the first measured_js reading at the goal of the motion's last
//     command (a motion: a run of commands less than still_window_s apart, the last run to end
//     inside or before the window) stamped one command period (timing.command_rate_hz) or more
//     after that command, and is complete at the
//     first measured_cp reading still_window_s or more after it; the same messages give the same
//     frame, byte for byte. Without them (an ECM moved by hand), the window starts at the first
//     still reading and is complete at the first reading still_window_s after it was received.
// Refused, with every reason (ImportRefused), and nothing written: a topic missing from the bag or
// silent (no message for longer than timing.topic_timeout_s while the procedure runs), readings
// all stamped 0 or all older than timing.arm_max_age_s / camera_max_age_s when recorded (the
// recorder's receipt time against the header stamp), fewer still windows than touches or
// captures (saying which are missing), a capture without a fresh frame inside its window.
// Clocks: header stamps throughout, as `record` uses them.
// Given the moments a person marked with `rigidcal guide` (scenarios/procedure_events.h), each
// touch and capture is instead the still window of its arm that holds its step's stamp, whatever
// other windows there are (a parked arm, a pause on the way); refused, naming the event, when the
// stamp falls in no still window of the bag or two steps' stamps in one window.

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bag/recording.h"
#include "calib/stereo_marker.h"
#include "dataset/dataset.h"
#include "rig/ros/record_config.h"
#include "rig/touching.h"
#include "scenarios/procedure_events.h"

namespace rigidcal::scenarios {

/// The bag's content could not give the procedure's touches and captures: every reason, each
/// naming the topic, the arm or the window.
class ImportRefused : public std::runtime_error {
 public:
  explicit ImportRefused(std::vector<std::string> reasons);
  const std::vector<std::string>& reasons() const { return reasons_; }

 private:
  std::vector<std::string> reasons_;
};

/// One still window of an arm's pose stream.
struct StillWindow {
  double start_s = 0, end_s = 0;  ///< Header stamps of its first and last readings.
  int first = 0, count = 0;       ///< Its readings: poses[first .. first + count - 1].
  /// The stamp of the reading that completes `record`'s window (see the top of this file; the
  /// last reading if the window is shorter by one interval).
  double complete_s = 0;
  int complete_count = 0;  ///< Readings from start_s to complete_s.
  Eigen::Isometry3d X_BTip_mean = Eigen::Isometry3d::Identity();  ///< Over the whole window.
  double max_position_spread_m = 0, max_rotation_spread_rad = 0;
};

/// The still windows of one pose stream (sorted by stamp), in time order, by the thresholds of
/// `timing` (see the top of this file). A run's readings cover still_window_s when their span plus
/// the stream's median reading interval reaches it (n readings at interval dt cover n dt).
std::vector<StillWindow> FindStillWindows(const std::vector<bag::StampedPose>& poses,
                                          const rig::ros_backend::RosTiming& timing);

/// The bag's touches and captures, found as the top of this file says (by the still windows in the
/// procedure's order, or, given `events`, by the windows that hold them: one event per step of
/// ProcedureSteps(config)); `log` gets the bag's first stamp and one line per window used (arm,
/// target, times from the bag's first stamp, readings). A stereo endoscope's recording
/// (config.camera.type stereo) gives each capture both eyes, rectified from their camera_info as
/// `record` rectifies them (vision/stereo_rectification.h; none when config.camera.rectified), and
/// the rectified pair in `stereo_pair` when given. Throws ImportRefused, also for a camera_info
/// whose calibration changes during the recording or a pair that is not a stereo calibration.
rig::TouchingRecord TouchingRecordOfBag(bag::BagReader& reader,
                                        const rig::ros_backend::RecordConfig& config,
                                        std::vector<std::string>* log = nullptr,
                                        const std::vector<ProcedureEvent>* events = nullptr,
                                        std::optional<RectifiedStereo>* stereo_pair = nullptr);

/// The whole job: reads the bags, finds the procedure, writes the captures' images into
/// `image_dir`/images/ and returns the dataset (its provenance: the generator, the bag files, the
/// topics with their types, the thresholds, the configuration file and the events file).
/// `config_file` and `events_file` are for the provenance only; `events` as TouchingRecordOfBag.
/// Throws ImportRefused, bag::BagError.
dataset::Dataset ImportBags(const std::vector<std::filesystem::path>& files,
                            const rig::ros_backend::RecordConfig& config,
                            const std::string& config_file, const std::filesystem::path& image_dir,
                            std::vector<std::string>* log = nullptr,
                            const std::vector<ProcedureEvent>* events = nullptr,
                            const std::string& events_file = "");

}  // namespace rigidcal::scenarios
