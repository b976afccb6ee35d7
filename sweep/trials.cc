#include "sweep/trials.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "dataset/files.h"

namespace rigidcal::sweep {
namespace {

std::uint64_t SplitMix64Finalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

int ParseInt(const std::string& text, const std::string& what) {
  int value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    throw std::invalid_argument(what + ": '" + text + "' is not an integer");
  }
  return value;
}

Shard MakeShard(int index, int count, const std::string& what) {
  if (count < 1) throw std::invalid_argument(what + ": the number of parts must be >= 1");
  if (index < 0 || index >= count) {
    throw std::invalid_argument(what + ": part " + std::to_string(index) + " is not in 0.." +
                                std::to_string(count - 1));
  }
  return {index, count};
}

}  // namespace

std::uint64_t TrialSeed(std::uint64_t base_seed, const std::string& source, double level,
                        int trial) {
  const std::string key = std::to_string(base_seed) + "/" + source + "/" +
                          dataset::FormatNumber(level) + "/" + std::to_string(trial);
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : key) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return SplitMix64Finalise(hash);
}

std::vector<Trial> EnumerateTrials(const SweepConfig& config) {
  std::vector<Trial> trials;
  for (const NoiseSource& source : config.sources) {
    for (size_t l = 0; l < source.levels.size(); ++l) {
      for (int t = 0; t < config.trials; ++t) {
        Trial trial;
        trial.index = static_cast<int>(trials.size());
        trial.source = source.knob;
        trial.level_index = static_cast<int>(l);
        trial.level = source.levels[l];
        trial.trial = t;
        trial.seed = TrialSeed(config.seed, source.knob, trial.level, t);
        trials.push_back(trial);
      }
    }
  }
  return trials;
}

std::string Shard::Name() const {
  char name[64];
  std::snprintf(name, sizeof name, "part-%03d-of-%03d", index, count);
  return name;
}

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) {
    throw std::invalid_argument("--shard '" + text +
                                "': expected i/N (part i of N, 0 <= i < N) or auto");
  }
  return MakeShard(ParseInt(text.substr(0, slash), "--shard " + text),
                   ParseInt(text.substr(slash + 1), "--shard " + text), "--shard " + text);
}

Shard ShardFromEnvironment() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) {
    throw std::invalid_argument(
        "--shard auto: SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not both set (not a "
        "Slurm "
        "array task); give the part as --shard i/N");
  }
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const char* step = std::getenv("SLURM_ARRAY_TASK_STEP");
  const std::string what = "--shard auto: SLURM_ARRAY_TASK_ID=" + std::string(id) +
                           " SLURM_ARRAY_TASK_COUNT=" + count +
                           (min ? " SLURM_ARRAY_TASK_MIN=" + std::string(min) : "") +
                           (step ? " SLURM_ARRAY_TASK_STEP=" + std::string(step) : "");
  if (step && ParseInt(step, what) != 1) {
    throw std::invalid_argument(what +
                                ": an array with a step does not make contiguous parts; "
                                "give the part as --shard i/N");
  }
  const int first = min ? ParseInt(min, what) : 0;
  return MakeShard(ParseInt(id, what) - first, ParseInt(count, what), what);
}

bool InSlurmArrayTask() { return std::getenv("SLURM_ARRAY_TASK_ID") != nullptr; }

Shard ChooseShard(const std::string& option) {
  if (option == "auto") return ShardFromEnvironment();
  if (!option.empty()) return ParseShard(option);
  if (InSlurmArrayTask()) {
    throw std::invalid_argument(
        "--shard: this is a Slurm array task (SLURM_ARRAY_TASK_ID=" +
        std::string(std::getenv("SLURM_ARRAY_TASK_ID")) +
        ") and a sweep does not guess its part: give --shard i/N (as "
        "examples/sweeps/slurm_array.sh "
        "does), --shard auto (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of "
        "SLURM_ARRAY_TASK_COUNT, "
        "right only for the whole array at once), or --shard 0/1 for the whole sweep");
  }
  return {};
}

}  // namespace rigidcal::sweep
