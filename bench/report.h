#pragma once
// The benchmark's outputs in a folder (each file written atomically):
//   summary.json        per benchmark and method max_mm, mean_mm, std_mm (dual-arm per radius, keys
//                       r10 r20 r30 r40) under grasping, grasping_known_location, dual_arm,
//                       spiral, spiral_centroid, moving_ecm; the calibration's ground-truth errors under calibration; configuration, seed,
//                       source revision and meta.timings_s under meta
//   *.csv               one row per measurement (grasping, moving_ecm, ring_observations,
//                       dual_arm, spiral, spiral_centroid, calibration_errors)
//   report.md           the tables in the published layout, the figures embedded
//   *.png               figures.h
//   calibration.yaml    the calibration that was benchmarked
// With several seeds (WriteSeedsOutputs) the CSVs get a leading seed column, per_seed.csv holds
// every benchmark's per-seed means, and summary.json's method objects the intervals over seeds.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench/bench.h"
#include "bench/figures.h"

namespace rigidcal::bench {

/// summary.json's content. `report_seconds` is the time the other outputs took (meta.timings_s).
nlohmann::json SummaryJson(const BenchResult& result, double report_seconds);

/// report.md's text, with `figures` embedded.
std::string ReportMarkdown(const BenchResult& result, const nlohmann::json& summary,
                           const std::vector<Figure>& figures);

/// Writes everything of several seeds' results (bench/seeds.h) into `out_dir` (created): the CSVs
/// pooled with a leading `seed` column, per_seed.csv (every benchmark's mean and max per seed and
/// method), summary.json of the pooled rows with the seed statistics (AddSeedStatistics),
/// report.md with their tables, and the figures and calibration.yaml of the first seed.
nlohmann::json WriteSeedsOutputs(const std::vector<BenchResult>& per_seed,
                                 const std::filesystem::path& out_dir);

/// Writes everything into `out_dir` (created). Returns summary.json's content.
nlohmann::json WriteBenchOutputs(const BenchResult& result, const std::filesystem::path& out_dir);

}  // namespace rigidcal::bench
