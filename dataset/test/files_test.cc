#include "dataset/files.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <random>

#include "calib/test/testing.h"
#include "dataset/dataset.h"
#include "dataset/outputs.h"

namespace rigidcal::dataset {
namespace {

TEST(FilesTest, FormatNumberRoundTripsExactlyAndShortly) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(NAN), "nan");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int i = 0; i < 1000; ++i) {
    const double value = uniform(rng);
    const std::string text = FormatNumber(value);
    double back = 0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(back, value) << text;
  }
}

TEST(FilesTest, AtomicWriteReplacesAndLeavesNoTemporary) {
  const auto folder = testing::TestTempPath("folder");
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder / "sub");
  WriteFileAtomically(folder / "sub" / "a.txt", "one");
  WriteFileAtomically(folder / "sub" / "a.txt", "two");
  EXPECT_EQ(ReadTextFile(folder / "sub" / "a.txt"), "two");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder / "sub"))
    ++entries;
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(folder);
}

TEST(FilesTest, AtomicWriteNeedsItsFolderAndAPlainFile) {
  const auto folder = testing::TestTempPath("plain");
  std::filesystem::remove_all(folder);
  // No silent creation of missing folders (dataset/outputs.h creates them when asked).
  EXPECT_THROW(WriteFileAtomically(folder / "a.txt", "x"), OutputError);
  EXPECT_FALSE(std::filesystem::exists(folder));
  std::filesystem::create_directories(folder / "sub");
  // A folder in the way: refused with the system's reason, never "Success".
  try {
    WriteFileAtomically(folder / "sub", "x");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a folder"), std::string::npos) << e.what();
  }
  // A device node is never replaced by a regular file.
  EXPECT_THROW(WriteFileAtomically("/dev/null", "x"), OutputError);
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  std::filesystem::remove_all(folder);
}

TEST(FilesTest, ReadingAMissingFileNamesIt) {
  try {
    ReadTextFile("/nonexistent/file.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/file.yaml: file not found"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace rigidcal::dataset
