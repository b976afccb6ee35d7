// The fast mode against the rendered mode (issue 6: "a test shows, on the same seeds, that its
// error statistics agree with the rendered mode's within their Monte-Carlo spread"). The same
// seeds of the default cell through RunBench in both modes (simulate, calibrate with every method,
// evaluate, and the quick grasping benchmark), two seeds at a time in two threads as the sweeps
// run them; then per estimate the means of the ground-truth errors over the seeds must agree:
//   |mean_rendered - mean_analytic| < 3 sqrt(sd_rendered^2 / N + sd_analytic^2 / N) + floor,
// floor the rendered mode's own zero-noise error, which the analytic model leaves out by design
// (docs/fast-mode.md measures it; each allowance below cites its measurement).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench.h"
#include "calib/test/testing.h"
#include "sim/config.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;

// The allowances: the rendered mode's own error with every noise knob at zero, where the analytic
// mode is exact to 0.002 mm (its only noise then is the 16UC1 stream's 1 mm step, averaged over the
// board region) and the rendered mode keeps what the stand-in leaves out. Measured with
// `rigidcal_fast_mode_compare 12 300 noise-free grasping` (docs/fast-mode.md), mm:
//   camera.X_WC / hand_eye.X_KC rigidcal      0.069  MuJoCo's multisampled depth read off the pixel
//                                                    centre, the print's 0.05 mm
//                                                    (docs/benchmarks.md)
//   rigidcal_colour_range                     0.430  OpenCV's corner bias on rendered edges (0.03
//   to
//                                                    0.19 px inwards) read as a colour range error
//   tsai and OpenCV's AX = XB solvers         7.154  the same corner bias, as a tilt error of every
//                                                    capture's colour-only pose, over the RCM's
//                                                    small motions (Tsai; OpenCV's 4.0 to 8.6)
//   tsai_depth                                1.402  the corner bias's in-plane part and the depth
//                                                    floor on depth-aligned poses
//   quick grasping, the paper's chains        0.256  the ring finder on multisampled depth
//   quick grasping, tsai                      7.336  its X_KC's floor above
// The allowance is the floor itself: an error source the stand-in omits adds at most its own size
// to a mean error (the errors are norms: an independent error adds less, a parallel one that much).
constexpr double FLOOR_CAMERA_RIGIDCAL = 0.069;
constexpr double FLOOR_HAND_EYE_RIGIDCAL = 0.069;
constexpr double FLOOR_COLOUR_RANGE = 0.430;
constexpr double FLOOR_TSAI = 7.154;
constexpr double FLOOR_TSAI_DEPTH = 1.402;
constexpr double FLOOR_GRASPING = 0.256;
constexpr double FLOOR_GRASPING_TSAI = 7.336;

struct Trial {
  std::map<std::string, double> board_points_mm;  ///< "transform method" -> error, usable ones.
  std::map<std::string, double> grasping_mm;      ///< method -> mean error over its reaches.
  std::string failure;
};

Trial RunTrial(std::uint64_t seed, bench::SensorMode mode, const fs::path& work_dir) {
  bench::BenchOptions options =
      bench::DefaultBenchOptions(sim::DefaultSimulationConfig(), seed, /*quick=*/true);
  options.sensor = mode;
  options.run_dual_arm = options.run_spiral = options.run_moving_ecm = false;
  Trial trial;
  const bench::BenchResult result = bench::RunBench(options, work_dir);
  fs::remove_all(work_dir);
  if (!result.calibration_failures.empty()) trial.failure = result.calibration_failures.front();
  for (const scenarios::ErrorRow& row : result.calibration_errors) {
    if (row.usable)
      trial.board_points_mm[row.transform + " " + row.method] = row.board_points_rms_mm;
  }
  std::map<std::string, std::pair<double, int>> sums;
  for (const bench::GraspRow& row : result.grasping.rows) {
    if (!row.reached) continue;
    sums[row.method].first += row.error_m * 1e3;
    sums[row.method].second += 1;
  }
  for (const auto& [method, sum] : sums) trial.grasping_mm[method] = sum.first / sum.second;
  return trial;
}

