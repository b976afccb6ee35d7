// `rigidcal export` end to end: the real binary on the example dataset's calibration and a lab's
// own dVRK configuration files; every export read back by its upstream loader's rules
// (scenarios/test/dvrk_loader_rules.h), every refusal with exit code 2, a message that says the way
// out, and nothing written.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>

#include "calib/test/testing.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "scenarios/test/dvrk_loader_rules.h"
#include "tests/run_rigidcal.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;
using scenarios::testing::LoadedArm;
using testing::ProgramRun;
using testing::RunRigidcal;

const fs::path kData = "scenarios/test/data";

// Each test calibrates the example dataset into a folder of its own (ctest runs the tests of one
// suite as separate processes, in parallel).
class CliExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::TestTempPath("cli_export");
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    const ProgramRun run = RunRigidcal("calibrate examples/synthetic -o " + Calibration());
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string Calibration() const { return (folder_ / "calibration.yaml").string(); }
  // A path in this test's folder; its folder is made (rigidcal creates no parents unasked).
  fs::path Out(const std::string& name) const {
    fs::create_directories((folder_ / name).parent_path());
    return folder_ / name;
  }
  ProgramRun Export(const std::string& arguments) {
    return RunRigidcal("export " + Calibration() + " " + arguments);
  }

  fs::path folder_;
};

TEST_F(CliExportTest, PatchesA24SystemFileForAFixedCart) {
  const fs::path out = Out("fixed-cart/system.json");
  const ProgramRun run = Export("--format dvrk-2.4 --system " +
                                (kData / "system-2.4-lab.json").string() + " -o " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("SUJ: SUJ_Fixed arm added"), std::string::npos) << run.output;
  std::map<std::string, LoadedArm> arms;
  ASSERT_TRUE(scenarios::testing::LoadsAsDvrk(dataset::ReadTextFile(out), true, &arms));
  EXPECT_EQ(arms["SUJ"].arm_file, "suj-fixed.json");
  EXPECT_EQ(arms["PSM2"].base_frame->interface, "PSM2");
  std::map<std::string, Eigen::Isometry3d> measured_cp;
  ASSERT_TRUE(scenarios::testing::LoadsAsSujFixed(
      dataset::ReadTextFile(out.parent_path() / "suj-fixed.json"), &measured_cp));
  EXPECT_EQ(measured_cp.size(), 3u);
  // PSM1's RCM in the cart (board) frame is the example dataset's true one (truth.yaml), to the
  // calibration's touch noise (0.5 mm sigma over a 0.2 m lever): within 5 mm.
  const dataset::Truth truth = dataset::ReadTruth("examples/synthetic/truth.yaml");
  EXPECT_LT((measured_cp.at("PSM1").translation() - truth.X_WB.at("PSM1").translation()).norm(),
            0.005);
  // Elsewhere, the SUJ entry names the file relative to the system file's folder.
  const ProgramRun elsewhere =
      Export("--format dvrk-2.4 --system " + (kData / "system-2.4-lab.json").string() + " -o " +
             out.string() + " --suj-fixed-out " + Out("fixed-cart/suj/my-suj.json").string());
  ASSERT_EQ(elsewhere.exit_code, 0) << elsewhere.output;
  arms.clear();
  ASSERT_TRUE(scenarios::testing::LoadsAsDvrk(dataset::ReadTextFile(out), true, &arms));
  EXPECT_EQ(arms["SUJ"].arm_file, "suj/my-suj.json");
}

TEST_F(CliExportTest, PatchesA23ConsoleFileAndTheOtherRoutes) {
  const ProgramRun console =
      Export("--format dvrk-2.3 --console " + (kData / "console-2.3-lab.json").string() + " -o " +
             Out("c23/console.json").string());
  ASSERT_EQ(console.exit_code, 0) << console.output;
  std::map<std::string, LoadedArm> arms;
  ASSERT_TRUE(scenarios::testing::LoadsAsDvrk(dataset::ReadTextFile(Out("c23/console.json")), false,
                                              &arms));
  EXPECT_EQ(arms["SUJ"].type, "SUJ_Fixed");
  EXPECT_TRUE(fs::exists(Out("c23/suj-fixed.json")));

  const ProgramRun camera = Export("--format dvrk-2.4 --setup fixed-camera --system " +
                                   (kData / "system-2.4-lab.json").string() + " -o " +
                                   Out("camera/system.json").string());
  ASSERT_EQ(camera.exit_code, 0) << camera.output;
  arms.clear();
  ASSERT_TRUE(scenarios::testing::LoadsAsDvrk(dataset::ReadTextFile(Out("camera/system.json")),
                                              true, &arms));
  EXPECT_EQ(arms["PSM1"].base_frame->reference_frame, "camera");
  EXPECT_FALSE(arms["ECM"].base_frame);
  EXPECT_FALSE(fs::exists(Out("camera/suj-fixed.json")));

  const ProgramRun suj = Export("--format dvrk-2.4 --replace-suj --system " +
                                (kData / "system-2.4-suj-classic.json").string() + " -o " +
                                Out("suj/system.json").string());
  ASSERT_EQ(suj.exit_code, 0) << suj.output;
  arms.clear();
  ASSERT_TRUE(
      scenarios::testing::LoadsAsDvrk(dataset::ReadTextFile(Out("suj/system.json")), true, &arms));
  EXPECT_EQ(arms["SUJ"].type, "SUJ_Fixed");
}

