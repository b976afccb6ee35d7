// The `rigidcal` program end to end: every bad input gets its message, its exit code
// (1: the calibration cannot be made; 2: bad usage or input) and no result file.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <regex>

#include "calib/test/testing.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "scenarios/synthetic_cell.h"
#include "tests/run_rigidcal.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;
using testing::ProgramRun;
using testing::RunRigidcal;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::TestTempPath("work");
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    scenarios::SyntheticCellConfig config;
    dataset::WriteDataset(scenarios::MakeSyntheticDataset(config, 3), folder_ / "data");
  }
  void TearDown() override { fs::remove_all(folder_); }

  void Edit(const std::string& file, const std::string& pattern, const std::string& replacement) {
    const fs::path path = folder_ / "data" / file;
    const std::string text = dataset::ReadTextFile(path);
    const std::string edited = std::regex_replace(text, std::regex(pattern), replacement,
                                                  std::regex_constants::format_first_only);
    ASSERT_NE(text, edited) << "pattern not found: " << pattern;
    dataset::WriteFileAtomically(path, edited);
  }

  // Replaces every touch of `arm` at dot `dot` (1..n) with position p (metres, in its base).
  void MoveTouch(const std::string& arm, int dot, const std::string& x, const std::string& y,
                 const std::string& z) {
    Edit("touches.csv", "\n" + arm + "," + std::to_string(dot) + ",[^,]*,[^,]*,[^,]*,",
         "\n" + arm + "," + std::to_string(dot) + "," + x + "," + y + "," + z + ",");
  }

  ProgramRun Calibrate() {
    return RunRigidcal("calibrate " + (folder_ / "data").string() + " -o " + Output().string());
  }
  fs::path Output() const { return folder_ / "calibration.yaml"; }

  fs::path folder_;
};

// A recorded dataset has no truth: evaluate then compares every estimate with the selected one.
TEST_F(CliTest, EvaluatesWithoutTruthAgainstTheSelectedEstimates) {
  ASSERT_EQ(Calibrate().exit_code, 0);
  const ProgramRun run =
      RunRigidcal("evaluate " + Output().string() + " --dataset " + (folder_ / "data").string() +
                  " --json " + (folder_ / "self.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("No truth given"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("PSM1.X_WB       rigidcal_procrustes"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("PSM1.X_WB       rigidcal "), std::string::npos)
      << "the reference itself";
  EXPECT_NE(run.output.find("hand_eye.X_KC   tsai"), std::string::npos) << run.output;
  const std::string json = dataset::ReadTextFile(folder_ / "self.json");
  EXPECT_NE(json.find("none: estimates compared with the selected ones"), std::string::npos);
  const ProgramRun bad =
      RunRigidcal("evaluate " + Output().string() + " --dataset " + (folder_ / "nowhere").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("no dataset here"), std::string::npos) << bad.output;
}

TEST_F(CliTest, CalibratesAndEvaluates) {
  const ProgramRun run = Calibrate();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(Output()));
  const std::string text = dataset::ReadTextFile(Output());
  for (const char* key : {"source_revision:", "dataset_provenance.seed: \"3\"",
                          "dataset_provenance.noise.touch_sigma_m",
                          "hand_eye:", "opencv_li:", "X_KC:", "by_method:"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
  const ProgramRun evaluate = RunRigidcal("evaluate " + Output().string() + " --truth " +
                                          (folder_ / "data" / "truth.yaml").string());
  ASSERT_EQ(evaluate.exit_code, 0) << evaluate.output;
  EXPECT_NE(evaluate.output.find("camera.X_WC"), std::string::npos);
  EXPECT_TRUE(fs::exists(folder_ / "evaluation.json"));
}

TEST_F(CliTest, ExportsTheDvrkJson) {
  ASSERT_EQ(Calibrate().exit_code, 0);
  const fs::path json = folder_ / "dvrk.json";
  const ProgramRun run =
      RunRigidcal("export " + Output().string() + " --format dvrk-2.4 -o " + json.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(dataset::ReadTextFile(json).find("\"base_frame\""), std::string::npos);
  EXPECT_EQ(RunRigidcal("export " + Output().string() + " --format pdf").exit_code, 2);
  EXPECT_EQ(RunRigidcal("export " + Output().string() +
                        " --format easy-handeye --hand-eye-method opencv_li")
                .exit_code,
            2);
}

TEST_F(CliTest, VersionHelpAndUsage) {
  EXPECT_EQ(RunRigidcal("--version").exit_code, 0);
  const ProgramRun help = RunRigidcal("calibrate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--arm-method"), std::string::npos);
  EXPECT_EQ(RunRigidcal("").exit_code, 2);
  EXPECT_EQ(RunRigidcal("calibrate").exit_code, 2);
  EXPECT_EQ(RunRigidcal("frobnicate").exit_code, 2);
  EXPECT_EQ(RunRigidcal("calibrate x --arm-method kabsch").exit_code, 2);
}

TEST_F(CliTest, FewerThanThreeDotsIsBadInput) {
  Edit("dataset.yaml", "dot_angles_rad: \\[[^\\]]*\\]", "dot_angles_rad: [0, 3.141592653589793]");
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("dataset.yaml:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("the method needs at least 3"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Output()));
}

TEST_F(CliTest, CollinearTouchesCannotCalibrate) {
  for (int dot = 1; dot <= 8; ++dot) MoveTouch("PSM1", dot, std::to_string(0.01 * dot), "0", "0.1");
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("PSM1 (rigidcal): the dot touches are collinear"), std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(Output()));
}

TEST_F(CliTest, CoincidentTouchesCannotCalibrate) {
  // One point within the ECM's reach (a point out of it is refused before: cli_plausibility_test).
  for (int dot = 1; dot <= 8; ++dot) MoveTouch("ECM", dot, "0.1", "0.1", "-0.15");
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("ECM (rigidcal): the 8 dot touches coincide"), std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(Output()));
}

TEST_F(CliTest, MissingAboveTouchIsBadInput) {
  Edit("touches.csv", "\nPSM2,above,[^\n]*", "");
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("touches.csv: PSM2 has no touch of the point above the board"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(Output()));
}

TEST_F(CliTest, TouchesOutOfDotOrderCannotCalibrate) {
  // The operator touched dots 3 and 4 in each other's place.
  Edit("touches.csv", "\nPSM2,3,", "\nPSM2,X,");
  Edit("touches.csv", "\nPSM2,4,", "\nPSM2,3,");
  Edit("touches.csv", "\nPSM2,X,", "\nPSM2,4,");
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("PSM2 (rigidcal): the touches do not follow the board's dot order"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(Output()));
}

TEST_F(CliTest, NanIsBadInputWithItsRow) {
  Edit("touches.csv", "\nPSM1,4,[^,]*,[^,]*,", "\nPSM1,4,0.1,NaN,");
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("touches.csv:5: column 'y': 'NaN' is not a finite number"),
            std::string::npos)
      << run.output;
}

TEST_F(CliTest, NonUnitQuaternionIsBadInputWithItsRow) {
  Edit("captures.csv", "\n2,([^,]*,){4}", "\n2,0,0,0,0.9,");
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("captures.csv:4:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("not a unit quaternion"), std::string::npos) << run.output;
}

TEST_F(CliTest, UnknownArmIsBadInput) {
  Edit("touches.csv", "\nPSM2,1,", "\nPSM3,1,");
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("unknown arm 'PSM3'"), std::string::npos) << run.output;
}

TEST_F(CliTest, MalformedCsvAndYamlAreBadInput) {
  Edit("captures.csv", "\n1,", "\n1,,");
  ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("captures.csv:3: has 18 fields"), std::string::npos) << run.output;
  SetUp();
  Edit("dataset.yaml", "board:", "board: [");
  run = Calibrate();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("YAML syntax error"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Output()));
}

