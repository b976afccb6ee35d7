#include "budget/budget.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "sim/analytic_sensor.h"
#include "sweep/sweep_config.h"
#include "sweep/trials.h"

namespace rigidcal::budget {
namespace {

bool InAnalyticModeWithoutEffect(const std::string& knob) {
  const std::vector<std::string> ignored = sim::KnobsWithoutEffectInAnalyticMode();
  return std::find(ignored.begin(), ignored.end(), knob) != ignored.end();
}

// The sweep configuration a trial runs under: the budget's cell, sensor and benchmarks, with the
// other sources zero (alone, floor) or as configured (default, removed).
sweep::SweepConfig SweepConfigOf(const BudgetConfig& config, bool others_zero) {
  sweep::SweepConfig sweep_config;
  sweep_config.cell_file = config.cell_file;
  sweep_config.cell = config.cell;
  sweep_config.others_zero = others_zero;
  sweep_config.seed = config.seed;
  sweep_config.trials = config.seeds;
  sweep_config.sensor = config.sensor;
  sweep_config.benchmarks = config.benchmarks;
  sweep_config.quick_benchmarks = config.quick_benchmarks;
  return sweep_config;
}

// The sweep trial that makes a budget trial's cell through sweep::TrialCell: one knob set to a
// level, the others zero or as configured. Default and floor set the first knob to its own value
// (as configured) or to zero.
struct SweepTrialOf {
  bool others_zero = false;
  sweep::Trial trial;
};

SweepTrialOf ToSweepTrial(const BudgetConfig& config, const BudgetTrial& trial) {
  const std::string knob = trial.source.empty() ? sim::NoiseKnobs().front().name : trial.source;
  const sim::NoiseKnob* found = sim::FindNoiseKnob(knob);
  if (!found) throw std::invalid_argument("unknown noise knob '" + knob + "'");
  const double configured = config.cell.noise.*found->member;
  SweepTrialOf out;
  out.trial.source = knob;
  out.trial.trial = trial.seed_index;
  out.trial.seed = trial.seed;
  switch (trial.condition) {
    case Condition::kDefault:
      out.others_zero = false;
      out.trial.level = configured;
      break;
    case Condition::kFloor:
      out.others_zero = true;
      out.trial.level = 0;
      break;
    case Condition::kAlone:
      out.others_zero = true;
      out.trial.level = configured;
      break;
    case Condition::kRemoved:
      out.others_zero = false;
      out.trial.level = 0;
      break;
  }
  return out;
}

// Values by seed index (NaN where the trial gave none) of one benchmark and method.
using BySeed = std::vector<double>;

report::MeanInterval PairedDifference(const BySeed& a, const BySeed& b) {
  std::vector<double> differences;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (std::isfinite(a[i]) && std::isfinite(b[i])) differences.push_back(a[i] - b[i]);
  }
  return report::MeanInterval95(differences);
}

}  // namespace

const char* ConditionName(Condition condition) {
  switch (condition) {
    case Condition::kDefault:
      return "default";
    case Condition::kFloor:
      return "floor";
    case Condition::kAlone:
      return "alone";
    case Condition::kRemoved:
      return "removed";
  }
  return "?";
}

std::vector<std::string> DefaultSources(const sim::SimulationConfig& cell, bench::SensorMode sensor,
                                        std::vector<LeftOut>* left_out) {
  std::vector<std::string> sources;
  for (const sim::NoiseKnob& knob : sim::NoiseKnobs()) {
    std::string why;
    if (knob.must_be_positive) {
      why = "a parameter of the imager, not an error source";
    } else if (cell.noise.*knob.member == 0) {
      why = "zero in this cell";
    } else if (sensor == bench::SensorMode::kAnalytic && InAnalyticModeWithoutEffect(knob.name)) {
      why =
          "acts on the rendered depth image only: measured by a rendered budget "
          "(--sensor rendered)";
    }
    if (why.empty()) {
      sources.emplace_back(knob.name);
    } else if (left_out) {
      left_out->push_back({knob.name, why});
    }
  }
  return sources;
}

