// Compares the fast mode (the analytic sensor model) with the rendered mode on the same seeds, for
// docs/fast-mode.md: per calibration estimate, the ground-truth board-point error (mean and sample
// sd over the seeds) in each mode and their paired difference; the quick grasping benchmark's mean
// error per method; and the mean seconds per stage of RunBench in each mode.
//
//   rigidcal_fast_mode_compare [SEEDS [FIRST_SEED [noise-free|noise-free-1mm|default [grasping]]]]
// noise-free-1mm: every knob at zero but the depth stream's 1 mm step (depth_quantisation_mm 1,
// the default's): the floor that the default cell's comparison carries.
//   rigidcal_fast_mode_compare profile [TRIALS]   where an analytic trial's time goes, by step
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "report/statistics.h"
#include "scenarios/calibrate.h"
#include "scenarios/evaluate.h"
#include "scenarios/simulate.h"
#include "sim/config.h"
#include "sim/simulator.h"

namespace {

using namespace rigidcal;

struct Stats {
  double mean = 0, sd = 0;
  int n = 0;
};

Stats Of(const std::vector<double>& values) {
  const report::SampleStats s = report::SampleStatsOf(values);
  return s.count == 0 ? Stats{} : Stats{s.mean, s.sd, s.count};
}

}  // namespace

