#pragma once
// `rigidcal plot SWEEP`: a sweep's table as figures and a Markdown report. Per noise source, error
// against the knob's level for each method: the mean over the trials with a bar of +-1 sample
// standard deviation, and the error theory's prediction (calib/error_theory.h, as
// scenarios/evaluate.h states it per trial) as a grey line where a theory applies. The report
// gives the same numbers as tables, with how many trials each mean is over.

#include <filesystem>
#include <string>
#include <vector>

namespace rigidcal::sweep {

/// A quantity plotted against the level: a column of the table, which rows it is read from (the
/// methods that own it), and its name in words.
struct SweepMetric {
  std::string column;  ///< "hand_eye.X_KC.board_points_mm"
  std::string title;   ///< "camera on the ECM (X_KC), board points RMS"
  /// The methods whose rows carry it (empty: every method's row).
  std::vector<std::string> methods;
  std::string predicted_column;  ///< Its theory column, or empty.
};

/// The metrics of the report: PSM1's registration, the camera's, the hand-eye, and each benchmark
/// that the table holds.
std::vector<SweepMetric> ReportMetrics(const std::vector<std::string>& benchmarks_present);

struct PlotSummary {
  std::vector<std::filesystem::path> figures;
  std::filesystem::path report;
};

/// Writes out_dir/<source>.png per noise source and out_dir/report.md (atomically). `table` is a
/// sweep's rows.csv (with its sweep.yaml beside it, whose configuration the report quotes).
/// Throws dataset::InputError for a table that does not read.
PlotSummary PlotSweep(const std::filesystem::path& table, const std::filesystem::path& out_dir);

}  // namespace rigidcal::sweep