void CheckBudgetConfig(const BudgetConfig& config) {
  if (config.seeds < 2) {
    throw std::invalid_argument("a budget needs at least 2 seeds (an interval over seeds), not " +
                                std::to_string(config.seeds));
  }
  if (config.benchmarks.empty()) throw std::invalid_argument("a budget needs a benchmark");
  const std::vector<std::string>& names = sweep::BenchmarkNames();
  std::set<std::string> seen;
  for (const std::string& benchmark : config.benchmarks) {
    if (std::find(names.begin(), names.end(), benchmark) == names.end()) {
      throw std::invalid_argument("unknown benchmark '" + benchmark +
                                  "' (grasping, dual_arm, spiral or moving_ecm)");
    }
    if (!seen.insert(benchmark).second) {
      throw std::invalid_argument("benchmark '" + benchmark + "' named twice");
    }
  }
  std::vector<LeftOut> left_out;
  const std::vector<std::string> measurable = DefaultSources(config.cell, config.sensor, &left_out);
  seen.clear();
  for (const std::string& source : config.sources) {
    if (!sim::FindNoiseKnob(source)) {
      throw std::invalid_argument("unknown noise knob '" + source + "' (models/cell.yaml's noise)");
    }
    for (const LeftOut& out : left_out) {
      if (out.knob == source) {
        throw std::invalid_argument("source '" + source + "' cannot be measured here: " + out.why);
      }
    }
    if (!seen.insert(source).second) {
      throw std::invalid_argument("source '" + source + "' named twice");
    }
  }
  if (SourcesOf(config).empty()) throw std::invalid_argument("no error source to measure");
}

std::uint64_t BudgetSeed(std::uint64_t base_seed, int seed_index) {
  return sweep::TrialSeed(base_seed, "budget", 0, seed_index);
}

std::vector<std::string> SourcesOf(const BudgetConfig& config) {
  return config.sources.empty() ? DefaultSources(config.cell, config.sensor) : config.sources;
}

std::vector<BudgetTrial> EnumerateBudgetTrials(const BudgetConfig& config) {
  std::vector<BudgetTrial> trials;
  const auto add = [&](Condition condition, const std::string& source) {
    for (int i = 0; i < config.seeds; ++i) {
      trials.push_back({condition, source, i, BudgetSeed(config.seed, i)});
    }
  };
  add(Condition::kDefault, "");
  add(Condition::kFloor, "");
  for (const std::string& source : SourcesOf(config)) {
    add(Condition::kAlone, source);
    add(Condition::kRemoved, source);
  }
  return trials;
}

sim::SimulationConfig CellOf(const BudgetConfig& config, const BudgetTrial& trial) {
  const SweepTrialOf of = ToSweepTrial(config, trial);
  return sweep::TrialCell(SweepConfigOf(config, of.others_zero), of.trial.source, of.trial.level);
}

