#pragma once
// Running a sweep (`rigidcal sweep`): the trials of one shard on a pool of threads, each finished
// trial's rows appended to the shard's table and flushed to disk at once (fsync), so that a sweep
// killed at any moment and started again with the same arguments goes on where it stopped: it
// keeps every finished trial, drops a trial whose rows were cut off by the kill, and runs the rest.
// When the shard is complete its table is rewritten in trial order, so that the same sweep gives
// the same bytes however it was threaded, interrupted or resumed.
//
// Files in the output folder (sweep/README.md):
//   rows.csv, sweep.yaml                     a whole sweep (shard 0/1)
//   part-III-of-NNN.csv, part-III-of-NNN.yaml  one shard; `rigidcal merge` joins them
// The .yaml beside each table records what made it: the configuration in full, its id, the shard,
// the source revision.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sweep/rows.h"
#include "sweep/sweep_config.h"
#include "sweep/trials.h"

namespace rigidcal::sweep {

/// How far a sweep is: trials done of the shard's total (those found done at the start included),
/// the rate of the trials run in this session and the time left at that rate.
struct Progress {
  int done = 0, total = 0, resumed = 0, failed = 0;
  double trials_per_second = 0, seconds_left = 0, elapsed_s = 0;
};
using ProgressFn = std::function<void(const Progress&)>;

/// Runs one trial into rows (RunTrial by default; a test may count or stop calls).
using TrialRunner = std::function<std::vector<Row>(const SweepConfig&, const Trial&,
                                                   const std::filesystem::path& work_dir)>;

/// The trials a sweep runs at once by default: the CPUs this process may run on (sched_getaffinity:
/// what taskset, a cgroup's cpuset or Slurm's task affinity leaves it), at most the CPUs its cgroup
/// v2 quota allows (CgroupCpuLimit: a container's `--cpus`, systemd's CPUQuota), at most
/// SLURM_CPUS_PER_TASK when that is set to a positive integer (a Slurm job without task affinity
/// still sees every core of the node), and at least 1.
int DefaultThreads();

/// The CPUs a cgroup v2 `cpu.max` text allows: "QUOTA PERIOD" (microseconds of CPU time per period
/// of wall time, both positive integers; a newline may follow) gives QUOTA / PERIOD rounded up (1.5
/// CPUs: 2 threads, which the quota slows to 1.5 CPUs between them; rounding down would leave half
/// a CPU unused), and at least 1. "max PERIOD" (no limit) and any other text give nullopt.
std::optional<int> CpusOfCpuMax(const std::string& cpu_max);

/// The process's cgroup v2 path in `/proc/self/cgroup`'s text: the "0::PATH" line's PATH (absolute,
/// relative to the cgroup2 mount), or nullopt when there is none (cgroup v1 only) or it is not a
/// plain absolute path (holds "..": a cgroup outside this namespace's root).
std::optional<std::string> CgroupV2Path(const std::string& proc_self_cgroup);

/// The mount point of the cgroup2 filesystem in `/proc/self/mountinfo`'s text (the first mount of
/// type cgroup2: /sys/fs/cgroup on a unified host, /sys/fs/cgroup/unified on a hybrid one), or
/// nullopt when there is none.
std::optional<std::filesystem::path> CgroupV2Mount(const std::string& proc_self_mountinfo);

/// The CPUs the cgroup quotas allow a process in cgroup `cgroup_path` (CgroupV2Path) of the
/// hierarchy mounted at `mount`: the least of CpusOfCpuMax over the `cpu.max` files of that cgroup
/// and each of its ancestors up to the mount (a parent's quota binds its children; the root cgroup
/// has no cpu.max), or nullopt when none of them sets a limit or can be read.
std::optional<int> CgroupCpuLimit(const std::filesystem::path& mount,
                                  const std::string& cgroup_path);

struct SweepOptions {
  std::filesystem::path out_dir;
  Shard shard;
  int threads = 2;
  ProgressFn progress;  ///< Called from the calling thread after every trial (may be empty).
  TrialRunner runner = RunTrial;
};

struct SweepSummary {
  std::filesystem::path table, meta;  ///< The shard's rows and its record.
  int trials = 0;                     ///< In the shard.
  int resumed = 0;                    ///< Found finished at the start.
  int ran = 0;                        ///< Run now.
  int failed = 0;  ///< Trials whose cell failed (FailedTrialRow), of all the shard's.
  double seconds = 0;
};

/// The shard's table and record in `out_dir`.
std::filesystem::path TablePath(const std::filesystem::path& out_dir, const Shard& shard);
std::filesystem::path MetaPath(const std::filesystem::path& out_dir, const Shard& shard);

/// The record beside a table: what made it.
struct TableMeta {
  std::string generator = "rigidcal sweep";
  std::string version, source_revision;
  std::string config_id;
  Shard shard;
  int trials_in_shard = 0, total_trials = 0;
  std::string sensor;       ///< "analytic" (fast mode) or "rendered".
  std::string config_text;  ///< CanonicalText() of the configuration.
};
/// The record of `config`'s shard, made by this build.
TableMeta MetaOf(const SweepConfig& config, const Shard& shard);
std::string MetaYaml(const TableMeta& meta);
/// Throws dataset::InputError naming the file and key for a record that does not read.
TableMeta ReadMeta(const std::filesystem::path& file);

/// Refuses (dataset::InputError naming the record, nothing touched) an output folder whose records
/// (sweep.yaml, part-III-of-NNN.yaml) belong to another configuration than `config_id`; and, when
/// `shard` is given (a sweep, not a merge), a folder holding parts of this sweep split into another
/// number of parts than shard.count (a whole run into a parts folder: a resubmitted array index
/// that ran as part 0 of 1).
void CheckOutputFolder(const std::filesystem::path& out_dir, const std::string& config_id,
                       const std::optional<Shard>& shard);

/// Runs (or resumes) the shard. Throws dataset::InputError when out_dir holds a table of another
/// configuration (its config id differs: nothing is touched) or parts of another split
/// (CheckOutputFolder), and whatever a trial throws that is
/// not a property of its cell (the rows finished before it stay on disk).
SweepSummary RunSweep(const SweepConfig& config, const SweepOptions& options);

/// The finished trials' rows of a table, in file order: rows of a trial that the kill cut short,
/// and a torn last line, are not counted. Throws
/// dataset::InputError for a header that is not RowColumns() or rows of another configuration.
struct TableContents {
  std::vector<Row> rows;
  std::vector<int> finished_trials;  ///< Trial indices, in the order they appear.
};
TableContents ReadTable(const std::filesystem::path& file, const std::string& config_id);

/// `rows` sorted in trial order (stable: a trial's rows keep their method order).
std::vector<Row> InTrialOrder(std::vector<Row> rows);

/// A table's text: the header, then the rows.
std::string TableText(const std::vector<Row>& rows);

}  // namespace rigidcal::sweep
