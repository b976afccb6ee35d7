#include "sweep/merge.h"

#include <algorithm>
#include <map>
#include <regex>
#include <set>

#include "dataset/dataset.h"
#include "dataset/files.h"
#include "sweep/run.h"

namespace rigidcal::sweep {
namespace {

std::vector<std::filesystem::path> PartTables(const std::vector<std::filesystem::path>& inputs) {
  static const std::regex part_name(R"(part-\d+-of-\d+\.csv)");
  std::vector<std::filesystem::path> tables;
  for (const std::filesystem::path& input : inputs) {
    if (std::filesystem::is_directory(input)) {
      std::vector<std::filesystem::path> found;
      for (const auto& entry : std::filesystem::directory_iterator(input)) {
        if (std::regex_match(entry.path().filename().string(), part_name))
          found.push_back(entry.path());
      }
      if (found.empty())
        throw dataset::InputError(input, 0, "no part-III-of-NNN.csv in this folder");
      std::sort(found.begin(), found.end());
      tables.insert(tables.end(), found.begin(), found.end());
    } else if (std::filesystem::exists(input)) {
      tables.push_back(input);
    } else {
      throw dataset::InputError(input, 0, "no such file or folder");
    }
  }
  return tables;
}

// How to run part `index` of `count` again (it resumes what it finished), by hand and as a Slurm
// array task.
std::string RerunHint(const std::filesystem::path& dir, int index, int count) {
  const std::string folder = dir.empty() ? "." : dir.string();
  const std::string part = std::to_string(index), parts = std::to_string(count);
  return "run part " + part + " again (it resumes): rigidcal sweep --config SWEEP.yaml --out " +
         folder + " --shard " + part + "/" + parts + ", or on Slurm: sbatch --array=" + part +
         " examples/sweeps/slurm_array.sh SWEEP.yaml " + folder + " " + parts +
         " (sweep/README.md)";
}

}  // namespace

MergeSummary MergeShards(const std::vector<std::filesystem::path>& inputs,
                         const std::filesystem::path& out_dir) {
  const std::vector<std::filesystem::path> tables = PartTables(inputs);
  std::optional<TableMeta> first;
  std::filesystem::path first_meta;
  std::map<int, std::filesystem::path> part_of_index;
  std::vector<Row> rows;
  std::set<int> trials;
  for (const std::filesystem::path& table : tables) {
    std::filesystem::path meta_file = table;
    meta_file.replace_extension(".yaml");
    if (!std::filesystem::exists(meta_file)) {
      throw dataset::InputError(table, 0,
                                "no record " + meta_file.filename().string() +
                                    " beside it: cannot tell which sweep it belongs to");
    }
    const TableMeta meta = ReadMeta(meta_file);
    if (!first) {
      first = meta;
      first_meta = meta_file;
    } else if (meta.config_id != first->config_id) {
      throw dataset::InputError(meta_file, 0,
                                "a part of another sweep (config id " + meta.config_id + "; " +
                                    first_meta.string() + " has " + first->config_id +
                                    "): not merged");
    } else if (meta.shard.count != first->shard.count) {
      throw dataset::InputError(meta_file, 0,
                                "split into " + std::to_string(meta.shard.count) + " parts, " +
                                    first_meta.string() + " into " +
                                    std::to_string(first->shard.count));
    }
    if (!part_of_index.emplace(meta.shard.index, table).second) {
      throw dataset::InputError(table, 0,
                                "part " + std::to_string(meta.shard.index) + " given twice (also " +
                                    part_of_index[meta.shard.index].string() + ")");
    }
    TableContents contents = ReadTable(table, meta.config_id);
    if (static_cast<int>(contents.finished_trials.size()) != meta.trials_in_shard) {
      throw dataset::InputError(
          table, 0,
          "unfinished: " + std::to_string(contents.finished_trials.size()) + " of its " +
              std::to_string(meta.trials_in_shard) + " trials; " +
              RerunHint(table.parent_path(), meta.shard.index, meta.shard.count));
    }
    for (int trial : contents.finished_trials) {
      if (!trials.insert(trial).second) {
        throw dataset::InputError(table, 0,
                                  "trial " + std::to_string(trial) + " is in another part too");
      }
      const Shard shard = meta.shard;
      if (trial % shard.count != shard.index) {
        throw dataset::InputError(table, 0,
                                  "trial " + std::to_string(trial) + " does not belong to part " +
                                      std::to_string(shard.index) + " of " +
                                      std::to_string(shard.count));
      }
    }
    for (Row& row : contents.rows) rows.push_back(std::move(row));
  }
  if (!first) throw dataset::InputError(out_dir, 0, "nothing to merge");
  std::string missing;
  int first_missing = -1;
  for (int i = 0; i < first->shard.count; ++i) {
    if (part_of_index.count(i)) continue;
    missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    if (first_missing < 0) first_missing = i;
  }
  if (!missing.empty()) {
    throw dataset::InputError(
        first_meta, 0,
        "parts missing of " + std::to_string(first->shard.count) + ": " + missing + "; " +
            RerunHint(first_meta.parent_path(), first_missing, first->shard.count));
  }

  TableMeta merged = *first;
  merged.shard = Shard{};
  merged.trials_in_shard = merged.total_trials;
  MergeSummary summary;
  summary.table = TablePath(out_dir, merged.shard);
  summary.meta = MetaPath(out_dir, merged.shard);
  summary.parts = first->shard.count;
  summary.trials = static_cast<int>(trials.size());
  summary.rows = static_cast<int>(rows.size());
  // Like `rigidcal sweep`: a folder that holds another sweep (merged or in parts) is never overwritten.
  CheckOutputFolder(out_dir, merged.config_id, std::nullopt);
  std::filesystem::create_directories(out_dir);
  dataset::WriteFileAtomically(summary.table, TableText(InTrialOrder(std::move(rows))));
  dataset::WriteFileAtomically(summary.meta, MetaYaml(merged));
  return summary;
}

}  // namespace rigidcal::sweep
