// The plausibility gates (scenarios/plausibility.h, docs/plausibility.md) against the cells they
// must accept: every level of every fast-mode noise sweep in examples/sweeps/ (the default cell
// with one knob moved, up to its worst level) calibrates with no gate firing, and `evaluate`'s
// disagreement check flags nothing, except on AX = XB estimates that are truly far off (below). A
// gate that fires otherwise is a wrong bound. The test prints, per
// sweep, the largest value of each gated quantity as a fraction of its bound (the margin that
// docs/plausibility.md reports); DISABLED_EveryTrialOfEverySweep runs all 100 trials per level
// (run it with --gtest_also_run_disabled_tests to reproduce the documented figures).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "bench/camera_measurements.h"
#include "calib/test/testing.h"
#include "rig/rig.h"
#include "scenarios/calibrate.h"
#include "scenarios/evaluate.h"
#include "scenarios/simulate.h"
#include "sweep/sweep_config.h"
#include "sweep/trials.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;

double NumberIn(const dataset::Diagnostics& diagnostics, const std::string& key) {
  for (const auto& [name, value] : diagnostics) {
    if (name != key) continue;
    if (const double* number = std::get_if<double>(&value)) return *number;
    if (const int* count = std::get_if<int>(&value)) return *count;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The largest ratio of each gated quantity to its bound over the trials (1 = at the bound).
struct Margins {
  std::map<std::string, double> largest;
  void Add(const std::string& quantity, double ratio) {
    if (!std::isfinite(ratio)) return;
    double& value = largest[quantity];
    value = std::max(value, ratio);
  }
};

// Where the AX = XB methods truly fail, their gates are right to fire: with the camera unit's
// intrinsics error a single marker's colour-only pose is several degrees off on some captures, and
// the ECM's small RCM rotations (about 7 degrees) then leave AX = XB far off. A gate or flag on an
// AX = XB estimate is a wrong bound only where that method is within half the disagreement bound
// (50 mm) of the truth; where one is farther, the residual gate (which says "a marker pose of the
// captures is wrong") is right for all of them.
constexpr double kAxXbTrulyWrong_m = 0.05;

// Runs `trials_per_level` trials of every level of every fast-mode sweep file; expects no gate to
// fire except on AX = XB estimates truly far off (above), and returns the margins per sweep.
void CheckSweeps(int trials_per_level) {
  const scenarios::PlausibilityBounds bounds;
  int sweeps = 0;
  std::vector<fs::path> files;
  for (const auto& entry :
       fs::directory_iterator(fs::path(RIGIDCAL_SOURCE_DIR) / "examples/sweeps")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    sweep::SweepConfig config = sweep::LoadSweepConfig(file);
    // The rendered-mode sweeps (depth validity knobs) act only on the rendered depth image, which
    // the fast mode does not model; their camera goes through the same gates in end_to_end_test.
    if (config.sensor != bench::SensorMode::kAnalytic) continue;
    ++sweeps;
    config.trials = trials_per_level;
    Margins margins;
    int unreachable = 0, ax_xb_wrong = 0;
    for (const sweep::Trial& trial : sweep::EnumerateTrials(config)) {
      const sim::SimulationConfig cell = sweep::TrialCell(config, trial.source, trial.level);
      // A cell whose true arm cannot touch a dot (a base jittered out of reach) makes no dataset:
      // the sweep records such a trial as failed, and it has nothing to gate.
      std::optional<scenarios::AnalyticDataset> simulated;
      try {
        simulated = scenarios::SimulateDatasetAnalytic(cell, trial.seed);
      } catch (const rig::UnreachableError&) {
        ++unreachable;
        continue;
      }
      const scenarios::AnalyticDataset& analytic = *simulated;
      const dataset::Dataset& data = analytic.dataset;
      const scenarios::CalibrationOutcome outcome =
          scenarios::Calibrate(data, bench::MarkerPosesFromAnalytic(analytic), {});
      const std::string where = file.filename().string() + " " + trial.source + " = " +
                                std::to_string(trial.level) + ", trial " +
                                std::to_string(trial.trial);
      EXPECT_TRUE(outcome.failures.empty()) << where << ": " << outcome.failures.front();
      // No estimate refused by a gate (the gates' reasons; OpenCV's own refusals are not theirs).
      for (const auto& [arm, estimates] : outcome.file.arms) {
        for (const auto& [method, estimate] : estimates.by_method) {
          EXPECT_TRUE(estimate.usable)
              << where << ": " << arm << " " << method << ": " << estimate.reason;
        }
      }
      // Each hand-eye estimate's error against the truth (board points, as evaluate reports it).
      std::map<std::string, double> true_error_m;
      double worst_ax_xb_m = 0;
      for (const scenarios::ErrorRow& row :
           scenarios::EvaluateCalibration(outcome.file, *data.truth, data.board)) {
        if (row.transform != "hand_eye.X_KC" || !row.usable) continue;
        true_error_m[row.method] = row.board_points_rms_mm * 1e-3;
        if (row.method.rfind("rigidcal", 0) != 0)
          worst_ax_xb_m = std::max(worst_ax_xb_m, row.board_points_rms_mm * 1e-3);
      }
      if (worst_ax_xb_m > kAxXbTrulyWrong_m) {
        ++ax_xb_wrong;
        std::printf("%s: an AX = XB estimate %.0f mm off the truth\n", where.c_str(),
                    worst_ax_xb_m * 1e3);
      }
      for (const auto& [method, estimate] : outcome.file.hand_eye) {
        const bool gated = estimate.reason.find("plausibility") != std::string::npos ||
                           estimate.reason.find("X_KC") != std::string::npos;
        const bool ax_xb = method.rfind("rigidcal", 0) != 0;
        EXPECT_FALSE(gated && !(ax_xb && worst_ax_xb_m > kAxXbTrulyWrong_m))
            << where << ": hand-eye " << method << ": " << estimate.reason
            << " (the AX = XB estimates at most " << worst_ax_xb_m * 1e3 << " mm off the truth)";
        if (!estimate.usable) continue;
        margins.Add("camera offset |p_KC|",
                    estimate.X->translation().norm() / bounds.max_camera_offset_m);
        margins.Add("AX = XB rotation residual",
                    NumberIn(estimate.diagnostics, "rotation_residual_deg") * std::numbers::pi /
                        180 / bounds.max_hand_eye_rotation_residual_rad);
        margins.Add("AX = XB translation residual",
                    NumberIn(estimate.diagnostics, "translation_residual_mm") * 1e-3 /
                        bounds.max_hand_eye_translation_residual_m);
      }
      // The layout gate's ratios, with the touch error it uses for this dataset.
      const std::optional<scenarios::StatedNoiseModel> stated =
          scenarios::StatedNoiseModelOf(data.provenance);
      const double fle_m = scenarios::LayoutTouchError_m(
          stated ? std::optional<double>(stated->touch_fle_m) : std::nullopt, bounds);
      const int n = data.board.dot_count();
      for (const auto& [arm, estimates] : outcome.file.arms) {
        const dataset::Estimate* all_dots =
            dataset::Find(estimates.by_method, scenarios::kArmMethodProcrustes);
        margins.Add("layout RMS", NumberIn(all_dots->diagnostics, "layout_rms_mm") * 1e-3 /
                                      (bounds.layout_rms_factor * std::sqrt(1 - 2.0 / n) * fle_m));
        margins.Add("layout largest dot", NumberIn(all_dots->diagnostics, "layout_max_mm") * 1e-3 /
                                              (bounds.layout_max_factor * fle_m));
      }
      for (const dataset::Touch& touch : data.touches) {
        const double reach_m = (touch.arm == "ECM" ? 0.2557 : 0.2335) + bounds.reach_margin_m;
        margins.Add("touch reach " + touch.arm.substr(0, 3),
                    touch.X_BTip.translation().norm() / reach_m);
      }
      for (const dataset::Capture& capture : data.captures) {
        margins.Add("capture reach",
                    capture.X_BkK.translation().norm() / (0.2557 + bounds.reach_margin_m));
      }
      margins.Add("adapter |p_KA|", data.X_KA.translation().norm() / bounds.max_adapter_offset_m);
      // evaluate without a truth: nothing flagged.
      const std::vector<scenarios::ErrorRow> rows =
          scenarios::CompareWithSelected(outcome.file, data.board);
      const std::vector<std::string> flags =
          scenarios::FlagDisagreements(outcome.file, rows, bounds);
      for (const std::string& flag : flags) {
        // "hand_eye.X_KC METHOD disagrees ...": right when METHOD itself is that far off.
        bool right = false;
        for (const auto& [method, error_m] : true_error_m) {
          const bool ax_xb = method.rfind("rigidcal", 0) != 0;
          if (ax_xb && error_m > kAxXbTrulyWrong_m &&
              flag.rfind("hand_eye.X_KC " + method + " ", 0) == 0)
            right = true;
        }
        EXPECT_TRUE(right) << where << ": " << flag;
      }
      for (const scenarios::ErrorRow& row : rows) {
        if (!row.usable) continue;
        const std::string kind =
            row.transform == "camera.X_WC" ? "camera disagreement"
            : row.transform == "hand_eye.X_KC" && row.method != "rigidcal_procrustes"
                ? "hand-eye disagreement"
                : "";
        if (kind.empty()) continue;
        if (kind == "hand-eye disagreement") {
          margins.Add(kind + " (" + row.method + ")",
                      row.board_points_rms_mm * 1e-3 / bounds.max_hand_eye_disagreement_m);
        }
        margins.Add(kind, row.board_points_rms_mm * 1e-3 /
                              (kind == "camera disagreement" ? bounds.max_camera_disagreement_m
                                                             : bounds.max_hand_eye_disagreement_m));
      }
    }
    std::printf(
        "%s (%d trials per level, %d not simulated: a dot out of the true arm's reach, %d with an "
        "AX = XB estimate over 50 mm off the truth): largest fraction of each bound\n",
        file.filename().c_str(), trials_per_level, unreachable, ax_xb_wrong);
    for (const auto& [quantity, ratio] : margins.largest)
      std::printf("  %-30s %.3f\n", quantity.c_str(), ratio);
  }
  EXPECT_GE(sweeps, 10) << "examples/sweeps/ should hold the fast-mode sweeps";
}

TEST(PlausibilitySweepsTest, EveryLevelOfEverySweepPassesTheGates) { CheckSweeps(8); }

TEST(PlausibilitySweepsTest, DISABLED_EveryTrialOfEverySweep) { CheckSweeps(100); }

}  // namespace
}  // namespace rigidcal
