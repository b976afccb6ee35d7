// `rigidcal guide [--config FILE] --out events.yaml`: the touching procedure printed step by step
// for the person at the robot while the lab's own recorder runs (rosbag record, ros2 bag record),
// and a stamp per Enter written to events.yaml for `rigidcal import --events`
// (scenarios/procedure_events.h). It reads nothing but the configuration and the keyboard, and
// talks to no robot, so it runs on any computer whose clock is the robot's. Written atomically at
// the end: input that ends before the last step leaves nothing.
#include <chrono>
#include <iostream>
#include <string>

#include "calib/version.h"
#include "cli/commands.h"
#include "dataset/files.h"
#include "rig/ros/record_config.h"
#include "scenarios/procedure_events.h"
#include "scenarios/recording_header.h"

namespace rigidcal::cli {
namespace {

struct GuideOptions {
  std::string out, config;
  dataset::OutputOptions writing;
};

void Guide(const GuideOptions& options) {
  namespace rb = rig::ros_backend;
  const rb::RecordConfig config =
      options.config.empty() ? rb::DefaultRecordConfig() : rb::LoadRecordConfig(options.config);
  dataset::OutputPlan plan(options.writing);
  plan.Reads(options.config);
  plan.WritesFile(options.out).Check();
  const std::vector<scenarios::ProcedureStep> steps = scenarios::ProcedureSteps(config);
  std::cout << "The touching procedure, " << steps.size()
            << " steps. Start the recording now (README: \"Recording with rosbag\", \"Recording "
               "on ROS 2\"),\nthen follow each step; press Enter when it says so (your Enter "
               "stamps the step: this\ncomputer's clock must be the robot's). Ctrl-D stops "
               "without writing anything.\n";
  std::vector<scenarios::ProcedureEvent> events;
  std::string previous_arm;
  for (size_t i = 0; i < steps.size(); ++i) {
    const scenarios::ProcedureStep& step = steps[i];
    if (!previous_arm.empty() && step.arm != previous_arm && step.capture <= 0) {
      std::cout << previous_arm << " is done: move it out of the camera's view.\n";
    }
    previous_arm = step.arm;
    std::cout << "[" << i + 1 << "/" << steps.size() << "] " << step.Label() << ": "
              << step.Instruction() << std::endl;
    std::string line;
    if (!std::getline(std::cin, line)) {
      throw CalibrationFailed({"the input ended at step " + std::to_string(i + 1) + " of " +
                               std::to_string(steps.size()) + " (" + step.Label() + ")"},
                              "the guide was stopped, nothing was written");
    }
    const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch).count();
    events.push_back({step.Label(), ns / 1000000000, static_cast<std::uint32_t>(ns % 1000000000)});
  }
  const std::vector<std::pair<std::string, std::string>> header = {
      {"generator", "rigidcal guide"},
      {"version", Version()},
      {"source_revision", SourceRevision()},
      {"date_utc", scenarios::UtcNow()},
      {"config_file", options.config.empty() ? "(defaults: rig/ros/record.yaml)" : options.config}};
  dataset::WriteFileAtomically(options.out, scenarios::EventsYaml(header, events));
  std::cout << "wrote " << options.out << " (" << events.size()
            << " events): stop the recording, then rigidcal import BAG... --events " << options.out
            << "\n";
}

}  // namespace

void AddGuideCommand(CLI::App& app) {
  auto options = std::make_shared<GuideOptions>();
  CLI::App* command = app.add_subcommand(
      "guide",
      "Print the touching procedure step by step and write events.yaml with a stamp per Enter\n"
      "(UTC, ROS time's units), for `rigidcal import --events`; talks to no robot, so it runs on\n"
      "any computer whose clock is the robot's. README.md, \"Recording with rosbag\".");
  command->add_option("--out", options->out, "the events file to write (at the end, atomically)")
      ->required();
  command->add_option("--config", options->config,
                      "the recording configuration that import will be given (its arms, board, "
                      "capture poses;\ndefault: rig/ros/record.yaml's values)");
  AddOutputFlags(command, &options->writing);
  command->callback([options] { Guide(*options); });
}

}  // namespace rigidcal::cli
