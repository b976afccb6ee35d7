#pragma once
// `rigidcal merge`: the shards of one sweep joined into one table, the same bytes as the sweep
// run whole (rows.csv and sweep.yaml of shard 0/1).

#include <filesystem>
#include <vector>

namespace rigidcal::sweep {

struct MergeSummary {
  std::filesystem::path table, meta;
  int parts = 0, trials = 0, rows = 0;
};

/// Joins the shards found in `inputs` (folders holding part-*-of-*.csv with their .yaml records, or
/// the .csv files themselves) into out_dir/rows.csv and out_dir/sweep.yaml, atomically. Refuses,
/// with dataset::InputError naming the file, and writes nothing when: a part has no record, parts
/// come from different configurations (config id) or different splits, a part is missing or given
/// twice, a part is unfinished (its trials are not all in its table), or a trial appears twice.
MergeSummary MergeShards(const std::vector<std::filesystem::path>& inputs,
                         const std::filesystem::path& out_dir);

}  // namespace rigidcal::sweep
