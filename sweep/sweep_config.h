#pragma once
// A noise sweep's configuration (`rigidcal sweep --config FILE`; the format is in sweep/README.md):
// which knobs of the simulator's noise configuration (sim/config.h, NoiseKnobs()) to vary, over
// which levels, how many seeded trials per level, measured by which sensor model, scored by which
// benchmarks. Everything that decides a sweep's rows is in this struct, and CanonicalText() prints
// all of it; its hash, ConfigId(), tells parts of the same sweep from parts of another.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "sim/config.h"

namespace rigidcal::sweep {

/// One swept source: a knob of sim::NoiseConfig (by its configuration-file name, unit in the name)
/// or a parameter of the cell's geometry (sweep/cell_parameters.h: the working distance, the
/// stereo baseline), and its levels, in its own unit.
struct NoiseSource {
  std::string knob;
  std::vector<double> levels;
};

/// The benchmarks a sweep can score every trial with (bench/bench.h), in report order.
inline const std::vector<std::string>& BenchmarkNames() {
  static const std::vector<std::string> names = {"grasping", "dual_arm", "spiral", "moving_ecm"};
  return names;
}

struct SweepConfig {
  /// The cell configuration file the trials start from (empty: the built-in cell, which is
  /// models/cell.yaml).
  std::filesystem::path cell_file;
  sim::SimulationConfig cell;
  /// When set, every noise knob that is not being swept is zero, so that each source's effect is
  /// seen alone; otherwise the other knobs keep the cell's values.
  bool others_zero = false;
  std::uint64_t seed = 1;  ///< The base seed of every trial seed (TrialSeed, sweep/trials.h).
  int trials = 100;        ///< Per source and level.
  bench::SensorMode sensor = bench::SensorMode::kAnalytic;
  std::vector<std::string> benchmarks;  ///< Of BenchmarkNames(); empty: calibration errors only.
  bool quick_benchmarks = true;         ///< The benchmarks' quick sizes (`rigidcal bench --quick`).
  std::vector<NoiseSource> sources;
};

/// Reads a sweep file. Throws dataset::InputError ("FILE:LINE: KEY: message") for a malformed file,
/// an unknown key, an unknown knob, parameter or benchmark, a level the knob cannot take (a cell
/// parameter: a level the cell cannot have, e.g. a working distance beyond the ECM's insertion
/// range), or a cell file that does not load.
SweepConfig LoadSweepConfig(const std::filesystem::path& file);

/// Everything that decides the rows, as YAML text in a fixed order (the cell configuration
/// included in full, not by file name): the sweep's identity.
std::string CanonicalText(const SweepConfig& config);

/// 16 hex digits of a 64-bit FNV-1a hash of CanonicalText(): equal for equal configurations.
std::string ConfigId(const SweepConfig& config);

/// The cell of one trial: the sweep's cell with `knob` (a noise knob or a cell parameter) at
/// `level` (and the other noise knobs at zero when others_zero).
sim::SimulationConfig TrialCell(const SweepConfig& config, const std::string& knob, double level);

}  // namespace rigidcal::sweep
