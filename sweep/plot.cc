#include "sweep/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "dataset/files.h"
#include "report/chart.h"
#include "report/statistics.h"
#include "scenarios/calibrate.h"
#include "scenarios/evaluate.h"
#include "sweep/cell_parameters.h"
#include "sweep/rows.h"
#include "sweep/run.h"

namespace rigidcal::sweep {
namespace {

// A cell of the report: the trials' values at one level (report::SampleStatsOf) and how many trials
// could have given one.
struct Stat {
  int n = 0, trials = 0;
  double mean = NAN, sd = NAN;
};

Stat StatOf(const std::vector<double>& values, int trials) {
  const report::SampleStats s = report::SampleStatsOf(values);
  return {s.count, trials, s.mean, s.sd};
}

// The table by source, then level, then method.
struct Level {
  double value = 0;
  int trials = 0;  ///< Distinct trials, failed ones included.
  int failed = 0;  ///< Trials whose cell failed (no method ran).
  std::map<std::string, std::vector<const Row*>> by_method;
};
struct Source {
  std::string knob;
  std::map<int, Level> levels;  ///< By level_index.
};

std::string Cell(const Stat& s) {
  if (s.n == 0) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.3g ± %.2g", s.mean, s.sd);
  std::string cell = text;
  if (s.n < s.trials) cell += " (" + std::to_string(s.n) + "/" + std::to_string(s.trials) + ")";
  return cell;
}

std::string FileSafe(std::string name) {
  for (char& c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  }
  return name;
}

}  // namespace

std::vector<SweepMetric> ReportMetrics(const std::vector<std::string>& benchmarks_present) {
  using namespace scenarios;
  std::vector<SweepMetric> metrics = {
      {"PSM1.X_WB.board_points_mm",
       "PSM1 base (X_WB): board points RMS, mm",
       {kArmMethodDotOne, kArmMethodProcrustes},
       "PSM1.X_WB.predicted_board_points_mm"},
      {"camera.X_WC.board_points_mm",
       "camera in W at the calibration pose (X_WC): board points RMS, mm",
       {kArmMethodDotOne, kCameraMethodColourRange, kCameraMethodStereoDense,
        kCameraMethodStereoLeft, kCameraMethodStereoJoint},
       "camera.X_WC.predicted_board_points_mm"},
      {"hand_eye.X_KC.board_points_mm",
       "camera on the ECM tip (X_KC): board points RMS, mm",
       {},
       "hand_eye.X_KC.predicted_board_points_mm"},
  };
  const std::map<std::string, std::string> titles = {
      {"grasping", "benchmark 1, grasping: mean tip-to-ring error, mm"},
      {"dual_arm", "benchmark 2, dual-arm: mean deviation, mm"},
      {"spiral", "benchmark 3, spiral: mean camera-to-truth error, mm"},
      {"moving_ecm", "benchmark 4, moving endoscope: mean tip-to-ring error, mm"}};
  for (const std::string& benchmark : benchmarks_present) {
    metrics.push_back({benchmark + ".mean_mm", titles.at(benchmark), {}, ""});
  }
  return metrics;
}

namespace {

// A row's level; a table whose level is not a number is refused (a corrupt or foreign table).
double LevelOf(const std::filesystem::path& table, const Row& row) {
  const std::string& text = row[ColumnIndex("level")];
  const double value = RowNumber(text);
  if (!std::isfinite(value)) {
    throw dataset::InputError(table, 0,
                              "a row's level '" + text + "' is not a number: the table is corrupt");
  }
  return value;
}

}  // namespace

PlotSummary PlotSweep(const std::filesystem::path& table, const std::filesystem::path& out_dir) {
  const TableContents contents = ReadTable(table, "");
  if (contents.rows.empty()) {
    throw dataset::InputError(table, 0,
                              "the table has no rows: nothing to plot (is the sweep finished?)");
  }
  std::filesystem::create_directories(out_dir);
  std::filesystem::path meta_file = table;
  meta_file.replace_extension(".yaml");
  if (table.filename() == "rows.csv") meta_file = table.parent_path() / "sweep.yaml";
  const bool has_meta = std::filesystem::exists(meta_file);
  const TableMeta meta = has_meta ? ReadMeta(meta_file) : TableMeta{};

  std::vector<Source> sources;
  std::vector<std::string> methods;
  std::vector<std::string> benchmarks;
  const int c_source = ColumnIndex("source");
  // First the sources (in table order) and their levels (in the order of their values: the sweep
  // file may list them in any order).
  std::map<std::string, std::set<double>> level_order;
  for (const Row& row : contents.rows) {
    const std::string& knob = row[c_source];
    if (std::none_of(sources.begin(), sources.end(),
                     [&](const Source& s) { return s.knob == knob; })) {
      sources.push_back(Source{knob, {}});
    }
    level_order[knob].insert(LevelOf(table, row));
  }
  std::set<std::string> trials_seen;  // trial indices are unique over the sweep
  for (const Row& row : contents.rows) {
    const std::string& knob = row[c_source];
    Source& source = *std::find_if(sources.begin(), sources.end(),
                                   [&](const Source& s) { return s.knob == knob; });
    const double value = LevelOf(table, row);
    const auto& order = level_order[knob];
    Level& level = source.levels[static_cast<int>(std::distance(order.begin(), order.find(value)))];
    level.value = value;
    if (trials_seen.insert(row[ColumnIndex("trial_index")]).second) ++level.trials;
    const std::string& method = row[ColumnIndex("method")];
    if (method == "-") {
      ++level.failed;
      continue;
    }
    level.by_method[method].push_back(&row);
    if (std::find(methods.begin(), methods.end(), method) == methods.end())
      methods.push_back(method);
    for (const std::string& benchmark : BenchmarkNames()) {
      if (!row[ColumnIndex(benchmark + ".count")].empty() &&
          std::find(benchmarks.begin(), benchmarks.end(), benchmark) == benchmarks.end()) {
        benchmarks.push_back(benchmark);
      }
    }
  }
  std::sort(benchmarks.begin(), benchmarks.end(), [](const std::string& a, const std::string& b) {
    const auto& names = BenchmarkNames();
    return std::find(names.begin(), names.end(), a) < std::find(names.begin(), names.end(), b);
  });
  const std::vector<SweepMetric> metrics = ReportMetrics(benchmarks);

  PlotSummary summary;
  std::ostringstream md;
  md << "# Noise sweep " << table.parent_path().filename().string() << "\n\n";
  if (has_meta) {
    md << "Config id `" << meta.config_id << "`, " << meta.total_trials << " trials, sensor mode **"
       << meta.sensor << "**" << (meta.sensor == "analytic" ? " (fast mode: no rendering)" : "")
       << ", source revision `" << meta.source_revision << "`. The configuration is in `"
       << meta_file.filename().string() << "`.\n\n";
  }
  md << "Figures: one per noise knob below; the dashed line is the theory's prediction.\n"
        "Each cell: mean ± sample standard deviation over the trials at that level (with `(n/N)` "
        "when\n"
        "only n of the N trials gave a value: the method was unusable in the others). `theory "
        "(m)`: the\n"
        "error theory's prediction for method m (scenarios/evaluate.h), mean over the trials; "
        "none\n"
        "exists for the AX = XB methods.\n";

  for (const Source& source : sources) {
    md << "\n## " << source.knob << "\n\n";
    if (const CellParameter* parameter = FindCellParameter(source.knob)) {
      md << "A parameter of the cell, not a noise source (" << parameter->description
         << "): the noise sources are as the sweep configured them, and the theory's lines are "
            "their prediction at each level's geometry.\n\n";
    } else {
      md << (scenarios::PredictionModelsKnob(source.knob)
                 ? "The theory models this source.\n\n"
                 : "The theory leaves this source out: its lines are the prediction from the other "
                   "sources at their configured levels.\n\n");
    }
    int failed = 0, trials = 0;
    for (const auto& [index, level] : source.levels) failed += level.failed, trials += level.trials;
    if (failed > 0) {
      md << failed << " of " << trials
         << " trials failed (the arms could not touch the cell drawn): ";
      for (const auto& [index, level] : source.levels) {
        if (level.failed)
          md << level.failed << " at " << dataset::FormatNumber(level.value) << "; ";
      }
      md << "\n\n";
    }
    std::vector<cv::Mat> panels;
    for (const SweepMetric& metric : metrics) {
      // The metric's methods that the table has (a stereo cell has no rigidcal_colour_range, a
      // D435 cell no stereo method).
      std::vector<std::string> metric_methods;
      for (const std::string& method : metric.methods.empty() ? methods : metric.methods) {
        if (std::find(methods.begin(), methods.end(), method) != methods.end())
          metric_methods.push_back(method);
      }
      const int column = ColumnIndex(metric.column);
      report::chart::Axes axes;
      axes.title = metric.title;
      axes.x_label = source.knob;
      axes.y_label = "mm";
      std::vector<report::chart::Series> series;
      md << "**" << metric.title << "**\n\n| method |";
      for (const auto& [index, level] : source.levels)
        md << " " << dataset::FormatNumber(level.value) << " |";
      md << "\n|---|";
      for (size_t i = 0; i < source.levels.size(); ++i) md << "---|";
      md << "\n";
      int colour = 0;
      for (const std::string& method : metric_methods) {
        report::chart::Series s;
        s.label = method;
        s.colour = report::chart::SeriesColour(colour++);
        s.markers = true;
        bool any = false;
        md << "| " << method << " |";
        for (const auto& [index, level] : source.levels) {
          std::vector<double> values;
          const auto it = level.by_method.find(method);
          if (it != level.by_method.end()) {
            for (const Row* row : it->second) values.push_back(RowNumber((*row)[column]));
          }
          const Stat stat = StatOf(values, level.trials);
          any = any || stat.n > 0;
          s.x.push_back(level.value);
          s.y.push_back(stat.mean);
          s.y_low.push_back(stat.mean - stat.sd);
          s.y_high.push_back(stat.mean + stat.sd);
          md << " " << Cell(stat) << " |";
        }
        md << "\n";
        if (any) series.push_back(std::move(s));
      }
      // The theory of each method that has one (a dashed line in the method's colour): the paper's
      // arm registration and Procrustes (Fitzpatrick-West), the paper's camera, the paper's chains.
      for (size_t m = 0; m < metric_methods.size() && !metric.predicted_column.empty(); ++m) {
        const std::string& method = metric_methods[m];
        report::chart::Series theory;
        theory.label = "theory (" + method + ")";
        theory.colour = report::chart::SeriesColour(static_cast<int>(m));
        theory.dashed = true;
        std::string cells;
        bool any = false;
        for (const auto& [index, level] : source.levels) {
          std::vector<double> values;
          const auto it = level.by_method.find(method);
          if (it != level.by_method.end()) {
            for (const Row* row : it->second) {
              values.push_back(RowNumber((*row)[ColumnIndex(metric.predicted_column)]));
            }
          }
          const Stat stat = StatOf(values, level.trials);
          any = any || stat.n > 0;
          theory.x.push_back(level.value);
          theory.y.push_back(stat.mean);
          cells += " " +
                   (stat.n ? dataset::FormatNumber(std::round(stat.mean * 1000) / 1000)
                           : std::string("-")) +
                   " |";
        }
        if (!any) continue;
        md << "| theory (" << method << ") |" << cells << "\n";
        series.push_back(std::move(theory));
      }
      md << "\n";
      panels.push_back(report::chart::Chart(axes, series, {1100, 560}));
    }
    const cv::Mat figure = report::chart::WithTitle(
        report::chart::Tile(panels, 2),
        "noise sweep: " + source.knob +
            " (mean +- 1 sd over the trials; dashed: the error theory's prediction)");
    const std::filesystem::path file = out_dir / (FileSafe(source.knob) + ".png");
    report::chart::WritePng(file, figure);
    summary.figures.push_back(file);
    md << "![" << source.knob << "](" << file.filename().string() << ")\n";
  }
  summary.report = out_dir / "report.md";
  dataset::WriteFileAtomically(summary.report, md.str());
  return summary;
}

}  // namespace rigidcal::sweep
