#include <algorithm>
#include <cstdio>
#include <filesystem>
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
  std::printf("%-6s %-20s %-8s %10s %10s %12s\n", "arm", "method", "usable", "plane_mm",
              "layout_mm", "pred_tre_mm");
  for (const auto& [arm, result] : file.arms) {
    for (const auto& [method, estimate] : result.by_method) {
      std::printf("%-6s %-20s %-8s %10s %10s %12s%s\n", arm.c_str(), method.c_str(),
                  estimate.usable ? "yes" : "NO", Get(estimate.diagnostics, "plane_rms_mm").c_str(),
                  Get(estimate.diagnostics, "layout_rms_mm").c_str(),
                  Get(estimate.diagnostics, "predicted_tre_centre_mm").c_str(),
                  estimate.usable ? "" : ("  " + estimate.reason).c_str());
    }
  }
  if (file.camera) {
    for (const auto& [method, estimate] : file.camera->by_method) {
      std::printf("%-6s %-20s %-8s %s\n", "camera", method.c_str(), estimate.usable ? "yes" : "NO",
                  estimate.usable ? "" : estimate.reason.c_str());
    }
  }
  std::printf("%-20s %-8s %12s %12s\n", "hand-eye method", "usable", "rot_res_deg", "trans_res_mm");
  for (const auto& [method, estimate] : file.hand_eye) {
    std::printf("%-20s %-8s %12s %12s%s\n", method.c_str(), estimate.usable ? "yes" : "no",
                Get(estimate.diagnostics, "rotation_residual_deg").c_str(),
                Get(estimate.diagnostics, "translation_residual_mm").c_str(),
                estimate.usable ? "" : ("  " + estimate.reason).c_str());
  }
}

// `dataset_folder` relative to the folder of `calibration_file` (docs/dataset-format.md: meta.dataset).
std::string DatasetPathFrom(const std::filesystem::path& calibration_file,
                            const std::filesystem::path& dataset_folder) {
  const std::filesystem::path from = std::filesystem::absolute(calibration_file).parent_path();
  return std::filesystem::absolute(dataset_folder)
      .lexically_normal()
      .lexically_relative(from.lexically_normal())
      .generic_string();
}

}  // namespace

CalibrationFailed::CalibrationFailed(const std::vector<std::string>& reasons,
                                     const std::string& headline)
    : std::runtime_error(headline), reasons_(reasons), headline_(headline) {}

