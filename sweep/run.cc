#include "sweep/run.h"

#include <fcntl.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "calib/version.h"
#include "dataset/csv.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "dataset/yaml_io.h"

namespace rigidcal::sweep {
namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

std::string HeaderLine() { return dataset::CsvLine(RowColumns()); }

int TrialIndexOf(const Row& row) { return std::stoi(row[ColumnIndex("trial_index")]); }

// Appends to a file and makes each append durable before returning (a finished trial survives a
// kill or a power cut once AppendDurably has returned).
class DurableAppender {
 public:
  explicit DurableAppender(const std::filesystem::path& file) : file_(file) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0) Fail("cannot open for appending");
  }
  ~DurableAppender() {
    if (fd_ >= 0) ::close(fd_);
  }
  DurableAppender(const DurableAppender&) = delete;
  DurableAppender& operator=(const DurableAppender&) = delete;

  void AppendDurably(const std::string& text) {
    size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) Fail("cannot write");
      written += static_cast<size_t>(n);
    }
    if (::fsync(fd_) != 0) Fail("cannot flush to disk");
  }

 private:
  [[noreturn]] void Fail(const char* what) const {
    throw std::runtime_error(file_.string() + ": " + what + ": " + std::strerror(errno));
  }
  std::filesystem::path file_;
  int fd_ = -1;
};

std::string Indented(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) out += "  " + line + "\n";
  return out;
}

}  // namespace

std::filesystem::path TablePath(const std::filesystem::path& out_dir, const Shard& shard) {
  return out_dir / (shard.count == 1 ? std::string("rows.csv") : shard.Name() + ".csv");
}

std::filesystem::path MetaPath(const std::filesystem::path& out_dir, const Shard& shard) {
  return out_dir / (shard.count == 1 ? std::string("sweep.yaml") : shard.Name() + ".yaml");
}

TableMeta MetaOf(const SweepConfig& config, const Shard& shard) {
  TableMeta meta;
  meta.version = Version();
  meta.source_revision = SourceRevision();
  meta.config_id = ConfigId(config);
  meta.shard = shard;
  const std::vector<Trial> trials = EnumerateTrials(config);
  meta.total_trials = static_cast<int>(trials.size());
  meta.trials_in_shard = static_cast<int>(
      std::count_if(trials.begin(), trials.end(), [&](const Trial& t) { return shard.Holds(t); }));
  meta.sensor = bench::SensorModeName(config.sensor);
  meta.config_text = CanonicalText(config);
  return meta;
}

std::string MetaYaml(const TableMeta& meta) {
  std::ostringstream y;
  y << "# What made the table beside this file (sweep/README.md). sensor: analytic is the fast "
       "mode\n"
       "# (camera measurements from the analytic sensor model, no rendering); rendered is the "
       "MuJoCo\n"
       "# cell's images through the vision pipeline.\n"
    << "generator: " << meta.generator << "\n"
    << "version: " << meta.version << "\n"
    << "source_revision: " << meta.source_revision << "\n"
    << "config_id: \"" << meta.config_id << "\"\n"
    << "shard: {index: " << meta.shard.index << ", count: " << meta.shard.count << "}\n"
    << "trials_in_shard: " << meta.trials_in_shard << "\n"
    << "total_trials: " << meta.total_trials << "\n"
    << "sensor: " << meta.sensor << "\n"
    << "config: |\n"
    << Indented(meta.config_text);
  return y.str();
}

TableMeta ReadMeta(const std::filesystem::path& file) {
  const YAML::Node root = dataset::LoadYamlFile(file);
  const dataset::YamlContext context{file, ""};
  TableMeta meta;
  meta.generator =
      dataset::ReadString(dataset::Require(root, "generator", context), context.Child("generator"));
  meta.version =
      dataset::ReadString(dataset::Require(root, "version", context), context.Child("version"));
  meta.source_revision = dataset::ReadString(dataset::Require(root, "source_revision", context),
                                             context.Child("source_revision"));
  meta.config_id =
      dataset::ReadString(dataset::Require(root, "config_id", context), context.Child("config_id"));
  const YAML::Node shard = dataset::Require(root, "shard", context);
  meta.shard.index = dataset::ReadInteger(dataset::Require(shard, "index", context.Child("shard")),
                                          context.Child("shard.index"));
  meta.shard.count = dataset::ReadInteger(dataset::Require(shard, "count", context.Child("shard")),
                                          context.Child("shard.count"));
  if (meta.shard.count < 1 || meta.shard.index < 0 || meta.shard.index >= meta.shard.count) {
    context.Child("shard").Fail(shard, "not a part i of N with 0 <= i < N");
  }
  meta.trials_in_shard = dataset::ReadInteger(dataset::Require(root, "trials_in_shard", context),
                                              context.Child("trials_in_shard"));
  meta.total_trials = dataset::ReadInteger(dataset::Require(root, "total_trials", context),
                                           context.Child("total_trials"));
  meta.sensor =
      dataset::ReadString(dataset::Require(root, "sensor", context), context.Child("sensor"));
  meta.config_text =
      dataset::ReadString(dataset::Require(root, "config", context), context.Child("config"));
  return meta;
}

