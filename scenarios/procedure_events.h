#pragma once
// The touching procedure as marked by a person: `rigidcal guide` prints the procedure's steps
// (ProcedureSteps) and stamps each Enter, and `rigidcal import --events` takes each touch and each
// capture from the still window of the bag that holds its step's stamp (scenarios/import_bag.h),
// rather than the still windows in order. A pause elsewhere (a parked arm, a hand resting on the
// way) is then not a touch.
//
// Clock: an event's stamp is the wall clock of the computer the guide runs on, as UTC seconds and
// nanoseconds since 1970-01-01: the units and the epoch of ROS time (ros::Time, builtin_interfaces
// Time) off simulation, which the dVRK and the RealSense stamp their headers with. The guide's
// computer and the robot's must therefore keep the same clock (the guide run on the robot's
// computer, or both synchronised by NTP or chrony, as the bag's own stamps already need): an event
// must fall inside its still window, which is refused otherwise, so an offset of more than a
// fraction of the window (0.5 s) is caught, not absorbed.
//
// events.yaml:
//   generator: rigidcal guide       (and version, source_revision, date_utc, config_file)
//   clock: ...                      (the sentence above, for the reader of the file)
//   events:
//     - {step: PSM1 dot 1, sec: 1765930000, nanosec: 123456789, utc: "2025-12-17T00:06:40.123456Z"}
//     ...
// one event per step, in the procedure's order (utc is for people; sec and nanosec are read).

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rig/ros/record_config.h"

namespace rigidcal::scenarios {

/// One step of the procedure: a touch (dot 1..n, or 0 for the point above) or a capture pose.
struct ProcedureStep {
  std::string arm;   ///< "PSM1", "PSM2", "ECM".
  int dot = 0;       ///< 1..n: a dot; 0: the point above (touches only).
  int capture = -1;  ///< 0..m for the ECM's capture poses (0 the calibration pose); -1: a touch.
  /// "PSM1 dot 1", "PSM1 above", "ECM capture 0": the step's name in events.yaml and messages.
  std::string Label() const;
  /// What the person does, one line (printed by the guide).
  std::string Instruction() const;
};

/// The procedure's steps in the order `record` and `import` take them: each arm of config.arms
/// (PSM1, PSM2, ECM) touching dots 1..n and then the point above, then the ECM's 1 + m capture
/// poses (procedure.ecm_calibration_jp, ecm_further_jp).
std::vector<ProcedureStep> ProcedureSteps(const rig::ros_backend::RecordConfig& config);

/// A marked moment: the step and when its Enter was pressed (UTC, seconds since the Unix epoch).
struct ProcedureEvent {
  std::string step;  ///< ProcedureStep::Label().
  std::int64_t sec = 0;
  std::uint32_t nanosec = 0;
  double stamp_s() const { return static_cast<double>(sec) + 1e-9 * nanosec; }
};

/// events.yaml's text: `header` (key, value pairs: the provenance) then the clock's sentence and
/// the events.
std::string EventsYaml(const std::vector<std::pair<std::string, std::string>>& header,
                       const std::vector<ProcedureEvent>& events);

/// Reads events.yaml. Throws dataset::InputError naming the file (and the event) for a missing
/// file, a missing or malformed key, nanosec beyond 999999999, or stamps that go back in time.
std::vector<ProcedureEvent> LoadEvents(const std::filesystem::path& file);

/// The events of `steps`, in order, by name: a reason for each step without an event, each event
/// of no step or given twice, and events out of the procedure's order; empty when they match.
std::vector<std::string> WhyEventsDoNotMatch(const std::vector<ProcedureStep>& steps,
                                             const std::vector<ProcedureEvent>& events);

}  // namespace rigidcal::scenarios
