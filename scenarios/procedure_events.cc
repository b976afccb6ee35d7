#include "scenarios/procedure_events.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <sstream>

#include "calib/frames.h"
#include "dataset/dataset.h"

namespace rigidcal::scenarios {
namespace {

constexpr const char* kClockSentence =
    "UTC wall time of the guide's computer, seconds and nanoseconds since 1970-01-01 (ROS time's "
    "units and epoch): keep it synchronised with the robot's computer (NTP, chrony)";

std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string UtcText(std::int64_t sec, std::uint32_t nanosec) {
  const std::time_t t = static_cast<std::time_t>(sec);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", &utc);
  char micro[16];
  std::snprintf(micro, sizeof micro, ".%06uZ", nanosec / 1000);
  return std::string(date) + micro;
}

}  // namespace

std::string ProcedureStep::Label() const {
  if (capture >= 0) return arm + " capture " + std::to_string(capture);
  return arm + (dot > 0 ? " dot " + std::to_string(dot) : std::string(" above"));
}

std::string ProcedureStep::Instruction() const {
  if (capture == 0) {
    return "move the ECM to the calibration pose (procedure.ecm_calibration_jp), the board in "
           "view, hold it still and press Enter; keep it still for 1 s more";
  }
  if (capture > 0) {
    return "move the ECM to capture pose " + std::to_string(capture) +
           " (procedure.ecm_further_jp), the board in view, hold it still and press Enter; keep it "
           "still for 1 s more";
  }
  const std::string tip = arm == kEcm ? "the adapter's tip" : "the tip";
  // As `record` asks (rig/ros/ros_rig.h, InteractiveOperator).
  const std::string where =
      dot > 0 ? "on dot " + std::to_string(dot)
              : "on a point about 3 cm above the board's centre (any point above it)";
  return "place " + tip + " " + where +
         ", hold it still and press Enter; keep it still for 1 s more";
}

std::vector<ProcedureStep> ProcedureSteps(const rig::ros_backend::RecordConfig& config) {
  std::vector<ProcedureStep> steps;
  const int dots = config.board.dot_count();
  for (const rig::ros_backend::RosArmConfig& arm : config.arms) {
    for (int i = 1; i <= dots + 1; ++i) steps.push_back({arm.name, i <= dots ? i : 0, -1});
  }
  const int captures = 1 + static_cast<int>(config.ecm_further_jp.size());
  for (int j = 0; j < captures; ++j) steps.push_back({std::string(kEcm), 0, j});
  return steps;
}

std::string EventsYaml(const std::vector<std::pair<std::string, std::string>>& header,
                       const std::vector<ProcedureEvent>& events) {
  std::ostringstream out;
  out << "# The moments a person marked during the touching procedure (rigidcal guide), for\n"
         "# rigidcal import --events: each touch and capture is the bag's still window that holds\n"
         "# its stamp. scenarios/procedure_events.h.\n";
  for (const auto& [key, value] : header) out << key << ": " << Quoted(value) << "\n";
  out << "clock: " << Quoted(kClockSentence) << "\n";
  out << "events:\n";
  for (const ProcedureEvent& e : events) {
    out << "  - {step: " << Quoted(e.step) << ", sec: " << e.sec << ", nanosec: " << e.nanosec
        << ", utc: " << Quoted(UtcText(e.sec, e.nanosec)) << "}\n";
  }
  return out.str();
}

std::vector<ProcedureEvent> LoadEvents(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file))
    throw dataset::InputError(file, 0, "no such events file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw dataset::InputError(file, e.mark.line + 1, std::string("not YAML: ") + e.msg);
  }
  const YAML::Node list = root["events"];
  if (!root.IsMap() || !list || !list.IsSequence())
    throw dataset::InputError(file, 0, "no 'events' list (rigidcal guide writes one)");
  std::vector<ProcedureEvent> events;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const int line = entry.Mark().line + 1;
    const std::string which = "event " + std::to_string(i + 1);
    if (!entry.IsMap() || !entry["step"] || !entry["sec"] || !entry["nanosec"])
      throw dataset::InputError(file, line, which + ": needs step, sec and nanosec");
    ProcedureEvent e;
    try {
      e.step = entry["step"].as<std::string>();
      e.sec = entry["sec"].as<std::int64_t>();
      const auto nanosec = entry["nanosec"].as<std::int64_t>();
      if (nanosec < 0 || nanosec > 999999999)
        throw dataset::InputError(file, line,
                                  which + " (" + e.step + "): nanosec " + std::to_string(nanosec) +
                                      " is not in 0..999999999");
      e.nanosec = static_cast<std::uint32_t>(nanosec);
    } catch (const YAML::Exception&) {
      throw dataset::InputError(file, line,
                                which + ": step must be text, sec and nanosec whole numbers");
    }
    if (e.sec <= 0) throw dataset::InputError(file, line, which + " (" + e.step + "): sec <= 0");
    if (!events.empty() && e.stamp_s() < events.back().stamp_s()) {
      throw dataset::InputError(file, line,
                                which + " (" + e.step +
                                    ") is stamped before the event before it (" +
                                    events.back().step + ")");
    }
    events.push_back(e);
  }
  return events;
}

std::vector<std::string> WhyEventsDoNotMatch(const std::vector<ProcedureStep>& steps,
                                             const std::vector<ProcedureEvent>& events) {
  std::vector<std::string> reasons;
  std::map<std::string, int> order;  // step label: its index in the procedure
  for (size_t i = 0; i < steps.size(); ++i) order[steps[i].Label()] = static_cast<int>(i);
  std::map<std::string, int> seen;
  int previous = -1;
  for (const ProcedureEvent& e : events) {
    const auto found = order.find(e.step);
    if (found == order.end()) {
      reasons.push_back("event '" + e.step +
                        "': not a step of this procedure (the configuration's "
                        "arms, board and capture poses)");
      continue;
    }
    if (++seen[e.step] == 2) reasons.push_back("event '" + e.step + "': given more than once");
    if (found->second < previous) {
      reasons.push_back("event '" + e.step + "': after '" +
                        steps[static_cast<size_t>(previous)].Label() +
                        "', out of the procedure's order");
    }
    previous = std::max(previous, found->second);
  }
  std::string missing;
  for (const ProcedureStep& step : steps) {
    if (!seen.count(step.Label())) missing += (missing.empty() ? "" : ", ") + step.Label();
  }
  if (!missing.empty()) reasons.push_back("no event for " + missing);
  return reasons;
}

}  // namespace rigidcal::scenarios