TableContents ReadTable(const std::filesystem::path& file, const std::string& config_id) {
  const std::string text = dataset::ReadTextFile(file);
  TableContents contents;
  size_t start = 0;
  int line_number = 0;
  std::string id = config_id;
  std::map<int, std::vector<Row>> by_trial;
  std::vector<int> order;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // a torn last line: the kill came mid-write
    std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1) {
      if (line + "\n" != HeaderLine()) {
        throw dataset::InputError(file, 1,
                                  "not a sweep table of this version (its header differs from "
                                  "sweep/README.md's columns)");
      }
      continue;
    }
    if (line.empty()) continue;
    Row row = SplitFields(line);
    if (row.size() != RowColumns().size()) {
      throw dataset::InputError(
          file, line_number,
          std::to_string(row.size()) + " fields, expected " + std::to_string(RowColumns().size()));
    }
    const std::string& row_id = row[ColumnIndex("config_id")];
    if (id.empty()) id = row_id;
    if (row_id != id) {
      throw dataset::InputError(
          file, line_number,
          "a row of another sweep (config id " + row_id + ", expected " + id + ")");
    }
    const int trial = std::stoi(row[ColumnIndex("trial_index")]);
    if (!by_trial.count(trial)) order.push_back(trial);
    by_trial[trial].push_back(std::move(row));
  }
  for (int trial : order) {
    std::vector<Row>& rows = by_trial[trial];
    const size_t expected = std::stoul(rows.front()[ColumnIndex("trial_rows")]);
    if (rows.size() > expected) {
      throw dataset::InputError(file, 0,
                                "trial " + std::to_string(trial) + " has " +
                                    std::to_string(rows.size()) + " rows, more than its " +
                                    std::to_string(expected) + " (written twice?)");
    }
    if (rows.size() < expected) continue;  // cut short by a kill: it runs again
    contents.finished_trials.push_back(trial);
    for (Row& row : rows) contents.rows.push_back(std::move(row));
  }
  return contents;
}

std::vector<Row> InTrialOrder(std::vector<Row> rows) {
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Row& a, const Row& b) { return TrialIndexOf(a) < TrialIndexOf(b); });
  return rows;
}

std::string TableText(const std::vector<Row>& rows) {
  std::string text = HeaderLine();
  for (const Row& row : rows) text += dataset::CsvLine(row);
  return text;
}

namespace {

// A positive decimal integer that fills `text`, else nullopt.
std::optional<long long> PositiveInteger(const std::string& text) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const auto parsed = std::from_chars(text.data(), end, value);
  if (text.empty() || parsed.ec != std::errc() || parsed.ptr != end || value <= 0)
    return std::nullopt;
  return value;
}

}  // namespace

std::optional<int> CpusOfCpuMax(const std::string& cpu_max) {
  std::string text = cpu_max;
  if (!text.empty() && text.back() == '\n') text.pop_back();
  const size_t space = text.find(' ');
  if (space == std::string::npos) return std::nullopt;
  const std::optional<long long> quota = PositiveInteger(text.substr(0, space));
  const std::optional<long long> period = PositiveInteger(text.substr(space + 1));
  if (!quota || !period) return std::nullopt;  // "max PERIOD": no limit
  const long long cpus = (*quota + *period - 1) / *period;
  return static_cast<int>(std::min<long long>(cpus, std::numeric_limits<int>::max()));
}

