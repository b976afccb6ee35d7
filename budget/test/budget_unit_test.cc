// The budget's bookkeeping: which sources it measures, the cell of every condition, paired seeds,
// its refusals, and the arithmetic of its summary on hand-made rows (the trials themselves are
// sweep::RunTrial, tested in sweep/; budget_accuracy_test runs real ones).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "budget/budget.h"
#include "budget/outputs.h"
#include "calib/test/testing.h"
#include "dataset/files.h"
#include "sim/analytic_sensor.h"
#include "sweep/rows.h"

namespace rigidcal::budget {
namespace {

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(BudgetSources, EveryNonzeroErrorSourceOfTheCellAndNoImagerParameter) {
  const sim::SimulationConfig cell = sim::DefaultSimulationConfig();
  std::vector<LeftOut> left_out;
  const std::vector<std::string> rendered =
      DefaultSources(cell, bench::SensorMode::kRendered, &left_out);
  for (const sim::NoiseKnob& knob : sim::NoiseKnobs()) {
    const bool expected = !knob.must_be_positive && cell.noise.*knob.member != 0;
    EXPECT_EQ(Contains(rendered, knob.name), expected) << knob.name;
  }
  EXPECT_FALSE(Contains(rendered, "depth_focal_px"));
  EXPECT_FALSE(Contains(rendered, "depth_baseline_m"));
  EXPECT_TRUE(Contains(rendered, "kinematic_error_mean_mm"));
  EXPECT_EQ(rendered.size() + left_out.size(), sim::NoiseKnobs().size());

  // The fast mode leaves out what it does not model (it would measure a flat zero).
  const std::vector<std::string> analytic = DefaultSources(cell, bench::SensorMode::kAnalytic);
  size_t rendered_only = 0;
  for (const std::string& knob : sim::KnobsWithoutEffectInAnalyticMode()) {
    EXPECT_FALSE(Contains(analytic, knob)) << knob;
    rendered_only += Contains(rendered, knob);
  }
  EXPECT_EQ(analytic.size() + rendered_only, rendered.size());

  // A knob at zero in the cell has nothing to remove.
  sim::SimulationConfig quiet = cell;
  quiet.noise.touch_placement_mm = 0;
  EXPECT_FALSE(Contains(DefaultSources(quiet, bench::SensorMode::kRendered), "touch_placement_mm"));
}

TEST(BudgetCells, EachConditionIsTheCellItNames) {
  BudgetConfig config;
  config.seeds = 3;
  config.sources = {"touch_placement_mm", "depth_scale_bias"};
  const sim::NoiseConfig& configured = config.cell.noise;
  for (const BudgetTrial& trial : EnumerateBudgetTrials(config)) {
    const sim::SimulationConfig cell = CellOf(config, trial);
    for (const sim::NoiseKnob& knob : sim::NoiseKnobs()) {
      const double value = cell.noise.*knob.member;
      const double as_configured = configured.*knob.member;
      double expected = as_configured;
      if (!knob.must_be_positive) {
        switch (trial.condition) {
          case Condition::kDefault:
            break;
          case Condition::kFloor:
            expected = 0;
            break;
          case Condition::kAlone:
            expected = knob.name == trial.source ? as_configured : 0;
            break;
          case Condition::kRemoved:
            expected = knob.name == trial.source ? 0 : as_configured;
            break;
        }
      }
      EXPECT_EQ(value, expected) << ConditionName(trial.condition) << " " << trial.source << " "
                                 << knob.name;
    }
    // Nothing but the noise differs.
    EXPECT_EQ(sim::SimulationConfigYaml({cell.cell, cell.camera, configured, cell.procedure}),
              sim::SimulationConfigYaml(config.cell));
  }
}

TEST(BudgetTrials, EveryConditionRunsTheSameSeeds) {
  BudgetConfig config;
  config.seeds = 4;
  config.sources = {"touch_placement_mm", "color_noise_sigma", "kinematic_error_mean_mm"};
  const std::vector<BudgetTrial> trials = EnumerateBudgetTrials(config);
  ASSERT_EQ(trials.size(), 4u * (2 + 2 * 3));
  std::set<std::uint64_t> distinct;
  for (const BudgetTrial& trial : trials) {
    EXPECT_EQ(trial.seed, BudgetSeed(config.seed, trial.seed_index));
    distinct.insert(trial.seed);
  }
  EXPECT_EQ(distinct.size(), 4u);  // one seed per index, whatever the condition
  BudgetConfig other = config;
  other.seed = 2;
  EXPECT_NE(BudgetSeed(other.seed, 0), BudgetSeed(config.seed, 0));
}

TEST(BudgetConfigCheck, RefusesWhatCannotGiveAnInterval) {
  const auto refused = [](const BudgetConfig& config, const std::string& words) {
    try {
      CheckBudgetConfig(config);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "not refused: " << words;
  };
  BudgetConfig config;
  EXPECT_NO_THROW(CheckBudgetConfig(config));
  BudgetConfig one = config;
  one.seeds = 1;
  refused(one, "at least 2 seeds");
  BudgetConfig no_benchmark = config;
  no_benchmark.benchmarks = {};
  refused(no_benchmark, "needs a benchmark");
  BudgetConfig unknown_benchmark = config;
  unknown_benchmark.benchmarks = {"grasp"};
  refused(unknown_benchmark, "unknown benchmark 'grasp'");
  BudgetConfig twice = config;
  twice.sources = {"touch_placement_mm", "touch_placement_mm"};
  refused(twice, "named twice");
  BudgetConfig unknown = config;
  unknown.sources = {"touch_mm"};
  refused(unknown, "unknown noise knob 'touch_mm'");
  BudgetConfig parameter = config;
  parameter.sources = {"depth_focal_px"};
  refused(parameter, "a parameter of the imager");
  BudgetConfig zero = config;
  zero.cell.noise.touch_placement_mm = 0;
  zero.sources = {"touch_placement_mm"};
  refused(zero, "zero in this cell");
  // A knob only the rendered mode models, and that the cell has.
  std::string rendered_only;
  for (const std::string& knob : sim::KnobsWithoutEffectInAnalyticMode()) {
    if (config.cell.noise.*sim::FindNoiseKnob(knob)->member != 0) rendered_only = knob;
  }
  if (!rendered_only.empty()) {
    BudgetConfig fast = config;
    fast.sources = {rendered_only};
    refused(fast, "rendered depth image only");
    fast.sensor = bench::SensorMode::kRendered;
    EXPECT_NO_THROW(CheckBudgetConfig(fast));
  }
}

// A row of sweep's table with the method and the grasping mean set.
sweep::Row RowOf(const std::string& method, double grasping_mm) {
  sweep::Row row(sweep::RowColumns().size());
  row[static_cast<size_t>(sweep::ColumnIndex("method"))] = method;
  row[static_cast<size_t>(sweep::ColumnIndex("grasping.mean_mm"))] =
      std::isfinite(grasping_mm) ? dataset::FormatNumber(grasping_mm) : "";
  return row;
}

TEST(BudgetSummary, PairedDifferencesAndIntervalsOverSeeds) {
  BudgetConfig config;
  config.seeds = 3;
  config.benchmarks = {"grasping"};
  config.sources = {"touch_placement_mm", "color_noise_sigma"};
  // Grasping errors by seed (mm): default d, floor f, touch alone / removed, colour alone / removed.
  const std::map<std::string, std::vector<double>> by_condition = {
      {"default", {1.0, 1.2, 1.4}},
      {"floor", {0.1, 0.1, 0.1}},
      {"alone/touch_placement_mm", {0.5, 0.6, 0.7}},
      {"removed/touch_placement_mm", {0.8, 1.0, 1.2}},
      {"alone/color_noise_sigma", {0.1, NAN, 0.1}},
      {"removed/color_noise_sigma", {1.0, 1.2, 1.4}}};
  std::vector<TrialOutcome> outcomes;
  for (const BudgetTrial& trial : EnumerateBudgetTrials(config)) {
    const std::string key = std::string(ConditionName(trial.condition)) +
                            (trial.source.empty() ? "" : "/" + trial.source);
    const double value = by_condition.at(key)[static_cast<size_t>(trial.seed_index)];
    outcomes.push_back({trial, {RowOf("rigidcal", value), RowOf("tsai", 2 * value)}});
  }
  // A failed trial (the cell's arms could not reach) gives no value and is counted.
  outcomes.back().rows = {RowOf("-", NAN)};
  const Budget budget = Summarise(config, outcomes);
  EXPECT_EQ(budget.methods, (std::vector<std::string>{"rigidcal", "tsai"}));
  EXPECT_EQ(budget.failed_trials, 1);

  const report::MeanInterval& d = budget.default_error.at("grasping").at("rigidcal");
  EXPECT_NEAR(d.mean, 1.2, 1e-12);
  // t(0.975, 2) = 4.303, s = 0.2: half-width 4.303 * 0.2 / sqrt(3).
  EXPECT_NEAR(d.high - d.mean, 4.302653 * 0.2 / std::sqrt(3.0), 1e-5);

  const SourceEffect& touch = budget.effects.at("touch_placement_mm").at("grasping").at("rigidcal");
  EXPECT_NEAR(touch.alone.mean, 0.6, 1e-12);
  EXPECT_NEAR(touch.alone_above_floor.mean, 0.5, 1e-12);
  // default - removed is 0.2 on every seed: a paired interval of zero width.
  EXPECT_NEAR(touch.removed.mean, 0.2, 1e-12);
  EXPECT_NEAR(touch.removed.high - touch.removed.low, 0, 1e-12);
  EXPECT_NEAR(touch.removed_error.mean, 1.0, 1e-12);
  const SourceEffect& colour = budget.effects.at("color_noise_sigma").at("grasping").at("rigidcal");
  EXPECT_EQ(colour.alone.count, 2);  // seed 1 gave no value
  EXPECT_NEAR(colour.removed.mean, 0, 1e-12);
  // The failed trial was the last: colour removed, seed 2, both methods.
  EXPECT_EQ(budget.effects.at("color_noise_sigma").at("grasping").at("tsai").removed.count, 2);

  // The shares add up to the default error: floor 0.1^2, touch 0.6^2 - 0.1^2, colour 0.
  const auto shares = QuadratureShares(budget, "grasping", "rigidcal");
  double sum = 0;
  for (const auto& [name, share] : shares) sum += share;
  EXPECT_NEAR(sum, 1.2, 1e-12);
  ASSERT_EQ(shares.size(), 3u);
  EXPECT_EQ(shares[0].first, "floor");
  EXPECT_NEAR(shares[0].second, 1.2 * 0.01 / 0.36, 1e-12);
  EXPECT_NEAR(shares[1].second, 1.2 * 0.35 / 0.36, 1e-12);
  EXPECT_NEAR(shares[2].second, 0, 1e-12);

  // The files: the JSON's keys as budget/README.md names them, and a figure per benchmark.
  const std::filesystem::path folder = testing::TestTempPath("budget-out");
  std::filesystem::create_directories(folder);
  const nlohmann::json json = WriteBudgetOutputs(budget, outcomes, folder);
  const nlohmann::json& cell = json["sources"]["touch_placement_mm"]["grasping"]["rigidcal"];
  EXPECT_NEAR(cell["alone_mean_mm"].get<double>(), 0.6, 1e-12);
  EXPECT_NEAR(cell["removed_mean_mm"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(cell["removed_ci95_mm"].size(), 2u);
  EXPECT_EQ(json["limiting"]["grasping"]["rigidcal"]["source"], "touch_placement_mm");
  EXPECT_EQ(json["meta"]["seeds"], 3);
  EXPECT_EQ(json["meta"]["trial_seeds"].size(), 3u);
  EXPECT_TRUE(json["meta"]["config_yaml"].is_string());
  for (const char* name : {"budget.json", "budget.md", "trials.csv", "budget-grasping.png"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(folder / name)) << name;
  }
  const std::string md = dataset::ReadTextFile(folder / "budget.md");
  EXPECT_NE(md.find("| rigidcal | 1.200 ["), std::string::npos) << md;
  EXPECT_NE(md.find("`touch_placement_mm`"), std::string::npos);
  // One header line and a line per row.
  const std::string csv = dataset::ReadTextFile(folder / "trials.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 3 * 6 - 1);
}

}  // namespace
}  // namespace rigidcal::budget
