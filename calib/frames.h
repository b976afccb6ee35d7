#pragma once
// The frames of rigidcal, one letter each (../shared/method.md, "Frames"), in Drake's monogram
// notation: X_AB is the pose of frame B in frame A (it maps coordinates in B to coordinates in A),
// so p_AQ = X_AB * p_BQ and chains cancel adjacent letters, X_WC = X_WK * X_KC. R_AB is a rotation,
// p_AQ the position of point Q measured from A's origin, expressed in A.
//
//   W    the board (world) frame: origin at the dot centroid, z along the board normal towards the
//        robots and the camera, x from the centre towards dot 1.
//   B1   base frame of PSM1 (the frame its `measured_cp` is reported in; at its RCM).
//   B2   base frame of PSM2.
//   Bk   base frame of the ECM.
//   E1   PSM1 tool tip;  E2  PSM2 tool tip.
//   K    ECM tip.
//   A    tip of the touching adapter fitted to the endoscope (X_KA known from its design).
//   C    camera optical frame, OpenCV axes: x right, y down, z forward.
//   G    MuJoCo's camera frame: looks along -z with +y up (C is G rotated by pi about x).
//   M    ArUco marker frame (OpenCV's: origin at the marker centre, z out of the marker).
//
// Inside the code every transform is an Eigen::Isometry3d and every length is in metres, every
// angle in radians. Names carry the frames (X_BW, p_CQ) and, where not SI, the unit (error_mm).
//
// Arms are named as the dVRK names them: "PSM1", "PSM2", "ECM".

#include <array>
#include <string_view>

namespace rigidcal {

inline constexpr std::string_view kPsm1 = "PSM1";
inline constexpr std::string_view kPsm2 = "PSM2";
inline constexpr std::string_view kEcm = "ECM";
inline constexpr std::array<std::string_view, 3> kArmNames = {kPsm1, kPsm2, kEcm};

/// True for "PSM1", "PSM2" and "ECM".
constexpr bool IsKnownArm(std::string_view name) {
  for (auto known : kArmNames) {
    if (name == known) return true;
  }
  return false;
}

}  // namespace rigidcal
