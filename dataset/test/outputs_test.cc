#include "dataset/outputs.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "calib/test/testing.h"
#include "dataset/files.h"

namespace rigidcal::dataset {
namespace {

namespace fs = std::filesystem;

// A fresh, empty scratch folder per test.
fs::path Scratch(const std::string& name) {
  const fs::path folder = testing::TestTempPath("outputs_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string MessageOf(const OutputPlan& plan) {
  try {
    plan.Check();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

int EntriesIn(const fs::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++n;
  return n;
}

TEST(OutputPlanTest, RefusesToWriteOverAnInputOfTheSameRun) {
  const fs::path folder = Scratch("input");
  fs::create_directories(folder / "ds");
  WriteFileAtomically(folder / "ds" / "touches.csv", "data");
  OutputPlan plan;
  plan.Reads(folder / "ds").WritesFile(folder / "ds" / ".." / "ds" / "touches.csv");
  EXPECT_NE(MessageOf(plan).find("is an input of this run"), std::string::npos) << MessageOf(plan);
  // Another file in the input's folder is fine: only what the run reads is protected.
  OutputPlan beside;
  beside.Reads(folder / "ds").WritesFile(folder / "ds" / "calibration.yaml");
  EXPECT_EQ(MessageOf(beside), "");
}

TEST(OutputPlanTest, RefusesNonRegularTargetsAndOutputsNamedTwice) {
  const fs::path folder = Scratch("kinds");
  EXPECT_NE(MessageOf(OutputPlan().WritesFile("/dev/full")).find("a character device"),
            std::string::npos);
  fs::create_directories(folder / "dir");
  EXPECT_NE(MessageOf(OutputPlan().WritesFile(folder / "dir")).find("a folder"), std::string::npos);
  fs::create_symlink(folder / "elsewhere", folder / "link");
  EXPECT_NE(MessageOf(OutputPlan().WritesFile(folder / "link")).find("a symbolic link"),
            std::string::npos);
  OutputPlan twice;
  twice.WritesFile(folder / "x").WritesFile(folder / "." / "x");
  EXPECT_NE(MessageOf(twice).find("twice"), std::string::npos) << MessageOf(twice);
}

TEST(OutputPlanTest, CreatesMissingParentsOnlyWhenAsked) {
  const fs::path folder = Scratch("parents");
  const fs::path file = folder / "a" / "b" / "out.yaml";
  EXPECT_NE(MessageOf(OutputPlan().WritesFile(file)).find("--parents"), std::string::npos);
  EXPECT_FALSE(fs::exists(folder / "a"));
  EXPECT_EQ(MessageOf(OutputPlan({.parents = true}).WritesFile(file)), "");
  EXPECT_TRUE(fs::is_directory(folder / "a" / "b"));
}

TEST(OutputPlanTest, AFolderWithForeignFilesIsRefusedAndForceKeepsThem) {
  const fs::path folder = Scratch("foreign");
  const fs::path out = folder / "out";
  fs::create_directories(out / "mine");
  WriteFileAtomically(out / "notes.txt", "the user's");
  WriteFileAtomically(out / "mine" / "thesis.tex", "the user's too");
  const std::string why = WhyFolderNotWritable(out, {});
  EXPECT_NE(why.find("mine/thesis.tex"), std::string::npos) << why;
  EXPECT_NE(why.find("--force"), std::string::npos) << why;
  EXPECT_NE(MessageOf(OutputPlan().WritesFolder(out)), "");

  // Forced: the command's files go in, the user's stay, and a second forced run replaces only the
  // command's own (a file it no longer writes goes, the user's do not).
  {
    StagedFolder staged(out, {.force = true});
    WriteFileAtomically(staged.path() / "result.csv", "new");
    WriteFileAtomically(staged.path() / "stale.csv", "old");
    staged.Commit();
  }
  {
    StagedFolder staged(out, {.force = true});
    WriteFileAtomically(staged.path() / "result.csv", "newer");
    staged.Commit();
  }
  EXPECT_EQ(ReadTextFile(out / "notes.txt"), "the user's");
  EXPECT_EQ(ReadTextFile(out / "mine" / "thesis.tex"), "the user's too");
  EXPECT_EQ(ReadTextFile(out / "result.csv"), "newer");
  EXPECT_FALSE(fs::exists(out / "stale.csv"));
  EXPECT_EQ(EntriesIn(folder), 1) << "no staging folder left beside the output";
}

TEST(OutputPlanTest, AnOwnedFolderIsReplacedWholeAndAFailedRunLeavesItAsItWas) {
  const fs::path folder = Scratch("owned");
  const fs::path out = folder / "out";
  {
    StagedFolder staged(out, {});
    fs::create_directories(staged.path() / "images");
    WriteFileAtomically(staged.path() / "images" / "a.png", "1");
    WriteFileAtomically(staged.path() / "b.csv", "1");
    staged.Commit();
  }
  EXPECT_EQ(WhyFolderNotWritable(out, {}), "");
  {
    StagedFolder failed(out, {});
    WriteFileAtomically(failed.path() / "b.csv", "half");
    // No Commit(): the run failed.
  }
  EXPECT_EQ(ReadTextFile(out / "b.csv"), "1");
  {
    StagedFolder staged(out, {});
    WriteFileAtomically(staged.path() / "b.csv", "2");
    staged.Commit();
  }
  EXPECT_EQ(ReadTextFile(out / "b.csv"), "2");
  EXPECT_FALSE(fs::exists(out / "images")) << "an owned folder is replaced whole";
  EXPECT_EQ(EntriesIn(folder), 1);
}

TEST(OutputPlanTest, AFolderHoldingAnInputIsRefused) {
  const fs::path folder = Scratch("holds_input");
  fs::create_directories(folder / "out");
  WriteFileAtomically(folder / "out" / "cell.yaml", "config");
  OutputPlan plan({.force = true});
  plan.Reads(folder / "out" / "cell.yaml").WritesFolder(folder / "out");
  EXPECT_NE(MessageOf(plan).find("an input of this run"), std::string::npos) << MessageOf(plan);
}

TEST(OutputPlanTest, TemporaryNamesAreUniqueAndKeepTheSuffix) {
  const fs::path folder = Scratch("temporary");
  const fs::path a = MakeTemporaryFile(folder / "report.png", ".png");
  const fs::path b = MakeTemporaryFile(folder / "report.png", ".png");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.extension(), ".png");
  EXPECT_EQ(a.parent_path(), folder);
}

// Results are as readable as any file the user creates: the umask decides, not mkstemp's 0600.
TEST(OutputPlanTest, ResultsGetTheUsualPermissions) {
  const fs::path folder = Scratch("permissions");
  const mode_t mask = ::umask(022);
  WriteFileAtomically(folder / "a.txt", "x");
  {
    StagedFolder staged(folder / "out", {});
    WriteFileAtomically(staged.path() / "b.txt", "y");
    staged.Commit();
  }
  ::umask(mask);
  const auto mode = [](const fs::path& path) {
    return fs::status(path).permissions() & fs::perms::all;
  };
  const fs::perms file = fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                         fs::perms::others_read;
  EXPECT_EQ(mode(folder / "a.txt"), file);
  EXPECT_EQ(mode(folder / "out" / "b.txt"), file);
  EXPECT_EQ(mode(folder / "out"),
            fs::perms::all & ~(fs::perms::group_write | fs::perms::others_write));
}

}  // namespace
}  // namespace rigidcal::dataset
