#include "calib/camera_registration.h"

namespace rigidcal {

BoardPoints BoardPointsInCamera(const Eigen::Isometry3d& X_CM, const Board& board) {
  // M is W on the board (board.h), so the board's layout in W is its layout in M.
  return {X_CM * board.DotsInBoard(), X_CM * board.AboveInBoard()};
}

BoardFrameEstimate EstimateBoardFrameInCamera(const Eigen::Isometry3d& X_CM, const Board& board) {
  return EstimateBoardFrameByDotOne(BoardPointsInCamera(X_CM, board), board);
}

Eigen::Isometry3d HandEyeFromBoard(const Eigen::Isometry3d& X_BkW, const Eigen::Isometry3d& X_BkK,
                                   const Eigen::Isometry3d& X_CW) {
  const Eigen::Isometry3d X_WK = X_BkW.inverse() * X_BkK;
  return X_WK.inverse() * X_CW.inverse();
}

}  // namespace rigidcal
