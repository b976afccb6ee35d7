#include <iostream>

#include "cli/commands.h"
#include "dataset/dataset.h"
#include "scenarios/synthetic_cell.h"

namespace rigidcal::cli {

void AddSynthesizeCommand(CLI::App& app) {
  struct Options {
    std::string out;
    std::uint64_t seed = 1;
    bool exact = false;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("synthesize",
                         "Write a dataset made by the analytic stand-in cell: plain geometry plus "
                         "Gaussian noise, marker poses\n"
                         "in captures.csv, no rendering (scenarios/synthetic_cell.h). For fast "
                         "tests and examples; the MuJoCo\n"
                         "cell (`rigidcal simulate`) is the real harness.");
  command
      ->add_option(
          "--out", options->out,
          "dataset folder to write (new, empty or an earlier output; replaced as one step)")
      ->required();
  AddSeedOption(command, &options->seed, "random seed");
  command->add_flag("--exact", options->exact, "every noise knob at zero");
  AddOutputFlags(command, &options->writing);
  command->callback([options] {
    scenarios::SyntheticCellConfig config;
    if (options->exact) config.noise = scenarios::SyntheticNoise::None();
    dataset::OutputPlan(options->writing).WritesFolder(options->out).Check();
    dataset::WriteDataset(scenarios::MakeSyntheticDataset(config, options->seed), options->out,
                          std::nullopt, options->writing);
    std::cout << "wrote " << options->out << "\n";
  });
}

}  // namespace rigidcal::cli