double Seconds(const std::chrono::steady_clock::time_point& start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The fast mode's trial step by step (what RunBench's "simulate" and "calibrate" stages hold).
int Profile(int trials) {
  const sim::SimulationConfig config = sim::DefaultSimulationConfig();
  std::map<std::string, std::vector<double>> seconds;
  for (int k = 0; k < trials; ++k) {
    const std::uint64_t seed = 500 + static_cast<std::uint64_t>(k);
    auto start = std::chrono::steady_clock::now();
    auto simulator = std::make_unique<sim::Simulator>(config, seed);
    seconds["1 Simulator construction (true cell, URDF, MJCF, mj_loadXML)"].push_back(
        Seconds(start));
    start = std::chrono::steady_clock::now();
    simulator.reset();
    seconds["1b Simulator destruction"].push_back(Seconds(start));
    start = std::chrono::steady_clock::now();
    const scenarios::AnalyticDataset analytic = scenarios::SimulateDatasetAnalytic(config, seed);
    seconds["2 SimulateDatasetAnalytic (construction + touching + analytic captures)"].push_back(
        Seconds(start));
    start = std::chrono::steady_clock::now();
    const scenarios::MarkerPoses poses = bench::MarkerPosesFromAnalytic(analytic);
    seconds["3 MarkerPosesFromAnalytic"].push_back(Seconds(start));
    start = std::chrono::steady_clock::now();
    const scenarios::CalibrationOutcome outcome = scenarios::Calibrate(analytic.dataset, poses, {});
    seconds["4 Calibrate (every method, OpenCV's 7 solvers)"].push_back(Seconds(start));
    start = std::chrono::steady_clock::now();
    const auto errors = scenarios::EvaluateCalibration(
        outcome.file, *analytic.dataset.truth, analytic.dataset.board,
        scenarios::StatedNoiseModelOf(analytic.dataset.provenance));
    seconds["5 EvaluateCalibration"].push_back(Seconds(start));
    start = std::chrono::steady_clock::now();
    for (int i = 0; i < 100; ++i) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(i));
      const sim::AnalyticMarkerObservation o =
          sim::ObserveMarker(analytic.model, analytic.captures[0].X_WC_true.inverse(), rng);
      if (!o.depth_plane.usable) return 1;
    }
    seconds["6 ObserveMarker (one capture)"].push_back(Seconds(start) / 100);
    bench::BenchOptions options = bench::DefaultBenchOptions(config, seed, /*quick=*/true);
    options.sensor = bench::SensorMode::kAnalytic;
    const bench::BenchResult result = bench::RunBench(options, {});
    for (const auto& [stage, s] : result.timings_s)
      seconds["7 RunBench quick, stage " + stage].push_back(s);
  }
  std::printf("analytic trial, mean seconds over %d trials (default noise):\n", trials);
  for (const auto& [step, v] : seconds) std::printf("  %-75s %.4f\n", step.c_str(), Of(v).mean);
  return 0;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "profile")
    return Profile(argc > 2 ? std::atoi(argv[2]) : 5);
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 6;
  const std::uint64_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 100;
  const std::string noise = argc > 3 ? argv[3] : "default";
  const bool noise_free = noise == "noise-free" || noise == "noise-free-1mm";
  const bool grasping = argc > 4 && std::string(argv[4]) == "grasping";
  sim::SimulationConfig config = sim::DefaultSimulationConfig();
  if (noise_free) config.noise = sim::NoiseConfig::Zero();
  if (noise == "noise-free-1mm") config.noise.depth_quantisation_mm = 1;
  std::map<std::string, std::vector<double>> errors[2];
  std::map<std::string, std::vector<double>> difference;
  std::map<std::string, std::vector<double>> seconds[2];
  const bench::SensorMode modes[2] = {bench::SensorMode::kRendered, bench::SensorMode::kAnalytic};
  const std::filesystem::path work = std::filesystem::temp_directory_path() /
                                     ("rigidcal_fast_compare_" + std::to_string(::getpid()));
  for (int k = 0; k < seeds; ++k) {
    std::map<std::string, double> row[2];
    for (int m = 0; m < 2; ++m) {
      bench::BenchOptions options = bench::DefaultBenchOptions(config, first + k, /*quick=*/true);
      options.sensor = modes[m];
      options.run_dual_arm = options.run_spiral = options.run_moving_ecm = false;
      options.run_grasping = grasping;
      const bench::BenchResult result = bench::RunBench(options, work);
      std::filesystem::remove_all(work);
      for (const auto& [stage, s] : result.timings_s) seconds[m][stage].push_back(s);
      for (const scenarios::ErrorRow& e : result.calibration_errors) {
        if (!e.usable) continue;
        row[m][e.transform + " " + e.method] = e.board_points_rms_mm;
      }
      if (grasping) {
        std::map<std::string, std::vector<double>> per_method;
        for (const bench::GraspRow& g : result.grasping.rows) {
          if (g.reached) per_method[g.method].push_back(g.error_m * 1e3);
        }
        for (const auto& [method, v] : per_method) row[m]["grasping " + method] = Of(v).mean;
      }
    }
    for (int m = 0; m < 2; ++m) {
      for (const auto& [key, v] : row[m]) errors[m][key].push_back(v);
    }
    for (const auto& [key, v] : row[0]) {
      if (row[1].count(key)) difference[key].push_back(v - row[1][key]);
    }
    std::fprintf(stderr, "seed %llu done\n", static_cast<unsigned long long>(first + k));
  }
  std::printf(
      "%s noise, %d seeds from %llu (board-point RMS error in mm; grasping: mean of the seeds' "
      "mean error)\n",
      noise_free ? "zero" : "default", seeds, static_cast<unsigned long long>(first));
  std::printf(
      "| estimate | rendered mean +- sd | analytic mean +- sd | rendered - analytic (paired) mean "
      "+- sd |\n");
  std::printf("| --- | ---: | ---: | ---: |\n");
  for (const auto& [key, v] : errors[0]) {
    const Stats r = Of(v), a = Of(errors[1][key]), d = Of(difference[key]);
    std::printf("| %s | %.3f +- %.3f (%d) | %.3f +- %.3f (%d) | %+.3f +- %.3f |\n", key.c_str(),
                r.mean, r.sd, r.n, a.mean, a.sd, a.n, d.mean, d.sd);
  }
  for (int m = 0; m < 2; ++m) {
    std::printf("%s seconds per stage:", m == 0 ? "rendered" : "analytic");
    for (const auto& [stage, v] : seconds[m]) std::printf(" %s %.3f", stage.c_str(), Of(v).mean);
    std::printf("\n");
  }
  return 0;
}
