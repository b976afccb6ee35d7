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

}  // namespace
}  // namespace rigidcal::scenarios