struct Stats {
  double mean = 0, sd = 0;
  int n = 0;
};

Stats Of(const std::vector<double>& values) {
  Stats s;
  s.n = static_cast<int>(values.size());
  for (double v : values) s.mean += v / s.n;
  double sum2 = 0;
  for (double v : values) sum2 += (v - s.mean) * (v - s.mean);
  s.sd = s.n > 1 ? std::sqrt(sum2 / (s.n - 1)) : 0.0;
  return s;
}

class FastModeAgreementTest : public ::testing::Test {
 protected:
  static constexpr int kSeeds = 12;
  static constexpr std::uint64_t kFirstSeed = 300;

  static void SetUpTestSuite() {
    rendered_.assign(kSeeds, {});
    analytic_.assign(kSeeds, {});
    std::vector<std::thread> threads;
    for (int t = 0; t < 2; ++t) {
      threads.emplace_back([t] {
        const fs::path work = testing::TestTempPath("fast_mode_" + std::to_string(::getpid()) +
                                                    "_" + std::to_string(t));
        for (int k = t; k < kSeeds; k += 2) {
          const std::uint64_t seed = kFirstSeed + static_cast<std::uint64_t>(k);
          try {
            rendered_[k] = RunTrial(seed, bench::SensorMode::kRendered, work);
            analytic_[k] = RunTrial(seed, bench::SensorMode::kAnalytic, work);
          } catch (const std::exception& e) {
            rendered_[k].failure = analytic_[k].failure = std::string("threw: ") + e.what();
          }
        }
      });
    }
    for (std::thread& thread : threads) thread.join();
  }
  static void TearDownTestSuite() {
    rendered_.clear();
    analytic_.clear();
  }

  // Checks one estimate's mean error in both modes; `floor_mm` the stated allowance.
  static void ExpectAgreement(const std::string& key, double floor_mm, bool grasping = false) {
    std::vector<double> r, a;
    for (int k = 0; k < kSeeds; ++k) {
      const auto& rm = grasping ? rendered_[k].grasping_mm : rendered_[k].board_points_mm;
      const auto& am = grasping ? analytic_[k].grasping_mm : analytic_[k].board_points_mm;
      ASSERT_TRUE(rm.count(key)) << key << " unusable on seed " << kFirstSeed + k << " (rendered)";
      ASSERT_TRUE(am.count(key)) << key << " unusable on seed " << kFirstSeed + k << " (analytic)";
      r.push_back(rm.at(key));
      a.push_back(am.at(key));
    }
    const Stats sr = Of(r), sa = Of(a);
    const double spread = 3 * std::sqrt(sr.sd * sr.sd / sr.n + sa.sd * sa.sd / sa.n);
    // A stand-in that leaves error sources out may be better than the rendered mode by up to their
    // floor, never worse beyond the spread.
    EXPECT_LT(sa.mean - sr.mean, spread)
        << key << ": analytic " << sa.mean << " mm, rendered " << sr.mean;
    EXPECT_LT(std::abs(sr.mean - sa.mean), spread + floor_mm)
        << key << ": rendered " << sr.mean << " +- " << sr.sd << " mm, analytic " << sa.mean
        << " +- " << sa.sd << " mm over " << kSeeds << " seeds; 3 standard errors " << spread
        << " mm, floor " << floor_mm;
  }

  static std::vector<Trial> rendered_, analytic_;
};
std::vector<Trial> FastModeAgreementTest::rendered_, FastModeAgreementTest::analytic_;

