#include <iostream>

#include "cli/commands.h"
#include "dataset/calibration_file.h"
#include "dataset/files.h"
#include "scenarios/export.h"

namespace rigidcal::cli {

void AddExportCommand(CLI::App& app) {
  struct Options {
    std::string calibration, output, camera, relative_to = "board";
    scenarios::ExportOptions exporting;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Export a calibration for real use: the dVRK system JSON (dvrk-2.4 'base_frame', dvrk-2.3 'base-frame'),\n"
      "suj-fixed.json, easy_handeye YAML of the camera on the ECM, or a ROS camera_info YAML. Formats and\n"
      "examples: docs/exports.md.");
  command->add_option("calibration", options->calibration, "calibration result from `rigidcal calibrate`")->required();
  command->add_option("--format", options->exporting.format, "export format")
      ->required()
      ->check(CLI::IsMember(scenarios::ExportFormats()));
  command->add_option("-o,--output", options->output, "output file (default: standard output)");
  command->add_option("--relative-to", options->relative_to, "express the arms' base frames in the board frame or the ECM's base")
      ->check(CLI::IsMember({"board", "ecm"}))
      ->capture_default_str();
  command->add_option("--reference-frame", options->exporting.reference_frame_name, "the dVRK reference_frame name to write")
      ->capture_default_str();
  command->add_option("--hand-eye-method", options->exporting.hand_eye_method, "whose X_KC easy-handeye exports")
      ->capture_default_str();
  command->add_option("--camera", options->camera, "camera.yaml (ROS camera_calibration) for camera-info");
  AddOutputFlags(command, &options->writing);
  command->callback([options] {
    dataset::OutputPlan plan(options->writing);
    plan.Reads(options->calibration).Reads(options->camera);
    if (!options->output.empty()) plan.WritesFile(options->output);
    plan.Check();
    options->exporting.reference =
        options->relative_to == "ecm" ? scenarios::ExportReference::kEcm : scenarios::ExportReference::kBoard;
    if (!options->camera.empty()) options->exporting.camera = dataset::ReadCameraYaml(options->camera);
    // Read and checked for every format, camera-info too: an export of a file that is not a
    // calibration is a mistake to say, not to carry out.
    const dataset::CalibrationFile calibration = dataset::ReadCalibrationFile(options->calibration);
    const std::string text = scenarios::ExportCalibration(calibration, options->exporting);
    if (options->output.empty()) {
      std::cout << text;
    } else {
      dataset::WriteFileAtomically(options->output, text);
    }
  });
}

}  // namespace rigidcal::cli
