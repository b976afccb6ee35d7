// `rigidcal sweep`, `rigidcal merge`, `rigidcal plot`: noise sweeps over the simulated cell
// (sweep/README.md), split into shards for a cluster, joined, and drawn.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "cli/commands.h"
#include "sweep/merge.h"
#include "sweep/plot.h"
#include "sweep/run.h"
#include "sweep/sweep_config.h"

namespace rigidcal::cli {
namespace {

std::string Duration(double seconds) {
  char text[32];
  if (seconds < 90) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < 5400) {
    std::snprintf(text, sizeof text, "%.1f min", seconds / 60);
  } else {
    std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  }
  return text;
}

/// The progress of a sweep on stderr: rewritten in place on a terminal; in a log (a Slurm job's
/// output), a line at every tenth of the trials and at least every 30 s.
class SweepProgress {
 public:
  SweepProgress() : terminal_(::isatty(2) == 1) {}
  void operator()(const sweep::Progress& p) {
    char line[160];
    std::snprintf(
        line, sizeof line, "sweep: %d/%d trials%s, %.2f trials/s, %s left%s", p.done, p.total,
        p.resumed ? (" (" + std::to_string(p.resumed) + " found done)").c_str() : "",
        p.trials_per_second, p.trials_per_second > 0 ? Duration(p.seconds_left).c_str() : "?",
        p.failed ? (", " + std::to_string(p.failed) + " cells failed").c_str() : "");
    if (terminal_) {
      std::fprintf(stderr, "\r\033[K%s", line);
      if (p.done == p.total) std::fprintf(stderr, "\n");
    } else if (p.done == p.total || p.done * 10 / std::max(1, p.total) != last_tenth_ ||
               p.elapsed_s - last_line_s_ >= 30) {
      std::fprintf(stderr, "%s\n", line);
      last_tenth_ = p.done * 10 / std::max(1, p.total);
      last_line_s_ = p.elapsed_s;
    }
    std::fflush(stderr);
  }

 private:
  bool terminal_;
  int last_tenth_ = -1;
  double last_line_s_ = 0;
};

}  // namespace

void AddSweepCommand(CLI::App& app) {
  struct Options {
    std::string config, out = "results/sweep", shard;
    int threads = sweep::DefaultThreads();
    bool no_plot = false;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "sweep",
      "Run a noise sweep (sweep/README.md): for each noise knob and level of the sweep file, N "
      "seeded trials of\n"
      "simulate + calibrate with every method + the named benchmarks, one row per trial and "
      "method in\n"
      "OUT/rows.csv (OUT/part-III-of-NNN.csv for a shard). Killed, it resumes where it stopped "
      "when run again\n"
      "with the same arguments. A whole sweep also draws its figures into OUT/plots/.\n"
      "Sweep files: examples/sweeps/; on a Slurm cluster: examples/sweeps/slurm_submit.sh "
      "(sweep/README.md).");
  command
      ->add_option("--config", options->config,
                   "sweep file (examples/sweeps/ has one per noise knob)")
      ->required();
  command->add_option("--out", options->out, "output folder")->capture_default_str();
  command->add_option("--shard", options->shard,
                      "run part i of N (0 <= i < N), or `auto`: SLURM_ARRAY_TASK_ID - "
                      "SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT (a whole array at once);\n"
                      "default the whole sweep, refused inside a Slurm array task (give the part: "
                      "examples/sweeps/slurm_array.sh)");
  command
      ->add_option("--threads", options->threads,
                   "trials run at once (default: the CPUs this process may use, at most its "
                   "cgroup's CPU quota and SLURM_CPUS_PER_TASK)")
      ->capture_default_str();
  command->add_flag("--no-plot", options->no_plot, "do not draw the figures of a whole sweep");
  command->add_flag("--parents", options->writing.parents,
                    "create the output folder's missing parents");
  command->callback([options] {
    const sweep::SweepConfig config = sweep::LoadSweepConfig(options->config);
    dataset::OutputPlan(options->writing).Reads(options->config).WritesInto(options->out).Check();
    sweep::SweepOptions run;
    run.out_dir = options->out;
    try {
      run.shard = sweep::ChooseShard(options->shard);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--shard", e.what());
    }
    if (options->threads < 1) throw CLI::ValidationError("--threads", "must be >= 1");
    run.threads = options->threads;
    run.progress = SweepProgress();
    std::fprintf(stderr, "sweep %s: %s mode, config id %s, part %d of %d, %d threads, into %s\n",
                 options->config.c_str(), bench::SensorModeName(config.sensor).c_str(),
                 sweep::ConfigId(config).c_str(), run.shard.index, run.shard.count, run.threads,
                 run.out_dir.string().c_str());
    const sweep::SweepSummary summary = sweep::RunSweep(config, run);
    std::printf("%d trials (%d run now, %d found done, %d cells failed) in %.1f s: %s\n",
                summary.trials, summary.ran, summary.resumed, summary.failed, summary.seconds,
                summary.table.string().c_str());
    if (run.shard.count == 1 && !options->no_plot) {
      const sweep::PlotSummary plots = sweep::PlotSweep(summary.table, run.out_dir / "plots");
      std::printf("figures and report: %s\n", plots.report.string().c_str());
    } else if (run.shard.count > 1) {
      std::printf("when every part is done: rigidcal merge %s --out DIR\n",
                  run.out_dir.string().c_str());
    }
  });
}

void AddMergeCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string out;
    bool no_plot = false;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "merge",
      "Join the parts of a sharded sweep (folders holding part-III-of-NNN.csv, or the files) into "
      "OUT/rows.csv\n"
      "and OUT/sweep.yaml, the same bytes as the sweep run whole; refuses parts of different "
      "configurations,\n"
      "missing, repeated or unfinished parts, and a folder holding another sweep. Draws the "
      "figures into OUT/plots/.");
  command->add_option("inputs", options->inputs, "part folders or part files")->required();
  command->add_option("--out", options->out, "output folder")->required();
  command->add_flag("--no-plot", options->no_plot, "do not draw the figures");
  command->add_flag("--parents", options->writing.parents,
                    "create the output folder's missing parents");
  command->callback([options] {
    std::vector<std::filesystem::path> inputs(options->inputs.begin(), options->inputs.end());
    dataset::OutputPlan(options->writing).Reads(inputs).WritesInto(options->out).Check();
    const sweep::MergeSummary summary = sweep::MergeShards(inputs, options->out);
    std::printf("merged %d parts: %d trials, %d rows: %s\n", summary.parts, summary.trials,
                summary.rows, summary.table.string().c_str());
    if (!options->no_plot) {
      const sweep::PlotSummary plots =
          sweep::PlotSweep(summary.table, std::filesystem::path(options->out) / "plots");
      std::printf("figures and report: %s\n", plots.report.string().c_str());
    }
  });
}

void AddPlotCommand(CLI::App& app) {
  struct Options {
    std::string sweep, out;
    dataset::OutputOptions writing;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "plot",
      "Draw a sweep (its folder or its rows.csv): per noise source, error against level for every "
      "method, mean\n"
      "+- 1 sd over the trials, the error theory's prediction as a line; and report.md with the "
      "same as tables.");
  command->add_option("sweep", options->sweep, "sweep folder or table")->required();
  command->add_option("--out", options->out, "output folder (default: SWEEP/plots)");
  command->add_flag("--parents", options->writing.parents,
                    "create the output folder's missing parents");
  command->callback([options] {
    std::filesystem::path table = options->sweep;
    if (std::filesystem::is_directory(table)) table /= "rows.csv";
    const std::filesystem::path out =
        options->out.empty() ? table.parent_path() / "plots" : std::filesystem::path(options->out);
    dataset::OutputPlan(options->writing).Reads(table).WritesInto(out).Check();
    const sweep::PlotSummary plots = sweep::PlotSweep(table, out);
    std::printf("%zu figures and %s\n", plots.figures.size(), plots.report.string().c_str());
  });
}

}  // namespace rigidcal::cli
