#pragma once
// The trials of a sweep, their seeds and how a sweep is split into shards.
//
// Trial order: source by source (the file's order), level by level, trial 0..trials-1; a trial's
// index is its place in that order. Its seed is a hash of (base seed, source, level, trial), never
// of the index or of the shard, so the same trial gets the same seed and the same rows however the
// sweep is split or resumed, and adding a level or a source leaves the other trials' seeds alone.

#include <cstdint>
#include <string>
#include <vector>

#include "sweep/sweep_config.h"

namespace rigidcal::sweep {

struct Trial {
  int index = 0;  ///< In the sweep's trial order.
  std::string source;
  int level_index = 0;
  double level = 0;
  int trial = 0;  ///< 0..trials-1 at this source and level.
  std::uint64_t seed = 0;
};

/// The seed of trial `trial` at `level` of `source`: SplitMix64's finaliser over a 64-bit FNV-1a
/// hash of "base_seed/source/level/trial" (the level as its shortest exact decimal).
std::uint64_t TrialSeed(std::uint64_t base_seed, const std::string& source, double level,
                        int trial);

/// Every trial of the sweep, in trial order.
std::vector<Trial> EnumerateTrials(const SweepConfig& config);

/// Part `index` (0-based) of `count`: the trials whose index is `index` modulo `count` (dealt out
/// round-robin, so that each part gets every source and level: parts take about equal time).
struct Shard {
  int index = 0;
  int count = 1;
  bool Holds(const Trial& trial) const { return trial.index % count == index; }
  /// "part-003-of-010" (file names).
  std::string Name() const;
};

/// Parses "i/N" (0 <= i < N). Throws std::invalid_argument saying what is wrong.
Shard ParseShard(const std::string& text);

/// The shard a Slurm array task is (`--shard auto`): SLURM_ARRAY_TASK_ID minus
/// SLURM_ARRAY_TASK_MIN (0 when unset) of SLURM_ARRAY_TASK_COUNT. Right only for the whole array
/// submitted at once: a resubmitted index (`sbatch --array=2`) is an array of one, part 0 of 1 here,
/// so examples/sweeps/slurm_array.sh passes the part explicitly. Throws std::invalid_argument when
/// the variables are not set (not an array task), do not make a shard, or the array has a step
/// (SLURM_ARRAY_TASK_STEP other than 1).
Shard ShardFromEnvironment();

/// Whether this process is a task of a Slurm array (SLURM_ARRAY_TASK_ID is set).
bool InSlurmArrayTask();

/// The shard `rigidcal sweep --shard OPTION` runs: "i/N" (ParseShard), "auto" (ShardFromEnvironment)
/// or "" (the whole sweep). A sweep never guesses its part: "" inside a Slurm array task throws
/// std::invalid_argument (every task would run the whole sweep, or the guess would be wrong for a
/// resubmitted index), saying to pass --shard i/N, --shard auto or --shard 0/1.
Shard ChooseShard(const std::string& option);

}  // namespace rigidcal::sweep
