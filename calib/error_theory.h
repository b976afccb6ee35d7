#pragma once
// The error a registration should have, predicted from the fiducial layout and the localisation
// error (../shared/facts.md, "Registration error theory"). A measured error far below these is a
// bug; one far above wastes information.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/board.h"
#include "calib/camera_model.h"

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

/// The levels of an RGB-D camera's systematic errors (sim/camera_error.h's knobs, in SI units), as
/// the prediction below needs them. Every sigma is over units (or captures, for the drift): a
/// zero-mean Gaussian draw per unit, so the prediction is an expectation over units.
struct CameraErrorLevels {
  double depth_scale_bias = 0;          ///< Relative depth scale error (fixed, not drawn).
  double depth_drift_m = 0;             ///< Depth offset per capture, 1 sigma.
  double depth_ripple_m = 0;            ///< The correlated depth field's RMS.
  double depth_ripple_length_px = 200;  ///< Its Gaussian correlation length, colour pixels.
  double extrinsic_m = 0;               ///< Colour-to-depth translation error, 1 sigma per axis.
  double extrinsic_rad = 0;             ///< Its rotation error, 1 sigma per axis.
  double focal_px = 0;                  ///< fx and fy each off the nominal, 1 sigma.
  double principal_px = 0;              ///< cx and cy each off the nominal, 1 sigma.
  double k1 = 0;                        ///< Radial distortion the nominal camera lacks, 1 sigma.
};

/// The mean-square error each source adds to the depth-plane camera registration's board points,
/// m^2 (the expectation over units of the mean over the board centre and dots of |error|^2), and
/// the RMS of their sum, m.
struct CameraPlaneErrorPrediction {
  double bias_m2 = 0, drift_m2 = 0, ripple_m2 = 0, extrinsic_m2 = 0, intrinsics_m2 = 0;
  double rms_m = 0;
};

/// The error of the paper's camera registration (method.md Step 2: the colour marker pose aligned
/// on the depth plane, vision/depth_alignment.h) that a camera unit's systematic errors cause, to
/// first order in each; this project's derivation, checked against the fast mode's sensor model
/// over many drawn units in sim/test/camera_error_test.cc. The registration's error is a small
/// rigid motion of the board frame: its centre moves by dc and the frame turns by dtheta, so board
/// point q (in the board plane, from the centre) moves by dc + dtheta x q, and since the points'
/// centroid is the centre, the mean over the board points of |error|^2 is
/// |dc|^2 + mean_j |dtheta x q_j|^2 (no cross term). The alignment puts the centre where the
/// colour ray r meets the depth plane, takes the plane's normal n as the frame's z and keeps the
/// colour pose's x projected onto it (so the frame's turn about n is the colour pose's). With c
/// the marker centre in C, r = c / |c| and M2 the board points' in-plane second moment (mean of
/// q q^T):
///   depth scale bias b  every depth point scales by 1 + b about the camera: the plane moves, its
///                       normal stays, dc = b c; (b |c|)^2 (fixed, the error's mean part).
///   depth drift d, and  a depth offset field dz(u) moves each point along its ray, by dz r_u /
///   ripple rho(u)       r_u.z, so the plane offset along n by h = dz (n . r_u) / r_u.z; the fit
///                       (least squares over the board region, uniform on the board disc like the
///                       fast mode's samples, in-plane coordinates q) gives an offset a and a
///                       gradient g at the centre, linear in h: (a, g) = W h. The centre moves
///                       along r by a / (n . r), the normal tilts by g, the dots move along n by
///                       g . q: a^2 / (n . r)^2 + g^T M2 g. For the drift (one value over the
///                       image) h = d (n . r_u) / r_u.z exactly; for the ripple (Gaussian field
///                       of covariance rho^2 exp(-|du|^2 / 2 L^2) over units, L in pixels)
///                       E[(a, g)(a, g)^T] = W diag(h_1) K diag(h_1) W^T, K the covariance at the
///                       samples' pixels: a quadratic form, no approximation beyond first order.
///   colour-to-depth     the depth cloud moves rigidly, p -> p + omega x p + t: the plane to
///   extrinsic           n' = n + omega x n, offset + n . t (omega's part cancels for points on
///   (t, omega)          the plane). The ray meets it at dlambda = (n . t - omega . (n x c)) /
///                       (n . r) along r, and the frame turns by omega's in-plane part, the x
///                       axis staying the colour pose's. Over units with sigma_t, sigma_w per
///                       axis: (sigma_t^2 + sigma_w^2 |n x c|^2) / (n . r)^2 + sigma_w^2 tr(M2).
///   intrinsics          the pixels come from the true camera and the pipeline back-projects them
///   (fx, fy, cx, cy,    with the nominal one at the true depth: colour and depth alike see the
///   k1)                 scene through Phi(p) = z g(p / z), g the nominal back-projection of the
///                       true projection (z unchanged). The colour pose's centre moves by the
///                       mean of its four corners' Phi(p) - p (for a principal point off by dcx:
///                       z dcx / fx across the ray; for a focal off by dfx: x dfx / fx, the
///                       centre's lateral offset x scaled; under k1 also Phi's curvature across
///                       the marker); the depth plane is fitted to Phi(board region) as above
///                       (offset and gradient from the normal moves n . (Phi(p) - p)), and the
///                       ray meets it. The colour pose turns about n by what a weak-perspective
///                       pose solver makes of the marker's image stretched by g's derivative: 4
///                       linear equations (the image of the board axes) in a scale and a turn.
///                       Each of the five parameters' response by finite differences at its own
///                       sigma (each nearly linear there), summed over the independent draws.
/// Left out, and smaller: the white depth noise's fit over the region's tens of thousands of
/// points (under 0.02 mm), the colour corners' own error (its in-plane turn, about 0.01 mm at the
/// dots in the fast mode's model), second-order products of the sources. The rendered mode's
/// edge fattening has no step inside the board region to act on, so it is no term here.
///   board           the board: its dots and their radius
///   camera          the nominal colour intrinsics (camera.yaml's; distortion ignored)
///   X_CW            the board frame in the camera at the capture (the marker at its centre)
///   region_radius_m the alignment's board region about the marker centre (dots' radius plus margin)
/// Throws std::invalid_argument for an invalid board or camera, a board behind the camera or seen
/// edge-on, a region radius not positive or a negative level.
CameraPlaneErrorPrediction PredictedDepthPlaneCameraError(const Board& board,
                                                          const CameraIntrinsics& camera,
                                                          const Eigen::Isometry3d& X_CW,
                                                          double region_radius_m,
                                                          const CameraErrorLevels& levels);

}  // namespace rigidcal
