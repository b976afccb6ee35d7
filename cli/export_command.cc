// `rigidcal export`: a calibration in the formats a dVRK and ROS load (docs/exports.md). With
// --system (dVRK 2.4) or --console (2.3) the lab's own configuration file is patched as text
// (scenarios/dvrk_config.h); the other formats are written whole.
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "dataset/calibration_file.h"
#include "dataset/files.h"
#include "scenarios/dvrk_config.h"
#include "scenarios/export.h"

namespace rigidcal::cli {
namespace {

struct ExportCommandOptions {
  std::string calibration, output, camera, relative_to = "board", camera_frame, reference_frame;
  std::string system, console, setup = "fixed-cart", suj_fixed_out;
  bool replace_suj = false;
  scenarios::ExportOptions exporting;
  dataset::OutputOptions writing;
};

// Where the fixed-cart route writes suj-fixed.json: --suj-fixed-out, or beside -o.
std::filesystem::path SujFixedFile(const ExportCommandOptions& options) {
  return options.suj_fixed_out.empty()
             ? std::filesystem::path(options.output).parent_path() / "suj-fixed.json"
             : std::filesystem::path(options.suj_fixed_out);
}

scenarios::CameraConvention ConventionOf(const std::string& name,
                                         scenarios::CameraConvention fallback) {
  if (name.empty()) return fallback;
  return name == "isi" ? scenarios::CameraConvention::kIsi : scenarios::CameraConvention::kOpenCv;
}

scenarios::ExportReference ReferenceOf(const std::string& name) {
  if (name == "ecm") return scenarios::ExportReference::kEcm;
  if (name == "camera") return scenarios::ExportReference::kCamera;
  return scenarios::ExportReference::kBoard;
}

std::string DefaultReferenceFrameName(scenarios::ExportReference reference) {
  switch (reference) {
    case scenarios::ExportReference::kEcm:
      return "ECM_base";
    case scenarios::ExportReference::kCamera:
      return "camera";
    case scenarios::ExportReference::kBoard:
      break;
  }
  return "board";
}

// The lab's configuration file patched (and suj-fixed.json beside it for the fixed-cart route).
void ExportIntoConfiguration(const ExportCommandOptions& options,
                             const dataset::CalibrationFile& calibration) {
  const bool v24 = options.exporting.format == "dvrk-2.4";
  const std::filesystem::path input = v24 ? options.system : options.console;
  if (options.output.empty()) {
    throw std::invalid_argument(
        std::string(v24 ? "--system" : "--console") +
        " needs -o NEW.json (the patched copy; the lab's file is only read)");
  }
  scenarios::DvrkPatchOptions patch;
  patch.version = v24 ? scenarios::DvrkVersion::k2_4 : scenarios::DvrkVersion::k2_3;
  patch.replace_suj = options.replace_suj;
  std::vector<scenarios::DvrkArmFrame> frames;
  std::filesystem::path suj_file;
  if (options.setup == "fixed-cart") {
    // Each arm's RCM in the cart frame, the board W: SUJ_Fixed composes them with the ECM.
    patch.setup = scenarios::DvrkSetup::kSujFixed;
    frames = scenarios::ExportBaseFrames(calibration, scenarios::ExportReference::kBoard);
    const std::filesystem::path out_dir = std::filesystem::path(options.output).parent_path();
    suj_file = SujFixedFile(options);
    const std::filesystem::path relative = std::filesystem::absolute(suj_file).lexically_relative(
        std::filesystem::absolute(out_dir.empty() ? "." : out_dir));
    patch.suj_fixed_file = relative.empty() || *relative.begin() == ".."
                               ? std::filesystem::absolute(suj_file).string()
                               : relative.string();
    patch.suj_fixed_comment = "rigidcal export of " + options.calibration +
                              ": each arm's RCM in the cart frame (the board)";
  } else {
    patch.setup = scenarios::DvrkSetup::kFixedTransforms;
    const scenarios::ExportReference reference = options.setup == "fixed-camera"
                                                     ? scenarios::ExportReference::kCamera
                                                     : ReferenceOf(options.relative_to);
    frames = scenarios::ExportBaseFrames(
        calibration, reference,
        ConventionOf(options.camera_frame, scenarios::CameraConvention::kIsi));
    if (reference != scenarios::ExportReference::kBoard) {
      // The reference arm's own frame would be the identity (ECM) or the camera holder's; only the
      // PSMs are placed in the camera's frame.
      std::erase_if(frames, [&](const scenarios::DvrkArmFrame& f) { return f.arm == "ECM"; });
    }
    patch.reference_frame_name = options.reference_frame.empty()
                                     ? DefaultReferenceFrameName(reference)
                                     : options.reference_frame;
  }
  const scenarios::DvrkPatchResult result =
      scenarios::PatchDvrkConfiguration(dataset::ReadTextFile(input), input, frames, patch);
  // suj-fixed.json first: the system file names it, so it must exist once the system file does.
  if (!result.suj_fixed_text.empty()) dataset::WriteFileAtomically(suj_file, result.suj_fixed_text);
  dataset::WriteFileAtomically(options.output, result.text);
  for (const std::string& note : result.notes) std::cout << note << "\n";
  if (!result.suj_fixed_text.empty()) std::cout << "wrote " << suj_file.string() << "\n";
  std::cout << "wrote " << options.output << " (" << input.string()
            << " with only these spans changed)\n";
}

}  // namespace

void AddExportCommand(CLI::App& app) {
  auto options = std::make_shared<ExportCommandOptions>();
  CLI::App* command = app.add_subcommand("export",
                                         "Export a calibration for real use. With --system "
                                         "SYSTEM.json (dVRK 2.4) or --console CONSOLE.json\n"
                                         "(2.3): patch the lab's own file (only the base frames; "
                                         "comments and layout kept), by default for a\n"
                                         "fixed cart whose ECM holds the camera (SUJ_Fixed + "
                                         "suj-fixed.json). Without: fragments to paste\n"
                                         "(dvrk-2.4 'base_frame', dvrk-2.3 'base-frame'), "
                                         "suj-fixed.json, easy_handeye / easy_handeye2 YAML of\n"
                                         "the camera on the ECM, a camera_info_url YAML. Routes "
                                         "per setup and examples: docs/exports.md.");
  command
      ->add_option("calibration", options->calibration,
                   "calibration result from `rigidcal calibrate`")
      ->required();
  command->add_option("--format", options->exporting.format, "export format")
      ->required()
      ->check(CLI::IsMember(scenarios::ExportFormats()));
  command->add_option("-o,--output", options->output, "output file (default: standard output)");
  command->add_option(
      "--system", options->system,
      "dvrk-2.4: the lab's system JSON to patch (needs $id and $version); writes -o");
  command->add_option("--console", options->console,
                      "dvrk-2.3: the lab's console JSON to patch; writes -o");
  command
      ->add_option(
          "--setup", options->setup,
          "with --system/--console: fixed-cart (SUJ_Fixed, the PSMs follow the ECM's camera),\n"
          "fixed-camera (the PSMs fixed in a camera that does not move), fixed-base (each arm\n"
          "fixed in the board frame, or --relative-to)")
      ->check(CLI::IsMember({"fixed-cart", "fixed-camera", "fixed-base"}))
      ->capture_default_str();
  command->add_option("--suj-fixed-out", options->suj_fixed_out,
                      "fixed-cart: where suj-fixed.json goes (default: beside -o)");
  command->add_flag("--replace-suj", options->replace_suj,
                    "fixed-cart: replace an SUJ_Classic / SUJ_Si arm by SUJ_Fixed (valid while the "
                    "setup joints stay put)");
  command
      ->add_option("--relative-to", options->relative_to,
                   "express the arms' base frames in the board frame, the ECM's base, or the "
                   "camera (capture 0)")
      ->check(CLI::IsMember({"board", "ecm", "camera"}))
      ->capture_default_str();
  command->add_option(
      "--reference-frame", options->reference_frame,
      "the dVRK reference_frame name to write (default: board, ECM_base or camera)");
  command
      ->add_option("--camera-frame", options->camera_frame,
                   "the camera axes: opencv (optical frame) or isi (the dVRK's camera frame, "
                   "diag(-1,-1,1));\n"
                   "default opencv for easy-handeye(2), isi for --relative-to camera")
      ->check(CLI::IsMember({"opencv", "isi"}));
  command
      ->add_option("--hand-eye-method", options->exporting.hand_eye_method,
                   "whose X_KC easy-handeye(2) exports")
      ->capture_default_str();
  command
      ->add_option("--name", options->exporting.calibration_name,
                   "easy_handeye's namespace / easy_handeye2's calibration name")
      ->capture_default_str();
  command->add_option(
      "--camera", options->camera,
      "camera-info: camera.yaml (camera_calibration YAML) or a CameraInfo message as YAML");
  AddOutputFlags(command, &options->writing);
  command->callback([options, command] {
    scenarios::ExportOptions& exporting = options->exporting;
    const bool patching = !options->system.empty() || !options->console.empty();
    if (!options->system.empty() && exporting.format != "dvrk-2.4") {
      throw std::invalid_argument(
          "--system (a dVRK 2.4 system file) goes with --format dvrk-2.4; a 2.3 console "
          "file goes with --format dvrk-2.3 --console");
    }
    if (!options->console.empty() && exporting.format != "dvrk-2.3") {
      throw std::invalid_argument(
          "--console (a dVRK 2.3 console file) goes with --format dvrk-2.3; a 2.4 system "
          "file goes with --format dvrk-2.4 --system");
    }
    if (!options->system.empty() && !options->console.empty()) {
      throw std::invalid_argument("--system and --console: one file, of one version");
    }
    if (!patching) {
      for (const char* option : {"--setup", "--suj-fixed-out", "--replace-suj"}) {
        if (command->count(option) > 0) {
          throw std::invalid_argument(std::string(option) +
                                      " goes with --system (dvrk-2.4) or --console (dvrk-2.3)");
        }
      }
    } else if (options->setup != "fixed-base" && command->count("--relative-to") > 0) {
      throw std::invalid_argument(
          "--relative-to goes with --setup fixed-base (fixed-cart places the arms in "
          "the board frame, fixed-camera in the camera's)");
    }
    // Where it writes, checked before anything is read or computed.
    dataset::OutputPlan plan(options->writing);
    plan.Reads(options->calibration)
        .Reads(options->camera)
        .Reads(options->system)
        .Reads(options->console);
    if (!options->output.empty()) plan.WritesFile(options->output);
    if (patching && options->setup == "fixed-cart" && !options->output.empty())
      plan.WritesFile(SujFixedFile(*options));
    plan.Check();
    exporting.reference = ReferenceOf(options->relative_to);
    exporting.camera_convention = ConventionOf(
        options->camera_frame, exporting.reference == scenarios::ExportReference::kCamera
                                   ? scenarios::CameraConvention::kIsi
                                   : scenarios::CameraConvention::kOpenCv);
    exporting.reference_frame_name = options->reference_frame.empty()
                                         ? DefaultReferenceFrameName(exporting.reference)
                                         : options->reference_frame;
    if (!options->camera.empty())
      exporting.camera = scenarios::ReadRosCameraCalibration(options->camera);
    // Read and checked for every format, camera-info too: an export of a file that is not a
    // calibration is a mistake to say, not to carry out.
    const dataset::CalibrationFile calibration = dataset::ReadCalibrationFile(options->calibration);
    if (patching) {
      ExportIntoConfiguration(*options, calibration);
      return;
    }
    const std::string text = scenarios::ExportCalibration(calibration, exporting);
    if (options->output.empty()) {
      std::cout << text;
    } else {
      dataset::WriteFileAtomically(options->output, text);
    }
  });
}

}  // namespace rigidcal::cli
