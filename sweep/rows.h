#pragma once
// A sweep's table: one row per trial and calibration method, every parameter in the row (the
// trial's seed and every noise knob, units in the column names), the ground-truth error of each
// transform with the error theory's prediction beside it, and each benchmark's errors. The format
// is documented in sweep/README.md. CSV in the dataset's dialect (dataset/csv.h: no quoting; a
// reason's commas are written as semicolons).

#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "sweep/sweep_config.h"
#include "sweep/trials.h"

namespace rigidcal::sweep {

using Row = std::vector<std::string>;

/// The table's columns, in order.
const std::vector<std::string>& RowColumns();

/// The column index of `name` in RowColumns(); throws std::out_of_range for an unknown one.
int ColumnIndex(const std::string& name);

/// A numeric field's value: NaN for an empty field (a value that does not exist) or one that is not
/// a number in full.
double RowNumber(const std::string& field);

/// The rows of a trial that ran: one per method of the calibration (bench::MethodsOf), in its order.
std::vector<Row> TrialRows(const SweepConfig& config, const Trial& trial,
                           const bench::BenchResult& result);

/// The single row of a trial whose cell could not be calibrated or benchmarked (an arm that cannot
/// reach a dot of this cell, say): method "-", usable false, `why` as the reason. Such a trial is
/// finished (the same seed fails the same way), and counted in the plots as a failure.
Row FailedTrialRow(const SweepConfig& config, const Trial& trial, const std::string& why);

/// Runs one trial: its cell (TrialCell), bench::RunBench in the sweep's sensor mode with the
/// sweep's benchmarks; the rendered mode's images go under `work_dir` (removed afterwards). A cell
/// that the arms cannot touch (rig::UnreachableError) gives FailedTrialRow; anything else (no
/// OpenGL, a broken model) is thrown: it would fail every trial.
std::vector<Row> RunTrial(const SweepConfig& config, const Trial& trial,
                          const std::filesystem::path& work_dir);

}  // namespace rigidcal::sweep
