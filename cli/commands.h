#pragma once
// The subcommands of the `rigidcal` program. Each Add*Command registers one CLI11 subcommand whose
// callback does the work; errors leave as exceptions that main() turns into exit codes:
//   0  success
//   1  the calibration could not be made or cannot be trusted (CalibrationFailed: degenerate or
//      implausible data, estimates that disagree; it says why)
//   2  bad usage or bad input (CLI11 errors, dataset::InputError naming file and line)

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "dataset/outputs.h"

namespace rigidcal::cli {

/// Exit code 1: the data were read, but no trustworthy calibration can be made from them (or, for
/// evaluate, the calibration's estimates disagree). main() prints the headline, then each reason.
class CalibrationFailed : public std::runtime_error {
 public:
  explicit CalibrationFailed(
      const std::vector<std::string>& reasons,
      const std::string& headline = "the calibration could not be made, nothing was written");
  const std::vector<std::string>& reasons() const { return reasons_; }
  const std::string& headline() const { return headline_; }

 private:
  std::vector<std::string> reasons_;
  std::string headline_;
};

/// The output policy's flags (dataset/outputs.h) on a command that writes: --force, --parents.
void AddOutputFlags(CLI::App* command, dataset::OutputOptions* options);

/// A seed option that refuses what is not a non-negative integer below 2^64 (CLI11 alone turns
/// "-1" into 2^64 - 1).
CLI::Option* AddSeedOption(CLI::App* command, std::uint64_t* seed, const std::string& help);

void AddCalibrateCommand(CLI::App& app);
void AddEvaluateCommand(CLI::App& app);
void AddSynthesizeCommand(CLI::App& app);
void AddExportCommand(CLI::App& app);
void AddSimulateCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddSweepCommand(CLI::App& app);
void AddMergeCommand(CLI::App& app);
void AddPlotCommand(CLI::App& app);
void AddBudgetCommand(CLI::App& app);  // the error budget (budget/)
void AddRecordCommand(CLI::App& app);  // the ROS 1 backend; says so when built without it
void AddSimNodeCommand(CLI::App& app);
void AddImportCommand(CLI::App& app);  // bags recorded with rosbag (scenarios/import_bag.h)
void AddGuideCommand(CLI::App& app);   // the procedure's moments for import --events

}  // namespace rigidcal::cli
