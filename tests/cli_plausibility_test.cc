// The plausibility gates (docs/plausibility.md) through the `rigidcal` program, as a table: each
// row mutates a correct dataset (the analytic stand-in's, the files a user would edit), runs
// calibrate (and, for the rows that say so, evaluate without a truth), and checks the exit code,
// a fragment of the message and that every file is as it was and no result was written. The first
// rows are inputs that once exited 0 with a nonsense calibration.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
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

// Every regular file under `folder` with its bytes.
std::map<fs::path, std::string> Snapshot(const fs::path& folder) {
  std::map<fs::path, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file()) files[entry.path()] = dataset::ReadTextFile(entry.path());
  }
  return files;
}

class Work {
 public:
  explicit Work(const fs::path& folder) : folder_(folder) {}
  fs::path Data() const { return folder_ / "data"; }
  fs::path Folder() const { return folder_; }

  // Replaces the first match of `pattern` in a dataset file (it must match).
  void Edit(const std::string& file, const std::string& pattern,
            const std::string& replacement) const {
    const fs::path path = Data() / file;
    const std::string text = dataset::ReadTextFile(path);
    const std::string edited = std::regex_replace(text, std::regex(pattern), replacement,
                                                  std::regex_constants::format_first_only);
    ASSERT_NE(text, edited) << "pattern not found in " << file << ": " << pattern;
    dataset::WriteFileAtomically(path, edited);
  }
  // Sets the x of capture `id`'s ECM reading (captures.csv's second column) to `x`.
  void SetCaptureX(int id, const std::string& x) const {
    Edit("captures.csv", "\n" + std::to_string(id) + ",[^,]*,",
         "\n" + std::to_string(id) + "," + x + ",");
  }
  // Adds `dx` metres to the x of `arm`'s touch of dot `dot` (1..n).
  void ShiftTouchX(const std::string& arm, int dot, double dx) const {
    const std::string text = dataset::ReadTextFile(Data() / "touches.csv");
    std::smatch match;
    const std::string prefix = "\n" + arm + "," + std::to_string(dot) + ",";
    ASSERT_TRUE(std::regex_search(text, match, std::regex(prefix + "([^,]*),")));
    char x[64];
    std::snprintf(x, sizeof x, "%.17g", std::stod(match[1].str()) + dx);
    Edit("touches.csv", prefix + "[^,]*,", prefix + x + ",");
  }
  // The ECM adapter offset along z, in both of dataset.yaml's forms of X_KA (they must agree).
  void SetAdapterZ(const std::string& z) const {
    Edit("dataset.yaml", R"(- \[0, 0, 1, 0.012\])", "- [0, 0, 1, " + z + "]");
    Edit("dataset.yaml", R"(translation_m: \[0, 0, 0.012\])", "translation_m: [0, 0, " + z + "]");
  }
  // A plausibility file beside the dataset; returns the option that passes it.
  std::string Bounds(const std::string& text) const {
    dataset::WriteFileAtomically(folder_ / "bounds.yaml", text);
    return " --plausibility " + (folder_ / "bounds.yaml").string();
  }

 private:
  fs::path folder_;
};

struct Case {
  const char* name;
  std::function<std::string(const Work&)> mutate;  // returns extra calibrate arguments
  int exit_code;
  std::vector<std::string> fragments;
};

// What evaluate (without a truth) must say after a calibrate that succeeded.
struct EvaluateExpectation {
  int exit_code;
  std::vector<std::string> fragments;
};