// One test case, so that ctest (one process per test case) runs the trials once: about 30 s on 2
// cores (12 rendered trials with the quick grasping, 1.8 s simulate + 0.3 s calibrate + 1 s
// grasping each, and 12 analytic ones at 0.04 s).
TEST_F(FastModeAgreementTest, ErrorStatisticsAgreeWithTheRenderedModes) {
  {
    SCOPED_TRACE("EveryTrialRunsInBothModes");
    for (int k = 0; k < kSeeds; ++k) {
      EXPECT_TRUE(rendered_[k].failure.empty())
          << "seed " << kFirstSeed + k << ": " << rendered_[k].failure;
      EXPECT_TRUE(analytic_[k].failure.empty())
          << "seed " << kFirstSeed + k << ": " << analytic_[k].failure;
    }
  }
  {
    SCOPED_TRACE("TheArmsRegistrationsAreIdenticalInBothModes");
    // The same simulator draws the same touches: the camera plays no part in them.
    for (int k = 0; k < kSeeds; ++k) {
      int arms = 0;
      for (const auto& [key, error] : rendered_[k].board_points_mm) {
        if (key.find(".X_WB") == std::string::npos) continue;
        ASSERT_TRUE(analytic_[k].board_points_mm.count(key)) << key;
        EXPECT_EQ(error, analytic_[k].board_points_mm.at(key)) << key << " seed " << kFirstSeed + k;
        ++arms;
      }
      EXPECT_EQ(arms, 6);  // 3 arms x 2 methods
    }
  }
  {
    SCOPED_TRACE("ThePapersCameraAndHandEyeAgree");
    ExpectAgreement("camera.X_WC rigidcal", FLOOR_CAMERA_RIGIDCAL);
    ExpectAgreement("hand_eye.X_KC rigidcal", FLOOR_HAND_EYE_RIGIDCAL);
    ExpectAgreement("hand_eye.X_KC rigidcal_procrustes", FLOOR_HAND_EYE_RIGIDCAL);
    // Paired, seed by seed: the paper's camera error is the depth bias times the range in both
    // modes, so they differ by the floor alone (measured -0.054 +- 0.006 mm at default noise:
    // the print's 0.05 mm and the multisampled depth); 0.1 mm is the floor and 0.03 mm for the
    // white noise's share, which the analytic model draws independently.
    for (int k = 0; k < kSeeds; ++k) {
      const std::string key = "camera.X_WC rigidcal";
      if (!rendered_[k].board_points_mm.count(key) || !analytic_[k].board_points_mm.count(key))
        continue;
      EXPECT_NEAR(rendered_[k].board_points_mm.at(key), analytic_[k].board_points_mm.at(key),
                  FLOOR_CAMERA_RIGIDCAL + 0.03)
          << "seed " << kFirstSeed + k;
    }
  }
  {
    SCOPED_TRACE("TheColourRangeCameraAgreesUpToTheCornerBias");
    ExpectAgreement("camera.X_WC rigidcal_colour_range", FLOOR_COLOUR_RANGE);
    ExpectAgreement("hand_eye.X_KC rigidcal_colour_range", FLOOR_COLOUR_RANGE);
  }
  {
    SCOPED_TRACE("TheAxXbBaselinesAgreeUpToTheCornerBias");
    ExpectAgreement("hand_eye.X_KC tsai", FLOOR_TSAI);
    ExpectAgreement("hand_eye.X_KC tsai_depth", FLOOR_TSAI_DEPTH);
  }
  {
    SCOPED_TRACE("OpenCvsSolversAgreeUpToTheCornerBias");
    // Each solver's own zero-noise floor (same measurement as above). OpenCV's Andreff is refused
    // in both modes (its solution does not fit RCM motions) and has no error to compare.
    const std::map<std::string, double> floors = {
        {"opencv_tsai", 7.108},       {"opencv_park", 7.102}, {"opencv_horaud", 7.103},
        {"opencv_daniilidis", 5.361}, {"opencv_shah", 3.996}, {"opencv_li", 8.646}};
    for (const auto& [method, floor_mm] : floors)
      ExpectAgreement("hand_eye.X_KC " + method, floor_mm);
  }
  {
    SCOPED_TRACE("TheQuickGraspingBenchmarkAgrees");
    ExpectAgreement("rigidcal", FLOOR_GRASPING, /*grasping=*/true);
    ExpectAgreement("rigidcal_procrustes", FLOOR_GRASPING, /*grasping=*/true);
    ExpectAgreement("tsai", FLOOR_GRASPING_TSAI, /*grasping=*/true);
  }
}

}  // namespace
}  // namespace rigidcal
