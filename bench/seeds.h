#pragma once
// The bench over many seeds (`rigidcal bench --seeds N`): a claim that one method beats another
// needs the spread over independent cells, not one draw. Each seed is a whole RunBench (its own
// true cell, noise and calibration); the seeds' rows are pooled for max / mean / std over every
// trial, and each figure also gets its per-seed means, the 95 % interval of their mean, and, for
// every method but the paper's, the paired difference to `rigidcal` seed by seed (the same cell
// under both methods, so the cell's own luck cancels).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/bench.h"

namespace rigidcal::bench {

/// One result holding every seed's rows (grasping, moving ECM, dual-arm, spiral, calibration
/// errors, observations), the options, camera, dataset and calibration of the first seed, a
/// method usable only where it is usable on every seed (its reason names the seeds), the seeds in
/// `seeds`, and the timings summed. Precondition: `per_seed` non-empty, all of one configuration.
BenchResult PoolSeeds(const std::vector<BenchResult>& per_seed);

/// Adds to every benchmark's method object of `summary` (SummaryJson of the pooled result):
/// `seeds` (N), `per_seed_mean_mm` (N values, null where a seed measured nothing),
/// `mean_ci95_mm` ([low, high] of the mean over seeds), and for every method other than
/// `rigidcal` `paired_diff_vs_rigidcal_mm` ({mean, ci95: [low, high], seeds}: this method's mean
/// minus rigidcal's, seed by seed). Dual-arm per radius (r10 ...). `per_seed` in the order of the
/// pooled result's seeds.
void AddSeedStatistics(const std::vector<BenchResult>& per_seed, nlohmann::json* summary);

/// Runs seeds first, first + 1, ... first + count - 1 of `options` on `threads` threads (each seed
/// is independent: its own simulators and work folder under `work_dir`), in seed order whatever
/// finishes first. `progress` is called from the caller's thread only.
std::vector<BenchResult> RunSeeds(const BenchOptions& options, std::uint64_t first, int count,
                                  int threads, const std::filesystem::path& work_dir,
                                  const ProgressFn& progress = {});

}  // namespace rigidcal::bench
