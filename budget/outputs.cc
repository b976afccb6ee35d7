#include "budget/outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "calib/version.h"
#include "dataset/csv.h"
#include "dataset/files.h"
#include "report/chart.h"
#include "sweep/rows.h"

namespace rigidcal::budget {
namespace {

using nlohmann::json;

const char* SensorName(bench::SensorMode sensor) {
  return sensor == bench::SensorMode::kAnalytic ? "analytic" : "rendered";
}

json Number(double value) { return std::isfinite(value) ? json(value) : json(); }

json Interval(const report::MeanInterval& m) {
  if (!std::isfinite(m.low) || !std::isfinite(m.high)) return json();
  return json::array({m.low, m.high});
}

std::string Mm(double value) {
  if (!std::isfinite(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

std::string WithInterval(const report::MeanInterval& m) {
  if (m.count == 0) return "-";
  return Mm(m.mean) + " [" + Mm(m.low) + ", " + Mm(m.high) + "]";
}

const SourceEffect& EffectOf(const Budget& budget, const std::string& source,
                             const std::string& benchmark, const std::string& method) {
  return budget.effects.at(source).at(benchmark).at(method);
}

// The source whose removal lowers the error the most (by the mean reduction), or "".
std::string LimitingSource(const Budget& budget, const std::string& benchmark,
                           const std::string& method) {
  std::string best;
  double most = -INFINITY;
  for (const std::string& source : budget.sources) {
    const double reduction = EffectOf(budget, source, benchmark, method).removed.mean;
    if (std::isfinite(reduction) && reduction > most) most = reduction, best = source;
  }
  return best;
}

// Sources ordered by the reduction their removal brings to `method` (largest first; unmeasured
// last).
std::vector<std::string> ByReduction(const Budget& budget, const std::string& benchmark,
                                     const std::string& method) {
  std::vector<std::string> order = budget.sources;
  const auto key = [&](const std::string& source) {
    const double value = EffectOf(budget, source, benchmark, method).removed.mean;
    return std::isfinite(value) ? value : -INFINITY;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](const std::string& a, const std::string& b) { return key(a) > key(b); });
  return order;
}

std::string BenchmarkTitle(const std::string& benchmark) {
  if (benchmark == "grasping") return "1. Grasping (tip to ring)";
  if (benchmark == "dual_arm") return "2. Dual-arm (deviation of PSM2 from PSM1's sphere)";
  if (benchmark == "spiral") return "3. Spiral (camera to truth)";
  if (benchmark == "moving_ecm") return "4. Moving endoscope (tip to ring, new ECM poses)";
  return benchmark;
}

cv::Mat Figure(const Budget& budget, const std::string& benchmark) {
  namespace chart = report::chart;
  // The palette holds 12 colours: the floor, the 10 largest sources (by their share of each
  // method's error, summed over methods) and the rest together.
  std::vector<std::pair<std::string, double>> total_share;
  for (const std::string& source : budget.sources) total_share.emplace_back(source, 0.0);
  for (const std::string& method : budget.methods) {
    const double total = budget.default_error.at(benchmark).at(method).mean;
    for (const auto& [name, share] : QuadratureShares(budget, benchmark, method)) {
      for (auto& [source, sum] : total_share) {
        if (source == name && total > 0) sum += share / total;
      }
    }
  }
  std::stable_sort(total_share.begin(), total_share.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  constexpr size_t kNamed = 10;
  chart::Bars bars;
  bars.title = "Error budget: " + BenchmarkTitle(benchmark) + ", " +
               std::to_string(budget.config.seeds) + " seeds";
  bars.x_label =
      "share of the default cell's squared mean error [%]: alone^2 - floor^2 per source, and "
      "floor^2";
  bars.stacks.push_back("floor (every source at 0)");
  for (size_t i = 0; i < total_share.size() && i < kNamed; ++i) {
    bars.stacks.push_back(total_share[i].first);
  }
  if (total_share.size() > kNamed) bars.stacks.push_back("the other sources");
  for (const std::string& method : budget.methods) {
    const std::vector<std::pair<std::string, double>> shares =
        QuadratureShares(budget, benchmark, method);
    const report::MeanInterval& measured = budget.default_error.at(benchmark).at(method);
    if (shares.empty() || !(measured.mean > 0)) continue;  // not measured, or exact
    std::vector<double> values(bars.stacks.size(), 0.0);
    for (const auto& [name, share] : shares) {
      const double percent = 100 * share / measured.mean;
      if (name == "floor") {
        values[0] = percent;
        continue;
      }
      const auto named = std::find(bars.stacks.begin(), bars.stacks.end(), name);
      if (named != bars.stacks.end()) {
        values[static_cast<size_t>(named - bars.stacks.begin())] = percent;
      } else {
        values.back() += percent;
      }
    }
    bars.categories.push_back(method);
    bars.values.push_back(values);
    bars.notes.push_back(Mm(measured.mean) + " mm");
  }
  return chart::StackedBars(bars);
}

}  // namespace

std::vector<std::string> HeadlineMethods(const Budget& budget) {
  std::vector<std::string> headline;
  for (const char* name : {"rigidcal", "tsai", "tsai_depth", "refined_charuco"}) {
    if (std::find(budget.methods.begin(), budget.methods.end(), name) != budget.methods.end()) {
      headline.emplace_back(name);
    }
  }
  return headline.empty() ? budget.methods : headline;
}

json BudgetJson(const Budget& budget) {
  const BudgetConfig& c = budget.config;
  json meta;
  meta["generator"] = "rigidcal budget";
  meta["version"] = Version();
  meta["source_revision"] = SourceRevision();
  meta["seed"] = c.seed;
  meta["seeds"] = c.seeds;
  std::vector<std::uint64_t> trial_seeds;
  for (int i = 0; i < c.seeds; ++i) trial_seeds.push_back(BudgetSeed(c.seed, i));
  meta["trial_seeds"] = trial_seeds;
  meta["sensor"] = SensorName(c.sensor);
  meta["benchmarks"] = c.benchmarks;
  meta["quick_benchmarks"] = c.quick_benchmarks;
  meta["cell_file"] = c.cell_file.empty() ? json("(built in: models/cell.yaml)")
                                          : json(dataset::YamlSafeText(c.cell_file.string()));
  meta["config_yaml"] = sim::SimulationConfigYaml(c.cell);
  json values = json::object();
  for (const std::string& source : budget.sources) {
    const sim::NoiseKnob* knob = sim::FindNoiseKnob(source);
    values[source] = {{"value", c.cell.noise.*knob->member}, {"description", knob->description}};
  }
  meta["sources"] = values;
  json left_out = json::array();
  for (const LeftOut& out : budget.left_out)
    left_out.push_back({{"knob", out.knob}, {"why", out.why}});
  meta["left_out"] = left_out;
  meta["failed_trials"] = budget.failed_trials;
  meta["methods"] = budget.methods;

  json out;
  out["meta"] = meta;
  for (const auto& [name, table] :
       {std::pair{"default", &budget.default_error}, std::pair{"floor", &budget.floor_error}}) {
    json reference = json::object();
    for (const auto& [benchmark, by_method] : *table) {
      for (const auto& [method, m] : by_method) {
        reference[benchmark][method] = {
            {"mean_mm", Number(m.mean)}, {"ci95_mm", Interval(m)}, {"seeds", m.count}};
      }
    }
    out[name] = reference;
  }
  json sources = json::object();
  json limiting = json::object();
  for (const std::string& benchmark : c.benchmarks) {
    for (const std::string& method : budget.methods) {
      for (const std::string& source : budget.sources) {
        const SourceEffect& e = EffectOf(budget, source, benchmark, method);
        sources[source][benchmark][method] = {
            {"alone_mean_mm", Number(e.alone.mean)},
            {"alone_ci95_mm", Interval(e.alone)},
            {"alone_above_floor_mean_mm", Number(e.alone_above_floor.mean)},
            {"alone_above_floor_ci95_mm", Interval(e.alone_above_floor)},
            {"removed_mean_mm", Number(e.removed.mean)},
            {"removed_ci95_mm", Interval(e.removed)},
            {"removed_error_mean_mm", Number(e.removed_error.mean)},
            {"removed_error_ci95_mm", Interval(e.removed_error)},
            {"seeds", e.removed.count}};
      }
      const std::string limit = LimitingSource(budget, benchmark, method);
      if (!limit.empty()) {
        const SourceEffect& e = EffectOf(budget, limit, benchmark, method);
        limiting[benchmark][method] = {{"source", limit},
                                       {"removed_mean_mm", Number(e.removed.mean)},
                                       {"removed_ci95_mm", Interval(e.removed)}};
      }
    }
  }
  out["sources"] = sources;
  out["limiting"] = limiting;
  return out;
}

std::string BudgetMarkdown(const Budget& budget) {
  const BudgetConfig& c = budget.config;
  const std::vector<std::string> headline = HeadlineMethods(budget);
  std::ostringstream md;
  md << "# rigidcal budget: which error source limits each method\n\n";
  md << "Generated by `rigidcal budget` (" << Version() << ", " << SourceRevision()
     << "): " << c.seeds << " seeds (base seed " << c.seed << "), the " << SensorName(c.sensor)
     << " sensor mode, " << (c.quick_benchmarks ? "quick" : "full") << " benchmarks. Cell: "
     << (c.cell_file.empty() ? "the built-in cell (models/cell.yaml)"
                             : "`" + dataset::YamlSafeText(c.cell_file.string()) + "`")
     << "; every source at its value there (budget.json meta.sources). Every error is against the "
        "simulator's ground truth, in millimetres, the mean over seeds with its 95 % interval.\n\n";
  md << "How to read it (budget/README.md): **alone** is the error of a cell with only that "
        "source (every other at zero), beside the **floor** (every source at zero: what the "
        "renderer, the detector and the method leave on exact data); **removed** is how much the "
        "default cell's error falls when only that source is set to zero, paired seed by seed. "
        "The source with the largest removed value limits the method; an interval that holds 0 "
        "says removing it alone changes nothing measurable.\n\n";
  if (budget.failed_trials > 0) {
    md << budget.failed_trials
       << " trial(s) failed (the cell's arms could not touch its dots); their seeds give no value "
          "in that condition (budget.json meta.failed_trials).\n\n";
  }
  if (!budget.left_out.empty()) {
    md << "Not measured here:";
    for (size_t i = 0; i < budget.left_out.size(); ++i) {
      md << (i ? ";" : "") << " `" << budget.left_out[i].knob << "` (" << budget.left_out[i].why
         << ")";
    }
    md << ".\n\n";
  }
  for (const std::string& benchmark : c.benchmarks) {
    md << "## " << BenchmarkTitle(benchmark) << "\n\n";
    md << "![budget](budget-" << benchmark << ".png)\n\n";
    md << "| method | default cell | floor | limiting source | its removal lowers the error by "
          "|\n| --- | ---: | ---: | --- | ---: |\n";
    for (const std::string& method : budget.methods) {
      const std::string limit = LimitingSource(budget, benchmark, method);
      md << "| " << method << " | " << WithInterval(budget.default_error.at(benchmark).at(method))
         << " | " << WithInterval(budget.floor_error.at(benchmark).at(method)) << " | "
         << (limit.empty() ? "-" : "`" + limit + "`") << " | "
         << (limit.empty() ? "-" : WithInterval(EffectOf(budget, limit, benchmark, method).removed))
         << " |\n";
    }
    md << "\nEach source, ordered by its removal's effect on `" << headline.front()
       << "`: alone (the error with only it) / removed (the fall in the default cell's error "
          "without it).\n\n| source |";
    for (const std::string& method : headline) md << " " << method << " alone | removed |";
    md << "\n| --- |";
    for (size_t i = 0; i < headline.size(); ++i) md << " ---: | ---: |";
    md << "\n";
    for (const std::string& source : ByReduction(budget, benchmark, headline.front())) {
      md << "| `" << source << "` |";
      for (const std::string& method : headline) {
        const SourceEffect& e = EffectOf(budget, source, benchmark, method);
        md << " " << WithInterval(e.alone) << " | " << WithInterval(e.removed) << " |";
      }
      md << "\n";
    }
    md << "\n";
  }
  return md.str();
}

std::string TrialsCsv(const std::vector<TrialOutcome>& outcomes) {
  std::vector<std::string> header = {"condition", "budget_source", "seed_index"};
  for (const std::string& column : sweep::RowColumns()) header.push_back(column);
  std::string text = dataset::CsvLine(header);
  for (const TrialOutcome& outcome : outcomes) {
    for (const sweep::Row& row : outcome.rows) {
      std::vector<std::string> line = {ConditionName(outcome.trial.condition), outcome.trial.source,
                                       std::to_string(outcome.trial.seed_index)};
      line.insert(line.end(), row.begin(), row.end());
      text += dataset::CsvLine(line);
    }
  }
  return text;
}

json WriteBudgetOutputs(const Budget& budget, const std::vector<TrialOutcome>& outcomes,
                        const std::filesystem::path& folder) {
  const json summary = BudgetJson(budget);
  dataset::WriteFileAtomically(folder / "budget.json", summary.dump(2) + "\n");
  dataset::WriteFileAtomically(folder / "budget.md", BudgetMarkdown(budget));
  dataset::WriteFileAtomically(folder / "trials.csv", TrialsCsv(outcomes));
  for (const std::string& benchmark : budget.config.benchmarks) {
    report::chart::WritePng(folder / ("budget-" + benchmark + ".png"), Figure(budget, benchmark));
  }
  return summary;
}

}  // namespace rigidcal::budget