std::vector<TrialOutcome> RunBudgetTrials(const BudgetConfig& config, int threads,
                                          const std::filesystem::path& work_dir,
                                          const ProgressFn& progress) {
  CheckBudgetConfig(config);
  const std::vector<BudgetTrial> trials = EnumerateBudgetTrials(config);
  const sweep::SweepConfig as_configured = SweepConfigOf(config, false);
  const sweep::SweepConfig others_zero = SweepConfigOf(config, true);
  std::vector<TrialOutcome> outcomes(trials.size());
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards done and error
  int done = 0;
  std::exception_ptr error;
  const auto work = [&] {
    for (size_t i; !failed && (i = next++) < trials.size();) {
      const SweepTrialOf of = ToSweepTrial(config, trials[i]);
      const std::filesystem::path trial_dir = work_dir / ("trial-" + std::to_string(i));
      try {
        outcomes[i] = {trials[i], sweep::RunTrial(of.others_zero ? others_zero : as_configured,
                                                  of.trial, trial_dir)};
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress && !failed) progress(done, static_cast<int>(trials.size()));
    }
  };
  std::vector<std::thread> pool;
  const int count = static_cast<int>(trials.size());
  for (int t = 1; t < std::min(threads, count); ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  std::error_code ignored;
  std::filesystem::remove_all(work_dir, ignored);
  if (error) std::rethrow_exception(error);
  return outcomes;
}

Budget Summarise(const BudgetConfig& config, const std::vector<TrialOutcome>& outcomes) {
  Budget budget;
  budget.config = config;
  budget.sources = SourcesOf(config);
  if (config.sources.empty()) DefaultSources(config.cell, config.sensor, &budget.left_out);
  const int method_column = sweep::ColumnIndex("method");
  // values[condition/source][benchmark][method][seed]
  std::map<std::string, std::map<std::string, std::map<std::string, BySeed>>> values;
  const auto key_of = [](const BudgetTrial& trial) {
    return std::string(ConditionName(trial.condition)) +
           (trial.source.empty() ? "" : "/" + trial.source);
  };
  for (const TrialOutcome& outcome : outcomes) {
    for (const sweep::Row& row : outcome.rows) {
      const std::string& method = row[static_cast<size_t>(method_column)];
      if (method == "-") {
        ++budget.failed_trials;
        continue;
      }
      if (std::find(budget.methods.begin(), budget.methods.end(), method) == budget.methods.end()) {
        budget.methods.push_back(method);
      }
      for (const std::string& benchmark : config.benchmarks) {
        BySeed& by_seed = values[key_of(outcome.trial)][benchmark][method];
        by_seed.resize(static_cast<size_t>(config.seeds), NAN);
        by_seed[static_cast<size_t>(outcome.trial.seed_index)] =
            sweep::RowNumber(row[static_cast<size_t>(sweep::ColumnIndex(benchmark + ".mean_mm"))]);
      }
    }
  }
  const BySeed none(static_cast<size_t>(config.seeds), NAN);
  const auto get = [&](const std::string& key, const std::string& benchmark,
                       const std::string& method) -> const BySeed& {
    const auto a = values.find(key);
    if (a == values.end()) return none;
    const auto b = a->second.find(benchmark);
    if (b == a->second.end()) return none;
    const auto c = b->second.find(method);
    return c == b->second.end() ? none : c->second;
  };
  for (const std::string& benchmark : config.benchmarks) {
    for (const std::string& method : budget.methods) {
      const BySeed& at_default = get("default", benchmark, method);
      const BySeed& at_floor = get("floor", benchmark, method);
      budget.default_error[benchmark][method] = report::MeanInterval95(at_default);
      budget.floor_error[benchmark][method] = report::MeanInterval95(at_floor);
      for (const std::string& source : budget.sources) {
        const BySeed& alone = get("alone/" + source, benchmark, method);
        const BySeed& removed = get("removed/" + source, benchmark, method);
        SourceEffect& effect = budget.effects[source][benchmark][method];
        effect.alone = report::MeanInterval95(alone);
        effect.alone_above_floor = PairedDifference(alone, at_floor);
        effect.removed_error = report::MeanInterval95(removed);
        effect.removed = PairedDifference(at_default, removed);
      }
    }
  }
  return budget;
}

std::vector<std::pair<std::string, double>> QuadratureShares(const Budget& budget,
                                                             const std::string& benchmark,
                                                             const std::string& method) {
  const auto at = [](const auto& map, const std::string& key) -> const auto& {
    return map.at(key);
  };
  const double total = at(at(budget.default_error, benchmark), method).mean;
  const double floor = at(at(budget.floor_error, benchmark), method).mean;
  if (!std::isfinite(total)) return {};
  std::vector<std::pair<std::string, double>> squares;
  const double floor_squared = std::isfinite(floor) ? floor * floor : 0.0;
  squares.emplace_back("floor", floor_squared);
  double sum = floor_squared;
  for (const std::string& source : budget.sources) {
    const double alone = at(at(at(budget.effects, source), benchmark), method).alone.mean;
    const double excess = std::isfinite(alone) ? std::max(0.0, alone * alone - floor_squared) : 0.0;
    squares.emplace_back(source, excess);
    sum += excess;
  }
  for (auto& [name, value] : squares) value = sum > 0 ? total * value / sum : 0.0;
  return squares;
}

}  // namespace rigidcal::budget