std::optional<std::string> CgroupV2Path(const std::string& proc_self_cgroup) {
  std::istringstream lines(proc_self_cgroup);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("0::", 0) != 0) continue;
    const std::string path = line.substr(3);
    if (path.empty() || path.front() != '/' || path.find("/..") != std::string::npos)
      return std::nullopt;
    return path;
  }
  return std::nullopt;
}

std::optional<std::filesystem::path> CgroupV2Mount(const std::string& proc_self_mountinfo) {
  // Each line: ID PARENT MAJOR:MINOR ROOT MOUNT_POINT OPTIONS [OPTIONAL...] - TYPE SOURCE OPTIONS
  // (proc(5)); a mount point with a space in it is written with \040, which no cgroup2 mount has.
  std::istringstream lines(proc_self_mountinfo);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::vector<std::string> field;
    for (std::string f; fields >> f;) field.push_back(f);
    const auto dash = std::find(field.begin(), field.end(), "-");
    if (field.size() >= 5 && dash != field.end() && dash + 1 != field.end() &&
        *(dash + 1) == "cgroup2")
      return std::filesystem::path(field[4]);
  }
  return std::nullopt;
}

std::optional<int> CgroupCpuLimit(const std::filesystem::path& mount,
                                  const std::string& cgroup_path) {
  std::optional<int> least;
  std::filesystem::path relative = std::filesystem::path(cgroup_path).relative_path();
  while (true) {
    std::error_code error;
    const std::filesystem::path file = mount / relative / "cpu.max";
    if (std::filesystem::is_regular_file(file, error)) {
      std::string text;
      try {
        text = dataset::ReadTextFile(file);
      } catch (const std::exception&) {
        text.clear();  // unreadable: no limit known from it
      }
      if (const std::optional<int> cpus = CpusOfCpuMax(text))
        least = least ? std::min(*least, *cpus) : *cpus;
    }
    if (relative.empty()) return least;
    relative = relative.parent_path();
  }
}

namespace {

// The cgroup v2 quota of this process (CgroupCpuLimit of its own cgroup), or nullopt.
std::optional<int> OwnCgroupCpuLimit() {
  try {
    const std::optional<std::filesystem::path> mount =
        CgroupV2Mount(dataset::ReadTextFile("/proc/self/mountinfo"));
    const std::optional<std::string> path =
        CgroupV2Path(dataset::ReadTextFile("/proc/self/cgroup"));
    if (!mount || !path) return std::nullopt;
    return CgroupCpuLimit(*mount, *path);
  } catch (const std::exception&) {
    return std::nullopt;  // no /proc: no quota known
  }
}

}  // namespace

int DefaultThreads() {
  int cpus = static_cast<int>(std::thread::hardware_concurrency());
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) cpus = CPU_COUNT(&set);
  if (const std::optional<int> quota = OwnCgroupCpuLimit())
    cpus = cpus > 0 ? std::min(cpus, *quota) : *quota;
  if (const char* per_task = std::getenv("SLURM_CPUS_PER_TASK")) {
    int slurm = 0;
    const char* end = per_task + std::strlen(per_task);
    const auto parsed = std::from_chars(per_task, end, slurm);
    if (parsed.ec == std::errc() && parsed.ptr == end && slurm > 0)
      cpus = cpus > 0 ? std::min(cpus, slurm) : slurm;
  }
  return std::max(1, cpus);
}

void CheckOutputFolder(const std::filesystem::path& out_dir, const std::string& config_id,
                       const std::optional<Shard>& shard) {
  if (!std::filesystem::is_directory(out_dir)) return;
  static const std::regex record_name(R"(sweep\.yaml|part-\d+-of-\d+\.yaml)");
  std::vector<std::filesystem::path> records;
  for (const auto& entry : std::filesystem::directory_iterator(out_dir)) {
    if (std::regex_match(entry.path().filename().string(), record_name))
      records.push_back(entry.path());
  }
  std::sort(records.begin(), records.end());
  for (const std::filesystem::path& record : records) {
    const TableMeta existing = ReadMeta(record);
    if (existing.config_id != config_id) {
      throw dataset::InputError(
          record, 0,
          "this folder holds a sweep of another configuration (config id " + existing.config_id +
              ", this one is " + config_id +
              "): nothing was changed; use another --out or remove the folder");
    }
    if (shard && existing.shard.count > 1 && existing.shard.count != shard->count) {
      throw dataset::InputError(
          record, 0,
          "this folder holds part " + std::to_string(existing.shard.index) +
              " of this sweep split into " + std::to_string(existing.shard.count) +
              " parts, and this run is part " + std::to_string(shard->index) + " of " +
              std::to_string(shard->count) + ": nothing was changed; give --shard i/" +
              std::to_string(existing.shard.count) +
              " (a Slurm array task: examples/sweeps/slurm_array.sh SWEEP.yaml DIR " +
              std::to_string(existing.shard.count) + ") or use another --out");
    }
  }
}

