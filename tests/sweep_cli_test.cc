// `rigidcal sweep | merge | plot` end to end, on real trials of the simulated cell in fast mode
// (the analytic sensor model: no rendering) so that they run in seconds: a sweep run whole equals
// its 3 shards run as separate processes and merged; a sweep killed (SIGKILL) mid-way and started
// again ends with the same table as one that was never interrupted; merge refuses parts of another
// sweep.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "calib/test/testing.h"
#include "dataset/files.h"
#include "sweep/run.h"
#include "sweep/sweep_config.h"
#include "tests/run_rigidcal.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;
using testing::ProgramRun;
using testing::RunRigidcal;

// examples/sweeps/slurm_array.sh as a Slurm task runs it: bash, the array variables
// (`assignments`), RIGIDCAL (`rigidcal`, an assignment or empty), and the variables named in `unset`
// removed from the environment.
ProgramRun RunSlurmScript(const std::string& arguments, const std::string& assignments,
                          const std::string& rigidcal = "RIGIDCAL=" + std::string(RIGIDCAL_BINARY),
                          const std::vector<std::string>& unset = {}) {
  const fs::path log = testing::TestTempPath("slurm_array.log");
  std::string command = "env";
  for (const std::string& name : unset) command += " -u " + name;
  command += " " + rigidcal + " " + assignments +
             " bash " RIGIDCAL_SOURCE_DIR "/examples/sweeps/slurm_array.sh " + arguments + " > " +
             log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return {WEXITSTATUS(status), dataset::ReadTextFile(log)};
}

fs::path WriteSweepFile(const std::string& name, int trials, int seed = 11) {
  const fs::path file = testing::TestTempPath(name);
  std::ofstream(file) << "sensor: analytic\nseed: " << seed << "\ntrials: " << trials
                      << "\nbenchmarks: []\n"
                         "sources:\n  touch_placement_mm: [0.1, 1]\n  depth_scale_bias: [-0.02]\n";
  return file;
}

// A test's own path, emptied first: a sweep resumes whatever it finds in its folder, so a folder
// left by an earlier run of the test would change what the test sees.
fs::path FreshPath(const std::string& name) {
  const fs::path path = testing::TestTempPath(name);
  fs::remove_all(path);
  return path;
}

std::string Read(const fs::path& file) { return dataset::ReadTextFile(file); }

// Finished trials in a table that a running sweep is appending to.
size_t FinishedTrials(const fs::path& table) {
  if (!fs::exists(table)) return 0;
  try {
    return sweep::ReadTable(table, "").finished_trials.size();
  } catch (const std::exception&) {
    return 0;  // read while the header is being written
  }
}

