// `rigidcal budget` as a user meets it: a small real budget in fast mode writes its files and
// records its inputs; bad arguments exit 2 saying what is wrong; a folder that holds other files
// is refused and left as it was.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "calib/test/testing.h"
#include "dataset/files.h"
#include "tests/run_rigidcal.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;
using testing::ProgramRun;
using testing::RunRigidcal;

TEST(BudgetCliTest, WritesTheBudgetAndRecordsItsInputs) {
  const fs::path out = testing::TestTempPath("budget");
  fs::remove_all(out);
  const ProgramRun run = RunRigidcal(
      "budget --seeds 2 --seed 5 --benchmarks grasping --sources "
      "touch_placement_mm,color_noise_sigma --threads 2 --out " +
      out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* name : {"budget.json", "budget.md", "trials.csv", "budget-grasping.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  }
  const nlohmann::json json = nlohmann::json::parse(dataset::ReadTextFile(out / "budget.json"));
  EXPECT_EQ(json["meta"]["seed"], 5);
  EXPECT_EQ(json["meta"]["seeds"], 2);
  EXPECT_EQ(json["meta"]["sensor"], "analytic");
  EXPECT_FALSE(json["meta"]["source_revision"].get<std::string>().empty());
  EXPECT_EQ(json["meta"]["sources"]["touch_placement_mm"]["value"], 0.25);
  EXPECT_NE(json["meta"]["config_yaml"].get<std::string>().find("touch_placement_mm: 0.25"),
            std::string::npos);
  EXPECT_TRUE(
      json["sources"]["color_noise_sigma"]["grasping"]["rigidcal"].contains("removed_ci95_mm"));
  EXPECT_NE(run.output.find("limiting source"), std::string::npos) << run.output;
}

TEST(BudgetCliTest, BadArgumentsAreRefusedWithTheReason) {
  const fs::path out = testing::TestTempPath("refused");
  fs::remove_all(out);
  const auto refused = [&](const std::string& arguments, const std::string& words) {
    const ProgramRun run = RunRigidcal("budget " + arguments + " --out " + out.string());
    EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(words), std::string::npos) << arguments << "\n" << run.output;
    EXPECT_FALSE(fs::exists(out)) << arguments;
  };
  refused("--seeds 1", "--seeds");
  refused("--sources depth_focal_px", "a parameter of the imager");
  refused("--sources touch_mm", "unknown noise knob 'touch_mm'");
  refused("--benchmarks grasp", "unknown benchmark 'grasp'");
  refused("--sensor fast", "--sensor");
  refused("--config /nonexistent/cell.yaml", "/nonexistent/cell.yaml");
}

TEST(BudgetCliTest, AFolderWithOtherFilesIsRefusedUntouched) {
  const fs::path out = testing::TestTempPath("occupied");
  fs::remove_all(out);
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine\n";
  const ProgramRun run = RunRigidcal(
      "budget --seeds 2 --benchmarks grasping --sources touch_placement_mm --out " + out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_EQ(dataset::ReadTextFile(out / "notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(out / "budget.json"));
}

}  // namespace
}  // namespace rigidcal
