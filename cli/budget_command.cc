// `rigidcal budget`: which error source limits each method on each benchmark (budget/README.md).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "budget/budget.h"
#include "budget/outputs.h"
#include "cli/commands.h"
#include "sweep/run.h"

namespace rigidcal::cli {

void AddBudgetCommand(CLI::App& app) {
  struct Options {
    std::string out = "rigidcal-budget";
    std::string config, sensor = "analytic";
    std::uint64_t seed = 1;
    int seeds = 20;
    int threads = sweep::DefaultThreads();
    bool full = false;
    std::vector<std::string> benchmarks = {"grasping", "dual_arm", "spiral", "moving_ecm"};
    std::vector<std::string> sources;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "budget",
      "Measure which error source limits each method (budget/README.md): for every noise knob "
      "of the cell,\n"
      "the benchmarks' errors with that source alone and with only it removed, over paired "
      "seeds with\n"
      "95 % intervals. Writes budget.json, budget.md, budget-<benchmark>.png and trials.csv.");
  command->add_option("--out", options->out, "output folder")->capture_default_str();
  command->add_option("--config", options->config,
                      "simulation configuration (default: models/cell.yaml's values)");
  command->add_option("--seeds", options->seeds, "trials per condition (paired seeds)")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  AddSeedOption(command, &options->seed, "base seed of every trial's seed")->capture_default_str();
  command
      ->add_option("--sensor", options->sensor,
                   "analytic (fast mode, docs/fast-mode.md) or rendered (MuJoCo images)")
      ->check(CLI::IsMember({"analytic", "rendered"}))
      ->capture_default_str();
  command
      ->add_option("--benchmarks", options->benchmarks,
                   "of grasping, dual_arm, spiral, moving_ecm (default: all)")
      ->delimiter(',');
  command
      ->add_option("--sources", options->sources,
                   "the noise knobs to measure (default: every error source nonzero in the cell "
                   "and modelled by the sensor mode)")
      ->delimiter(',');
  command->add_flag("--full", options->full,
                    "the benchmarks' full sizes (default: the quick ones, as `bench --quick`)");
  command
      ->add_option("--threads", options->threads,
                   "trials run at once (default: the CPUs this process may use)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  AddOutputFlags(command, &options->writing);
  command->callback([options] {
    budget::BudgetConfig config;
    config.cell_file = options->config;
    config.cell = options->config.empty() ? sim::DefaultSimulationConfig()
                                          : sim::LoadSimulationConfig(options->config);
    config.seed = options->seed;
    config.seeds = options->seeds;
    config.sensor =
        options->sensor == "rendered" ? bench::SensorMode::kRendered : bench::SensorMode::kAnalytic;
    config.benchmarks = options->benchmarks;
    config.quick_benchmarks = !options->full;
    config.sources = options->sources;
    try {
      budget::CheckBudgetConfig(config);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("budget", e.what());
    }
    dataset::OutputPlan(options->writing).Reads(options->config).WritesFolder(options->out).Check();
    const int trials = static_cast<int>(budget::EnumerateBudgetTrials(config).size());
    std::fprintf(stderr, "budget: %zu sources, %d trials (%d seeds), %s mode, %d threads\n",
                 budget::SourcesOf(config).size(), trials, config.seeds,
                 bench::SensorModeName(config.sensor).c_str(), options->threads);
    const bool terminal = ::isatty(2) == 1;
    int last_tenth = 0;
    const auto progress = [&](int done, int total) {
      if (terminal) {
        std::fprintf(stderr, "\r\033[Kbudget: %d/%d trials", done, total);
        if (done == total) std::fprintf(stderr, "\n");
      } else if (done * 10 / total != last_tenth) {
        last_tenth = done * 10 / total;
        std::fprintf(stderr, "budget: %d/%d trials\n", done, total);
      }
      std::fflush(stderr);
    };
    const std::filesystem::path work =
        std::filesystem::temp_directory_path() / ("rigidcal-budget-" + std::to_string(::getpid()));
    const std::vector<budget::TrialOutcome> outcomes =
        budget::RunBudgetTrials(config, options->threads, work, progress);
    const budget::Budget result = budget::Summarise(config, outcomes);
    dataset::StagedFolder staged(options->out, options->writing);
    budget::WriteBudgetOutputs(result, outcomes, staged.path());
    staged.Commit();
    std::printf("%-22s %-14s %12s %12s  %s\n", "method", "benchmark", "default_mm", "floor_mm",
                "limiting source (its removal lowers the error by, mm)");
    const nlohmann::json summary = budget::BudgetJson(result);
    for (const std::string& method : budget::HeadlineMethods(result)) {
      for (const std::string& benchmark : config.benchmarks) {
        const nlohmann::json& limit = summary["limiting"][benchmark][method];
        const auto mm = [](const nlohmann::json& value) {
          char text[32];
          if (!value.is_number()) return std::string("-");
          std::snprintf(text, sizeof text, "%.3f", value.get<double>());
          return std::string(text);
        };
        std::printf("%-22s %-14s %12s %12s  %s\n", method.c_str(), benchmark.c_str(),
                    mm(summary["default"][benchmark][method]["mean_mm"]).c_str(),
                    mm(summary["floor"][benchmark][method]["mean_mm"]).c_str(),
                    limit.is_object() ? (limit["source"].get<std::string>() + " (" +
                                         mm(limit["removed_mean_mm"]) + ")")
                                            .c_str()
                                      : "-");
      }
    }
    std::printf("budget: %s\n",
                (std::filesystem::path(options->out) / "budget.md").string().c_str());
  });
}

}  // namespace rigidcal::cli
