#include "calib/board_frame.h"

#include <gtest/gtest.h>

#include <random>

#include "calib/error_theory.h"
#include "calib/test/testing.h"
#include "calib/transform.h"

namespace rigidcal {
namespace {

// The touches an arm with base frame B would record of the board at X_BW, exactly.
BoardPoints ExactTouches(const Board& board, const Eigen::Isometry3d& X_BW) {
  return {X_BW * board.DotsInBoard(), X_BW * Eigen::Vector3d(0.01, -0.02, 0.04)};
}

using Estimator = BoardFrameEstimate (*)(const BoardPoints&, const Board&);

class BoardFrameTest : public ::testing::TestWithParam<Estimator> {};

TEST_P(BoardFrameTest, ExactTouchesRecoverTheBoardFrame) {
  std::mt19937 rng(1);
  for (const auto& angles : {Board::DefaultDotAngles(),
                             std::vector<double>{0, 2.0943951023931957, 4.1887902047863905}}) {
    Board board;
    board.dot_angles_rad = angles;
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Isometry3d X_BW = testing::RandomTransform(rng, 0.3);
      const BoardFrameEstimate estimate = GetParam()(ExactTouches(board, X_BW), board);
      ASSERT_TRUE(estimate.summary.usable) << estimate.summary.reason;
      EXPECT_TRUE(testing::CompareTransforms(estimate.X_FW, X_BW, 1e-9, 1e-9));
      EXPECT_LT(estimate.summary.plane_rms_m, 1e-12);
      EXPECT_LT(estimate.summary.layout_max_m, 1e-12);
      EXPECT_EQ(estimate.summary.dots_used, board.dot_count());
    }
  }
}

TEST_P(BoardFrameTest, CollinearTouchesAreUnusable) {
  const Board board;
  BoardPoints points = ExactTouches(board, Eigen::Isometry3d::Identity());
  for (int i = 0; i < board.dot_count(); ++i) points.p_FD.col(i) << 0.01 * i, 0.0, 0.0;
  const BoardFrameEstimate estimate = GetParam()(points, board);
  EXPECT_FALSE(estimate.summary.usable);
  EXPECT_NE(estimate.summary.reason.find("collinear"), std::string::npos)
      << estimate.summary.reason;
}

TEST_P(BoardFrameTest, CoincidentTouchesAreUnusable) {
  const Board board;
  BoardPoints points = ExactTouches(board, Eigen::Isometry3d::Identity());
  points.p_FD.colwise() = Eigen::Vector3d(0.1, 0.2, 0.3);
  const BoardFrameEstimate estimate = GetParam()(points, board);
  EXPECT_FALSE(estimate.summary.usable);
  EXPECT_NE(estimate.summary.reason.find("coincide"), std::string::npos) << estimate.summary.reason;
}

TEST_P(BoardFrameTest, TouchesOutOfOrderAreUnusable) {
  const Board board;
  BoardPoints points = ExactTouches(board, Eigen::Isometry3d::Identity());
  points.p_FD.col(1).swap(points.p_FD.col(2));  // dots 2 and 3 touched in each other's place
  const BoardFrameEstimate estimate = GetParam()(points, board);
  EXPECT_FALSE(estimate.summary.usable);
  EXPECT_NE(estimate.summary.reason.find("dot order"), std::string::npos)
      << estimate.summary.reason;
}

TEST_P(BoardFrameTest, TouchesStartingAtTheWrongDotCannotBeToldFromTheTouches) {
  // A ring of equally spaced dots looks the same turned by one step, so touches that start at dot 2
  // and go round in order fit the layout exactly, in a frame turned by 45 degrees about z. No check
  // on the touches alone can see it: only the marker's x axis identifies dot 1 (method.md). This
  // test pins that limit down, so nobody mistakes the layout check for a guard against it.
  const Board board;
  BoardPoints points = ExactTouches(board, Eigen::Isometry3d::Identity());
  Eigen::Matrix3Xd shifted(3, board.dot_count());
  for (int i = 0; i < board.dot_count(); ++i) {
    shifted.col(i) = points.p_FD.col((i + 1) % board.dot_count());
  }
  points.p_FD = shifted;
  const BoardFrameEstimate estimate = GetParam()(points, board);
  EXPECT_TRUE(estimate.summary.usable) << estimate.summary.reason;
  const Eigen::Isometry3d turned = MakeTransform(
      Eigen::AngleAxisd(board.dot_angles_rad[1], Eigen::Vector3d::UnitZ()).toRotationMatrix(),
      Eigen::Vector3d::Zero());
  EXPECT_TRUE(testing::CompareTransforms(estimate.X_FW, turned, 1e-12, 1e-12));
}

TEST_P(BoardFrameTest, MirroredTouchOrderIsUnusable) {
  const Board board;
  BoardPoints points = ExactTouches(board, Eigen::Isometry3d::Identity());
  for (int i = 0; i < board.dot_count(); ++i) points.p_FD(1, i) = -points.p_FD(1, i);
  const BoardFrameEstimate estimate = GetParam()(points, board);
  EXPECT_FALSE(estimate.summary.usable) << "mirrored order must not pass";
}

TEST_P(BoardFrameTest, PointAboveOnThePlaneIsUnusable) {
  const Board board;
  BoardPoints points = ExactTouches(board, Eigen::Isometry3d::Identity());
  points.p_FAbove = Eigen::Vector3d(0.01, 0.01, 0.0002);
  const BoardFrameEstimate estimate = GetParam()(points, board);
  EXPECT_FALSE(estimate.summary.usable);
  EXPECT_NE(estimate.summary.reason.find("above"), std::string::npos) << estimate.summary.reason;
}

TEST_P(BoardFrameTest, WrongNumberOfDotsThrows) {
  const Board board;
  BoardPoints points = ExactTouches(board, Eigen::Isometry3d::Identity());
  points.p_FD.conservativeResize(3, 5);
  EXPECT_THROW(GetParam()(points, board), std::invalid_argument);
  points = ExactTouches(board, Eigen::Isometry3d::Identity());
  points.p_FAbove.x() = NAN;
  EXPECT_THROW(GetParam()(points, board), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(BothEstimators, BoardFrameTest,
                         ::testing::Values(&EstimateBoardFrameByDotOne,
                                           &EstimateBoardFrameByProcrustes));

// Monte-Carlo against the error theory. Each trial: the default board at a random pose in B, every
// touch perturbed by isotropic Gaussian noise of sigma per axis; the error of a target point r
// given in W is |X_BW_estimate r - X_BW_true r|. The mean of its square over trials is compared
// with the prediction.
struct MonteCarlo {
  double mean_sq_error_m2 = 0;
  double mean_sq_error_sem_m2 = 0;  // standard error of that mean
};

MonteCarlo RunMonteCarlo(Estimator estimator, const Eigen::Vector3d& p_WTarget, double sigma_m,
                         int trials, unsigned seed) {
  const Board board;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  double sum = 0, sum_sq = 0;
  for (int t = 0; t < trials; ++t) {
    const Eigen::Isometry3d X_BW = testing::RandomTransform(rng, 0.2);
    BoardPoints points = ExactTouches(board, X_BW);
    for (int i = 0; i < points.p_FD.cols(); ++i) {
      points.p_FD.col(i) += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    }
    const BoardFrameEstimate estimate = estimator(points, board);
    EXPECT_TRUE(estimate.summary.usable) << estimate.summary.reason;
    const double e2 = (estimate.X_FW * p_WTarget - X_BW * p_WTarget).squaredNorm();
    sum += e2;
    sum_sq += e2 * e2;
  }
  MonteCarlo result;
  result.mean_sq_error_m2 = sum / trials;
  const double variance = sum_sq / trials - result.mean_sq_error_m2 * result.mean_sq_error_m2;
  result.mean_sq_error_sem_m2 = std::sqrt(variance / trials);
  return result;
}

// 0.5 mm per axis is a hand-guided touch on a dVRK (facts.md: about 1 mm mean tip error overall).
constexpr double kSigma_m = 0.5e-3;
constexpr int kTrials = 4000;
// The bound: measured <TRE^2> within 10 % of the prediction. With 4000 trials the standard
// error of the mean of TRE^2 (a chi-square-like variable with about 3 degrees of freedom) is about
// 1.3 %, so 10 % is more than 7 standard errors: the test fails only when the estimator is off the
// theory, and the first-order theory's own error at sigma / R = 0.01 is far below 1 %.
constexpr double kRelativeTolerance = 0.10;

class ProcrustesTheoryTest : public ::testing::TestWithParam<Eigen::Vector3d> {};

TEST_P(ProcrustesTheoryTest, MeanSquaredTargetErrorMatchesFitzpatrickWest) {
  const Eigen::Vector3d p_WTarget = GetParam();
  const double fle_rms_m = std::sqrt(3.0) * kSigma_m;
  const double predicted =
      std::pow(PredictedTreRms(Board{}.DotsInBoard(), fle_rms_m, p_WTarget), 2);
  const MonteCarlo mc =
      RunMonteCarlo(&EstimateBoardFrameByProcrustes, p_WTarget, kSigma_m, kTrials, 17);
  EXPECT_NEAR(mc.mean_sq_error_m2 / predicted, 1.0, kRelativeTolerance)
      << "measured " << mc.mean_sq_error_m2 << " +- " << mc.mean_sq_error_sem_m2
      << " m^2, predicted " << predicted;
}

INSTANTIATE_TEST_SUITE_P(OriginAndOffBoard, ProcrustesTheoryTest,
                         ::testing::Values(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0.1),
                                           Eigen::Vector3d(0.1, 0.05, 0.0),
                                           Eigen::Vector3d(0.08, -0.06, 0.12)));

TEST(DotOneTheoryTest, OriginErrorMatchesFitzpatrickWest) {
  // At the centroid the paper's construction is as good as Procrustes: its origin is the centroid.
  const double fle_rms_m = std::sqrt(3.0) * kSigma_m;
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  const double predicted = std::pow(PredictedTreRms(Board{}.DotsInBoard(), fle_rms_m, origin), 2);
  const MonteCarlo mc = RunMonteCarlo(&EstimateBoardFrameByDotOne, origin, kSigma_m, kTrials, 23);
  EXPECT_NEAR(mc.mean_sq_error_m2 / predicted, 1.0, kRelativeTolerance);
}

TEST(DotOneTheoryTest, OffCentreErrorIsLargerAsDerived) {
  // Off the centre the paper's construction orients x by dot 1 alone, so its error exceeds
  // Fitzpatrick-West's; PredictedTreRmsDotOne is this project's first-order derivation of how much
  // (error_theory.h). At 100 mm in x and y on the board the derivation predicts 1.53 mm RMS against
  // Fitzpatrick's 0.92 mm for sigma = 0.5 mm: the Monte-Carlo must agree with the derivation to the
  // same 10 %, and must exceed Fitzpatrick-West by far more than its spread.
  const double fle_rms_m = std::sqrt(3.0) * kSigma_m;
  const Eigen::Vector3d target(0.1, 0.1, 0.0);
  const double fw = std::pow(PredictedTreRms(Board{}.DotsInBoard(), fle_rms_m, target), 2);
  const double derived = std::pow(PredictedTreRmsDotOne(Board{}, fle_rms_m, target), 2);
  const MonteCarlo mc = RunMonteCarlo(&EstimateBoardFrameByDotOne, target, kSigma_m, kTrials, 29);
  EXPECT_NEAR(mc.mean_sq_error_m2 / derived, 1.0, kRelativeTolerance)
      << "measured " << mc.mean_sq_error_m2 << " m^2, derived " << derived << ", FW " << fw;
  EXPECT_GT(mc.mean_sq_error_m2, fw + 10 * mc.mean_sq_error_sem_m2);
}

TEST(DotOneTheoryTest, HeightAboveTheCentreCostsTheSameAsProcrustes) {
  // Straight above the centre only the tilt matters, and the plane fit's tilt is Procrustes's.
  const double fle_rms_m = std::sqrt(3.0) * kSigma_m;
  const Eigen::Vector3d target(0, 0, 0.1);
  const double derived = std::pow(PredictedTreRmsDotOne(Board{}, fle_rms_m, target), 2);
  EXPECT_NEAR(derived, std::pow(PredictedTreRms(Board{}.DotsInBoard(), fle_rms_m, target), 2),
              1e-12 * derived);
  const MonteCarlo mc = RunMonteCarlo(&EstimateBoardFrameByDotOne, target, kSigma_m, kTrials, 31);
  EXPECT_NEAR(mc.mean_sq_error_m2 / derived, 1.0, kRelativeTolerance);
}

}  // namespace
}  // namespace rigidcal
