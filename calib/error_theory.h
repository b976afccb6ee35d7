#pragma once
// The error a registration should have, predicted from the fiducial layout and the localisation
// error (../shared/facts.md, "Registration error theory"). A measured error far below these is a
// bug; one far above wastes information.

#include <Eigen/Core>

#include "calib/board.h"

namespace rigidcal {

/// Fitzpatrick, West, Maurer, "Predicting error in rigid-body point-based registration", IEEE TMI
/// 17(5), 1998, eq. 46: the RMS target registration error sqrt(<TRE^2(r)>) of a least-squares rigid
/// registration on N fiducials with isotropic localisation error,
///   <TRE^2(r)> = (<FLE^2> / N) (1 + (1/3) sum_k d_k^2 / f_k^2),
/// d_k the distance of the target r from principal axis k of the fiducial set and f_k^2 the
/// fiducials' mean squared distance from that axis.
///   fiducials    3 x N, metres, any frame F (N >= 3, not collinear)
///   fle_rms_m    sqrt(<FLE^2>), the 3-D RMS localisation error (sqrt(3) sigma for sigma per axis)
///   p_FTarget    the target, in F
/// Throws std::invalid_argument for fewer than 3 fiducials, collinear ones, or a negative FLE.
double PredictedTreRms(const Eigen::Matrix3Xd& fiducials, double fle_rms_m,
                       const Eigen::Vector3d& p_FTarget);

/// <FRE^2> = (1 - 2/N) <FLE^2>: the fiducial residual to expect (Fitzpatrick et al. eq. 10). It is
/// uncorrelated with TRE, so a small residual says nothing about accuracy.
double PredictedFreRms(int fiducial_count, double fle_rms_m);

/// The same prediction for the paper's construction (EstimateBoardFrameByDotOne), to first order in
/// the noise; this project's derivation, checked by Monte-Carlo in board_frame_test.cc. With p_i
/// the dots in W, N of them, isotropic noise sigma^2 = <FLE^2> / 3 per axis, the estimate's error
/// is dp = dt + dtheta x r with independent parts:
///   dt       the centroid's error, covariance sigma^2 / N I (the same as Procrustes);
///   theta_x, theta_y  the plane fit's tilt, covariance sigma^2 J (Q Q^T)^-1 J^T with Q the dots'
///            in-plane coordinates (2 x N) and J = [[0, 1], [-1, 0]] (the same as Procrustes);
///   theta_z  the in-plane rotation from dot 1 alone: (n_1 - mean n) . e_perp / |q_1|, variance
///            sigma^2 (1 - 1/N) / |q_1|^2, against sigma^2 / sum_i |q_i|^2 for Procrustes, so N - 1
///            times larger on a ring of equal radii.
/// So <TRE^2(r)> = 3 sigma^2 / N + trace(skew(r)^T Cov(dtheta) skew(r)). At the origin it equals
/// Fitzpatrick's; away from it, it is larger by sigma^2 (|q_1|^-2 (1 - 1/N) - (sum|q_i|^2)^-1) (x^2
/// + y^2).
///   p_WTarget  the target in the board frame W, metres.
double PredictedTreRmsDotOne(const Board& board, double fle_rms_m,
                             const Eigen::Vector3d& p_WTarget);

}  // namespace rigidcal
