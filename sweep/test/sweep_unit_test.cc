// The sweep machinery on a stand-in trial runner (rows made from the trial's seed, no simulation):
// configuration, seeds, shards, durable tables, resume after an interruption, merge and its
// refusals. The real trials (the simulator in fast mode, a real kill of the program) are tested in
// tests/sweep_cli_test.cc.
#include <gtest/gtest.h>
#include <sched.h>

#include <atomic>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "calib/test/testing.h"
#include "dataset/csv.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "scenarios/evaluate.h"
#include "scenarios/simulate.h"
#include "sim/config.h"
#include "sim/true_cell.h"
#include "sweep/cell_parameters.h"
#include "sweep/merge.h"
#include "sweep/plot.h"
#include "sweep/rows.h"
#include "sweep/run.h"
#include "sweep/sweep_config.h"
#include "sweep/trials.h"

namespace rigidcal::sweep {
namespace {

namespace fs = std::filesystem;

// A test's own folder, emptied first: a sweep resumes whatever it finds in its folder, so a folder
// left by an earlier run of the test would change what the test sees.
fs::path TestTempPath(const std::string& name) {
  const fs::path path = rigidcal::testing::TestTempPath(name);
  fs::remove_all(path);
  return path;
}

fs::path WriteFile(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

SweepConfig SmallConfig() {
  const fs::path file = WriteFile(TestTempPath("sweep.yaml"),
                                  "seed: 3\ntrials: 4\nsources:\n"
                                  "  touch_placement_mm: [0, 0.5, 1]\n"
                                  "  depth_scale_bias: [-0.02, 0]\n");
  return LoadSweepConfig(file);
}

// Rows that depend on the trial alone (as a real trial's do): two "methods" per trial, the second
// failing on odd trials, with the seed in an error column.
std::vector<Row> StandInRows(const SweepConfig& config, const Trial& trial) {
  bench::BenchResult result;
  for (const char* name : {"rigidcal", "tsai"}) {
    bench::Method method;
    method.name = method.hand_eye_method = name;
    method.arm_method = "rigidcal";
    method.usable = !(trial.trial % 2 == 1 && std::string(name) == "tsai");
    if (!method.usable) method.reason = "degenerate, for the test";
    result.methods.push_back(method);
  }
  scenarios::ErrorRow error;
  error.transform = "hand_eye.X_KC";
  error.method = "rigidcal";
  error.usable = true;
  error.board_points_rms_mm = static_cast<double>(trial.seed % 1000) / 100;
  error.predicted_board_points_rms_mm = 5;
  result.calibration_errors.push_back(error);
  return TrialRows(config, trial, result);
}

std::string Read(const fs::path& file) { return dataset::ReadTextFile(file); }

TEST(SweepConfigTest, ReadsTheFileAndRefusesWhatItCannotRun) {
  const SweepConfig config = SmallConfig();
  EXPECT_EQ(config.seed, 3u);
  EXPECT_EQ(config.trials, 4);
  ASSERT_EQ(config.sources.size(), 2u);
  EXPECT_EQ(config.sources[0].knob, "touch_placement_mm");
  EXPECT_EQ(config.sources[1].levels, (std::vector<double>{-0.02, 0}));
  EXPECT_EQ(config.sensor, bench::SensorMode::kAnalytic);  // the fast mode is the default

  const auto refuses = [](const std::string& text, const std::string& expected) {
    const fs::path file = WriteFile(TestTempPath("bad.yaml"), text);
    try {
      LoadSweepConfig(file);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const dataset::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  };
  refuses("sources: {touch_mm: [1]}\n", "unknown noise knob or cell parameter 'touch_mm'");
  // Cell parameters: a level the cell cannot have is refused before any trial runs.
  refuses("sources: {working_distance_m: [0.37, 0]}\n", "levels must be > 0");
  refuses("sources: {working_distance_m: [0.9]}\n", "out of its range");
  refuses("sources: {baseline_m: [0.005]}\n", "the D435's depth baseline is the knob");
  refuses("sources: {touch_placement_mm: [-1]}\n", "levels must be >= 0");
  refuses("sources: {depth_focal_px: [0]}\n", "levels must be > 0");
  refuses("sources: {board_print_scale: [0.001, -0.2]}\n", "levels must lie in (-0.1, 0.1)");
  refuses("sources: {touch_placement_mm: [1, 1]}\n", "a level given twice");
  refuses("sources: {touch_placement_mm: []}\n", "no level");
  refuses("trials: 0\nsources: {touch_placement_mm: [1]}\n", "trials: must be >= 1");
  refuses("sensor: gpu\nsources: {touch_placement_mm: [1]}\n", "not analytic");
  refuses("benchmarks: [grasp]\nsources: {touch_placement_mm: [1]}\n", "unknown benchmark 'grasp'");
  refuses("seeds: 1\nsources: {touch_placement_mm: [1]}\n", "seeds");
  refuses("trials: 4\n", "sources");
  refuses("sources: {grazing_margin_deg: [0, 5]}\n", "no effect in the analytic sensor mode");
  refuses("cell: missing.yaml\nsources: {touch_placement_mm: [1]}\n", "missing.yaml");
}

TEST(SweepConfigTest, TheIdChangesWithAnythingThatChangesTheRows) {
  const SweepConfig config = SmallConfig();
  SweepConfig other = config;
  EXPECT_EQ(ConfigId(config), ConfigId(other));
  other.trials = 5;
  EXPECT_NE(ConfigId(config), ConfigId(other));
  other = config;
  other.cell.noise.color_noise_sigma += 1;  // a knob that is not swept
  EXPECT_NE(ConfigId(config), ConfigId(other));
  other = config;
  other.sensor = bench::SensorMode::kRendered;
  EXPECT_NE(ConfigId(config), ConfigId(other));
}

TEST(SweepConfigTest, TrialCellSetsTheKnobAndOptionallyZeroesTheOthers) {
  SweepConfig config = SmallConfig();
  sim::SimulationConfig cell = TrialCell(config, "touch_placement_mm", 0.7);
  EXPECT_EQ(cell.noise.touch_placement_mm, 0.7);
  EXPECT_EQ(cell.noise.kinematic_error_mean_mm, config.cell.noise.kinematic_error_mean_mm);
  config.others_zero = true;
  cell = TrialCell(config, "touch_placement_mm", 0.7);
  EXPECT_EQ(cell.noise.touch_placement_mm, 0.7);
  EXPECT_EQ(cell.noise.kinematic_error_mean_mm, 0);
  EXPECT_EQ(cell.noise.depth_focal_px, config.cell.noise.depth_focal_px);  // a parameter, not noise
}

SweepConfig EndoscopeConfig(const std::string& sources) {
  const fs::path cell = sim::DefaultConfigPath().parent_path() / "cell_endoscope.yaml";
  return LoadSweepConfig(
      WriteFile(TestTempPath("endoscope.yaml"),
                "sensor: rendered\ncell: " + cell.string() + "\nsources:\n" + sources));
}

// The working distance is the simulated camera's: the true cell's camera (its kinematic error and
// base jitter at 0, so that it is the design) at the calibration pose, along its axis to the board.
double TrueWorkingDistance(sim::SimulationConfig cell) {
  cell.noise.kinematic_error_mean_mm = cell.noise.base_position_jitter_mm = 0;
  cell.noise.base_rotation_jitter_deg = 0;
  const sim::TrueCell truth(cell, 1);
  const Eigen::Isometry3d X_WC = truth.TrueCameraPoseAt(cell.procedure.ecm_calibration_jp);
  return -X_WC.translation().z() / X_WC.linear().col(2).z();
}

TEST(CellParameterTest, TheWorkingDistanceMovesEveryCaptureAlongTheShaft) {
  const SweepConfig config = EndoscopeConfig("  working_distance_m: [0.06, 0.2]\n");
  // models/cell_endoscope.yaml's calibration pose looks straight down at the board: the RCM 0.22 m
  // above it, the insertion 0.10 m, the ECM's tip 0.7 mm beyond its insertion (0.3829 - 0.3822 m,
  // facts.md's DH table): 119.3 mm.
  constexpr double kConfigured_m = 0.22 - 0.10 - (0.3829 - 0.3822);
  EXPECT_NEAR(CalibrationWorkingDistance(config.cell), kConfigured_m, 1e-12);
  EXPECT_NEAR(TrueWorkingDistance(config.cell), kConfigured_m, 1e-12);
  for (const double level : {0.06, 0.2}) {
    const sim::SimulationConfig cell = TrialCell(config, "working_distance_m", level);
    EXPECT_NEAR(CalibrationWorkingDistance(cell), level, 1e-12);
    EXPECT_NEAR(TrueWorkingDistance(cell), level, 1e-12);  // the simulator agrees
    // Every capture moved along the shaft by the same insertion, nothing else.
    const double step =
        cell.procedure.ecm_calibration_jp[2] - config.cell.procedure.ecm_calibration_jp[2];
    EXPECT_NEAR(step, kConfigured_m - level, 1e-12);  // straight down: metre for metre
    ASSERT_EQ(cell.procedure.ecm_further_jp.size(), config.cell.procedure.ecm_further_jp.size());
    for (size_t i = 0; i < cell.procedure.ecm_further_jp.size(); ++i) {
      Eigen::VectorXd expected = config.cell.procedure.ecm_further_jp[i];
      expected[2] += step;
      EXPECT_TRUE(cell.procedure.ecm_further_jp[i].isApprox(expected, 1e-12)) << i;
    }
    EXPECT_EQ(cell.noise.touch_placement_mm, config.cell.noise.touch_placement_mm);
    EXPECT_EQ(FindCellParameter("working_distance_m")->value(cell),
              CalibrationWorkingDistance(cell));
  }
  // The ChArUco session stays at the cell's own calibration pose, where its 64 x 48 mm target fits
  // the view: at 60 mm the view is 74 x 59 mm, and no 15 poses would see the target whole.
  const sim::SimulationConfig near = TrialCell(config, "working_distance_m", 0.06);
  ASSERT_TRUE(near.procedure.charuco_reference_jp.has_value());
  EXPECT_TRUE(near.procedure.charuco_reference_jp->isApprox(
      config.cell.procedure.ecm_calibration_jp, 1e-15));
  const sim::TrueCell near_truth(near, 1);
  const std::vector<Eigen::VectorXd> session =
      scenarios::CharucoSessionPoses(near, near_truth.nominal_arm("ECM"), near_truth.intrinsics());
  ASSERT_EQ(session.size(), 15u);
  EXPECT_TRUE(session.front().isApprox(config.cell.procedure.ecm_calibration_jp, 1e-15));
  sim::SimulationConfig moved = near;
  moved.procedure.charuco_reference_jp.reset();  // the session moved with the paper's captures
  EXPECT_THROW(
      scenarios::CharucoSessionPoses(moved, near_truth.nominal_arm("ECM"), near_truth.intrinsics()),
      sim::ConfigError);
  // Farther than the ECM's insertion allows (it would have to pull out past 0): refused, saying
  // which pose and joint.
  try {
    EndoscopeConfig("  working_distance_m: [0.3]\n");
    ADD_FAILURE() << "accepted";
  } catch (const dataset::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out of its range"), std::string::npos) << e.what();
  }
}

TEST(CellParameterTest, TheBaselineIsTheStereoCellsAndNothingElseMoves) {
  const SweepConfig config = EndoscopeConfig("  baseline_m: [0.003, 0.006]\n");
  const sim::SimulationConfig cell = TrialCell(config, "baseline_m", 0.006);
  EXPECT_EQ(cell.camera.baseline_m, 0.006);
  EXPECT_EQ(
      sim::SimulationConfigYaml(TrialCell(config, "baseline_m", config.cell.camera.baseline_m)),
      sim::SimulationConfigYaml(config.cell));
}

TEST(TrialsTest, SeedsDependOnTheTrialNotOnItsPlace) {
  const SweepConfig config = SmallConfig();
  const std::vector<Trial> trials = EnumerateTrials(config);
  ASSERT_EQ(trials.size(), 4u * 5u);
  std::set<std::uint64_t> seeds;
  for (const Trial& t : trials) seeds.insert(t.seed);
  EXPECT_EQ(seeds.size(), trials.size());
  // Adding a level before the others leaves every existing trial's seed as it was.
  SweepConfig more = config;
  more.sources[0].levels.insert(more.sources[0].levels.begin(), 2.0);
  for (const Trial& t : EnumerateTrials(more)) {
    if (t.source == "touch_placement_mm" && t.level == 2.0) continue;
    EXPECT_EQ(t.seed, TrialSeed(config.seed, t.source, t.level, t.trial));
  }
  EXPECT_EQ(trials[5].seed, TrialSeed(3, "touch_placement_mm", 0.5, 1));
  EXPECT_NE(TrialSeed(3, "touch_placement_mm", 0.5, 1), TrialSeed(4, "touch_placement_mm", 0.5, 1));
}

TEST(TrialsTest, ShardsPartitionTheTrials) {
  const std::vector<Trial> trials = EnumerateTrials(SmallConfig());
  for (int count : {1, 2, 3, 7, 30}) {
    std::vector<int> owners(trials.size(), 0);
    for (int i = 0; i < count; ++i) {
      for (const Trial& t : trials) owners[t.index] += Shard{i, count}.Holds(t);
    }
    for (int owner : owners) EXPECT_EQ(owner, 1) << count << " parts";
  }
  EXPECT_EQ(ParseShard("2/5").index, 2);
  EXPECT_EQ(ParseShard("2/5").count, 5);
  EXPECT_THROW(ParseShard("5/5"), std::invalid_argument);
  EXPECT_THROW(ParseShard("-1/5"), std::invalid_argument);
  EXPECT_THROW(ParseShard("1"), std::invalid_argument);
  EXPECT_THROW(ParseShard("a/2"), std::invalid_argument);
}

// Sets Slurm's array variables for one test and removes them after it (unset: nullptr).
class SlurmVariables {
 public:
  SlurmVariables(const char* id, const char* count, const char* min, const char* step = nullptr) {
    Set("SLURM_ARRAY_TASK_ID", id);
    Set("SLURM_ARRAY_TASK_COUNT", count);
    Set("SLURM_ARRAY_TASK_MIN", min);
    Set("SLURM_ARRAY_TASK_STEP", step);
  }
  ~SlurmVariables() {
    for (const char* name : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT",
                             "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_STEP"}) {
      unsetenv(name);
    }
  }

 private:
  static void Set(const char* name, const char* value) {
    if (value) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
};

// Expects `call` to throw std::invalid_argument whose message holds `expected`.
template <typename Call>
void ExpectInvalid(Call call, const std::string& expected) {
  try {
    call();
    ADD_FAILURE() << "did not throw; expected: " << expected;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(TrialsTest, SlurmArrayVariablesGiveTheShardOnlyWhenAsked) {
  {
    const SlurmVariables array("4", "4", "1");  // --array=1-4, task 4
    const Shard shard = ShardFromEnvironment();
    EXPECT_EQ(shard.index, 3);
    EXPECT_EQ(shard.count, 4);
    EXPECT_EQ(ChooseShard("auto").index, 3);
    EXPECT_EQ(ChooseShard("1/2").index, 1);  // an explicit part wins
    // Without --shard, no guess: every task would otherwise run the whole sweep, or the wrong part.
    ExpectInvalid([] { ChooseShard(""); }, "does not guess its part");
  }
  {
    const SlurmVariables array("4", "4",
                               nullptr);  // --array=0-3 sets MIN=0; without it 0 is assumed
    ExpectInvalid([] { ShardFromEnvironment(); }, "part 4 is not in 0..3");
  }
  {
    const SlurmVariables stepped("2", "2", "0", "2");  // --array=0-3:2
    ExpectInvalid([] { ShardFromEnvironment(); }, "a step");
  }
  {
    const SlurmVariables none(nullptr, nullptr, nullptr);
    ExpectInvalid([] { ChooseShard("auto"); }, "not a Slurm array task");
    EXPECT_EQ(ChooseShard("").count, 1);
  }
}

TEST(RunSweepTest, ThreadsDefaultToTheCpusThisProcessMayUse) {
  unsetenv("SLURM_CPUS_PER_TASK");
  const int all = DefaultThreads();
  EXPECT_GE(all, 1);
  // Pinned to one CPU (as taskset or a cgroup's cpuset would): one thread. sched_getaffinity(0)
  // reads the calling thread's mask, so pinning this thread is the real thing.
  cpu_set_t before, one;
  ASSERT_EQ(sched_getaffinity(0, sizeof before, &before), 0);
  CPU_ZERO(&one);
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &before)) {
      CPU_SET(cpu, &one);
      break;
    }
  }
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  EXPECT_EQ(DefaultThreads(), 1);
  ASSERT_EQ(sched_setaffinity(0, sizeof before, &before), 0);
  // SLURM_CPUS_PER_TASK caps it (a job without task affinity sees the whole node); a value that is
  // not a positive integer is ignored.
  setenv("SLURM_CPUS_PER_TASK", "1", 1);
  EXPECT_EQ(DefaultThreads(), 1);
  setenv("SLURM_CPUS_PER_TASK", "1000000", 1);
  EXPECT_EQ(DefaultThreads(), all);
  setenv("SLURM_CPUS_PER_TASK", "two", 1);
  EXPECT_EQ(DefaultThreads(), all);
  unsetenv("SLURM_CPUS_PER_TASK");
}

// The cgroup v2 quota from texts and a folder made here, never the machine's own cgroup (which a
// test cannot set, and which differs between a laptop, a container and CI).
TEST(RunSweepTest, CgroupCpuMaxGivesTheCpusItsQuotaAllows) {
  EXPECT_EQ(CpusOfCpuMax("200000 100000\n"), 2);
  EXPECT_EQ(CpusOfCpuMax("100000 100000"), 1);
  EXPECT_EQ(CpusOfCpuMax("150000 100000\n"), 2);  // 1.5 CPUs: rounded up
  EXPECT_EQ(CpusOfCpuMax("50000 100000\n"), 1);   // half a CPU: still one thread
  EXPECT_EQ(CpusOfCpuMax("1000 1000000\n"), 1);
  EXPECT_EQ(CpusOfCpuMax("400000 100000\n"), 4);
  EXPECT_EQ(CpusOfCpuMax("99999999999999 1\n"), std::numeric_limits<int>::max());
  for (const char* no_limit :
       {"max 100000\n", "max 100000", "", "\n", "100000", "0 100000", "100000 0", "-5 100000",
        "1.5 1", "100000  100000", "abc def", "100000 100000 extra"})
    EXPECT_EQ(CpusOfCpuMax(no_limit), std::nullopt) << "'" << no_limit << "'";

  // /proc/self/cgroup: the v2 line of a unified host, of a hybrid one among v1 lines, none (v1
  // only), and a path outside the namespace's root.
  EXPECT_EQ(CgroupV2Path("0::/user.slice/user-1000.slice/session-2.scope\n"),
            "/user.slice/user-1000.slice/session-2.scope");
  EXPECT_EQ(CgroupV2Path("4:memory:/job\n1:cpu:/\n0::/\n"), "/");
  EXPECT_EQ(CgroupV2Path("4:memory:/job\n1:cpu:/\n"), std::nullopt);
  EXPECT_EQ(CgroupV2Path("0::/../../system.slice\n"), std::nullopt);
  EXPECT_EQ(CgroupV2Path(""), std::nullopt);

  // /proc/self/mountinfo (proc(5)'s layout): the cgroup2 mount, found after the cgroup (v1) ones.
  EXPECT_EQ(CgroupV2Mount("24 30 0:21 / /proc rw,nosuid shared:13 - proc proc rw\n"
                          "30 25 0:26 / /sys/fs/cgroup/cpu rw,relatime - cgroup cgroup rw,cpu\n"
                          "35 25 0:31 / /sys/fs/cgroup/unified rw,relatime shared:9 - cgroup2 "
                          "cgroup2 rw\n"),
            fs::path("/sys/fs/cgroup/unified"));
  EXPECT_EQ(CgroupV2Mount("24 30 0:21 / /proc rw - proc proc rw\n"), std::nullopt);

  // The hierarchy: the least quota of the cgroup and its ancestors; a folder with no cpu.max (the
  // root) or an unlimited one leaves it; nothing anywhere gives no limit.
  const fs::path mount = TestTempPath("cgroup");
  WriteFile(mount / "cgroup.controllers", "cpu\n");
  WriteFile(mount / "slurm" / "cpu.max", "max 100000\n");
  WriteFile(mount / "slurm" / "job_7" / "cpu.max", "300000 100000\n");
  WriteFile(mount / "slurm" / "job_7" / "step_0" / "cpu.max", "max 100000\n");
  WriteFile(mount / "slurm" / "job_7" / "step_0" / "task" / "cpu.max", "max 100000\n");
  EXPECT_EQ(CgroupCpuLimit(mount, "/slurm/job_7/step_0/task"), 3);
  EXPECT_EQ(CgroupCpuLimit(mount, "/slurm/job_7"), 3);
  EXPECT_EQ(CgroupCpuLimit(mount, "/slurm"), std::nullopt);
  EXPECT_EQ(CgroupCpuLimit(mount, "/"), std::nullopt);
  WriteFile(mount / "slurm" / "job_7" / "step_0" / "task" / "cpu.max", "50000 100000\n");
  EXPECT_EQ(CgroupCpuLimit(mount, "/slurm/job_7/step_0/task"), 1);  // tighter below the job's
  WriteFile(mount / "slurm" / "cpu.max", "200000 100000\n");
  EXPECT_EQ(CgroupCpuLimit(mount, "/slurm/job_7"), 2);  // tighter above
  EXPECT_EQ(CgroupCpuLimit(mount, "/not/there"), std::nullopt);
}

SweepOptions Options(const fs::path& out, Shard shard = {}, int threads = 2) {
  SweepOptions options;
  options.out_dir = out;
  options.shard = shard;
  options.threads = threads;
  options.runner = [](const SweepConfig& c, const Trial& t, const fs::path&) {
    return StandInRows(c, t);
  };
  return options;
}

TEST(RunSweepTest, AWholeSweepEqualsItsThreeShardsMerged) {
  const SweepConfig config = SmallConfig();
  const fs::path whole = TestTempPath("whole"), parts = TestTempPath("parts"),
                 merged = TestTempPath("merged");
  const SweepSummary summary = RunSweep(config, Options(whole));
  EXPECT_EQ(summary.trials, 20);
  EXPECT_EQ(summary.ran, 20);
  for (int i = 0; i < 3; ++i) RunSweep(config, Options(parts, {i, 3}, 1 + i % 2));
  const MergeSummary merge = MergeShards({parts}, merged);
  EXPECT_EQ(merge.parts, 3);
  EXPECT_EQ(merge.trials, 20);
  EXPECT_EQ(merge.rows, 40);
  EXPECT_EQ(Read(whole / "rows.csv"), Read(merged / "rows.csv"));
  EXPECT_EQ(Read(whole / "sweep.yaml"), Read(merged / "sweep.yaml"));
  // One row per trial and method, every trial once.
  const TableContents contents = ReadTable(whole / "rows.csv", ConfigId(config));
  EXPECT_EQ(contents.rows.size(), 40u);
  EXPECT_EQ(std::set<int>(contents.finished_trials.begin(), contents.finished_trials.end()).size(),
            20u);
}

TEST(RunSweepTest, AnInterruptedSweepResumesWithoutLosingOrRepeatingATrial) {
  const SweepConfig config = SmallConfig();
  const fs::path reference = TestTempPath("reference"), out = TestTempPath("interrupted");
  RunSweep(config, Options(reference));

  // First run: stops (throws) at its 8th trial, as a crash would.
  std::atomic<int> calls{0};
  SweepOptions first = Options(out, {}, 1);
  first.runner = [&](const SweepConfig& c, const Trial& t, const fs::path&) {
    if (++calls == 8) throw std::runtime_error("interrupted");
    return StandInRows(c, t);
  };
  EXPECT_THROW(RunSweep(config, first), std::runtime_error);
  EXPECT_EQ(ReadTable(out / "rows.csv", ConfigId(config)).finished_trials.size(), 7u);

  // A kill mid-write leaves half a trial (its first row) and a torn line.
  const std::vector<Row> next = StandInRows(config, EnumerateTrials(config)[19]);
  std::ofstream(out / "rows.csv", std::ios::app) << dataset::CsvLine(next[0]) << "cut sh";

  std::set<int> ran;
  SweepOptions second = Options(out, {}, 2);
  std::mutex mutex;
  second.runner = [&](const SweepConfig& c, const Trial& t, const fs::path&) {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_TRUE(ran.insert(t.index).second) << "trial " << t.index << " ran twice";
    return StandInRows(c, t);
  };
  const SweepSummary summary = RunSweep(config, second);
  EXPECT_EQ(summary.resumed, 7);
  EXPECT_EQ(summary.ran, 13);  // the 13 unfinished, the half-written one included
  EXPECT_EQ(Read(out / "rows.csv"), Read(reference / "rows.csv"));

  // Run again: nothing left to do, nothing changes.
  const SweepSummary again = RunSweep(config, Options(out));
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(Read(out / "rows.csv"), Read(reference / "rows.csv"));
}

TEST(RunSweepTest, RefusesAFolderOfAnotherSweep) {
  const SweepConfig config = SmallConfig();
  const fs::path out = TestTempPath("taken");
  RunSweep(config, Options(out));
  const std::string before = Read(out / "rows.csv");
  SweepConfig other = config;
  other.trials = 2;
  EXPECT_THROW(RunSweep(other, Options(out)), dataset::InputError);
  EXPECT_EQ(Read(out / "rows.csv"), before);
}

TEST(RunSweepTest, RefusesAFolderOfAnotherSplitOrHoldingAnotherSweepsPart) {
  const SweepConfig config = SmallConfig();
  const fs::path parts = TestTempPath("split");
  RunSweep(config, Options(parts, {1, 4}));
  const std::string before = Read(parts / "part-001-of-004.csv");
  const auto refuses = [&](const SweepConfig& c, Shard shard, const std::string& expected) {
    try {
      RunSweep(c, Options(parts, shard));
      ADD_FAILURE() << "ran part " << shard.index << " of " << shard.count;
    } catch (const dataset::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
    EXPECT_EQ(Read(parts / "part-001-of-004.csv"), before);
    EXPECT_FALSE(fs::exists(TablePath(parts, shard)));
  };
  // A resubmitted array index that ran as the whole sweep, and a part of another split.
  refuses(config, {}, "split into 4 parts, and this run is part 0 of 1");
  refuses(config, {0, 3}, "give --shard i/4");
  // Another sweep's part in the folder, whichever part this one is.
  SweepConfig other = config;
  other.seed = 9;
  refuses(other, {2, 4}, "another configuration");
  // The same split goes on.
  RunSweep(config, Options(parts, {2, 4}));
  EXPECT_TRUE(fs::exists(parts / "part-002-of-004.csv"));
}

TEST(MergeTest, RefusesAFolderOfAnotherSweep) {
  const SweepConfig config = SmallConfig();
  SweepConfig other = config;
  other.seed = 5;
  const fs::path parts = TestTempPath("merge-parts"), whole = TestTempPath("merge-other"),
                 other_parts = TestTempPath("merge-other-parts");
  for (int i = 0; i < 2; ++i) RunSweep(config, Options(parts, {i, 2}));
  RunSweep(other, Options(whole));
  RunSweep(other, Options(other_parts, {0, 3}));
  for (const fs::path& out : {whole, other_parts}) {
    std::map<fs::path, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(out)) {
      if (entry.is_regular_file()) files[entry.path()] = Read(entry.path());
    }
    try {
      MergeShards({parts}, out);
      ADD_FAILURE() << "merged into " << out;
    } catch (const dataset::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("holds a sweep of another configuration"),
                std::string::npos)
          << e.what();
    }
    for (const auto& [file, text] : files) EXPECT_EQ(Read(file), text) << file;
    if (out == other_parts) {
      EXPECT_FALSE(fs::exists(out / "rows.csv"));
    }
  }
  // Into the parts folder itself (same sweep): merged.
  EXPECT_EQ(MergeShards({parts}, parts).parts, 2);
}

TEST(MergeTest, RefusesPartsThatDoNotMakeOneSweep) {
  const SweepConfig config = SmallConfig();
  SweepConfig other = config;
  other.seed = 4;
  const fs::path a = TestTempPath("a"), b = TestTempPath("b"), out = TestTempPath("out");
  for (int i = 0; i < 2; ++i) RunSweep(config, Options(a, {i, 2}));
  RunSweep(other, Options(b, {1, 2}));
  const auto refuses = [&](const std::vector<fs::path>& inputs, const std::string& expected) {
    try {
      MergeShards(inputs, out);
      ADD_FAILURE() << "merged";
    } catch (const dataset::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out / "rows.csv"));
  };
  refuses({a / "part-000-of-002.csv", b / "part-001-of-002.csv"}, "another sweep");
  refuses({a / "part-000-of-002.csv"}, "parts missing of 2: 1");
  refuses({a / "part-000-of-002.csv"}, "--shard 1/2, or on Slurm: sbatch --array=1");
  refuses({a / "part-000-of-002.csv", a / "part-000-of-002.csv"}, "given twice");
  // An unfinished part: drop its last trial's rows.
  const fs::path c = TestTempPath("c");
  fs::create_directories(c);
  for (const char* name : {"part-000-of-002.csv", "part-000-of-002.yaml", "part-001-of-002.csv",
                           "part-001-of-002.yaml"}) {
    fs::copy_file(a / name, c / name);
  }
  std::string text = Read(c / "part-001-of-002.csv");
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  dataset::WriteFileAtomically(c / "part-001-of-002.csv", text);
  refuses({c}, "unfinished");
  refuses({c}, "run part 1 again (it resumes)");
  fs::remove(c / "part-000-of-002.yaml");
  refuses({c}, "no record");
}

// A reason is free text (an exception's message may quote a file): whatever it holds, the table
// reads back with it in the dialect's form (commas as semicolons, control characters as spaces,
// bytes that are not UTF-8 as \xNN), one row per method.
TEST(RowsTest, AHostileReasonReadsBack) {
  const SweepConfig config = SmallConfig();
  const Trial trial = EnumerateTrials(config)[1];
  for (const std::string& reason :
       {std::string("a, b\nc\r\nd"), std::string("tab\tNUL\0x", 9),
        std::string("\x1b[31m red, \x7f"), std::string("Latin-1 \xe9t\xe9 \xc3"),
        std::string("# \"quoted\": 'x' [y] {z}"), std::string(5000, ',')}) {
    bench::BenchResult result;
    bench::Method method;
    method.name = method.hand_eye_method = method.arm_method = "rigidcal";
    method.usable = false;
    method.reason = reason;
    result.methods.push_back(method);
    const std::vector<Row> rows = TrialRows(config, trial, result);
    const fs::path file = TestTempPath("hostile.csv");
    dataset::WriteFileAtomically(file, TableText(rows));
    const TableContents read = ReadTable(file, ConfigId(config));
    ASSERT_EQ(read.rows.size(), 1u) << dataset::Printable(reason);
    const std::string& written = read.rows[0][ColumnIndex("reason")];
    EXPECT_EQ(written.find_first_of(",\n\r"), std::string::npos);
    EXPECT_EQ(dataset::YamlSafeText(written), written)
        << "not UTF-8: " << dataset::Printable(written);
    EXPECT_EQ(read.rows[0], rows[0]);
  }
}

TEST(PlotTest, WritesAFigurePerSourceAndAReport) {
  const SweepConfig config = SmallConfig();
  const fs::path out = TestTempPath("plotted");
  RunSweep(config, Options(out));
  const PlotSummary plots = PlotSweep(out / "rows.csv", out / "plots");
  ASSERT_EQ(plots.figures.size(), 2u);
  EXPECT_TRUE(fs::exists(out / "plots" / "touch_placement_mm.png"));
  const std::string report = Read(plots.report);
  EXPECT_NE(report.find("## depth_scale_bias"), std::string::npos);
  EXPECT_NE(report.find("| theory (rigidcal) | 5 | 5 | 5 |"), std::string::npos) << report;
  // Each source says whether the theory models it: both of these it does.
  EXPECT_NE(report.find("## touch_placement_mm\n\nThe theory models this source."),
            std::string::npos)
      << report;
  EXPECT_EQ(report.find("The theory leaves this source out"), std::string::npos) << report;
  // tsai is unusable in the odd trials: 2 of the 4 trials at each level give it a value; the
  // stand-in gives it no X_KC error at all, so its cells are empty.
  EXPECT_NE(report.find("| tsai | - | - | - |"), std::string::npos) << report;
}

// The knobs the theory models are the cell's knobs by their names: a misspelt one would be reported
// as left out (11: the touch placement, the kinematic error and calib/error_theory.h's 9 levels).
TEST(PlotTest, TheTheorysKnobsAreNoiseKnobs) {
  int modelled = 0;
  for (const sim::NoiseKnob& knob : sim::NoiseKnobs())
    modelled += scenarios::PredictionModelsKnob(knob.name);
  EXPECT_EQ(modelled, 11);
  EXPECT_TRUE(scenarios::PredictionModelsKnob("depth_scale_bias"));
  EXPECT_FALSE(scenarios::PredictionModelsKnob("hysteresis_touch_mm"));
  EXPECT_FALSE(scenarios::PredictionModelsKnob("touch_bias_mm"));
  EXPECT_FALSE(scenarios::PredictionModelsKnob("stereo_epipolar_px"));
}

}  // namespace
}  // namespace rigidcal::sweep
