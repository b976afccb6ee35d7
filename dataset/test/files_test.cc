#include "dataset/files.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <random>

#include "dataset/dataset.h"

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
  const auto folder = std::filesystem::temp_directory_path() / "rigidcal_files_test";
  std::filesystem::remove_all(folder);
  WriteFileAtomically(folder / "sub" / "a.txt", "one");
  WriteFileAtomically(folder / "sub" / "a.txt", "two");
  EXPECT_EQ(ReadTextFile(folder / "sub" / "a.txt"), "two");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder / "sub")) ++entries;
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(folder);
}

TEST(FilesTest, ReadingAMissingFileNamesIt) {
  try {
    ReadTextFile("/nonexistent/file.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/file.yaml: file not found"), std::string::npos);
  }
}

}  // namespace
}  // namespace rigidcal::dataset