TEST_F(CliExportTest, RefusesAFileOfTheOtherVersionAndWritesNothing) {
  const fs::path out = Out("refused/system.json");
  const ProgramRun as24 = Export("--format dvrk-2.4 --system " +
                                 (kData / "console-2.3-lab.json").string() + " -o " + out.string());
  EXPECT_EQ(as24.exit_code, 2) << as24.output;
  EXPECT_NE(as24.output.find("console-2.3-lab.json:3: no \"$id\""), std::string::npos)
      << as24.output;
  EXPECT_NE(as24.output.find("--format dvrk-2.3 --console"), std::string::npos) << as24.output;
  const ProgramRun as23 = Export("--format dvrk-2.3 --console " +
                                 (kData / "system-2.4-lab.json").string() + " -o " + out.string());
  EXPECT_EQ(as23.exit_code, 2) << as23.output;
  EXPECT_NE(as23.output.find("--format dvrk-2.4 --system"), std::string::npos) << as23.output;
  const ProgramRun mixed = Export("--format dvrk-2.3 --system " +
                                  (kData / "system-2.4-lab.json").string() + " -o " + out.string());
  EXPECT_EQ(mixed.exit_code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("--system (a dVRK 2.4 system file) goes with --format dvrk-2.4"),
            std::string::npos)
      << mixed.output;
  const ProgramRun no_output =
      Export("--format dvrk-2.4 --system " + (kData / "system-2.4-lab.json").string());
  EXPECT_EQ(no_output.exit_code, 2) << no_output.output;
  EXPECT_NE(no_output.output.find("needs -o"), std::string::npos) << no_output.output;
  const ProgramRun classic =
      Export("--format dvrk-2.4 --system " + (kData / "system-2.4-suj-classic.json").string() +
             " -o " + out.string());
  EXPECT_EQ(classic.exit_code, 2) << classic.output;
  EXPECT_NE(classic.output.find("--replace-suj"), std::string::npos) << classic.output;
  const ProgramRun setup_alone =
      Export("--format dvrk-2.4 --setup fixed-camera -o " + out.string());
  EXPECT_EQ(setup_alone.exit_code, 2) << setup_alone.output;
  EXPECT_NE(setup_alone.output.find("--setup goes with --system"), std::string::npos)
      << setup_alone.output;
  const ProgramRun relative =
      Export("--format dvrk-2.4 --relative-to ecm --system " +
             (kData / "system-2.4-lab.json").string() + " -o " + out.string());
  EXPECT_EQ(relative.exit_code, 2) << relative.output;
  EXPECT_TRUE(fs::is_empty(out.parent_path())) << "nothing written on a refusal";
}

TEST_F(CliExportTest, WritesTheRosFormatsTheirLoadersRead) {
  ASSERT_EQ(Export("--format easy-handeye -o " + Out("eh.yaml").string()).exit_code, 0);
  const YAML::Node eh = YAML::LoadFile(Out("eh.yaml").string());
  EXPECT_FALSE(eh["parameters"]["calibration_method"])
      << "easy_handeye's loader raises TypeError on it";
  EXPECT_EQ(eh["parameters"]["tracking_base_frame"].as<std::string>(),
            "camera_color_optical_frame");
  const ProgramRun isi =
      Export("--format easy-handeye2 --camera-frame isi --name lab_ecm_camera -o " +
             Out("eh2.calib").string());
  ASSERT_EQ(isi.exit_code, 0) << isi.output;
  const YAML::Node eh2 = YAML::LoadFile(Out("eh2.calib").string());
  EXPECT_EQ(eh2["parameters"]["name"].as<std::string>(), "lab_ecm_camera");
  EXPECT_EQ(eh2["parameters"]["tracking_base_frame"].as<std::string>(), "camera_isi");
  EXPECT_TRUE(eh2["transform"]["rotation"]["w"]);
  const ProgramRun info =
      Export("--format camera-info --camera " + (kData / "right_camera.yaml").string() + " -o " +
             Out("right.yaml").string());
  ASSERT_EQ(info.exit_code, 0) << info.output;
  const YAML::Node right = YAML::LoadFile(Out("right.yaml").string());
  EXPECT_EQ(right["projection_matrix"]["data"][3].as<double>(), -4.35375)
      << "the stereo baseline survives";
  EXPECT_FALSE(right["K"]);
  const ProgramRun bad =
      Export("--format camera-info --camera " + (kData / "system-2.4-lab.json").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  const ProgramRun four = Export("--format suj-fixed");
  ASSERT_EQ(four.exit_code, 0) << four.output;
  std::map<std::string, Eigen::Isometry3d> measured_cp;
  EXPECT_TRUE(scenarios::testing::LoadsAsSujFixed(four.output, &measured_cp));
}

}  // namespace
}  // namespace rigidcal
