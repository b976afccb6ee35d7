#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "cli/commands.h"
#include "dataset/dataset.h"
#include "sim/simulate.h"

namespace rigidcal::cli {
namespace {

struct SimulationOptions {
  std::string out, config;
  std::uint64_t seed = 1;
};

void AddSimulationOptions(CLI::App* command, SimulationOptions* options) {
  command->add_option("--out", options->out, "output folder")->required();
  command->add_option("--seed", options->seed, "random seed: the same seed gives the same bytes")->capture_default_str();
  command->add_option("--config", options->config, "simulation configuration (default: models/cell.yaml's values)");
}

sim::SimulationConfig LoadConfig(const SimulationOptions& options) {
  return options.config.empty() ? sim::DefaultSimulationConfig() : sim::LoadSimulationConfig(options.config);
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto options = std::make_shared<SimulationOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate",
      "Run the touching procedure and the captures in the simulated cell (MuJoCo, rendered RGB-D through\n"
      "EGL) and write a dataset with its ground truth (docs/dataset-format.md).");
  AddSimulationOptions(command, options.get());
  command->callback([options] {
    const sim::SimulationConfig config = LoadConfig(*options);
    const std::filesystem::path out(options->out);
    const std::filesystem::path staging =
        (out.parent_path().empty() ? std::filesystem::path(".") : out.parent_path()) /
        ("." + out.filename().string() + ".staging-" + std::to_string(::getpid()));
    std::filesystem::remove_all(staging);
    try {
      const dataset::Dataset data = sim::SimulateDataset(config, options->seed, staging);
      dataset::WriteDataset(data, out, staging);
    } catch (...) {
      std::filesystem::remove_all(staging);
      throw;
    }
    std::filesystem::remove_all(staging);
    std::cout << "wrote " << out.string() << "\n";
  });
}

void AddRenderCommand(CLI::App& app) {
  auto options = std::make_shared<SimulationOptions>();
  CLI::App* command = app.add_subcommand(
      "render",
      "Render the simulated cell at the calibration pose: color.png (rgb8), depth.png (16-bit mm, 0 = no\n"
      "data), camera.yaml (ROS camera_calibration) and truth.yaml (camera.X_WC, camera.X_KC, arms).");
  AddSimulationOptions(command, options.get());
  command->callback([options] {
    sim::RenderCalibrationView(LoadConfig(*options), options->seed, options->out);
    std::cout << "wrote " << options->out << "\n";
  });
}

}  // namespace rigidcal::cli
