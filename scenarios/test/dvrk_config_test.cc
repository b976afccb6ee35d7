#include "scenarios/dvrk_config.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "calib/test/testing.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "scenarios/calibrate.h"
#include "scenarios/export.h"
#include "scenarios/jsonc.h"
#include "scenarios/synthetic_cell.h"
#include "scenarios/test/dvrk_loader_rules.h"

namespace rigidcal::scenarios {
namespace {

namespace fs = std::filesystem;
using testing::LoadedArm;

const fs::path kData = "scenarios/test/data";

// The example dataset's true base frames (examples/synthetic/truth.yaml): fixed numbers, so that
// the golden files are exact bytes.
std::vector<DvrkArmFrame> TrueFrames() {
  const dataset::Truth truth = dataset::ReadTruth("examples/synthetic/truth.yaml");
  return {{"PSM1", truth.X_WB.at("PSM1")},
          {"PSM2", truth.X_WB.at("PSM2")},
          {"ECM", truth.X_WB.at("ECM")}};
}

// Compares with a golden file; RIGIDCAL_UPDATE_GOLDEN=1 rewrites it (then read the diff).
void ExpectGolden(const std::string& text, const fs::path& golden) {
  if (std::getenv("RIGIDCAL_UPDATE_GOLDEN") != nullptr) dataset::WriteFileAtomically(golden, text);
  EXPECT_EQ(text, dataset::ReadTextFile(golden)) << "differs from " << golden;
}

// The text outside the edited spans is the input's, byte for byte: every line of the input that
// is a comment is still there, in the same order.
void ExpectCommentsKept(const std::string& input, const std::string& output) {
  std::size_t at = 0;
  std::istringstream lines(input);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t comment = std::min(line.find("//"), line.find("/*"));
    if (comment == std::string::npos) continue;
    const std::size_t found = output.find(line.substr(comment), at);
    ASSERT_NE(found, std::string::npos) << "comment lost: " << line;
    at = found;
  }
}

DvrkPatchResult Patch(const fs::path& input, DvrkPatchOptions options,
                      const std::vector<DvrkArmFrame>& frames = TrueFrames()) {
  options.suj_fixed_comment = "test";
  return PatchDvrkConfiguration(dataset::ReadTextFile(input), input, frames, options);
}

TEST(DvrkConfigTest, FixedCartPatchesA24SystemFileThatLoads) {
  const fs::path input = kData / "system-2.4-lab.json";
  const DvrkPatchResult result = Patch(input, {});
  ExpectGolden(result.text, kData / "system-2.4-lab.fixed-cart.json");
  ExpectGolden(result.suj_fixed_text, kData / "suj-fixed.fixed-cart.json");
  ExpectCommentsKept(dataset::ReadTextFile(input), result.text);

  std::map<std::string, LoadedArm> arms;
  ASSERT_TRUE(testing::LoadsAsDvrk(result.text, /*v24=*/true, &arms));
  ASSERT_EQ(arms.count("SUJ"), 1u);
  EXPECT_EQ(arms["SUJ"].type, "SUJ_Fixed");
  EXPECT_EQ(arms["SUJ"].arm_file, "suj-fixed.json");
  for (const char* name : {"PSM1", "PSM2", "ECM"}) {
    ASSERT_TRUE(arms[name].base_frame) << name;
    EXPECT_EQ(arms[name].base_frame->component, "SUJ") << name;
    EXPECT_EQ(arms[name].base_frame->interface, name);
  }
  ASSERT_TRUE(arms["MTML"].base_frame);
  EXPECT_EQ(arms["MTML"].base_frame->reference_frame, "HRSV")
      << "an arm not calibrated is left alone";
  std::map<std::string, Eigen::Isometry3d> measured_cp;
  ASSERT_TRUE(testing::LoadsAsSujFixed(result.suj_fixed_text, &measured_cp));
  EXPECT_EQ(measured_cp.size(), 3u) << "PSM3 is named without measured_cp (the loader only warns)";
  EXPECT_TRUE(::rigidcal::testing::CompareTransforms(measured_cp.at("PSM2"), TrueFrames()[1].X,
                                                     1e-15, 1e-15));
}

TEST(DvrkConfigTest, FixedCart23WritesTheOlderKeysAndLoads) {
  const fs::path input = kData / "console-2.3-lab.json";
  DvrkPatchOptions options;
  options.version = DvrkVersion::k2_3;
  const DvrkPatchResult result = Patch(input, options);
  ExpectGolden(result.text, kData / "console-2.3-lab.fixed-cart.json");
  ExpectCommentsKept(dataset::ReadTextFile(input), result.text);
  std::map<std::string, LoadedArm> arms;
  ASSERT_TRUE(testing::LoadsAsDvrk(result.text, /*v24=*/false, &arms));
  EXPECT_EQ(arms["SUJ"].arm_file, "suj-fixed.json");
  EXPECT_EQ(arms["PSM1"].base_frame->component, "SUJ")
      << "the fixed base-frame replaced as a whole";
  EXPECT_FALSE(arms["PSM1"].base_frame->transform);
}

TEST(DvrkConfigTest, FixedTransformsReplaceOrAddEachArmsBaseFrame) {
  const fs::path input = kData / "system-2.4-lab.json";
  DvrkPatchOptions options;
  options.setup = DvrkSetup::kFixedTransforms;
  options.reference_frame_name = "board";
  const DvrkPatchResult result = Patch(input, options);
  ExpectGolden(result.text, kData / "system-2.4-lab.fixed-base.json");
  EXPECT_TRUE(result.suj_fixed_text.empty());
  std::map<std::string, LoadedArm> arms;
  ASSERT_TRUE(testing::LoadsAsDvrk(result.text, true, &arms));
  EXPECT_EQ(arms.count("SUJ"), 0u);
  for (const DvrkArmFrame& frame : TrueFrames()) {
    ASSERT_TRUE(arms[frame.arm].base_frame && arms[frame.arm].base_frame->transform) << frame.arm;
    EXPECT_EQ(arms[frame.arm].base_frame->reference_frame, "board");
    EXPECT_TRUE(::rigidcal::testing::CompareTransforms(*arms[frame.arm].base_frame->transform,
                                                       frame.X, 1e-15, 1e-15));
  }
}

// SUJ_Fixed as sawIntuitiveResearchKit's update_forward_kinematics computes it, on the exact
// synthetic cell: the ECM reports cart * local, each PSM gets the base frame inverse(ECM's cart
// pose * ECM local) * its cart pose, and reports base * local. Then a PSM tip touching dot i must
// be where the dot is in the ECM tip frame K (from the truth): the direction of every transform.
TEST(DvrkConfigTest, SujFixedPutsThePsmsInTheEcmTipFrameOfTheTruth) {
  SyntheticCellConfig config;
  config.noise = SyntheticNoise::None();
  const dataset::Dataset data = MakeSyntheticDataset(config, 1);
  const dataset::CalibrationFile calibration =
      Calibrate(data, MarkerPosesFromCaptures(data), {}).file;
  const DvrkPatchResult result = Patch(kData / "system-2.4-lab.json", {},
                                       ExportBaseFrames(calibration, ExportReference::kBoard));
  std::map<std::string, Eigen::Isometry3d> cart;
  ASSERT_TRUE(testing::LoadsAsSujFixed(result.suj_fixed_text, &cart));
  const Eigen::Isometry3d X_BkK = data.captures.at(0).X_BkK;  // ECM local/measured_cp
  const Eigen::Isometry3d ecm_measured_cp = cart.at("ECM") * X_BkK;
  const Eigen::Isometry3d X_WK_true = data.truth->X_WB.at("ECM") * X_BkK;
  const Eigen::Matrix3Xd dots_W = data.board.DotsInBoard();
  for (const std::string arm : {"PSM1", "PSM2"}) {
    const Eigen::Isometry3d psm_base_frame = ecm_measured_cp.inverse() * cart.at(arm);
    for (const dataset::Touch& touch : data.TouchesOf(arm)) {
      if (touch.dot == 0) continue;
      const Eigen::Vector3d p_K = (psm_base_frame * touch.X_BTip).translation();  // PSM measured_cp
      const Eigen::Vector3d expected =
          X_WK_true.inverse() * Eigen::Vector3d(dots_W.col(touch.dot - 1));
      // Exact data: the registrations recover the truth to about 1e-9 (style.md); four composed
      // transforms at 0.5 m lever arms stay within 1e-8 m.
      EXPECT_LT((p_K - expected).norm(), 1e-8) << arm << " dot " << touch.dot;
    }
  }
}

// The fixed-camera route: the PSMs' base frames in the camera frame in the dVRK's ISI convention.
// A dot the camera sees right of centre (x_C > 0) is left (x_I < 0) in the ISI frame.
TEST(DvrkConfigTest, FixedCameraPutsThePsmsInTheIsiCameraFrame) {
  SyntheticCellConfig config;
  config.noise = SyntheticNoise::None();
  const dataset::Dataset data = MakeSyntheticDataset(config, 1);
  const dataset::CalibrationFile calibration =
      Calibrate(data, MarkerPosesFromCaptures(data), {}).file;
  std::vector<DvrkArmFrame> frames =
      ExportBaseFrames(calibration, ExportReference::kCamera, CameraConvention::kIsi);
  std::erase_if(frames, [](const DvrkArmFrame& f) { return f.arm == "ECM"; });
  DvrkPatchOptions options;
  options.setup = DvrkSetup::kFixedTransforms;
  options.reference_frame_name = "camera";
  const DvrkPatchResult result = Patch(kData / "system-2.4-lab.json", options, frames);
  std::map<std::string, LoadedArm> arms;
  ASSERT_TRUE(testing::LoadsAsDvrk(result.text, true, &arms));
  EXPECT_FALSE(arms["ECM"].base_frame) << "the ECM entry is left as it was";
  const Eigen::Isometry3d X_IB1 = *arms["PSM1"].base_frame->transform;
  const Eigen::Isometry3d X_CW_true = data.truth->X_WC->inverse();
  const Eigen::Matrix3Xd dots_W = data.board.DotsInBoard();
  for (const dataset::Touch& touch : data.TouchesOf("PSM1")) {
    if (touch.dot == 0) continue;
    const Eigen::Vector3d p_I = (X_IB1 * touch.X_BTip).translation();
    const Eigen::Vector3d p_C = X_CW_true * Eigen::Vector3d(dots_W.col(touch.dot - 1));
    EXPECT_LT((p_I - Eigen::Vector3d(-p_C.x(), -p_C.y(), p_C.z())).norm(), 1e-8)
        << "dot " << touch.dot;
  }
}

std::string ErrorOf(const fs::path& input, const DvrkPatchOptions& options) {
  try {
    Patch(input, options);
  } catch (const DvrkConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(DvrkConfigTest, RefusesAFileOfTheOtherVersionWithTheWayOut) {
  DvrkPatchOptions v24;
  const std::string as24 = ErrorOf(kData / "console-2.3-lab.json", v24);
  EXPECT_NE(as24.find("console-2.3-lab.json:3: no \"$id\""), std::string::npos) << as24;
  EXPECT_NE(as24.find("--format dvrk-2.3 --console"), std::string::npos) << as24;
  DvrkPatchOptions v23;
  v23.version = DvrkVersion::k2_3;
  const std::string as23 = ErrorOf(kData / "system-2.4-lab.json", v23);
  EXPECT_NE(as23.find("system-2.4-lab.json:5: has \"$id\""), std::string::npos) << as23;
  EXPECT_NE(as23.find("--format dvrk-2.4 --system"), std::string::npos) << as23;
}

TEST(DvrkConfigTest, RefusesWhatTheConsoleWouldNotLoad) {
  const fs::path folder = ::rigidcal::testing::TestTempPath("dvrk_config");
  fs::create_directories(folder);
  const std::string lab = dataset::ReadTextFile(kData / "system-2.4-lab.json");
  auto error_for = [&](const std::string& text,
                       const DvrkPatchOptions& options = {}) -> std::string {
    const fs::path file = folder / "edited.json";
    dataset::WriteFileAtomically(file, text);
    try {
      Patch(file, options);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(accepted)";
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    const std::size_t at = lab.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return std::string(lab).replace(at, from.size(), to);
  };
  EXPECT_NE(error_for(replaced("    \"$version\": \"1\",\n", "")).find("no \"$version\""),
            std::string::npos);
  EXPECT_NE(
      error_for(replaced("\"$version\": \"1\"", "\"$version\": \"2\"")).find("reads only \"1\""),
      std::string::npos);
  EXPECT_NE(error_for(replaced("\"dvrk-system.schema.json\"", "\"dvrk-arm.schema.json\""))
                .find("not a dVRK 2.4 system file"),
            std::string::npos);
  const std::string duplicate = error_for(replaced("\"name\": \"PSM2\"", "\"name\": \"PSM1\""));
  EXPECT_NE(duplicate.find("edited.json:46: a second arm named \"PSM1\" (the first is on line 31)"),
            std::string::npos)
      << duplicate;
  const std::string missing = error_for(replaced("\"name\": \"PSM2\"", "\"name\": \"PSM3\""));
  EXPECT_NE(missing.find("no arm named \"PSM2\""), std::string::npos) << missing;
  const std::string old_key =
      error_for(replaced("\"base_frame\": {\n                \"reference_frame\": \"Cart\"",
                         "\"base-frame\": {\n                \"reference-frame\": \"Cart\""));
  EXPECT_NE(old_key.find(":37: arm \"PSM1\" has \"base-frame\", which dVRK 2.4 ignores"),
            std::string::npos)
      << old_key;
  EXPECT_NE(
      error_for("{\"$id\": \"dvrk-system.schema.json\", \"$version\": \"1\"}").find("no \"arms\""),
      std::string::npos);
  EXPECT_NE(error_for(replaced("\"IO\": \"IO1\" // no base", "\"IO\": \"IO1\",, // no base"))
                .find("edited.json:50:"),
            std::string::npos)
      << "a syntax error names its line";
  // The SUJ_Fixed route needs the ECM (the PSMs are placed relative to its tip).
  const std::string text = dataset::ReadTextFile(kData / "system-2.4-lab.json");
  EXPECT_THROW(PatchDvrkConfiguration(text, "lab.json", {TrueFrames()[0]}, {}), DvrkConfigError);
}

TEST(DvrkConfigTest, AnSujClassicIsReplacedOnlyWhenAskedFor) {
  const fs::path input = kData / "system-2.4-suj-classic.json";
  const std::string refused = ErrorOf(input, {});
  EXPECT_NE(refused.find("system-2.4-suj-classic.json:6: arm \"SUJ\" is SUJ_Classic"),
            std::string::npos)
      << refused;
  EXPECT_NE(refused.find("--replace-suj"), std::string::npos) << refused;
  DvrkPatchOptions options;
  options.replace_suj = true;
  const DvrkPatchResult result = Patch(input, options);
  std::map<std::string, LoadedArm> arms;
  ASSERT_TRUE(testing::LoadsAsDvrk(result.text, true, &arms));
  EXPECT_EQ(arms["SUJ"].type, "SUJ_Fixed");
  EXPECT_EQ(arms["PSM3"].base_frame->component, "SUJ") << "PSM3 keeps its SUJ base frame";
  bool noted = false;
  for (const std::string& note : result.notes)
    noted = noted || note.find("PSM3: in the file but not calibrated") == 0;
  EXPECT_TRUE(noted);
}

TEST(DvrkConfigTest, SujFixedHasExactlyTheFourArms) {
  std::map<std::string, Eigen::Isometry3d> measured_cp;
  ASSERT_TRUE(testing::LoadsAsSujFixed(SujFixedText({TrueFrames()[0]}, ""), &measured_cp));
  EXPECT_EQ(measured_cp.size(), 1u);
  const std::string text = SujFixedText(TrueFrames(), "a comment");
  EXPECT_EQ(text.rfind("// a comment\n", 0), 0u);
  const jsonc::Value root = jsonc::Parse(text, "suj-fixed.json");
  ASSERT_EQ(root.Find("arms")->items.size(), 4u);
  const char* order[] = {"ECM", "PSM1", "PSM2", "PSM3"};
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(root.Find("arms")->items[static_cast<size_t>(i)].Find("name")->text, order[i]);
}

}  // namespace
}  // namespace rigidcal::scenarios
