#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "dataset/dataset.h"
#include "scenarios/simulate.h"

namespace rigidcal::cli {
namespace {

struct SimulationOptions {
  std::string out, config;
  std::uint64_t seed = 1;
  dataset::OutputOptions writing;
};

void AddSimulationOptions(CLI::App* command, SimulationOptions* options) {
  command->add_option("--out", options->out, "output folder")->required();
  AddSeedOption(command, &options->seed, "random seed: the same seed gives the same bytes");
  command->add_option("--config", options->config,
                      "simulation configuration (default: models/cell.yaml's values)");
  AddOutputFlags(command, &options->writing);
}

// The output folder, checked under the output policy before anything is simulated.
void CheckOutputs(const SimulationOptions& options) {
  dataset::OutputPlan(options.writing).Reads(options.config).WritesFolder(options.out).Check();
}

sim::SimulationConfig LoadConfig(const SimulationOptions& options) {
  return options.config.empty() ? sim::DefaultSimulationConfig()
                                : sim::LoadSimulationConfig(options.config);
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto options = std::make_shared<SimulationOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate",
      "Run the touching procedure and the captures in the simulated cell (MuJoCo, rendered RGB-D "
      "through\n"
      "EGL) and write a dataset with its ground truth (docs/dataset-format.md).");
  AddSimulationOptions(command, options.get());
  command->callback([options] {
    const sim::SimulationConfig config = LoadConfig(*options);
    CheckOutputs(*options);
    const std::filesystem::path out(options->out);
    dataset::StagedFolder staged(out, options->writing);
    dataset::WriteDatasetFiles(scenarios::SimulateDataset(config, options->seed, staged.path()),
                               staged.path());
    staged.Commit();
    std::cout << "wrote " << out.string() << "\n";
  });
}

void AddRenderCommand(CLI::App& app) {
  auto options = std::make_shared<SimulationOptions>();
  CLI::App* command = app.add_subcommand("render",
                                         "Render the simulated cell at the calibration pose: "
                                         "color.png (rgb8), depth.png (16-bit mm, 0 = no\n"
                                         "data), camera.yaml (ROS camera_calibration) and "
                                         "truth.yaml (camera.X_WC, camera.X_KC, arms).");
  AddSimulationOptions(command, options.get());
  command->callback([options] {
    const sim::SimulationConfig config = LoadConfig(*options);
    CheckOutputs(*options);
    dataset::StagedFolder staged(options->out, options->writing);
    scenarios::RenderCalibrationView(config, options->seed, staged.path());
    staged.Commit();
    std::cout << "wrote " << options->out << "\n";
  });
}

}  // namespace rigidcal::cli