TEST(SweepCliTest, AWholeSweepEqualsItsShardsMerged) {
  const fs::path config = WriteSweepFile("sweep.yaml", 3);
  const fs::path whole = FreshPath("whole"), parts = FreshPath("parts"),
                 merged = FreshPath("merged");
  const ProgramRun run =
      RunRigidcal("sweep --config " + config.string() + " --out " + whole.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("9 trials"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::exists(whole / "plots" / "report.md"));
  EXPECT_TRUE(fs::exists(whole / "plots" / "touch_placement_mm.png"));

  // Part 0 by --shard; parts 1 and 2 by the example Slurm script with the variables Slurm sets: part
  // 1 as a task of the array 0-2, part 2 as one index resubmitted alone (sbatch --array=2: an array
  // of one, SLURM_ARRAY_TASK_MIN=2), which must run part 2 of 3, not the whole sweep.
  ASSERT_EQ(
      RunRigidcal("sweep --config " + config.string() + " --out " + parts.string() + " --shard 0/3")
          .exit_code,
      0);
  for (const char* variables :
       {"SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=0",
        "SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=1 SLURM_ARRAY_TASK_MIN=2"}) {
    const ProgramRun task = RunSlurmScript(config.string() + " " + parts.string() + " 3",
                                           std::string(variables) + " SLURM_CPUS_PER_TASK=1");
    ASSERT_EQ(task.exit_code, 0) << variables << "\n" << task.output;
    EXPECT_NE(task.output.find("1 threads"), std::string::npos)
        << task.output;  // SLURM_CPUS_PER_TASK
  }
  EXPECT_FALSE(fs::exists(parts / "rows.csv"));
  const ProgramRun merge = RunRigidcal("merge " + parts.string() + " --out " + merged.string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_EQ(Read(whole / "rows.csv"), Read(merged / "rows.csv"));

  // Every parameter in the row: the seed, the knob swept and the others.
  const sweep::TableContents table = sweep::ReadTable(whole / "rows.csv", "");
  ASSERT_FALSE(table.rows.empty());
  const sweep::Row& row = table.rows.front();
  EXPECT_EQ(row[sweep::ColumnIndex("noise.touch_placement_mm")], "0.1");
  EXPECT_EQ(row[sweep::ColumnIndex("noise.kinematic_error_mean_mm")], "1.02");
  EXPECT_EQ(row[sweep::ColumnIndex("sensor")], "analytic");
  EXPECT_FALSE(row[sweep::ColumnIndex("hand_eye.X_KC.board_points_mm")].empty());

  // A part of another sweep is refused, and nothing is written.
  const fs::path other_config = WriteSweepFile("other.yaml", 3, 12);
  const fs::path other = FreshPath("other"), refused = FreshPath("refused");
  ASSERT_EQ(RunRigidcal("sweep --config " + other_config.string() + " --out " + other.string() +
                        " --shard 1/3")
                .exit_code,
            0);
  const ProgramRun bad =
      RunRigidcal("merge " + (parts / "part-000-of-003.csv").string() + " " +
                  (other / "part-001-of-003.csv").string() + " " +
                  (parts / "part-002-of-003.csv").string() + " --out " + refused.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("a part of another sweep"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(refused / "rows.csv"));
}

TEST(SweepCliTest, AKilledSweepResumesToTheSameTable) {
  // 30 trials on one thread: long enough (a few seconds) to be killed after a few have finished.
  const fs::path config = WriteSweepFile("sweep.yaml", 10);
  const fs::path reference = FreshPath("reference"), out = FreshPath("killed");
  ASSERT_EQ(
      RunRigidcal("sweep --no-plot --config " + config.string() + " --out " + reference.string())
          .exit_code,
      0);

  const fs::path pid_file = testing::TestTempPath("pid");
  const std::string start = std::string(RIGIDCAL_BINARY) +
                            " sweep --no-plot --threads 1 --config " + config.string() + " --out " +
                            out.string() + " > " + testing::TestTempPath("killed.log").string() +
                            " 2>&1 & echo $! > " + pid_file.string();
  ASSERT_EQ(std::system(start.c_str()), 0);
  const pid_t pid = std::stoi(Read(pid_file));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (FinishedTrials(out / "rows.csv") < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the shell reaps it
  const size_t finished = FinishedTrials(out / "rows.csv");
  ASSERT_GE(finished, 3u);
  ASSERT_LT(finished, 30u)
      << "the sweep finished before it could be killed: the test proves nothing";

  const ProgramRun resumed =
      RunRigidcal("sweep --no-plot --config " + config.string() + " --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(finished) + " found done"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(Read(out / "rows.csv"), Read(reference / "rows.csv"));
}

TEST(SweepCliTest, BadArgumentsAreRefused) {
  const fs::path config = WriteSweepFile("sweep.yaml", 1);
  const fs::path out = FreshPath("bad");
  ProgramRun run =
      RunRigidcal("sweep --config " + config.string() + " --out " + out.string() + " --shard 3/3");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("part 3 is not in 0..2"), std::string::npos) << run.output;
  run = RunRigidcal("sweep --shard auto --config " + config.string() + " --out " + out.string(),
                    "SLURM_ARRAY_TASK_ID=x SLURM_ARRAY_TASK_COUNT=2");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("SLURM_ARRAY_TASK_ID=x"), std::string::npos) << run.output;
  // Inside an array task a sweep does not guess its part; outside one, auto has nothing to read.
  run = RunRigidcal("sweep --config " + config.string() + " --out " + out.string(),
                    "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=0");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("does not guess its part"), std::string::npos) << run.output;
  run = RunRigidcal("sweep --shard auto --config " + config.string() + " --out " + out.string(),
                    "env -u SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("not a Slurm array task"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
  run = RunRigidcal("plot " + (out / "nothing.csv").string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_FALSE(fs::exists(out / "rows.csv"));
  // The help points to where the sweep files and the cluster scripts are.
  run = RunRigidcal("sweep --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.output.find("examples/sweeps/"), std::string::npos) << run.output;
}

TEST(SweepCliTest, ThreadsDefaultToTheCpusTheProcessMayUse) {
  const fs::path config = WriteSweepFile("sweep.yaml", 1);
  const fs::path out = FreshPath("pinned");
  const ProgramRun run =
      RunRigidcal("sweep --no-plot --config " + config.string() + " --out " + out.string(),
                  "env -u SLURM_CPUS_PER_TASK taskset -c 0");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(", 1 threads,"), std::string::npos) << run.output;
}

// The example Slurm script's refusals: each exits 2 with its reason before running anything.
TEST(SweepCliTest, TheSlurmScriptRefusesWhatWouldGoWrongOnTheCluster) {
  const fs::path config = WriteSweepFile("sweep.yaml", 1);
  const fs::path parts = FreshPath("slurm-parts");
  const std::string args = config.string() + " " + parts.string();
  const std::string task = "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=0";
  const auto refuses = [&](const ProgramRun& run, const std::string& expected) {
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find(expected), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(parts));
  };
  refuses(RunSlurmScript(args, task), "usage");  // N missing: no array size guessed
  refuses(RunSlurmScript(args + " two", task), "not a number of parts");
  refuses(RunSlurmScript(args + " 2", "", "RIGIDCAL=" + std::string(RIGIDCAL_BINARY),
                         {"SLURM_ARRAY_TASK_ID"}),
          "not an array task");
  refuses(RunSlurmScript(args + " 1", task), "array index 1 is not a part of 0..0");
  // The old default: a path relative to wherever the job starts.
  refuses(RunSlurmScript(args + " 2", task, "RIGIDCAL=build/cli/rigidcal"), "relative path");
  refuses(RunSlurmScript(args + " 2", task, "RIGIDCAL=/nonexistent/rigidcal"), "not found");
  // Neither RIGIDCAL nor rigidcal on PATH (as with sbatch --export=NONE).
  refuses(RunSlurmScript(args + " 2", task, "PATH=/usr/bin:/bin", {"RIGIDCAL"}), "not found");
  // On PATH, it is found.
  const ProgramRun on_path = RunSlurmScript(
      args + " 2", task,
      "PATH=" + fs::path(RIGIDCAL_BINARY).parent_path().string() + ":/usr/bin:/bin", {"RIGIDCAL"});
  EXPECT_EQ(on_path.exit_code, 0) << on_path.output;
  EXPECT_TRUE(fs::exists(parts / "part-001-of-002.csv"));
  // A whole run into the parts folder (the old trap of a resubmitted index) is refused.
  const ProgramRun whole =
      RunRigidcal("sweep --config " + config.string() + " --out " + parts.string());
  EXPECT_EQ(whole.exit_code, 2) << whole.output;
  EXPECT_NE(whole.output.find("split into 2 parts"), std::string::npos) << whole.output;
  EXPECT_FALSE(fs::exists(parts / "rows.csv"));
}

TEST(SweepCliTest, MergeRefusesAFolderOfAnotherSweep) {
  const fs::path config = WriteSweepFile("sweep.yaml", 1),
                 other_config = WriteSweepFile("other.yaml", 1, 12);
  const fs::path parts = FreshPath("merge-parts"), taken = FreshPath("merge-taken");
  for (const char* shard : {"0/2", "1/2"}) {
    ASSERT_EQ(RunRigidcal("sweep --config " + config.string() + " --out " + parts.string() +
                          " --shard " + shard)
                  .exit_code,
              0);
  }
  ASSERT_EQ(
      RunRigidcal("sweep --no-plot --config " + other_config.string() + " --out " + taken.string())
          .exit_code,
      0);
  const std::string before = Read(taken / "rows.csv");
  const ProgramRun run = RunRigidcal("merge " + parts.string() + " --out " + taken.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("holds a sweep of another configuration"), std::string::npos)
      << run.output;
  EXPECT_EQ(Read(taken / "rows.csv"), before);
  EXPECT_FALSE(fs::exists(taken / "plots"));
}

}  // namespace
}  // namespace rigidcal