SweepSummary RunSweep(const SweepConfig& config, const SweepOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  SweepSummary summary;
  summary.table = TablePath(options.out_dir, options.shard);
  summary.meta = MetaPath(options.out_dir, options.shard);
  const std::string id = ConfigId(config);
  std::filesystem::create_directories(options.out_dir);

  CheckOutputFolder(options.out_dir, id, options.shard);
  std::set<int> finished;
  std::vector<Row> kept;
  if (std::filesystem::exists(summary.table)) {
    TableContents contents = ReadTable(summary.table, id);
    finished.insert(contents.finished_trials.begin(), contents.finished_trials.end());
    kept = std::move(contents.rows);
  }
  // Start from the finished trials only (a trial cut short and a torn line are dropped), atomically.
  dataset::WriteFileAtomically(summary.table, TableText(kept));
  dataset::WriteFileAtomically(summary.meta, MetaYaml(MetaOf(config, options.shard)));

  std::vector<Trial> todo;
  for (const Trial& trial : EnumerateTrials(config)) {
    if (!options.shard.Holds(trial)) continue;
    ++summary.trials;
    if (!finished.count(trial.index)) todo.push_back(trial);
  }
  summary.resumed = summary.trials - static_cast<int>(todo.size());
  for (const Row& row : kept) summary.failed += row[ColumnIndex("method")] == "-";

  DurableAppender appender(summary.table);
  const std::filesystem::path work_root = options.out_dir / (".work-" + options.shard.Name());
  std::mutex mutex;
  std::condition_variable changed;
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  int ran = 0, running = 0;

  auto worker = [&] {
    while (!stop) {
      const size_t k = next++;
      if (k >= todo.size()) break;
      const Trial& trial = todo[k];
      try {
        const std::vector<Row> rows =
            options.runner(config, trial, work_root / ("trial-" + std::to_string(trial.index)));
        std::string block;
        for (const Row& row : rows) block += dataset::CsvLine(row);
        std::lock_guard<std::mutex> lock(mutex);
        appender.AppendDurably(block);
        ++ran;
        for (const Row& row : rows) summary.failed += row[ColumnIndex("method")] == "-";
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
      changed.notify_all();
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    changed.notify_all();
  };

  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  running = todo.empty() ? 0 : threads;
  for (int i = 0; i < running; ++i) pool.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lock(mutex);
    int reported = -1;
    while (true) {
      if (options.progress && ran != reported) {
        reported = ran;
        Progress progress;
        progress.total = summary.trials;
        progress.resumed = summary.resumed;
        progress.done = summary.resumed + ran;
        progress.failed = summary.failed;
        progress.elapsed_s = elapsed_s();
        progress.trials_per_second = ran > 0 ? ran / progress.elapsed_s : 0;
        progress.seconds_left =
            ran > 0 ? (summary.trials - progress.done) / progress.trials_per_second : 0;
        lock.unlock();
        options.progress(progress);
        lock.lock();
      }
      if (running == 0) break;
      changed.wait(lock);
    }
  }
  for (std::thread& thread : pool) thread.join();
  std::error_code ignored;
  std::filesystem::remove_all(work_root, ignored);
  summary.ran = ran;
  if (error) std::rethrow_exception(error);

  // Complete: the table in trial order, so that its bytes do not depend on the threads or on resumes.
  TableContents contents = ReadTable(summary.table, id);
  if (static_cast<int>(contents.finished_trials.size()) != summary.trials) {
    throw std::logic_error(summary.table.string() + ": " +
                           std::to_string(contents.finished_trials.size()) +
                           " trials finished of " + std::to_string(summary.trials));
  }
  dataset::WriteFileAtomically(summary.table, TableText(InTrialOrder(std::move(contents.rows))));
  summary.seconds = elapsed_s();
  return summary;
}

}  // namespace rigidcal::sweep
