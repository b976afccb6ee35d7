#pragma once
// The board frame in the camera from a marker pose (../shared/method.md, Step 2.3-2.4), and the
// camera's pose on the ECM from it (Step 3).

#include <Eigen/Geometry>

#include "calib/board.h"
#include "calib/board_frame.h"

namespace rigidcal {

/// Step 2.3: the dots (R cos t_i, R sin t_i, 0) and the point (0, 0, h) of the board, expressed in
/// the camera frame C through the (refined) marker pose X_CM. On a well-made board M is W.
BoardPoints BoardPointsInCamera(const Eigen::Isometry3d& X_CM, const Board& board);

/// Step 2.3-2.4: X_CW by Step 1's construction on the points BoardPointsInCamera generates. (With
/// the paper's construction this returns X_CM itself up to round-off; it is written as the paper
/// does so that a board whose marker is not at the centre can be added without changing callers.)
BoardFrameEstimate EstimateBoardFrameInCamera(const Eigen::Isometry3d& X_CM, const Board& board);

/// Step 3: the camera's pose on the ECM tip, X_KC = inverse(X_WK) * inverse(X_CW), where
/// X_WK = inverse(X_BkW) * X_BkK is the ECM tip in the board frame at the moment of the capture.
///   X_BkW  the board in the ECM's base (from the ECM's touches, Step 1)
///   X_BkK  the ECM's measured_cp when the image was captured
///   X_CW   the board in the camera (Step 2)
Eigen::Isometry3d HandEyeFromBoard(const Eigen::Isometry3d& X_BkW, const Eigen::Isometry3d& X_BkK,
                                   const Eigen::Isometry3d& X_CW);

/// The point the ECM records when its adapter touches a dot: p_BkA = X_BkK * p_KA (method.md
/// Step 1, "the ECM does this with the adapter tip").
inline Eigen::Vector3d AdapterTipInBase(const Eigen::Isometry3d& X_BkK,
                                        const Eigen::Isometry3d& X_KA) {
  return X_BkK * X_KA.translation();
}

}  // namespace rigidcal