TEST_F(CliTest, OneEcmMotionIsTooFewForAxXb) {
  // Keep captures 0 and 1: one motion.
  const std::string text = dataset::ReadTextFile(folder_ / "data" / "captures.csv");
  std::string kept;
  int lines = 0;
  for (size_t start = 0; start < text.size() && lines < 3; ++lines) {
    const size_t end = text.find('\n', start);
    kept += text.substr(start, end - start + 1);
    start = end + 1;
  }
  dataset::WriteFileAtomically(folder_ / "data" / "captures.csv", kept);
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("AX = XB (captures.csv rows 0..1): AX = XB needs at least 3 captures"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(Output()));
}

TEST_F(CliTest, ParallelRotationAxesCannotCalibrateAxXb) {
  // Every capture at the calibration pose's orientation turned about one axis: rewrite the ECM
  // quaternions of captures 1.. as rotations about z by 5, 10, 15 ... degrees.
  std::string text = dataset::ReadTextFile(folder_ / "data" / "captures.csv");
  for (int id = 1; id <= 4; ++id) {
    const double half = 0.5 * id * 5 * 3.14159265358979323846 / 180;
    const std::string q =
        "0,0," + std::to_string(std::sin(half)) + "," + std::to_string(std::cos(half));
    text = std::regex_replace(
        text,
        std::regex("\n" + std::to_string(id) + ",([^,]*),([^,]*),([^,]*),[^,]*,[^,]*,[^,]*,[^,]*,"),
        "\n" + std::to_string(id) + ",$1,$2,$3," + q + ",");
  }
  text =
      std::regex_replace(text, std::regex("\n0,([^,]*),([^,]*),([^,]*),[^,]*,[^,]*,[^,]*,[^,]*,"),
                         "\n0,$1,$2,$3,0,0,0,1,");
  dataset::WriteFileAtomically(folder_ / "data" / "captures.csv", text);
  const ProgramRun run = Calibrate();
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("parallel axes"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(Output()));
}

}  // namespace
}  // namespace rigidcal
