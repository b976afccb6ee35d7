#include "scenarios/simulate.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim/test/mujoco_fixture.h"

namespace rigidcal::scenarios {
namespace {

using namespace sim;  // the simulated cell under test

std::string Bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path Fresh(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

// Quarter resolution: the procedure and the files are what is tested here, and 5 frames at full
// size would cost seconds on CI's two cores.
SimulationConfig SmallConfig() {
  SimulationConfig config = DefaultSimulationConfig();
  config.camera.width = 640;
  config.camera.height = 360;
  return config;
}

class SimulateTest : public sim::testing::MujocoTest {};

TEST_F(SimulateTest, TheSameSeedGivesTheSameDatasetByteForByte) {
  std::vector<std::filesystem::path> folders;
  for (int run = 0; run < 2; ++run) {
    const std::filesystem::path staging = Fresh("rigidcal_sim_staging_" + std::to_string(run));
    const std::filesystem::path out = Fresh("rigidcal_sim_dataset_" + std::to_string(run));
    const dataset::Dataset dataset = SimulateDataset(SmallConfig(), 11, staging);
    dataset::WriteDataset(dataset, out, staging);
    folders.push_back(out);
  }
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folders[0])) {
    if (!entry.is_regular_file()) continue;
    const std::filesystem::path relative = std::filesystem::relative(entry.path(), folders[0]);
    EXPECT_EQ(Bytes(entry.path()), Bytes(folders[1] / relative)) << relative;
    ++files;
  }
  EXPECT_GE(files, 5 + 10);  // dataset, touches, captures, camera, truth, 5 x 2 images
}

TEST_F(SimulateTest, TheDatasetReadsBackWithTouchesCapturesAndTruth) {
  const std::filesystem::path staging = Fresh("rigidcal_sim_staging_read");
  const std::filesystem::path out = Fresh("rigidcal_sim_dataset_read");
  dataset::WriteDataset(SimulateDataset(SmallConfig(), 12, staging), out, staging);
  const dataset::Dataset dataset = dataset::ReadDataset(out);
  EXPECT_EQ(dataset.touches.size(), 3u * 9u);
  ASSERT_EQ(dataset.captures.size(), 5u);
  EXPECT_FALSE(dataset.captures[0].X_CM.has_value()) << "the image pipeline computes marker poses";
  ASSERT_TRUE(dataset.truth.has_value());
  EXPECT_TRUE(dataset.truth->X_WC.has_value());
  EXPECT_EQ(dataset.truth->X_WB.size(), 3u);
  ASSERT_TRUE(dataset.camera.has_value());
  EXPECT_EQ(dataset.camera->width, 640);
  bool has_seed = false;
  for (const auto& [key, value] : dataset.provenance)
    has_seed = has_seed || (key == "seed" && value == "12");
  EXPECT_TRUE(has_seed);
}

TEST_F(SimulateTest, RenderWritesTheCalibrationView) {
  const std::filesystem::path out = Fresh("rigidcal_sim_render");
  RenderCalibrationView(SmallConfig(), 3, out);
  for (const char* file : {"color.png", "depth.png", "camera.yaml", "truth.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  }
  const dataset::Truth truth = dataset::ReadTruth(out / "truth.yaml");
  EXPECT_TRUE(truth.X_WC.has_value());
  EXPECT_EQ(dataset::ReadCameraYaml(out / "camera.yaml").width, 640);
}

// The fast mode changes only the camera's measurements: the same seed gives the same true
// cell, the same touches, ECM readings and truth as the rendered mode, and the dataset says that
// its camera measurements come from the analytic sensor model.
TEST_F(SimulateTest, TheAnalyticModeHasTheRenderedModesTouchesEcmReadingsAndTruth) {
  const std::filesystem::path staging = Fresh("rigidcal_sim_staging_analytic");
  const dataset::Dataset rendered = SimulateDataset(SmallConfig(), 14, staging);
  const AnalyticDataset analytic = SimulateDatasetAnalytic(SmallConfig(), 14);
  const dataset::Dataset& fast = analytic.dataset;
  ASSERT_EQ(fast.touches.size(), rendered.touches.size());
  for (size_t i = 0; i < fast.touches.size(); ++i) {
    EXPECT_EQ(fast.touches[i].arm, rendered.touches[i].arm);
    EXPECT_EQ(fast.touches[i].dot, rendered.touches[i].dot);
    EXPECT_TRUE(fast.touches[i].X_BTip.isApprox(rendered.touches[i].X_BTip, 0)) << "touch " << i;
  }
  ASSERT_EQ(fast.captures.size(), rendered.captures.size());
  ASSERT_EQ(analytic.captures.size(), rendered.captures.size());
  for (size_t j = 0; j < fast.captures.size(); ++j) {
    EXPECT_TRUE(fast.captures[j].X_BkK.isApprox(rendered.captures[j].X_BkK, 0)) << "capture " << j;
    EXPECT_TRUE(fast.captures[j].color_file.empty());
    EXPECT_TRUE(analytic.captures[j].marker.colour_only.usable)
        << analytic.captures[j].marker.colour_only.reason;
    EXPECT_TRUE(analytic.captures[j].marker.depth_plane.usable)
        << analytic.captures[j].marker.depth_plane.reason;
  }
  for (const auto& [arm, X_WB] : rendered.truth->X_WB) {
    EXPECT_TRUE(fast.truth->X_WB.at(arm).isApprox(X_WB, 0)) << arm;
  }
  EXPECT_TRUE(fast.truth->X_WC->isApprox(*rendered.truth->X_WC, 0));
  // Capture 0's true camera pose is the truth's X_WC.
  EXPECT_TRUE(analytic.captures[0].X_WC_true.isApprox(*rendered.truth->X_WC, 1e-12));
  auto value = [](const dataset::Provenance& provenance, const std::string& key) {
    for (const auto& [k, v] : provenance) {
      if (k == key) return v;
    }
    return std::string("(absent)");
  };
  for (const char* key :
       {"predicted.touch_fle_m", "predicted.touch_systematic_m", "predicted.camera_depth_plane_m",
        "seed", "config.noise.depth_scale_bias"}) {
    EXPECT_EQ(value(fast.provenance, key), value(rendered.provenance, key)) << key;
  }
  EXPECT_NE(value(fast.provenance, "generator").find("analytic sensor model (fast mode)"),
            std::string::npos);
  EXPECT_NE(value(fast.provenance, "camera_measurements").find("analytic sensor model (fast mode)"),
            std::string::npos);
  std::filesystem::remove_all(staging);
}

// The arm-side knobs act in the fast mode through the same simulated arms and operator, each on
// what it should move and on nothing else: against the same seed with every knob at zero, which
// of the touches, the ECM's readings at the captures, the camera's true pose at capture 0 and the
// colour-only marker pose change.
TEST_F(SimulateTest, EachArmKnobMovesInTheFastModeWhatItShouldAndNothingElse) {
  SimulationConfig zero = SmallConfig();
  zero.noise = NoiseConfig::Zero();
  zero.procedure.charuco_captures = 0;  // the paper's captures are what is compared
  const AnalyticDataset reference = SimulateDatasetAnalytic(zero, 15);
  struct Case {
    const char* knob;
    double value;
    bool touches, camera_truth, colour_pose;
  };
  // The ECM's readings never change: the encoders sit on the goal whatever the joints do. The
  // servoed knobs leave the touches where they were to the operator's solver tolerance (the arms
  // start each touch from a slightly different pose), so "changed" means by more than 1 um.
  for (const Case& c : {Case{"hysteresis_touch_mm", 0.3, true, false, false},
                        Case{"hysteresis_reach_mm", 0.5, false, true, true},
                        Case{"servo_repeatability_mm", 0.1, false, true, true},
                        Case{"touch_bias_mm", 0.3, true, false, false},
                        Case{"board_print_scale", 0.001, true, false, true}}) {
    SimulationConfig config = zero;
    config.noise.*FindNoiseKnob(c.knob)->member = c.value;
    const AnalyticDataset fast = SimulateDatasetAnalytic(config, 15);
    double touch_change_m = 0;
    for (size_t i = 0; i < fast.dataset.touches.size(); ++i) {
      touch_change_m = std::max(touch_change_m, (fast.dataset.touches[i].X_BTip.translation() -
                                                 reference.dataset.touches[i].X_BTip.translation())
                                                    .norm());
    }
    // Each knob at its level moves a touch by at least 0.05 mm (a 0.001 print scale: 0.05 mm at
    // the 50 mm dot circle).
    if (c.touches) {
      EXPECT_GT(touch_change_m, 0.04e-3) << c.knob;
    } else {
      EXPECT_LT(touch_change_m, 1e-6) << c.knob;
    }
    for (size_t j = 0; j < fast.dataset.captures.size(); ++j) {
      EXPECT_TRUE(fast.dataset.captures[j].X_BkK.isApprox(reference.dataset.captures[j].X_BkK, 0))
          << c.knob << " capture " << j;
    }
    const double camera_change_m =
        (fast.captures[0].X_WC_true.translation() - reference.captures[0].X_WC_true.translation())
            .norm();
    EXPECT_EQ(camera_change_m > 1e-6, c.camera_truth) << c.knob << ": " << camera_change_m;
    EXPECT_TRUE(fast.dataset.truth->X_WC->isApprox(fast.captures[0].X_WC_true, 1e-12))
        << c.knob << ": the truth is where the camera was at capture 0";
    const double colour_change_m = (fast.captures[0].marker.colour_only.X_CM.translation() -
                                    reference.captures[0].marker.colour_only.X_CM.translation())
                                       .norm();
    EXPECT_EQ(colour_change_m > 1e-6, c.colour_pose) << c.knob << ": " << colour_change_m;
  }
}

}  // namespace
}  // namespace rigidcal::scenarios
