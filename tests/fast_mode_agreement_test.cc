// The fast mode against the rendered mode ("a test shows, on the same seeds, that its
// error statistics agree with the rendered mode's within their Monte-Carlo spread"). The same
// seeds of the default cell through RunBench in both modes (simulate, calibrate with every method,
// evaluate, and the quick grasping benchmark), two seeds at a time in two threads as the sweeps
// run them; then per estimate the means of the ground-truth errors over the seeds must agree:
//   |mean_rendered - mean_analytic| < 3 sqrt(sd_rendered^2 / N + sd_analytic^2 / N) + allowance,
// the allowance the rendered mode's own error that the analytic model still leaves out, stated
// with its measured size and cause below; zero where the model covers every measured source (the
// colour-only poses, since the model reproduces the rendered pipeline's measured corner error).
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

// The allowances: what the analytic model still leaves out, measured as the rendered mode's own
// error with every noise knob at zero but the default's 1 mm depth step
// (`rigidcal_fast_mode_compare 12 300 noise-free-1mm grasping`, docs/fast-mode.md), mm:
//   camera.X_WC / hand_eye.X_KC rigidcal  0.008  the colour pose's in-plane turn that the depth
//                                                alignment keeps (the model draws the corner
//                                                error's share afresh per seed)
//   quick grasping, every method          0.097  the ring finder on the 1 mm depth steps: a
//                                                partial step's bias over the few mm of depth
//                                                across the ring (the model has the step as
//                                                white noise only)
// An older renderer gave 0.069 and 0.256 mm: the multisampled depth read off the pixel centre
// and the print's 0.05 mm step (docs/benchmarks.md, "The zero-noise floor"), since removed.
// An error source the stand-in omits adds at most its own size to a mean error (the errors are
// norms: an independent error adds less, a parallel one that much).
// No allowance for the colour-only poses' estimates (rigidcal_colour_range, tsai, tsai_depth,
// OpenCV's AX = XB solvers): the model draws the rendered pipeline's corner error as measured on
// rendered frames alone (sim/tools/corner_error.cc, 1260 corners; never fitted to these hand-eye
// errors), so their means must agree within the Monte-Carlo spread. Before the model had it, the
// rendered floors they needed were 0.43 mm (colour range), 7.15 mm (Tsai), 4.0 to 8.6 mm
// (OpenCV's), 1.40 mm (tsai_depth).
// And seed by seed, for the paper's camera: the rendered mode remaps each frame onto the true
// camera's pixel grid when the intrinsics are off (sim/camera_error.h, RemapToTrueCamera: the
// colour bilinearly resampled, which the corner detector sees as a slight blur, the depth
// bilinearly in 1/z); the fast mode projects the corners with the true camera and has no
// resampling. Measured on seeds 300-311 at the default cell: the paired difference at most 0.031
// mm (sd 0.013) with the intrinsics knobs at 0, 0.049 mm with them at their defaults.
constexpr double FLOOR_CAMERA_REMAP = 0.02;
constexpr double FLOOR_CAMERA_RIGIDCAL = 0.008;
constexpr double FLOOR_HAND_EYE_RIGIDCAL = 0.008;
constexpr double FLOOR_GRASPING_RING_FINDER = 0.097;
constexpr double NO_ALLOWANCE = 0;

struct Trial {
  std::map<std::string, double> board_points_mm;  ///< "transform method" -> error, usable ones.
  std::map<std::string, double> grasping_mm;      ///< method -> mean error over its reaches.
  std::string failure;
};

Trial RunTrial(std::uint64_t seed, bench::SensorMode mode, const fs::path& work_dir) {
  sim::SimulationConfig config = sim::DefaultSimulationConfig();
  // The paper's protocol only: the ChArUco session's fast-mode model (projected corners plus the
  // colour noise's scatter, no fitted rendered-corner error) has not been measured against the
  // rendered session yet (docs/fast-mode.md), and its 15 rendered captures a seed would double
  // this test's time.
  config.procedure.charuco_captures = 0;
  bench::BenchOptions options = bench::DefaultBenchOptions(config, seed, /*quick=*/true);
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

  // Checks one estimate's mean error in both modes; `floor_mm` the stated allowance (0: none).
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
    // Paired, seed by seed: the paper's camera error comes from the same depth bias and the same
    // drawn camera unit in both modes, so they differ by the floors alone; the bound is the
    // floor, the remap's (FLOOR_CAMERA_REMAP) and 0.03 mm (3 sd, sd measured 0.010 mm without the
    // unit's errors, 0.013 mm with them but the intrinsics) for the shares of the white depth
    // noise, the ripple's sampling (the fast mode fits 240 points of the region, the rendered
    // mode all its pixels) and the corner residuals, which the analytic model draws
    // independently of the rendered frames.
    for (int k = 0; k < kSeeds; ++k) {
      const std::string key = "camera.X_WC rigidcal";
      if (!rendered_[k].board_points_mm.count(key) || !analytic_[k].board_points_mm.count(key))
        continue;
      EXPECT_NEAR(rendered_[k].board_points_mm.at(key), analytic_[k].board_points_mm.at(key),
                  FLOOR_CAMERA_RIGIDCAL + FLOOR_CAMERA_REMAP + 0.03)
          << "seed " << kFirstSeed + k;
    }
  }
  {
    SCOPED_TRACE("TheColourRangeCameraAgrees");
    ExpectAgreement("camera.X_WC rigidcal_colour_range", NO_ALLOWANCE);
    ExpectAgreement("hand_eye.X_KC rigidcal_colour_range", NO_ALLOWANCE);
  }
  {
    SCOPED_TRACE("TheAxXbBaselinesAgree");
    ExpectAgreement("hand_eye.X_KC tsai", NO_ALLOWANCE);
    ExpectAgreement("hand_eye.X_KC tsai_depth", NO_ALLOWANCE);
  }
  {
    SCOPED_TRACE("OpenCvsSolversAgree");
    // OpenCV's Andreff is refused in both modes (its solution does not fit RCM motions) and has no
    // error to compare.
    for (const char* method : {"opencv_tsai", "opencv_park", "opencv_horaud", "opencv_daniilidis",
                               "opencv_shah", "opencv_li"})
      ExpectAgreement(std::string("hand_eye.X_KC ") + method, NO_ALLOWANCE);
  }
  {
    SCOPED_TRACE("TheQuickGraspingBenchmarkAgrees");
    for (const char* method : {"rigidcal", "rigidcal_procrustes", "rigidcal_colour_range", "tsai",
                               "tsai_depth", "opencv_tsai", "opencv_park", "opencv_horaud",
                               "opencv_daniilidis", "opencv_shah", "opencv_li"})
      ExpectAgreement(method, FLOOR_GRASPING_RING_FINDER, /*grasping=*/true);
  }
}

}  // namespace
}  // namespace rigidcal
