// `rigidcal import BAG... --out DATASET [--config FILE] [--events FILE]`: a bag recorded with the lab's own tools
// (`rosbag record`) during the touching procedure, turned into a dataset offline
// (scenarios/import_bag.h), so that calibrate, evaluate and export work on it unchanged. Written
// atomically: a refused bag leaves nothing at --out.
#include <iostream>

#include "cli/commands.h"
#include "dataset/dataset.h"
#include "rig/ros/record_config.h"
#include "scenarios/import_bag.h"

namespace rigidcal::cli {
namespace {

struct ImportOptions {
  std::vector<std::string> bags;
  std::string out, config, events;
  bool quiet = false;
  dataset::OutputOptions writing;
};

void Import(const ImportOptions& options) {
  namespace rb = rig::ros_backend;
  rb::RecordConfig config =
      options.config.empty() ? rb::DefaultRecordConfig() : rb::LoadRecordConfig(options.config);
  if (const std::string why = rb::WhyRecordConfigInvalid(config); !why.empty()) {
    throw std::invalid_argument("the import configuration: " + why);
  }
  std::vector<std::filesystem::path> files(options.bags.begin(), options.bags.end());
  dataset::OutputPlan plan(options.writing);
  plan.Reads(options.config);
  plan.Reads(options.events);
  for (const auto& file : files) plan.Reads(file);
  plan.WritesFolder(options.out).Check();
  std::vector<scenarios::ProcedureEvent> events;
  if (!options.events.empty()) events = scenarios::LoadEvents(options.events);
  dataset::StagedFolder staged(options.out, options.writing);
  std::vector<std::string> log;
  dataset::Dataset data;
  try {
    data = scenarios::ImportBags(files, config, options.config, staged.path(), &log,
                                 options.events.empty() ? nullptr : &events, options.events);
  } catch (const scenarios::ImportRefused& e) {
    if (!options.quiet) {
      for (const std::string& line : log) std::cout << line << "\n";
    }
    throw CalibrationFailed(e.reasons(), "the bag cannot be imported, nothing was written");
  }
  dataset::WriteDatasetFiles(data, staged.path());
  staged.Commit();
  if (!options.quiet) {
    for (const std::string& line : log) std::cout << line << "\n";
  }
  std::cout << "imported " << data.touches.size() << " touches and " << data.captures.size()
            << " captures from " << files.size() << " bag file" << (files.size() == 1 ? "" : "s")
            << "; wrote " << options.out << "\n";
}

}  // namespace

void AddImportCommand(CLI::App& app) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* command = app.add_subcommand(
      "import",
      "Turn a bag recorded during the touching procedure (rosbag record: a ROS 1 bag; ros2 bag\n"
      "record: its .mcap files) into a dataset, offline: the touches and the captures are the "
      "still\n"
      "windows of the arms' poses, in the procedure's order. README.md, \"Recording with "
      "rosbag\".");
  command
      ->add_option("bags", options->bags, "the bag files of one recording (split parts together)")
      ->required()
      ->check(CLI::ExistingFile);
  command
      ->add_option("--out", options->out, "output dataset folder (written atomically at the end)")
      ->required();
  command->add_option(
      "--config", options->config,
      "the recording configuration: topics, timing (the still window), board, adapter, endoscope\n"
      "(rig/ros/record.yaml's keys; default: its values, which lack the endoscope)");
  command->add_option(
      "--events", options->events,
      "events.yaml from `rigidcal guide`: each touch and capture is the still window that holds\n"
      "its marked moment (refused, naming the event, when none does), not the windows in order");
  command->add_flag("--quiet", options->quiet,
                    "print only the last line, not the window of every touch");
  AddOutputFlags(command, &options->writing);
  command->callback([options] { Import(*options); });
}

}  // namespace rigidcal::cli
