#include <cstdio>
#include <iostream>

#include "cli/commands.h"
#include "dataset/calibration_file.h"
#include "dataset/files.h"
#include "scenarios/calibrate.h"

namespace rigidcal::cli {
namespace {

std::string Text(const dataset::DiagnosticValue& value) {
  if (const double* number = std::get_if<double>(&value)) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", *number);
    return buffer;
  }
  if (const int* count = std::get_if<int>(&value)) return std::to_string(*count);
  if (const bool* flag = std::get_if<bool>(&value)) return *flag ? "true" : "false";
  return std::get<std::string>(value);
}

std::string Get(const dataset::Diagnostics& diagnostics, const std::string& key) {
  for (const auto& [name, value] : diagnostics) {
    if (name == key) return Text(value);
  }
  return "-";
}

void PrintSummary(const dataset::CalibrationFile& file) {
  std::printf("%-6s %-20s %-8s %10s %10s %12s\n", "arm", "method", "usable", "plane_mm", "layout_mm", "pred_tre_mm");
  for (const auto& [arm, result] : file.arms) {
    for (const auto& [method, estimate] : result.by_method) {
      std::printf("%-6s %-20s %-8s %10s %10s %12s%s\n", arm.c_str(), method.c_str(), estimate.usable ? "yes" : "NO",
                  Get(estimate.diagnostics, "plane_rms_mm").c_str(), Get(estimate.diagnostics, "layout_rms_mm").c_str(),
                  Get(estimate.diagnostics, "predicted_tre_centre_mm").c_str(),
                  estimate.usable ? "" : ("  " + estimate.reason).c_str());
    }
  }
  if (file.camera) {
    std::printf("camera X_WC: %s%s\n", file.camera->usable ? "usable" : "UNUSABLE: ", file.camera->reason.c_str());
  }
  std::printf("%-20s %-8s %12s %12s\n", "hand-eye method", "usable", "rot_res_deg", "trans_res_mm");
  for (const auto& [method, estimate] : file.hand_eye) {
    std::printf("%-20s %-8s %12s %12s%s\n", method.c_str(), estimate.usable ? "yes" : "no",
                Get(estimate.diagnostics, "rotation_residual_deg").c_str(),
                Get(estimate.diagnostics, "translation_residual_mm").c_str(),
                estimate.usable ? "" : ("  " + estimate.reason).c_str());
  }
}

}  // namespace

CalibrationFailed::CalibrationFailed(const std::vector<std::string>& reasons)
    : std::runtime_error("the calibration could not be made"), reasons_(reasons) {}

void AddCalibrateCommand(CLI::App& app) {
  struct Options {
    std::string dataset;
    std::string output = "calibration.yaml";
    scenarios::CalibrateOptions calibrate;
    bool quiet = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "calibrate",
      "Calibrate every arm's base frame and the camera on the ECM from a dataset folder, with every method\n"
      "(the paper's, the all-dots variant, Tsai-Lenz and OpenCV's solvers). Exit 1 if the data cannot give a\n"
      "trustworthy calibration (it says why); 2 for bad input (it names the file and line).");
  command->add_option("dataset", options->dataset, "dataset folder (docs/dataset-format.md)")->required();
  command->add_option("-o,--output", options->output, "calibration result (YAML), written atomically")
      ->capture_default_str();
  command->add_option("--arm-method", options->calibrate.arm_method, "arm registration whose X_WB is selected")
      ->check(CLI::IsMember({scenarios::kArmMethodDotOne, scenarios::kArmMethodProcrustes}))
      ->capture_default_str();
  command->add_flag("-q,--quiet", options->quiet, "print nothing on success");
  command->callback([options] {
    const dataset::Dataset data = dataset::ReadDataset(options->dataset);
    const scenarios::CalibrationOutcome outcome =
        scenarios::Calibrate(data, scenarios::MarkerPosesFromCaptures(data), options->calibrate);
    if (!outcome.failures.empty()) throw CalibrationFailed(outcome.failures);
    dataset::WriteFileAtomically(options->output, dataset::CalibrationYamlText(outcome.file));
    if (!options->quiet) {
      PrintSummary(outcome.file);
      std::printf("wrote %s\n", options->output.c_str());
    }
  });
}

}  // namespace rigidcal::cli
