// `rigidcal bench`: the benchmarks of ../shared/method.md on the simulated cell (bench/bench.h),
// with a progress line on the terminal (stderr, only when it is a terminal).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "bench/bench.h"
#include "bench/report.h"
#include "bench/seeds.h"
#include "cli/commands.h"
#include "sim/config.h"

namespace rigidcal::cli {
namespace {

/// "\r[stage] done/total  elapsed" on stderr when it is a terminal; silent otherwise.
class ProgressLine {
 public:
  ProgressLine() : enabled_(::isatty(2) == 1) {}
  ~ProgressLine() { Finish(); }
  void Update(const std::string& stage, int done, int total) {
    if (!enabled_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r\033[K[%s] %d/%d  %.0f s", stage.c_str(), done, total, elapsed);
    std::fflush(stderr);
    shown_ = true;
  }
  void Finish() {
    if (enabled_ && shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

std::string Mm(const nlohmann::json& value) {
  if (!value.is_number() || !std::isfinite(value.get<double>())) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value.get<double>());
  return text;
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  struct Options {
    std::string out = "rigidcal-bench";
    std::string config;
    std::uint64_t seed = 7;
    int seeds = 0;
    int threads = 1;
    bool quick = false;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "bench",
      "Replay the published validation in the simulated cell for every calibration method, "
      "against ground\n"
      "truth: grasping, dual-arm, spiral projection, moving endoscope (docs/benchmarks.md). Writes "
      "summary.json,\n"
      "CSVs, report.md and PNG figures into the output folder.");
  command->add_option("--out", options->out, "output folder")->capture_default_str();
  CLI::Option* seed =
      AddSeedOption(command, &options->seed, "random seed (the simulated cell and its noise)");
  command
      ->add_option(
          "--seeds", options->seeds,
          "run seeds 1..N (independent cells) and report every figure over them: pooled\n"
          "max/mean/std, the 95 % interval of the mean over seeds, and each method minus rigidcal\n"
          "paired seed by seed (docs/benchmarks.md, \"Over seeds\")")
      ->check(CLI::Range(2, 1000))
      ->excludes(seed);
  command->add_option("--threads", options->threads, "seeds run at once (with --seeds)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  command->add_option("--config", options->config,
                      "simulation configuration (default: models/cell.yaml's values)");
  AddOutputFlags(command, &options->writing);
  command->add_flag("--quick", options->quick,
                    "a short run: 3 locations, fewer reaches, coarse dual-arm sphere, 12 spiral "
                    "frames, 1 new ECM pose");
  command->callback([options] {
    const sim::SimulationConfig config = options->config.empty()
                                             ? sim::DefaultSimulationConfig()
                                             : sim::LoadSimulationConfig(options->config);
    dataset::OutputPlan(options->writing).Reads(options->config).WritesFolder(options->out).Check();
    const bench::BenchOptions bench_options =
        bench::DefaultBenchOptions(config, options->seed, options->quick);
    const std::filesystem::path out(options->out);
    const std::filesystem::path work =
        std::filesystem::temp_directory_path() / ("rigidcal-bench-" + std::to_string(::getpid()));
    std::filesystem::remove_all(work);
    ProgressLine progress;
    const auto report = [&progress](const std::string& stage, int done, int total) {
      progress.Update(stage, done, total);
    };
    bench::BenchResult result;
    std::vector<bench::BenchResult> per_seed;
    try {
      if (options->seeds > 0) {
        per_seed =
            bench::RunSeeds(bench_options, 1, options->seeds, options->threads, work, report);
        result = bench::PoolSeeds(per_seed);
      } else {
        result = bench::RunBench(bench_options, work, report);
      }
    } catch (...) {
      progress.Finish();
      std::filesystem::remove_all(work);
      throw;
    }
    std::filesystem::remove_all(work);
    progress.Update("report", 0, 1);
    dataset::StagedFolder staged(out, options->writing);
    const nlohmann::json summary = per_seed.empty()
                                       ? bench::WriteBenchOutputs(result, staged.path())
                                       : bench::WriteSeedsOutputs(per_seed, staged.path());
    staged.Commit();
    progress.Finish();
    std::printf("%-22s %12s %12s %12s %12s%s\n", "method", "grasp_mean", "dual_r40_mean",
                "spiral_mean", "moving_mean",
                per_seed.empty() ? "" : "   grasp_mean_ci95   grasp_minus_rigidcal (ci95)");
    for (const bench::Method& method : result.methods) {
      const nlohmann::json& grasping = summary["grasping"][method.name];
      std::string over_seeds;
      if (!per_seed.empty()) {
        const nlohmann::json& ci = grasping["mean_ci95_mm"];
        over_seeds = "   [" + Mm(ci.is_array() ? ci[0] : nlohmann::json()) + ", " +
                     Mm(ci.is_array() ? ci[1] : nlohmann::json()) + "]";
        if (grasping.contains("paired_diff_vs_rigidcal_mm")) {
          const nlohmann::json& d = grasping["paired_diff_vs_rigidcal_mm"];
          over_seeds += "   " + Mm(d["mean"]) + " [" +
                        Mm(d["ci95"].is_array() ? d["ci95"][0] : nlohmann::json()) + ", " +
                        Mm(d["ci95"].is_array() ? d["ci95"][1] : nlohmann::json()) + "]";
        }
      }
      std::printf("%-22s %12s %12s %12s %12s%s%s\n", method.name.c_str(),
                  Mm(grasping["mean_mm"]).c_str(),
                  Mm(summary["dual_arm"][method.name]["r40"]["mean_mm"]).c_str(),
                  Mm(summary["spiral"][method.name]["mean_mm"]).c_str(),
                  Mm(summary["moving_ecm"][method.name]["mean_mm"]).c_str(), over_seeds.c_str(),
                  method.usable ? "" : ("  unusable: " + method.reason).c_str());
    }
    std::printf("total %.0f s; wrote %s (summary.json, report.md, CSVs, figures)\n",
                summary["meta"]["timings_s"]["total"].get<double>(), out.string().c_str());
  });
}

}  // namespace rigidcal::cli
