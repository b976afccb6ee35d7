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
    std::string calibration, truth, json;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("evaluate",
                         "Compare a calibration with the ground truth of a simulated dataset: "
                         "rotation error (degrees, geodesic)\n"
                         "and translation error (mm) of every transform and method, and for each "
                         "arm the RMS error at the board\n"
                         "centre and dots (board_mm). Prints a table, writes the same as JSON.");
  command
      ->add_option("calibration", options->calibration,
                   "calibration result from `rigidcal calibrate`")
      ->required();
  command->add_option("--truth", options->truth, "truth.yaml of the dataset")->required();
  command->add_option("--json", options->json,
                      "JSON output (default: evaluation.json beside the calibration)");
  command->callback([options] {
    const dataset::CalibrationFile calibration = dataset::ReadCalibrationFile(options->calibration);
    const dataset::Truth truth = dataset::ReadTruth(options->truth);
    // truth.yaml lives in its dataset's folder: the board there gives the points of board_mm.
    // Its provenance may state the touch error of its noise model, for the predicted column.
    Board board;
    std::optional<scenarios::StatedNoiseModel> stated_noise;
    const std::filesystem::path dataset_folder = std::filesystem::path(options->truth).parent_path();
    if (std::filesystem::is_regular_file(dataset_folder / "dataset.yaml")) {
      const dataset::Dataset data = dataset::ReadDataset(dataset_folder);
      board = data.board;
      stated_noise = scenarios::StatedNoiseModelOf(data.provenance);
    }
    const std::vector<scenarios::ErrorRow> rows =
        scenarios::EvaluateCalibration(calibration, truth, board, stated_noise);
    std::cout << scenarios::FormatErrorTable(rows);
    const std::filesystem::path json_file =
        options->json.empty()
            ? std::filesystem::path(options->calibration).parent_path() / "evaluation.json"
            : std::filesystem::path(options->json);
    dataset::Provenance meta = {{"generator", "rigidcal evaluate"},
                                {"version", Version()},
                                {"source_revision", SourceRevision()},
                                {"calibration", options->calibration},
                                {"truth", options->truth}};
    for (const auto& [key, value] : calibration.meta)
      meta.emplace_back("calibration." + key, value);
    dataset::WriteFileAtomically(json_file, scenarios::ErrorsJson(rows, meta).dump(2) + "\n");
    std::cout << "wrote " << json_file.string() << "\n";
  });
}

}  // namespace rigidcal::cli
