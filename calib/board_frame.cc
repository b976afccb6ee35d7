#include "calib/board_frame.h"

#include <Eigen/SVD>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "calib/plane_fit.h"
#include "calib/transform.h"

namespace rigidcal {
namespace {

// A spread of the dots (RMS distance from their centroid) below this fraction of the dot radius
// means the touches coincide; a second singular value below this fraction of the first means they
// lie on a line. Either way there is no plane to speak of. The layout check below catches anything
// subtler, so these only choose the clearest message.
constexpr double kMinSpreadFraction = 0.01;
constexpr double kMinCollinearityRatio = 0.05;

// Checks the plane the estimators rely on; returns the reason it is degenerate, or empty.
std::string WhyPlaneDegenerate(const PlaneFit& plane, const Board& board, int n) {
  std::ostringstream why;
  const double spread_m = plane.singular_values[0] / std::sqrt(static_cast<double>(n));
  if (spread_m < kMinSpreadFraction * board.dot_radius_m) {
    why << "the " << n << " dot touches coincide (their RMS spread is " << spread_m * 1e3
        << " mm for dots " << board.dot_radius_m * 1e3 << " mm from the centre)";
  } else if (plane.singular_values[1] < kMinCollinearityRatio * plane.singular_values[0]) {
    why << "the dot touches are collinear (singular values " << plane.singular_values[0] * 1e3
        << " and " << plane.singular_values[1] * 1e3 << " mm): they do not span a plane";
  }
  return why.str();
}

// Fills the layout diagnostics and checks that every dot lies nearer its own board dot than any
// other, which is exactly when the touches can be matched to the board unambiguously: a reordered,
// mirrored or shifted touch sequence fails here. Returns the reason, or empty.
std::string CheckLayout(const BoardPoints& points, const Board& board,
                        const Eigen::Isometry3d& X_FW, BoardFrameSummary* summary) {
  const Eigen::Matrix3Xd p_WD_board = board.DotsInBoard();
  const Eigen::Matrix3Xd p_WD_measured = X_FW.inverse() * points.p_FD;
  const int n = board.dot_count();
  double sum_sq = 0, max_m = 0;
  std::string why;
  for (int i = 0; i < n; ++i) {
    const double own_m = (p_WD_measured.col(i) - p_WD_board.col(i)).norm();
    sum_sq += own_m * own_m;
    max_m = std::max(max_m, own_m);
    for (int j = 0; j < n && why.empty(); ++j) {
      const double other_m = (p_WD_measured.col(i) - p_WD_board.col(j)).norm();
      if (j != i && other_m < own_m) {
        std::ostringstream message;
        message << "the touches do not follow the board's dot order: touch " << i + 1 << " lies "
                << own_m * 1e3 << " mm from dot " << i + 1 << " but " << other_m * 1e3
                << " mm from dot " << j + 1;
        why = message.str();
      }
    }
  }
  summary->layout_rms_m = std::sqrt(sum_sq / n);
  summary->layout_max_m = max_m;
  return why;
}

// Common tail of both estimators: diagnostics of the point above and of the layout.
void Finish(const BoardPoints& points, const Board& board, const PlaneFit& plane,
            BoardFrameEstimate* estimate) {
  BoardFrameSummary& summary = estimate->summary;
  const Eigen::Vector3d z_FW = estimate->X_FW.linear().col(2);
  const double height_m = z_FW.dot(points.p_FAbove - estimate->X_FW.translation());
  summary.above_distance_m = std::abs((points.p_FAbove - plane.centroid).dot(plane.normal));
  std::ostringstream why;
  if (summary.above_distance_m < kMinAboveDistance_m) {
    why << "the point above the board is only " << summary.above_distance_m * 1e3
        << " mm from the dots' plane; it must be at least " << kMinAboveDistance_m * 1e3
        << " mm above it to tell which way the normal points";
  } else if (height_m < 0) {
    why << "the point above lies below the board as the dots orient it: the touches go round the "
           "board the wrong way (mirrored dot order)";
  } else {
    why << CheckLayout(points, board, estimate->X_FW, &summary);
  }
  summary.reason = why.str();
  summary.usable = summary.reason.empty();
}

}  // namespace

void CheckBoardPoints(const BoardPoints& points, const Board& board) {
  const std::string why_board = board.WhyInvalid();
  if (!why_board.empty()) throw std::invalid_argument("invalid board: " + why_board);
  if (points.p_FD.cols() != board.dot_count()) {
    std::ostringstream message;
    message << "the board has " << board.dot_count() << " dots but " << points.p_FD.cols()
            << " dot points were given";
    throw std::invalid_argument(message.str());
  }
  if (!points.p_FD.allFinite() || !points.p_FAbove.allFinite()) {
    throw std::invalid_argument("a board point is not finite");
  }
}

BoardFrameEstimate EstimateBoardFrameByDotOne(const BoardPoints& points, const Board& board) {
  CheckBoardPoints(points, board);
  const int n = board.dot_count();
  const PlaneFit plane = FitPlane(points.p_FD);
  BoardFrameEstimate estimate;
  estimate.summary.dots_used = n;
  estimate.summary.plane_rms_m = plane.rms_m;
  estimate.summary.singular_values_m = plane.singular_values;
  if (std::string why = WhyPlaneDegenerate(plane, board, n); !why.empty()) {
    estimate.summary.reason = why;
    return estimate;
  }
  const Eigen::Vector3d& c = plane.centroid;
  // Step 1.2-1.3: orient the normal towards the point above, then x towards dot 1. l is normalised
  // because p_1 - c need not be exactly perpendicular to u once the touches carry noise.
  const Eigen::Vector3d n_d = (points.p_FAbove - c).normalized();
  const Eigen::Vector3d u =
      plane.normal.dot(n_d) >= 0 ? plane.normal : Eigen::Vector3d(-plane.normal);
  const Eigen::Vector3d l = u.cross((points.p_FD.col(0) - c).normalized()).normalized();
  const Eigen::Vector3d f = l.cross(u);
  Eigen::Matrix3d R_FW;
  R_FW << f, l, u;  // Step 1.4: X_FW = [[f l u c], [0 0 0 1]].
  estimate.X_FW = MakeTransform(R_FW, c);
  Finish(points, board, plane, &estimate);
  return estimate;
}

BoardFrameEstimate EstimateBoardFrameByProcrustes(const BoardPoints& points, const Board& board) {
  CheckBoardPoints(points, board);
  const int n = board.dot_count();
  const PlaneFit plane = FitPlane(points.p_FD);
  BoardFrameEstimate estimate;
  estimate.summary.dots_used = n;
  estimate.summary.plane_rms_m = plane.rms_m;
  estimate.summary.singular_values_m = plane.singular_values;
  if (std::string why = WhyPlaneDegenerate(plane, board, n); !why.empty()) {
    estimate.summary.reason = why;
    return estimate;
  }
  // Kabsch: minimise sum_i |p_FD_i - (R_FW q_i + p_FW)|^2 over rotations. The board layout q_i is
  // centred (Board::WhyInvalid), so p_FW is the measured centroid.
  const Eigen::Matrix3Xd q_W = board.DotsInBoard();
  const Eigen::Vector3d q_mean = q_W.rowwise().mean();
  const Eigen::Matrix3d H =
      (q_W.colwise() - q_mean) * (points.p_FD.colwise() - plane.centroid).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d R_FW = svd.matrixV() * D * svd.matrixU().transpose();
  estimate.X_FW = MakeTransform(R_FW, plane.centroid - R_FW * q_mean);
  Finish(points, board, plane, &estimate);
  return estimate;
}

}  // namespace rigidcal
