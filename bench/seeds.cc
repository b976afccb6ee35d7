#include "bench/seeds.h"

#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "bench/report.h"
#include "report/statistics.h"

namespace rigidcal::bench {
namespace {

using nlohmann::json;

template <class T>
void Append(std::vector<T>* to, const std::vector<T>& from) {
  to->insert(to->end(), from.begin(), from.end());
}

// The per-seed value at `path` in each seed's summary (NaN where absent or not a number).
std::vector<double> PerSeed(const std::vector<json>& summaries, const json::json_pointer& path) {
  std::vector<double> values;
  for (const json& summary : summaries) {
    const bool present = summary.contains(path) && summary.at(path).is_number();
    values.push_back(present ? summary.at(path).get<double>() : NAN);
  }
  return values;
}

json Finite(const std::vector<double>& values) {
  json out = json::array();
  for (double v : values) out.push_back(std::isfinite(v) ? json(v) : json(nullptr));
  return out;
}

json Interval(const report::MeanInterval& interval) {
  if (!std::isfinite(interval.low)) return json(nullptr);
  return json::array({interval.low, interval.high});
}

// The seed statistics of one figure (an object holding mean_mm), `path` its place in a summary.
void AddTo(json* entry, const std::vector<json>& summaries, const json::json_pointer& path,
           const json::json_pointer& reference_path, bool is_reference) {
  const std::vector<double> values = PerSeed(summaries, path / "mean_mm");
  (*entry)["seeds"] = static_cast<int>(summaries.size());
  (*entry)["per_seed_mean_mm"] = Finite(values);
  (*entry)["mean_ci95_mm"] = Interval(report::MeanInterval95(values));
  if (is_reference) return;
  const std::vector<double> reference = PerSeed(summaries, reference_path / "mean_mm");
  std::vector<double> differences;
  for (size_t i = 0; i < values.size(); ++i) differences.push_back(values[i] - reference[i]);
  const report::MeanInterval difference = report::MeanInterval95(differences);
  (*entry)["paired_diff_vs_rigidcal_mm"] = {
      {"mean", std::isfinite(difference.mean) ? json(difference.mean) : json(nullptr)},
      {"ci95", Interval(difference)},
      {"seeds", difference.count}};
}

constexpr const char* kReference = "rigidcal";  // the paper's method: what every row is paired with

}  // namespace

BenchResult PoolSeeds(const std::vector<BenchResult>& per_seed) {
  if (per_seed.empty()) throw std::invalid_argument("PoolSeeds: no seed");
  BenchResult pooled = per_seed.front();
  pooled.grasping = {};
  pooled.moving_ecm = {};
  pooled.dual_arm.clear();
  pooled.spiral.rows.clear();
  pooled.spiral.centroid_rows.clear();
  pooled.calibration_errors.clear();
  pooled.calibration_failures.clear();
  pooled.timings_s.clear();
  pooled.capture_timings.clear();
  pooled.seeds.clear();
  std::map<std::string, std::string> unusable;  // method: "seed S: reason; ..."
  for (const BenchResult& result : per_seed) {
    pooled.seeds.push_back(result.options.seed);
    Append(&pooled.grasping.rows, result.grasping.rows);
    Append(&pooled.grasping.observations, result.grasping.observations);
    Append(&pooled.moving_ecm.rows, result.moving_ecm.rows);
    Append(&pooled.moving_ecm.observations, result.moving_ecm.observations);
    Append(&pooled.dual_arm, result.dual_arm);
    Append(&pooled.spiral.rows, result.spiral.rows);
    Append(&pooled.spiral.centroid_rows, result.spiral.centroid_rows);
    Append(&pooled.calibration_errors, result.calibration_errors);
    for (const std::string& failure : result.calibration_failures) {
      pooled.calibration_failures.push_back("seed " + std::to_string(result.options.seed) + ": " +
                                            failure);
    }
    for (const auto& [stage, seconds] : result.timings_s) {
      bool found = false;
      for (auto& [name, total] : pooled.timings_s) {
        if (name == stage) total += seconds, found = true;
      }
      if (!found) pooled.timings_s.emplace_back(stage, seconds);
    }
    for (const BenchResult::CaptureTiming& timing : result.capture_timings) {
      bool found = false;
      for (BenchResult::CaptureTiming& total : pooled.capture_timings) {
        if (total.stage == timing.stage) {
          total.captures += timing.captures;
          total.seconds += timing.seconds;
          found = true;
        }
      }
      if (!found) pooled.capture_timings.push_back(timing);
    }
    for (const Method& method : result.methods) {
      if (method.usable) continue;
      std::string& reasons = unusable[method.name];
      reasons += (reasons.empty() ? "" : "; ") + ("seed " + std::to_string(result.options.seed)) +
                 ": " + method.reason;
    }
  }
  for (Method& method : pooled.methods) {
    const auto reasons = unusable.find(method.name);
    method.usable = reasons == unusable.end();
    method.reason = method.usable ? "" : reasons->second;
  }
  return pooled;
}

void AddSeedStatistics(const std::vector<BenchResult>& per_seed, json* summary) {
  std::vector<json> summaries;
  for (const BenchResult& result : per_seed) summaries.push_back(SummaryJson(result, 0));
  for (const char* section : {"grasping", "grasping_known_location", "moving_ecm", "spiral",
                              "spiral_centroid", "dual_arm"}) {
    if (!summary->contains(section)) continue;
    for (auto& [method, entry] : (*summary)[section].items()) {
      const json::json_pointer at = json::json_pointer("/" + std::string(section)) / method;
      const json::json_pointer reference =
          json::json_pointer("/" + std::string(section)) / kReference;
      const bool is_reference = method == kReference;
      if (std::string(section) != "dual_arm") {
        AddTo(&entry, summaries, at, reference, is_reference);
        continue;
      }
      for (auto& [radius, stats] : entry.items()) {
        if (!stats.is_object()) continue;  // usable, reason
        AddTo(&stats, summaries, at / radius, reference / radius, is_reference);
      }
    }
  }
}

std::vector<BenchResult> RunSeeds(const BenchOptions& options, std::uint64_t first, int count,
                                  int threads, const std::filesystem::path& work_dir,
                                  const ProgressFn& progress) {
  if (count < 1 || threads < 1)
    throw std::invalid_argument("RunSeeds: count and threads must be >= 1");
  std::vector<BenchResult> results(static_cast<size_t>(count));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards done, error and progress
  int done = 0;
  std::exception_ptr error;
  const auto work = [&] {
    for (int i; !failed && (i = next++) < count;) {
      BenchOptions seed_options = options;
      seed_options.seed = first + static_cast<std::uint64_t>(i);
      const std::filesystem::path seed_dir =
          work_dir / ("seed-" + std::to_string(seed_options.seed));
      try {
        results[static_cast<size_t>(i)] = RunBench(seed_options, seed_dir);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
      std::error_code ignored;
      std::filesystem::remove_all(seed_dir, ignored);
      const std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress && !failed) progress("seeds", done, count);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, count); ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace rigidcal::bench
