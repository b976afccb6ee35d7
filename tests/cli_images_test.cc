// `rigidcal calibrate` on a rendered dataset whose images are bad: every case exits non-zero with its
// message and writes neither the result nor the report image ("Bad image input").
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/core.hpp>

#include "calib/test/testing.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "scenarios/simulate.h"
#include "vision/images.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;

class CliImagesTest : public ::testing::Test {
 protected:
  // One rendered dataset for the suite (2 s), copied per test. ctest runs each test in its own
  // process, so the folder is per process.
  static void SetUpTestSuite() {
    const std::string pid = std::to_string(::getpid());
    source_ = testing::TestTempPath("cli_images_dataset_" + pid);
    const fs::path staging = testing::TestTempPath("cli_images_staging_" + pid);
    fs::remove_all(source_);
    fs::remove_all(staging);
    dataset::WriteDataset(scenarios::SimulateDataset(sim::DefaultSimulationConfig(), 3, staging),
                          source_, staging);
    fs::remove_all(staging);
  }
  static void TearDownTestSuite() { fs::remove_all(source_); }

  void SetUp() override {
    folder_ = testing::TestTempPath("work");
    fs::remove_all(folder_);
    fs::create_directories(folder_ / "out");
    fs::copy(source_, folder_ / "data", fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(folder_); }

  struct Result {
    int exit_code;
    std::string output;
  };
  Result Calibrate() {
    const fs::path log = folder_ / "log.txt";
    const std::string command =
        std::string(RIGIDCAL_BINARY) + " calibrate " + (folder_ / "data").string() + " -o " +
        (folder_ / "out" / "calibration.yaml").string() + " > " + log.string() + " 2>&1";
    const int status = std::system(command.c_str());
    return {WEXITSTATUS(status), dataset::ReadTextFile(log)};
  }
  // Nothing written: no result, no report, no temporary file.
  bool WroteNothing() const {
    return !fs::exists(folder_ / "out") || fs::is_empty(folder_ / "out");
  }
  fs::path Image(const std::string& name) const { return folder_ / "data" / "images" / name; }

  static fs::path source_;
  fs::path folder_;
};
fs::path CliImagesTest::source_;

TEST_F(CliImagesTest, TheRenderedDatasetCalibrates) {
  const Result result = Calibrate();
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(folder_ / "out" / "calibration.yaml"));
  EXPECT_TRUE(fs::exists(folder_ / "out" / "calibration_report.png"));
}

TEST_F(CliImagesTest, MissingImageIsBadInput) {
  fs::remove(Image("depth_002.png"));
  const Result result = Calibrate();
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("image 'images/depth_002.png' does not exist"), std::string::npos)
      << result.output;
  EXPECT_TRUE(WroteNothing());
}

TEST_F(CliImagesTest, UnreadableImageIsBadInput) {
  dataset::WriteFileAtomically(Image("color_000.png"), "this is not a PNG");
  const Result result = Calibrate();
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("color_000.png"), std::string::npos) << result.output;
  EXPECT_TRUE(WroteNothing());
}

TEST_F(CliImagesTest, ImageOfTheWrongSizeIsBadInput) {
  vision::WriteColorPng(Image("color_001.png"),
                        cv::Mat(360, 640, CV_8UC3, cv::Scalar(200, 200, 200)));
  const Result result = Calibrate();
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("color_001.png"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("640"), std::string::npos) << result.output;
  EXPECT_TRUE(WroteNothing());
}

TEST_F(CliImagesTest, DepthOfTheWrongEncodingIsBadInput) {
  vision::WriteColorPng(Image("depth_000.png"), cv::Mat(720, 1280, CV_8UC3, cv::Scalar(1, 1, 1)));
  const Result result = Calibrate();
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("depth_000.png"), std::string::npos) << result.output;
  EXPECT_TRUE(WroteNothing());
}

TEST_F(CliImagesTest, NoMarkerInTheCalibrationImageCannotCalibrate) {
  vision::WriteColorPng(Image("color_000.png"),
                        cv::Mat(720, 1280, CV_8UC3, cv::Scalar(180, 180, 180)));
  const Result result = Calibrate();
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("camera (rigidcal): capture 0 (images/color_000.png)"),
            std::string::npos)
      << result.output;
  EXPECT_TRUE(WroteNothing());
}

TEST_F(CliImagesTest, NoDepthOnTheBoardCannotCalibrate) {
  vision::WriteDepthPng(Image("depth_000.png"), cv::Mat(720, 1280, CV_16UC1, cv::Scalar(0)));
  const Result result = Calibrate();
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("camera (rigidcal): capture 0"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("depth"), std::string::npos) << result.output;
  EXPECT_TRUE(WroteNothing());
}

}  // namespace
}  // namespace rigidcal
