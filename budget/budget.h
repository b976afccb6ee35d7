#pragma once
// The error budget (`rigidcal budget`): which error source limits each method on each benchmark.
// For every source (a knob of the cell's noise section, sim/config.h NoiseKnobs()) it measures,
// over the same seeds:
//   alone    the cell with every source at zero but this one, at the cell's value
//   removed  the cell as configured with only this source at zero
// beside two reference cells, `default` (the cell as configured) and `floor` (every source at
// zero: what the renderer, the detector and the methods leave on exact data). Every condition runs
// the same seeds, so a source's effect is a paired difference seed by seed (the other sources'
// draws are the same: each random quantity has its own stream of the seed), with a 95 % interval
// over seeds. A trial is a sweep trial (sweep::RunTrial): the cell simulated, calibrated with every
// method and scored by the benchmarks against the truth. The format of what it writes is in
// budget/README.md.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bench/bench.h"
#include "report/statistics.h"
#include "sim/config.h"
#include "sweep/rows.h"

namespace rigidcal::budget {

/// The cells a budget runs (see the file comment).
enum class Condition { kDefault, kFloor, kAlone, kRemoved };
/// "default", "floor", "alone", "removed".
const char* ConditionName(Condition condition);

struct BudgetConfig {
  /// The cell configuration file (empty: the built-in cell, models/cell.yaml); for the record.
  std::filesystem::path cell_file;
  sim::SimulationConfig cell = sim::DefaultSimulationConfig();
  std::uint64_t seed = 1;  ///< The base seed of every trial's seed (BudgetSeed).
  int seeds = 20;          ///< Trials per condition, seeds paired across conditions.
  bench::SensorMode sensor = bench::SensorMode::kAnalytic;
  /// Of sweep::BenchmarkNames(), at least one.
  std::vector<std::string> benchmarks = {"grasping", "dual_arm", "spiral", "moving_ecm"};
  bool quick_benchmarks = true;  ///< The benchmarks' quick sizes (`rigidcal bench --quick`).
  /// The sources measured, knob names; empty: DefaultSources(cell, sensor).
  std::vector<std::string> sources;
};

/// A source left out of a default budget and why.
struct LeftOut {
  std::string knob, why;
};

/// The sources a budget measures by default: every knob of the cell's noise section that is an
/// error source (not an imager parameter such as depth_focal_px) and is not zero in `cell`, and in
/// the analytic sensor mode only those that mode models (sim::KnobsWithoutEffectInAnalyticMode);
/// in NoiseKnobs() order. `left_out` (optional) receives the others with the reason.
std::vector<std::string> DefaultSources(const sim::SimulationConfig& cell, bench::SensorMode sensor,
                                        std::vector<LeftOut>* left_out = nullptr);

/// Throws std::invalid_argument naming the problem: fewer than 2 seeds (no interval), no benchmark
/// or an unknown one, an unknown source or one that cannot be measured here (an imager parameter,
/// zero in the cell, not modelled by the analytic sensor mode), a source named twice.
void CheckBudgetConfig(const BudgetConfig& config);

/// The seed of trial `seed_index` of every condition (the same for all: paired).
std::uint64_t BudgetSeed(std::uint64_t base_seed, int seed_index);

struct BudgetTrial {
  Condition condition = Condition::kDefault;
  std::string source;  ///< The source alone or removed; empty for default and floor.
  int seed_index = 0;
  std::uint64_t seed = 0;
};

/// Every trial: default, floor, then alone and removed for each source, each over seeds
/// 0..seeds-1 (the config's sources, or DefaultSources when it names none).
std::vector<BudgetTrial> EnumerateBudgetTrials(const BudgetConfig& config);

/// The sources a config measures: config.sources, or DefaultSources when empty.
std::vector<std::string> SourcesOf(const BudgetConfig& config);

/// The cell of one trial.
sim::SimulationConfig CellOf(const BudgetConfig& config, const BudgetTrial& trial);

/// A finished trial: its rows (sweep/rows.h: one per method, or one failed row when the cell's
/// arms could not touch its dots).
struct TrialOutcome {
  BudgetTrial trial;
  std::vector<sweep::Row> rows;
};

using ProgressFn = std::function<void(int done, int total)>;

/// Runs every trial on `threads` threads (rendered images under `work_dir`, removed afterwards).
/// Rethrows the first exception a trial throws (an unreachable cell is a failed row, not an
/// exception); the outcomes are in EnumerateBudgetTrials' order.
std::vector<TrialOutcome> RunBudgetTrials(const BudgetConfig& config, int threads,
                                          const std::filesystem::path& work_dir,
                                          const ProgressFn& progress = {});

/// One source's effect on one benchmark and method, in mm, each the mean over seeds with its 95 %
/// interval (report::MeanInterval95).
struct SourceEffect {
  report::MeanInterval alone;              ///< The error with the source alone.
  report::MeanInterval alone_above_floor;  ///< alone - floor, paired.
  report::MeanInterval removed_error;      ///< The error with only this source removed.
  report::MeanInterval removed;            ///< The reduction: default - removed_error, paired.
};

/// The budget: per benchmark and method, the default and floor errors and each source's effect.
struct Budget {
  BudgetConfig config;
  std::vector<std::string> sources;
  std::vector<LeftOut> left_out;     ///< Sources not measured (DefaultSources' reasons).
  std::vector<std::string> methods;  ///< In the trials' row order.
  std::map<std::string, std::map<std::string, report::MeanInterval>> default_error, floor_error;
  /// sources_effect[source][benchmark][method].
  std::map<std::string, std::map<std::string, std::map<std::string, SourceEffect>>> effects;
  int failed_trials = 0;  ///< Trials whose cell failed (no method ran); their seeds give no value.
};

/// The budget of finished trials (the benchmark value is sweep's `<benchmark>.mean_mm`).
Budget Summarise(const BudgetConfig& config, const std::vector<TrialOutcome>& outcomes);

/// The share of the default cell's mean error that each source takes (and the floor, under the key
/// "floor"), in mm, summing to the default error: the squared errors' excess over the floor,
/// alone^2 - floor^2 (clipped at 0), and floor^2, scaled to the default error (independent errors
/// add in quadrature). Empty when the default error is not measured.
std::vector<std::pair<std::string, double>> QuadratureShares(const Budget& budget,
                                                             const std::string& benchmark,
                                                             const std::string& method);

}  // namespace rigidcal::budget
