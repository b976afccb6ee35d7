#include "bench/report.h"

#include <gtest/gtest.h>

#include <fstream>

#include "bench/test/fake_cell.h"
#include "calib/test/testing.h"

namespace rigidcal::bench {
namespace {

// A small result built by hand: two methods (one unusable), two grasps, a dual-arm sweep, spiral
// rows. The summary must carry every benchmark's statistics, with the numbers of the rows.
BenchResult ExampleResult() {
  BenchResult result;
  result.options = DefaultBenchOptions(sim::DefaultSimulationConfig(), 7, true);
  result.version = "test";
  result.source_revision = "abc";
  result.methods.push_back(testing::MethodWith("rigidcal", testing::ExampleBases()));
  Method broken;
  broken.name = "tsai";
  broken.reason = "hand-eye unusable: degenerate";
  result.methods.push_back(broken);
  for (int i = 0; i < 2; ++i) {
    GraspRow row;
    row.method = "rigidcal";
    row.arm = i == 0 ? "PSM1" : "PSM2";
    row.location = 1;
    row.reached = true;
    row.error_m = 0.001 * (i + 1);
    row.known_location_error_m = 0.0002 * (i + 1);
    result.grasping.rows.push_back(row);
    result.moving_ecm.rows.push_back(row);
  }
  GraspRow failed;
  failed.method = "tsai";
  failed.reason = "method unusable: degenerate";
  result.grasping.rows.push_back(failed);
  for (const DualArmWaypoint& w : DualArmWaypoints(result.options.dual_arm)) {
    DualArmRow row;
    row.method = "rigidcal";
    row.waypoint = w;
    row.reached = true;
    row.deviation_m = w.radius_m / 100;  // 0.1 mm at r = 10 mm, ...
    result.dual_arm.push_back(row);
  }
  SpiralRow spiral;
  spiral.method = "rigidcal";
  spiral.measured = true;
  spiral.kinematic_vs_camera_m = 0.0005;
  spiral.kinematic_vs_true_m = 0.0004;
  spiral.camera_vs_true_m = 0.0003;
  result.spiral.rows.push_back(spiral);
  spiral.camera_vs_true_m = 0.0012;
  spiral.kinematic_vs_camera_m = 0.0011;
  result.spiral.centroid_rows.push_back(spiral);
  result.timings_s = {{"simulate", 1.0}, {"grasping", 2.0}};
  return result;
}

TEST(SummaryJson, HasEveryBenchmarkMethodAndRadius) {
  const nlohmann::json s = SummaryJson(ExampleResult(), 0.5);
  EXPECT_NEAR(s["grasping"]["rigidcal"]["mean_mm"].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(s["grasping"]["rigidcal"]["max_mm"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(s["grasping"]["rigidcal"]["std_mm"].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(s["grasping"]["tsai"]["usable"].get<bool>());
  EXPECT_EQ(s["grasping"]["tsai"]["count"].get<int>(), 0);
  for (const char* key : {"r10", "r20", "r30", "r40"}) {
    ASSERT_TRUE(s["dual_arm"]["rigidcal"].contains(key)) << key;
  }
  EXPECT_NEAR(s["dual_arm"]["rigidcal"]["r30"]["mean_mm"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(s["spiral"]["rigidcal"]["mean_mm"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(s["spiral"]["rigidcal"]["camera_vs_true"]["mean_mm"].get<double>(), 0.3, 1e-12);
  // The paper's observables, each from its own rows.
  EXPECT_NEAR(s["grasping_known_location"]["rigidcal"]["mean_mm"].get<double>(), 0.3, 1e-12);
  EXPECT_EQ(s["grasping_known_location"]["tsai"]["count"].get<int>(), 0);
  EXPECT_NEAR(s["spiral_centroid"]["rigidcal"]["mean_mm"].get<double>(), 1.1, 1e-12);
  EXPECT_NEAR(s["spiral_centroid"]["rigidcal"]["camera_vs_true"]["mean_mm"].get<double>(), 1.2,
              1e-12);
  EXPECT_TRUE(s.contains("moving_ecm"));
  EXPECT_TRUE(s.contains("calibration"));
  EXPECT_EQ(s["meta"]["seed"].get<int>(), 7);
  EXPECT_EQ(s["meta"]["source_revision"], "abc");
  EXPECT_NEAR(s["meta"]["timings_s"]["report"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(s["meta"]["timings_s"]["total"].get<double>(), 3.5, 1e-12);
  EXPECT_NE(s["meta"]["config_yaml"].get<std::string>().find("noise:"), std::string::npos);
}

TEST(WriteBenchOutputs, WritesTheTablesCsvsAndFigures) {
  const std::filesystem::path out = rigidcal::testing::TestTempPath("bench");
  std::filesystem::remove_all(out);
  WriteBenchOutputs(ExampleResult(), out);
  for (const char* file :
       {"summary.json", "report.md", "grasping.csv", "dual_arm.csv", "spiral.csv",
        "spiral_centroid.csv", "moving_ecm.csv", "calibration_errors.csv",
        "grasping_per_location.png", "dual_arm_r10.png", "dual_arm_r40.png", "spiral_3d.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  }
  std::ifstream report(out / "report.md");
  const std::string text((std::istreambuf_iterator<char>(report)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| tsai |"), std::string::npos);  // the unusable method keeps its row
  EXPECT_NE(text.find("unusable: hand-eye unusable: degenerate"), std::string::npos);
  EXPECT_NE(text.find("![dual_arm_r20.png](dual_arm_r20.png)"), std::string::npos);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace rigidcal::bench
