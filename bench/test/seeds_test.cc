#include "bench/seeds.h"

#include <gtest/gtest.h>

#include "bench/report.h"
#include "bench/test/fake_cell.h"
#include "calib/test/testing.h"
#include "dataset/files.h"
#include "report/statistics.h"

namespace rigidcal::bench {
namespace {

// A seed's result built by hand: `rigidcal` grasps with errors e and 2e, `tsai` with e + offset
// (unusable on the seeds listed), so the statistics over seeds have known answers.
BenchResult SeedResult(std::uint64_t seed, double e_m, double offset_m, bool tsai_usable = true) {
  BenchResult result;
  result.options = DefaultBenchOptions(sim::DefaultSimulationConfig(), seed, true);
  result.version = "test";
  result.source_revision = "abc";
  result.methods.push_back(testing::MethodWith("rigidcal", testing::ExampleBases()));
  result.methods.push_back(testing::MethodWith("tsai", testing::ExampleBases()));
  if (!tsai_usable) {
    result.methods.back().usable = false;
    result.methods.back().reason = "degenerate";
  }
  for (const char* method : {"rigidcal", "tsai"}) {
    for (int i = 1; i <= 2; ++i) {
      GraspRow row;
      row.method = method;
      row.arm = "PSM1";
      row.location = 1;
      row.reached = std::string(method) == "rigidcal" || tsai_usable;
      row.error_m = (std::string(method) == "tsai" ? offset_m : 0) + e_m * i;
      result.grasping.rows.push_back(row);
    }
  }
  result.timings_s = {{"simulate", 1.0}};
  return result;
}

TEST(PoolSeeds, RowsOfEverySeedAndAMethodUsableOnlyWhereEverySeedHadIt) {
  const BenchResult pooled =
      PoolSeeds({SeedResult(1, 0.001, 0.0005), SeedResult(2, 0.002, 0.0005, false)});
  EXPECT_EQ(pooled.seeds, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(pooled.grasping.rows.size(), 8u);
  EXPECT_TRUE(pooled.methods[0].usable);
  EXPECT_FALSE(pooled.methods[1].usable);
  EXPECT_EQ(pooled.methods[1].reason, "seed 2: degenerate");
  EXPECT_DOUBLE_EQ(pooled.timings_s.at(0).second, 2.0);
}

TEST(AddSeedStatistics, IntervalsOverSeedsAndPairedDifferences) {
  // rigidcal's seed means are 1.5 e: 1.5, 3, 4.5 mm; tsai's are 0.5 mm more on every seed, so the
  // paired difference is exactly 0.5 with no spread, while the unpaired intervals overlap.
  std::vector<BenchResult> seeds = {SeedResult(1, 0.001, 0.0005), SeedResult(2, 0.002, 0.0005),
                                    SeedResult(3, 0.003, 0.0005)};
  nlohmann::json summary = SummaryJson(PoolSeeds(seeds), 0);
  AddSeedStatistics(seeds, &summary);
  const nlohmann::json& rigidcal = summary["grasping"]["rigidcal"];
  EXPECT_EQ(rigidcal["seeds"].get<int>(), 3);
  EXPECT_NEAR(rigidcal["per_seed_mean_mm"][1].get<double>(), 3.0, 1e-12);
  // mean 3, sd 1.5, t(0.975, 2) = 4.3027: 3 +- 4.3027 * 1.5 / sqrt(3).
  const double half = report::StudentT975(2) * 1.5 / std::sqrt(3.0);
  EXPECT_NEAR(rigidcal["mean_ci95_mm"][0].get<double>(), 3 - half, 1e-9);
  EXPECT_NEAR(rigidcal["mean_ci95_mm"][1].get<double>(), 3 + half, 1e-9);
  EXPECT_FALSE(rigidcal.contains("paired_diff_vs_rigidcal_mm"));
  const nlohmann::json& paired = summary["grasping"]["tsai"]["paired_diff_vs_rigidcal_mm"];
  EXPECT_NEAR(paired["mean"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(paired["ci95"][0].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(paired["ci95"][1].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(paired["seeds"].get<int>(), 3);
  // The pooled figures are over every trial of every seed.
  EXPECT_NEAR(rigidcal["mean_mm"].get<double>(), 3.0, 1e-12);
  EXPECT_NEAR(rigidcal["max_mm"].get<double>(), 6.0, 1e-12);
  EXPECT_EQ(summary["meta"]["seeds"].size(), 3u);
}

TEST(AddSeedStatistics, ASeedWithoutMeasurementsIsNullAndLeftOutOfThePairs) {
  std::vector<BenchResult> seeds = {SeedResult(1, 0.001, 0.0005),
                                    SeedResult(2, 0.002, 0.0005, false),
                                    SeedResult(3, 0.003, 0.0005)};
  nlohmann::json summary = SummaryJson(PoolSeeds(seeds), 0);
  AddSeedStatistics(seeds, &summary);
  const nlohmann::json& tsai = summary["grasping"]["tsai"];
  EXPECT_TRUE(tsai["per_seed_mean_mm"][1].is_null());
  EXPECT_EQ(tsai["paired_diff_vs_rigidcal_mm"]["seeds"].get<int>(), 2);
}

TEST(WriteSeedsOutputs, CsvsCarryTheSeedAndTheReportTheIntervals) {
  std::vector<BenchResult> seeds = {SeedResult(1, 0.001, 0.0005), SeedResult(2, 0.002, 0.0005)};
  const auto out = rigidcal::testing::TestTempPath("seeds_out");
  std::filesystem::remove_all(out);
  WriteSeedsOutputs(seeds, out);
  const std::string grasping = dataset::ReadTextFile(out / "grasping.csv");
  EXPECT_EQ(grasping.rfind("seed,", 0), 0u) << grasping.substr(0, 80);
  EXPECT_NE(grasping.find("\n2,"), std::string::npos);
  const std::string per_seed = dataset::ReadTextFile(out / "per_seed.csv");
  EXPECT_NE(per_seed.find("2,grasping,rigidcal,,3.0000,4.0000,2"), std::string::npos) << per_seed;
  const std::string report = dataset::ReadTextFile(out / "report.md");
  EXPECT_NE(report.find("seeds 1..2"), std::string::npos);
  EXPECT_NE(report.find("## Over seeds"), std::string::npos);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace rigidcal::bench
