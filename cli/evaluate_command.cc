#include <filesystem>
#include <iostream>
#include <optional>

#include "calib/version.h"
#include "cli/commands.h"
#include "dataset/calibration_file.h"
#include "dataset/files.h"
#include "scenarios/evaluate.h"

namespace rigidcal::cli {

void AddEvaluateCommand(CLI::App& app) {
  struct Options {
    std::string calibration, truth, json, dataset, plausibility;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "evaluate",
      "Compare a calibration with the ground truth of a simulated dataset: "
      "rotation error (degrees, geodesic)\n"
      "and translation error (mm) of every transform and method, and for each "
      "arm the RMS error at the board\n"
      "centre and dots (board_mm). Prints a table, writes the same as JSON.\n"
      "Without --truth (a dataset recorded on a real robot): every estimate against "
      "the selected one of its\n"
      "transform, with the same measures; estimates that disagree beyond their "
      "predicted errors\n"
      "(docs/plausibility.md) are listed and the exit code is 1, with nothing written.");
  command
      ->add_option("calibration", options->calibration,
                   "calibration result from `rigidcal calibrate`")
      ->required();
  command->add_option("--truth", options->truth, "truth.yaml of the dataset (simulated datasets)");
  command->add_option("--dataset", options->dataset,
                      "the calibrated dataset, for its board (default: the truth's folder, else "
                      "the calibration's meta.dataset when it exists)");
  command->add_option("--json", options->json,
                      "JSON output (default: evaluation.json beside the calibration)");
  AddOutputFlags(command, &options->writing);
  command->add_option(
      "--plausibility", options->plausibility,
      "the bounds of the disagreements without a truth (YAML, docs/plausibility.md)");
  command->callback([options] {
    const scenarios::PlausibilityBounds bounds =
        options->plausibility.empty() ? scenarios::PlausibilityBounds{}
                                      : scenarios::ReadPlausibilityBounds(options->plausibility);
    const dataset::CalibrationFile calibration = dataset::ReadCalibrationFile(options->calibration);
    // The dataset gives the board (the points of board_mm) and, in its provenance, the noise model
    // its generator states (the predicted column).
    std::filesystem::path dataset_folder = options->dataset;
    if (dataset_folder.empty() && !options->truth.empty()) {
      dataset_folder = std::filesystem::path(options->truth).parent_path();
    }
    if (dataset_folder.empty()) {
      // meta.dataset is relative to the calibration file's folder (docs/dataset-format.md).
      for (const auto& [key, value] : calibration.meta) {
        if (key == "dataset" && !value.empty()) {
          dataset_folder = std::filesystem::path(value).is_absolute()
                               ? std::filesystem::path(value)
                               : std::filesystem::path(options->calibration).parent_path() / value;
        }
      }
    }
    const std::filesystem::path json_file =
        options->json.empty()
            ? std::filesystem::path(options->calibration).parent_path() / "evaluation.json"
            : std::filesystem::path(options->json);
    dataset::OutputPlan plan(options->writing);
    plan.Reads(options->calibration)
        .Reads(options->truth)
        .Reads(options->plausibility)
        .WritesFile(json_file);
    Board board;
    std::optional<scenarios::StatedNoiseModel> stated_noise;
    if (std::filesystem::is_regular_file(dataset_folder / "dataset.yaml")) {
      const dataset::Dataset data = dataset::ReadDataset(dataset_folder);
      plan.Reads(dataset::DatasetFiles(data));
      board = data.board;
      stated_noise = scenarios::StatedNoiseModelOf(data.provenance);
    } else if (!options->dataset.empty()) {
      throw dataset::InputError(dataset_folder / "dataset.yaml", 0, "no dataset here (--dataset)");
    } else {
      std::cout << "(no dataset found: board points from the default board of calib/board.h)\n";
    }
    plan.Check();
    std::vector<scenarios::ErrorRow> rows;
    if (options->truth.empty()) {
      std::cout << "No truth given: each estimate against the selected one of its transform "
                   "(disagreement, not error).\n";
      rows = scenarios::CompareWithSelected(calibration, board);
    } else {
      rows = scenarios::EvaluateCalibration(calibration, dataset::ReadTruth(options->truth), board,
                                            stated_noise);
    }
    std::cout << scenarios::FormatErrorTable(rows);
    // Without a truth, estimates that disagree beyond their bounds make the verdict (exit 1), and
    // as for calibrate's, nothing is written.
    if (options->truth.empty()) {
      const std::vector<std::string> flags =
          scenarios::FlagDisagreements(calibration, rows, bounds);
      if (!flags.empty()) {
        throw CalibrationFailed(
            flags,
            "the estimates disagree beyond their predicted errors: the data need a "
            "look (docs/plausibility.md); nothing was written");
      }
    }
    dataset::Provenance meta = {
        {"generator", "rigidcal evaluate"},
        {"version", Version()},
        {"source_revision", SourceRevision()},
        // Command-line paths are whatever bytes they are; JSON holds UTF-8 only.
        {"calibration", dataset::YamlSafeText(options->calibration)},
        {"truth", options->truth.empty()
                      ? std::string("none: estimates compared with the selected ones")
                      : dataset::YamlSafeText(options->truth)}};
    for (const auto& [key, value] : calibration.meta)
      meta.emplace_back("calibration." + key, value);
    dataset::WriteFileAtomically(json_file, scenarios::ErrorsJson(rows, meta).dump(2) + "\n");
    std::cout << "wrote " << json_file.string() << "\n";
  });
}

}  // namespace rigidcal::cli
