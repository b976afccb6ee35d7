#include "dataset/dataset.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "calib/test/testing.h"
#include "calib/transform.h"
#include "dataset/files.h"

namespace rigidcal::dataset {
namespace {

namespace fs = std::filesystem;

// A small, complete dataset with every kind of row: two arms, two captures with marker poses.
Dataset MakeDataset() {
  std::mt19937 rng(3);
  Dataset dataset;
  dataset.arms = {"PSM1", "ECM"};
  dataset.X_KA = MakeTransform(Eigen::Matrix3d::Identity(), {0, 0, 0.012});
  dataset.provenance = {
      {"generator", "dataset_test"}, {"seed", "3"}, {"noise.touch_sigma_m", "0.0005"}};
  // Rows in the order an operator records them: dots 1..n, then the point above (dot 0).
  for (const std::string arm : {"PSM1", "ECM"}) {
    for (int k = 1; k <= dataset.board.dot_count() + 1; ++k) {
      const int dot = k % (dataset.board.dot_count() + 1);
      dataset.touches.push_back({arm, dot, testing::RandomTransform(rng, 0.2), 0});
    }
  }
  for (int id = 0; id < 2; ++id) {
    Capture capture;
    capture.id = id;
    capture.X_BkK = testing::RandomTransform(rng, 0.2);
    capture.X_CM = testing::RandomTransform(rng, 0.3);
    dataset.captures.push_back(capture);
  }
  Truth truth;
  truth.X_WB["PSM1"] = testing::RandomTransform(rng, 0.3);
  truth.X_KC = testing::RandomTransform(rng, 0.1);
  dataset.truth = truth;
  return dataset;
}

class DatasetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::TestTempPath("dataset");
    fs::remove_all(folder_);
    WriteDataset(MakeDataset(), folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // Replaces the first match of `pattern` in one of the dataset's files.
  void Edit(const std::string& file, const std::string& pattern, const std::string& replacement) {
    const std::string text = ReadTextFile(folder_ / file);
    const std::string edited = std::regex_replace(text, std::regex(pattern), replacement,
                                                  std::regex_constants::format_first_only);
    ASSERT_NE(text, edited) << "pattern not found: " << pattern;
    WriteFileAtomically(folder_ / file, edited);
  }

  std::string ReadError() {
    try {
      ReadDataset(folder_);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }

  fs::path folder_;
};

TEST_F(DatasetTest, RoundTripIsExact) {
  const Dataset written = MakeDataset();
  const Dataset read = ReadDataset(folder_);
  ASSERT_EQ(read.touches.size(), written.touches.size());
  for (size_t i = 0; i < read.touches.size(); ++i) {
    EXPECT_EQ(read.touches[i].arm, written.touches[i].arm);
    EXPECT_EQ(read.touches[i].dot, written.touches[i].dot);
    // Shortest round-trip numbers: the pose comes back to round-off of the quaternion conversion.
    EXPECT_TRUE(
        testing::CompareTransforms(read.touches[i].X_BTip, written.touches[i].X_BTip, 1e-15, 0));
  }
  ASSERT_EQ(read.captures.size(), 2u);
  EXPECT_TRUE(
      testing::CompareTransforms(*read.captures[1].X_CM, *written.captures[1].X_CM, 1e-15, 0));
  EXPECT_EQ(read.board.dot_count(), 8);
  EXPECT_TRUE(testing::CompareTransforms(read.X_KA, written.X_KA, 0, 0));
  ASSERT_TRUE(read.truth.has_value());
  EXPECT_TRUE(testing::CompareTransforms(read.truth->X_WB.at("PSM1"),
                                         written.truth->X_WB.at("PSM1"), 1e-15, 0));
  EXPECT_EQ(read.provenance, written.provenance);
  EXPECT_EQ(read.TouchesOf("PSM1").back().dot, 0) << "the point above comes last";
}

TEST_F(DatasetTest, WritingTwiceIsByteIdentical) {
  const std::string first =
      ReadTextFile(folder_ / "touches.csv") + ReadTextFile(folder_ / "dataset.yaml");
  WriteDataset(MakeDataset(), folder_);
  EXPECT_EQ(ReadTextFile(folder_ / "touches.csv") + ReadTextFile(folder_ / "dataset.yaml"), first);
}

// The endoscope type (straight, 30_up, 30_down) sets the ECM tip frame the captures are in: kept
// when written, the dVRK's names read as the project's, anything else refused at its line.
TEST_F(DatasetTest, EcmEndoscopeIsKeptAndChecked) {
  EXPECT_FALSE(ReadDataset(folder_).ecm_endoscope) << "absent: not recorded";
  Dataset with_scope = MakeDataset();
  with_scope.ecm_endoscope = "30_down";
  WriteDataset(with_scope, folder_);
  EXPECT_EQ(ReadDataset(folder_).ecm_endoscope, "30_down");
  Edit("dataset.yaml", "ecm_endoscope: 30_down", "ecm_endoscope: SCOPE_Classic_HD_UP");
  EXPECT_EQ(ReadDataset(folder_).ecm_endoscope, "30_up");
  Edit("dataset.yaml", "ecm_endoscope: SCOPE_Classic_HD_UP", "ecm_endoscope: 45_left");
  EXPECT_NE(ReadError().find("dataset.yaml:"), std::string::npos);
  EXPECT_NE(ReadError().find("ecm_endoscope: '45_left' is not straight, 30_up or 30_down"),
            std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, UnknownArmNamesTheRow) {
  Edit("touches.csv", "\nECM,1,", "\nECN,1,");
  EXPECT_NE(ReadError().find("touches.csv:11: unknown arm 'ECN'"), std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, UnknownArmInTheListNamesTheLine) {
  Edit("dataset.yaml", "ECM\\]", "PSM3]");
  EXPECT_NE(ReadError().find("dataset.yaml:3: arms: unknown arm 'PSM3'"), std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, MissingAboveTouchIsNamed) {
  Edit("touches.csv", "\nPSM1,above,[^\n]*", "");
  EXPECT_NE(ReadError().find("PSM1 has no touch of the point above the board"), std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, MissingDotIsNamed) {
  Edit("touches.csv", "\nECM,5,[^\n]*", "");
  EXPECT_NE(ReadError().find("ECM has no touch of dot 5"), std::string::npos) << ReadError();
}

TEST_F(DatasetTest, DuplicateTouchNamesTheRow) {
  Edit("touches.csv", "\nPSM1,2,", "\nPSM1,3,");
  EXPECT_NE(ReadError().find("touches.csv:4: PSM1 touches 3 a second time"), std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, DotBeyondTheBoardIsRefused) {
  Edit("touches.csv", "\nPSM1,2,", "\nPSM1,9,");
  EXPECT_NE(ReadError().find("touches.csv:3: target '9' is neither a dot number 1..8 nor 'above'"),
            std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, NanInATouchNamesRowAndColumn) {
  Edit("touches.csv", "\nPSM1,1,[^,]*,", "\nPSM1,1,nan,");
  EXPECT_NE(ReadError().find("touches.csv:2: column 'x': 'nan' is not a finite number"),
            std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, NonUnitQuaternionNamesTheRow) {
  Edit("touches.csv", ",([^,\n]*)\nPSM1,2,", ",0.3\nPSM1,2,");
  EXPECT_NE(ReadError().find("touches.csv:2: TransformFromXyzw: quaternion"), std::string::npos)
      << ReadError();
  EXPECT_NE(ReadError().find("is not a unit quaternion"), std::string::npos);
}

TEST_F(DatasetTest, MalformedCsvRowIsNamed) {
  Edit("captures.csv", "\n1,", "\n1,2,");
  EXPECT_NE(ReadError().find("captures.csv:3: has 18 fields; the header has 17"), std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, CaptureIdsMustCountFromZero) {
  Edit("captures.csv", "\n1,", "\n2,");
  EXPECT_NE(ReadError().find("captures.csv:3: capture id 2 out of order"), std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, PartialMarkerPoseIsRefused) {
  Edit("captures.csv", ",([^,\n]*)\n1,", ",\n1,");
  EXPECT_NE(ReadError().find("captures.csv:2: the marker pose needs all 7 columns"),
            std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, MissingImageIsNamed) {
  Edit("captures.csv", "\n1,([^,]*,){7},", "\n1,0,0,0,0,0,0,1,images/none.png,");
  EXPECT_NE(ReadError().find("image 'images/none.png' does not exist"), std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, MalformedYamlNamesTheLine) {
  Edit("dataset.yaml", "version: 1", "version: [1");
  EXPECT_NE(ReadError().find("dataset.yaml:"), std::string::npos);
  EXPECT_NE(ReadError().find("YAML syntax error"), std::string::npos) << ReadError();
}

// A board with the ChArUco patch (calib/board.h) keeps its pattern's keys; the single marker's
// board writes none of them (a dataset from before them reads the same); a pattern of another name,
// or a patch without its size, is refused at its line.
TEST_F(DatasetTest, BoardPatternIsKeptAndChecked) {
  EXPECT_EQ(ReadTextFile(folder_ / "dataset.yaml").find("pattern"), std::string::npos);
  Dataset with_patch = MakeDataset();
  with_patch.board.pattern = BoardPattern::kCharuco;
  with_patch.board.marker_size_m = 0.03;
  with_patch.board.charuco_squares = 5;
  with_patch.board.charuco_marker_size_m = 0.0045;
  WriteDataset(with_patch, folder_);
  const Board read = ReadDataset(folder_).board;
  EXPECT_EQ(read.pattern, BoardPattern::kCharuco);
  EXPECT_EQ(read.charuco_squares, 5);
  EXPECT_EQ(read.charuco_marker_size_m, 0.0045);
  Edit("dataset.yaml", "pattern: charuco", "pattern: chessboard");
  EXPECT_NE(ReadError().find("'chessboard' is not aruco or charuco"), std::string::npos)
      << ReadError();
  Edit("dataset.yaml", "pattern: chessboard", "pattern: charuco");
  // Images of a camera without a right eye: the RGB-D camera's methods read the single marker.
  fs::create_directories(folder_ / "images");
  WriteFileAtomically(folder_ / "images" / "color_001.png", "");
  Edit("captures.csv", "\n1,([^,]*,){7},", "\n1,0,0,0,0,0,0,1,images/color_001.png,");
  EXPECT_NE(ReadError().find("a board with a ChArUco patch needs a stereo dataset"),
            std::string::npos)
      << ReadError();
  Edit("dataset.yaml", " *charuco_squares: 5\n", "");
  EXPECT_NE(ReadError().find("charuco_squares"), std::string::npos) << ReadError();
}

TEST_F(DatasetTest, MisspeltKeyIsRefused) {
  Edit("dataset.yaml", "dot_radius_m", "dot_radious_m");
  EXPECT_NE(ReadError().find("unknown key 'dot_radious_m'"), std::string::npos) << ReadError();
}

TEST_F(DatasetTest, BoardWithTwoDotsIsRefused) {
  Edit("dataset.yaml", "dot_angles_rad: \\[[^\\]]*\\]", "dot_angles_rad: [0, 3.141592653589793]");
  EXPECT_NE(ReadError().find("board: the board has 2 dots; the method needs at least 3"),
            std::string::npos)
      << ReadError();
}

TEST_F(DatasetTest, WrongFormatOrVersionIsRefused) {
  Edit("dataset.yaml", "version: 1", "version: 2");
  EXPECT_NE(ReadError().find("version 2 is not supported"), std::string::npos) << ReadError();
}

TEST_F(DatasetTest, MissingFolderOrFileIsNamed) {
  fs::remove(folder_ / "touches.csv");
  EXPECT_NE(ReadError().find("touches.csv: file not found"), std::string::npos) << ReadError();
  fs::remove_all(folder_);
  EXPECT_NE(ReadError().find("no such dataset folder"), std::string::npos) << ReadError();
}

TEST(CameraYamlTest, RosCameraCalibrationRoundTrip) {
  CameraIntrinsics camera;
  camera.width = 1280;
  camera.height = 720;
  camera.fx = 920.5;
  camera.fy = 921;
  camera.cx = 640.25;
  camera.cy = 359.75;
  camera.distortion = {0.1, -0.2, 0.001, 0.002, 0.05};
  const fs::path file = testing::TestTempPath("camera.yaml");
  WriteFileAtomically(file, CameraYamlText(camera));
  const CameraIntrinsics read = ReadCameraYaml(file);
  EXPECT_EQ(read.width, 1280);
  EXPECT_EQ(read.fx, 920.5);
  EXPECT_EQ(read.cy, 359.75);
  EXPECT_EQ(read.distortion, camera.distortion);
  const std::string text = ReadTextFile(file);
  EXPECT_NE(text.find("projection_matrix"), std::string::npos);
  EXPECT_NE(text.find("distortion_model: plumb_bob"), std::string::npos);
}

}  // namespace
}  // namespace rigidcal::dataset