void AddCalibrateCommand(CLI::App& app) {
  struct Options {
    std::string dataset;
    std::string output = "calibration.yaml";
    scenarios::CalibrateOptions calibrate;
    std::string report;
    std::string plausibility;
    bool quiet = false;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "calibrate",
      "Calibrate every arm's base frame and the camera on the ECM from a dataset folder, with "
      "every method\n"
      "(the paper's, the all-dots variant, Tsai-Lenz and OpenCV's solvers). Exit 1 if the data "
      "cannot give a\n"
      "trustworthy calibration (it says why); 2 for bad input (it names the file and line).");
  command->add_option("dataset", options->dataset, "dataset folder (docs/dataset-format.md)")
      ->required();
  command
      ->add_option("-o,--output", options->output, "calibration result (YAML), written atomically")
      ->capture_default_str();
  command
      ->add_option("--arm-method", options->calibrate.arm_method,
                   "arm registration whose X_WB is selected")
      ->check(CLI::IsMember({scenarios::kArmMethodDotOne, scenarios::kArmMethodProcrustes}))
      ->capture_default_str();
  command
      ->add_option(
          "--camera-method", options->calibrate.camera_method,
          "camera registration whose X_WC is selected: rigidcal (method.md Step 2.2, the marker\n"
          "centre on the depth plane) or rigidcal_colour_range (orientation from depth, range "
          "from\n"
          "colour: for a depth camera with an uncalibrated scale bias; needs images); a stereo\n"
          "dataset's methods: stereo_aruco, its default (the marker's corners triangulated from\n"
          "the rectified pair), stereo_sgbm (the depth alignment on the pair's dense matching)\n"
          "stereo_left (the left eye's marker pose alone) and stereo_joint (the pose fitted to\n"
          "both eyes' corners at once); on a board with a ChArUco patch stereo_charuco, the\n"
          "default there (the patch's corners triangulated)")
      ->check(
          CLI::IsMember({scenarios::kCameraMethodDepthPlane, scenarios::kCameraMethodColourRange,
                         scenarios::kCameraMethodStereo, scenarios::kCameraMethodStereoDense,
                         scenarios::kCameraMethodStereoLeft, scenarios::kCameraMethodStereoJoint,
                         scenarios::kCameraMethodStereoCharuco}))
      ->capture_default_str();
  command->add_option("--report", options->report,
                      "calibration report image (PNG: the marker, its axes, the generated dots and "
                      "the board frame\n"
                      "drawn on capture 0; default: calibration_report.png beside the output, when "
                      "there are images)");
  command->add_option("--plausibility", options->plausibility,
                      "the plausibility gates' bounds (YAML, docs/plausibility.md; default: "
                      "models/plausibility.yaml's\n"
                      "values, compiled in)");
  command->add_flag("-q,--quiet", options->quiet, "print nothing on success");
  AddOutputFlags(command, &options->writing);
  command->callback([options, command] {
    if (!options->plausibility.empty()) {
      options->calibrate.plausibility = scenarios::ReadPlausibilityBounds(options->plausibility);
    }
    const dataset::Dataset data = dataset::ReadDataset(options->dataset);
    if (command->count("--camera-method") == 0)
      options->calibrate.camera_method = scenarios::DefaultCameraMethod(data);
    const bool has_images =
        std::any_of(data.captures.begin(), data.captures.end(),
                    [](const dataset::Capture& capture) { return !capture.color_file.empty(); });
    const std::filesystem::path output(options->output);
    std::filesystem::path report = options->report;
    if (report.empty() && has_images) report = output.parent_path() / "calibration_report.png";
    dataset::OutputPlan plan(options->writing);
    plan.Reads(dataset::DatasetFiles(data)).Reads(options->plausibility).WritesFile(output);
    if (!report.empty()) plan.WritesFile(report);
    plan.Check();
    // The report is drawn to a temporary file and renamed with the result, so that a failed
    // calibration (or bad input found after capture 0) leaves neither behind.
    const std::filesystem::path report_temporary =
        report.empty() ? report : dataset::MakeTemporaryFile(report, ".png");
    struct RemoveUnlessKept {
      std::filesystem::path file;
      ~RemoveUnlessKept() {
        std::error_code ignored;
        if (!file.empty()) std::filesystem::remove(file, ignored);
      }
    } temporary_guard{report_temporary};
    const scenarios::MarkerPoses poses =
        has_images ? scenarios::MarkerPosesFromImages(data, report_temporary)
                   : scenarios::MarkerPosesFromCaptures(data);
    scenarios::CalibrationOutcome outcome = scenarios::Calibrate(data, poses, options->calibrate);
    if (!outcome.failures.empty()) throw CalibrationFailed(outcome.failures);
    // The dataset as seen from the calibration file, so that `evaluate` finds it from anywhere.
    for (auto& [key, value] : outcome.file.meta) {
      if (key == "dataset") value = DatasetPathFrom(output, data.folder);
    }
    dataset::WriteFileAtomically(output, dataset::CalibrationYamlText(outcome.file));
    if (!report_temporary.empty() && std::filesystem::file_size(report_temporary) > 0) {
      dataset::ReplaceFile(report_temporary, report);
    }
    if (!options->quiet) {
      PrintSummary(outcome.file);
      std::printf("wrote %s\n", options->output.c_str());
      if (!report.empty() && std::filesystem::exists(report))
        std::printf("wrote %s\n", report.c_str());
    }
  });
}

}  // namespace rigidcal::cli
