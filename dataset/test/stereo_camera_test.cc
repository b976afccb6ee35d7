#include "dataset/stereo_camera.h"

#include <gtest/gtest.h>

#include <regex>

#include "calib/test/testing.h"
#include "dataset/dataset.h"
#include "dataset/files.h"

namespace rigidcal::dataset {
namespace {

namespace fs = std::filesystem;

// The Xi's figures (facts.md, "Stereo endoscopes"): 1280 x 1024, fx 1035 px, B 4.3 mm.
CameraIntrinsics LeftEye() {
  CameraIntrinsics camera;
  camera.camera_name = "endoscope_left";
  camera.width = 1280;
  camera.height = 1024;
  camera.fx = camera.fy = 1035.25;
  camera.cx = 639.5;
  camera.cy = 511.5;
  return camera;
}

StereoRight RightEye() {
  StereoRight right;
  right.camera = LeftEye();
  right.camera.camera_name = "endoscope_right";
  right.camera.cx = 641.75;  // a rectified pair may shift cx (ROS's alpha), never cy
  right.baseline_m = 0.0043;
  return right;
}

std::string ReadError(const fs::path& file) {
  try {
    ReadStereoRightYaml(file, LeftEye());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StereoCameraTest, RightYamlRoundTripKeepsTxAndBaseline) {
  const fs::path file = testing::TestTempPath("camera_right.yaml");
  WriteFileAtomically(file, StereoRightYamlText(RightEye()));
  const std::string text = ReadTextFile(file);
  // ROS's right camera_info: P[0][3] = Tx = -fx B = -1035.25 * 0.0043 = -4.451575 px m.
  EXPECT_NE(text.find("-4.451575"), std::string::npos) << text;
  const StereoRight read = ReadStereoRightYaml(file, LeftEye());
  EXPECT_EQ(read.camera.width, 1280);
  EXPECT_EQ(read.camera.fx, 1035.25);
  EXPECT_EQ(read.camera.cx, 641.75);
  EXPECT_EQ(read.camera.camera_name, "endoscope_right");
  // B = -Tx / fx through one product and one quotient: within 2 ulp of 4.3 mm.
  EXPECT_NEAR(read.baseline_m, 0.0043, 4 * std::numeric_limits<double>::epsilon() * 0.0043);
}

// Each bad value is refused with the file, the key and the value.
TEST(StereoCameraTest, BadRightYamlNamesFileAndKey) {
  const fs::path file = testing::TestTempPath("camera_right_bad.yaml");
  const std::string good = StereoRightYamlText(RightEye());
  struct Case {
    std::string pattern, replacement, expected;
  };
  const std::vector<Case> cases = {
      // Tx = 0: a left eye's or a mono camera's file given as the right.
      {"-4\\.451575", "0", "projection_matrix.data: P[0][3] = Tx = 0"},
      // Tx > 0: the eyes swapped.
      {"-4\\.451575", "4.451575", "Tx = 4.451575"},
      // Rows not aligned: not a rectified pair.
      {"511\\.5, 0, 0, 0, 1, 0\\]", "520, 0, 0, 0, 1, 0]", "the pair is not rectified"},
      {"image_height: 1024", "image_height: 1000", "1280 x 1000, the left eye's is 1280 x 1024"},
      {"projection_matrix:", "projection_matrix_typo:", "projection_matrix"},
  };
  for (const Case& c : cases) {
    const std::string bad = std::regex_replace(good, std::regex(c.pattern), c.replacement,
                                               std::regex_constants::format_first_only);
    ASSERT_NE(bad, good) << c.pattern;
    WriteFileAtomically(file, bad);
    const std::string error = ReadError(file);
    EXPECT_NE(error.find(file.string()), std::string::npos) << error;
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.pattern << ": " << error;
  }
}

// A stereo dataset through its writer and reader: camera_right.yaml, captures.csv's right column,
// no depth.
TEST(StereoCameraTest, StereoDatasetRoundTrip) {
  const fs::path folder = testing::TestTempPath("stereo_dataset");
  fs::remove_all(folder);
  const fs::path staging = testing::TestTempPath("stereo_dataset_images");
  fs::remove_all(staging);
  fs::create_directories(staging / "images");
  Dataset dataset;
  dataset.arms = {"PSM1"};
  std::mt19937 rng(5);
  for (int k = 1; k <= dataset.board.dot_count() + 1; ++k) {
    dataset.touches.push_back(
        {"PSM1", k % (dataset.board.dot_count() + 1), testing::RandomTransform(rng, 0.2), 0});
  }
  dataset.camera = LeftEye();
  dataset.camera_right = RightEye();
  for (int id = 0; id < 2; ++id) {
    Capture capture;
    capture.id = id;
    capture.X_BkK = testing::RandomTransform(rng, 0.2);
    capture.color_file = "images/color_00" + std::to_string(id) + ".png";
    capture.right_file = "images/right_00" + std::to_string(id) + ".png";
    WriteFileAtomically(staging / capture.color_file, "left");
    WriteFileAtomically(staging / capture.right_file, "right");
    dataset.captures.push_back(capture);
  }
  WriteDataset(dataset, folder, staging);
  const Dataset read = ReadDataset(folder);
  ASSERT_TRUE(read.camera_right);
  EXPECT_EQ(read.camera_right_file, "camera_right.yaml");
  EXPECT_NEAR(read.camera_right->baseline_m, 0.0043, 1e-15);
  ASSERT_EQ(read.captures.size(), 2u);
  EXPECT_EQ(read.captures[1].right_file, "images/right_001.png");
  EXPECT_TRUE(read.captures[1].depth_file.empty());
  const std::string header = ReadTextFile(folder / "captures.csv");
  EXPECT_EQ(header.substr(0, header.find('\n')).substr(header.find("marker_qw")),
            "marker_qw,right");
  // The right image named in the row must exist, as every image must.
  fs::remove(folder / "images/right_001.png");
  try {
    ReadDataset(folder);
    ADD_FAILURE() << "a missing right image was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("captures.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("right_001.png"), std::string::npos) << e.what();
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace rigidcal::dataset
