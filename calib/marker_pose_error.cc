#include "calib/marker_pose_error.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

#include "calib/camera_registration.h"
#include "calib/transform.h"

namespace rigidcal {

namespace {

// sigma^2 (J^T J)^-1, checked (see MarkerPoseErrorFromJacobian).
Eigen::Matrix<double, 6, 6> PoseCovariance(const Eigen::Matrix<double, Eigen::Dynamic, 6>& J,
                                           double sigma_px, const std::string& who) {
  if (!(std::isfinite(sigma_px) && sigma_px >= 0))
    throw std::invalid_argument(who + ": sigma_px must be finite and >= 0");
  if (!J.allFinite())
    throw std::invalid_argument(who + ": the projections' Jacobian is not finite");
  // The weakest direction is the tilt, whose information against the shift's falls as s^4 / Z^2
  // (radians and metres): 5e-7 for a 15 mm square face-on at 0.12 m (f = 1035 px). Below 1e-12,
  // beyond about 80 m for that square, the corners do not determine the pose.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> information(J.transpose() * J);
  const Eigen::Matrix<double, 6, 1>& lambda = information.eigenvalues();
  if (!(lambda(0) > 1e-12 * lambda(5)))
    throw std::invalid_argument(who +
                                ": the corners do not determine the pose (the marker too far "
                                "for its size)");
  return sigma_px * sigma_px * information.eigenvectors() * lambda.cwiseInverse().asDiagonal() *
         information.eigenvectors().transpose();
}

}  // namespace

MarkerPosePrediction MarkerPoseErrorFromJacobian(const Eigen::Matrix<double, Eigen::Dynamic, 6>& J,
                                                 const Eigen::Isometry3d& X_CM, const Board& board,
                                                 double sigma_px, const std::string& who) {
  const Eigen::Matrix<double, 6, 6> covariance = PoseCovariance(J, sigma_px, who);
  MarkerPosePrediction prediction;
  prediction.centre_m = std::sqrt(covariance.block<3, 3>(3, 3).trace());
  prediction.rotation_rad = std::sqrt(covariance.block<3, 3>(0, 0).trace());
  // The generated points move with the pose: dp = dtheta x (R p_M) + dt = A (dtheta; dt).
  const Eigen::Vector3d t = X_CM.translation();
  const BoardPoints points = BoardPointsInCamera(X_CM, board);
  const int dots = board.dot_count();
  double squared = 0;
  for (int i = 0; i <= dots; ++i) {
    const Eigen::Vector3d p_C = i < dots ? Eigen::Vector3d(points.p_FD.col(i)) : points.p_FAbove;
    Eigen::Matrix<double, 3, 6> A;
    A << -Skew(p_C - t), Eigen::Matrix3d::Identity();
    squared += (A * covariance * A.transpose()).trace();
  }
  prediction.dots_m = std::sqrt(squared / (dots + 1));
  return prediction;
}

namespace {

// The 8 x 6 Jacobian of the four corners' projections in the pose's parameters (the header's).
Eigen::Matrix<double, 8, 6> MonocularPoseJacobian(const Eigen::Isometry3d& X_CM,
                                                  const CameraIntrinsics& camera,
                                                  const Board& board, const std::string& who) {
  const std::string why_camera = camera.WhyInvalid();
  if (!why_camera.empty()) throw std::invalid_argument(who + ": camera: " + why_camera);
  const std::string why_board = board.WhyInvalid();
  if (!why_board.empty()) throw std::invalid_argument(who + ": board: " + why_board);
  const Eigen::Matrix<double, 3, 4> p_MQ = MarkerCornersInMarker(board.marker_size_m);
  const Eigen::Matrix3d R = X_CM.linear();
  const Eigen::Vector3d t = X_CM.translation();
  for (int k = 0; k < 4; ++k) {
    if (!((R * p_MQ.col(k) + t).z() > 0))
      throw std::invalid_argument(who + ": a marker corner is behind the camera");
  }
  // The projections' Jacobian in (dtheta, dt) by central differences: the projection is smooth
  // and closed-form, the camera's distortion included. A step of 1e-5 (radians, metres; 0.1 px at
  // f = 1000 px and 0.1 m) leaves a truncation of (1e-5 / 0.1 m)^2 = 1e-8 relative and a
  // round-off of 1e-16 x 1000 px / 1e-5: both far below what the weakly determined tilt needs of
  // J.
  auto project = [&](const Eigen::Matrix<double, 6, 1>& xi) {
    const double angle = xi.head<3>().norm();
    const Eigen::Matrix3d turn =
        angle > 0 ? Eigen::AngleAxisd(angle, xi.head<3>() / angle).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
    Eigen::Matrix<double, 8, 1> u;
    for (int k = 0; k < 4; ++k)
      u.segment<2>(2 * k) = ProjectToPixel(camera, turn * R * p_MQ.col(k) + t + xi.tail<3>());
    return u;
  };
  constexpr double h = 1e-5;
  Eigen::Matrix<double, 8, 6> J;
  for (int j = 0; j < 6; ++j) {
    Eigen::Matrix<double, 6, 1> step = Eigen::Matrix<double, 6, 1>::Zero();
    step(j) = h;
    J.col(j) = (project(step) - project(-step)) / (2 * h);
  }
  return J;
}

}  // namespace

MarkerPosePrediction PredictMonocularMarkerError(const Eigen::Isometry3d& X_CM,
                                                 const CameraIntrinsics& camera, const Board& board,
                                                 double sigma_px) {
  const std::string who = "PredictMonocularMarkerError";
  return MarkerPoseErrorFromJacobian(MonocularPoseJacobian(X_CM, camera, board, who), X_CM, board,
                                     sigma_px, who);
}

double PredictMirrorTiltChance(const Eigen::Isometry3d& X_CM, const CameraIntrinsics& camera,
                               const Board& board, double sigma_px) {
  const std::string who = "PredictMirrorTiltChance";
  if (!(std::isfinite(sigma_px) && sigma_px > 0))
    throw std::invalid_argument(who + ": sigma_px must be finite and > 0");
  const Eigen::Matrix<double, 6, 6> covariance =
      PoseCovariance(MonocularPoseJacobian(X_CM, camera, board, who), sigma_px, who);
  const Eigen::Vector3d v = -X_CM.translation().normalized();  // marker centre to camera
  const Eigen::Vector3d n = X_CM.linear().col(2);
  const Eigen::Vector3d axis = n.cross(v);  // a turn about it brings n towards v
  if (!(axis.norm() > 1e-12)) return 0.5;   // face-on: either tilt
  const double angle = std::atan2(axis.norm(), n.dot(v));
  const Eigen::Vector3d u = axis.normalized();
  const double sigma_rad = std::sqrt(u.dot(covariance.block<3, 3>(0, 0) * u));
  // Phi(-x) = erfc(x / sqrt(2)) / 2.
  return 0.5 * std::erfc(angle / sigma_rad / std::sqrt(2.0));
}

MarkerPosePrediction PropagatePixelErrorToBoard(
    const Eigen::VectorXd& coordinates,
    const std::function<Eigen::Isometry3d(const Eigen::VectorXd&)>& estimate, const Board& board,
    double sigma_px) {
  const Eigen::Isometry3d at = estimate(coordinates);
  const int dots = board.dot_count();
  const int outputs = 6 + 3 * (dots + 1);
  // The outputs: the centre, the rotation off the nominal estimate, the generated points.
  auto evaluate = [&](const Eigen::VectorXd& c) {
    const Eigen::Isometry3d X_CM = estimate(c);
    Eigen::VectorXd y(outputs);
    y.head<3>() = X_CM.translation();
    const Eigen::AngleAxisd turn(X_CM.linear() * at.linear().transpose());
    y.segment<3>(3) = turn.angle() * turn.axis();
    const BoardPoints points = BoardPointsInCamera(X_CM, board);
    for (int i = 0; i < dots; ++i) y.segment<3>(6 + 3 * i) = points.p_FD.col(i);
    y.segment<3>(6 + 3 * dots) = points.p_FAbove;
    return y;
  };
  // Central differences: the estimators are smooth in the coordinates; 1e-4 px leaves truncation
  // (h^2 times the third derivative) and round-off (1e-16 / 1e-4 of the 0.1 m outputs) far below
  // the digits a prediction needs.
  constexpr double h = 1e-4;
  Eigen::MatrixXd J(outputs, coordinates.size());
  for (Eigen::Index k = 0; k < coordinates.size(); ++k) {
    Eigen::VectorXd plus = coordinates, minus = coordinates;
    plus[k] += h;
    minus[k] -= h;
    J.col(k) = (evaluate(plus) - evaluate(minus)) / (2 * h);
  }
  const Eigen::MatrixXd covariance = sigma_px * sigma_px * J * J.transpose();
  MarkerPosePrediction prediction;
  prediction.centre_m = std::sqrt(covariance.block<3, 3>(0, 0).trace());
  prediction.rotation_rad = std::sqrt(covariance.block<3, 3>(3, 3).trace());
  double points = 0;
  for (int i = 0; i <= dots; ++i) points += covariance.block<3, 3>(6 + 3 * i, 6 + 3 * i).trace();
  prediction.dots_m = std::sqrt(points / (dots + 1));
  return prediction;
}

}  // namespace rigidcal