void RunCase(const Case& c, const std::optional<EvaluateExpectation>& evaluate = std::nullopt) {
  SCOPED_TRACE(c.name);
  const fs::path folder = testing::TestTempPath(std::string("plausibility_") + c.name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  const Work work(folder);
  dataset::WriteDataset(scenarios::MakeSyntheticDataset(scenarios::SyntheticCellConfig{}, 3),
                        work.Data());
  const std::string extra = c.mutate(work);
  if (::testing::Test::HasFatalFailure()) return;
  const fs::path out = folder / "out" / "calibration.yaml";
  fs::create_directories(out.parent_path());
  const std::map<fs::path, std::string> before = Snapshot(folder);
  const ProgramRun run =
      RunRigidcal("calibrate " + work.Data().string() + " -o " + out.string() + extra);
  EXPECT_EQ(run.exit_code, c.exit_code) << run.output;
  for (const std::string& fragment : c.fragments) {
    EXPECT_NE(run.output.find(fragment), std::string::npos) << "missing '" << fragment << "' in\n"
                                                            << run.output;
  }
  if (c.exit_code != 0) {
    EXPECT_EQ(Snapshot(folder), before) << "a file was written, removed or changed";
  } else {
    EXPECT_TRUE(fs::exists(out));
  }
  if (evaluate) {
    const std::map<fs::path, std::string> calibrated = Snapshot(folder);
    const fs::path json = folder / "out" / "evaluation.json";
    const ProgramRun e = RunRigidcal("evaluate " + out.string() + " --dataset " +
                                     work.Data().string() + " --json " + json.string() + extra);
    EXPECT_EQ(e.exit_code, evaluate->exit_code) << e.output;
    for (const std::string& fragment : evaluate->fragments) {
      EXPECT_NE(e.output.find(fragment), std::string::npos) << "missing '" << fragment << "' in\n"
                                                            << e.output;
    }
    if (evaluate->exit_code != 0) {
      EXPECT_EQ(Snapshot(folder), calibrated) << "evaluate wrote, removed or changed a file";
    } else {
      EXPECT_TRUE(fs::exists(json));
    }
  }
  fs::remove_all(folder);
}

const std::string kNothingWritten = "the calibration could not be made, nothing was written";

// The inputs that once passed, and each gate's boundary, through calibrate.
TEST(CliPlausibilityTest, CalibrateGates) {
  const std::vector<Case> cases = {
      // The control row: the correct dataset passes every gate.
      {"unchanged", [](const Work&) { return std::string(); }, 0, {"wrote"}},
      // An ECM reading 1 km off at the calibration capture (X_KC = -1000 m, "usable").
      {"ecm_capture_1km",
       [](const Work& w) {
         w.SetCaptureX(0, "1000");
         return std::string();
       },
       1,
       {kNothingWritten, "captures.csv:2 (capture 0): ECM's tip at (1000,",
        "beyond the arm's reach of 0.3057 m"}},
      {"ecm_capture_1e300",
       [](const Work& w) {
         w.SetCaptureX(0, "1e300");
         return std::string();
       },
       1,
       {"captures.csv:2 (capture 0): ECM's tip at (1e+300,", "1e+300 m from its base"}},
      // A further capture off: Tsai's translation residual was inf and still "usable".
      {"ecm_capture_3_1km",
       [](const Work& w) {
         w.SetCaptureX(3, "1000");
         return std::string();
       },
       1,
       {"captures.csv:5 (capture 3): ECM's tip at (1000,"}},
      // Two readings out of reach: both listed.
      {"two_readings",
       [](const Work& w) {
         w.SetCaptureX(2, "-3");
         w.ShiftTouchX("PSM2", 4, 5.0);
         return std::string();
       },
       1,
       {"captures.csv:4 (capture 2): ECM's tip at (-3,",
        "touches.csv:14 (PSM2, dot 4): PSM2's tip at ("}},
      // The adapter offset 1.03 m (ECM.X_WB 977 mm wrong, "usable").
      {"adapter_1_03_m",
       [](const Work& w) {
         w.SetAdapterZ("1.03");
         return std::string();
       },
       1,
       {"dataset.yaml ecm_adapter.X_KA: the ECM adapter tip is 1.03 m from the ECM tip",
        "max_adapter_offset_m 0.1 m"}},
      // The same with the adapter bound widened: the stand-in's ECM touches all have one orientation,
      // so the wrong offset shifts every touch alike and fits the layout, but the paper's chain then
      // puts the camera 0.87 m from the ECM tip, which the camera offset gate refuses.
      {"adapter_1_03_m_widened",
       [](const Work& w) {
         w.SetAdapterZ("1.03");
         return w.Bounds("plausibility:\n  max_adapter_offset_m: 2\n");
       },
       1,
       {"hand-eye (rigidcal): X_KC puts the camera 0.86", "max_camera_offset_m 0.5 m"}},
      // One touch 3 cm off, well within reach: the layout gate (bound 7.07 mm RMS, 10.9 mm one dot).
      {"touch_3_cm_off",
       [](const Work& w) {
         w.ShiftTouchX("PSM1", 3, 0.03);
         return std::string();
       },
       1,
       {"PSM1 (rigidcal): the touches do not fit the board's layout",
        "against at most 7.067 mm and 10.88 mm"}},
      // 5 mm off is within the bounds of a 2.72 mm touch error: accepted.
      {"touch_5_mm_off",
       [](const Work& w) {
         w.ShiftTouchX("PSM1", 3, 0.005);
         return std::string();
       },
       0,
       {"wrote"}},
      // A camera bound tighter than the stand-in cell's mount (0.152 m): the selected chain is refused.
      {"camera_bound_below_mount",
       [](const Work& w) { return w.Bounds("plausibility:\n  max_camera_offset_m: 0.1\n"); },
       1,
       {"hand-eye (rigidcal): X_KC puts the camera 0.15", "max_camera_offset_m 0.1 m"}},
      // A bounds file with a misspelt key is bad input.
      {"bounds_file_misspelt",
       [](const Work& w) { return w.Bounds("plausibility:\n  max_adaptor_offset_m: 2\n"); },
       2,
       {"bounds.yaml:2", "max_adaptor_offset_m"}},
  };
  for (const Case& c : cases) RunCase(c);
}

// Without a truth, evaluate flags estimates that disagree beyond their predicted errors, exits 1
// and writes nothing; on the correct dataset it flags nothing and writes its JSON.
TEST(CliPlausibilityTest, EvaluateFlagsDisagreementsWithoutATruth) {
  RunCase({"evaluate_unchanged", [](const Work&) { return std::string(); }, 0, {"wrote"}},
          EvaluateExpectation{0, {"No truth given", "wrote"}});
  // Issue 19: with the gates widened so that calibrate writes the 1.03 m adapter's result, Tsai-Lenz
  // (which does not use the ECM's touches) and the paper's chain disagree by about 1 m.
  RunCase(
      {"evaluate_adapter_widened",
       [](const Work& w) {
         w.SetAdapterZ("1.03");
         return w.Bounds("plausibility:\n  max_adapter_offset_m: 2\n  max_camera_offset_m: 2\n");
       },
       0,
       {"wrote"}},
      EvaluateExpectation{
          1,
          {"the estimates disagree beyond their predicted errors", "hand_eye.X_KC   tsai",
           "hand_eye.X_KC tsai disagrees with the selected rigidcal by",
           "plausibility.max_hand_eye_disagreement_m: no predicted error for tsai"}});
}

}  // namespace
}  // namespace rigidcal
