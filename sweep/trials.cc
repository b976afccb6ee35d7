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
    throw std::invalid_argument("--shard '" + text + "': expected i/N (part i of N, 0 <= i < N)");
  }
  return MakeShard(ParseInt(text.substr(0, slash), "--shard " + text),
                   ParseInt(text.substr(slash + 1), "--shard " + text), "--shard " + text);
}

Shard ShardFromEnvironment() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return {};
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const std::string what = "SLURM_ARRAY_TASK_ID=" + std::string(id) +
                           " SLURM_ARRAY_TASK_COUNT=" + count +
                           (min ? " SLURM_ARRAY_TASK_MIN=" + std::string(min) : "");
  const int first = min ? ParseInt(min, what) : 0;
  return MakeShard(ParseInt(id, what) - first, ParseInt(count, what), what);
}

}  // namespace rigidcal::sweep
