#pragma once
// The MuJoCo world (MJCF), generated from the project's own models, never kept by hand: the board
// with its ArUco marker (a texture made with OpenCV), dots, the ring, the ChArUco target and the
// table, the arms from
// their URDF (urdf_arm.h) at their base placements, the D435 on its mount on the endoscope, the
// touching adapter, and the coloured marker on PSM1's tip. MuJoCo's world frame is the board frame
// W.
//
// Names in the model: joints "<ARM>/<joint>_joint", sites "<ARM>/tip" (the tip frame E or K),
// "ECM/adapter_tip" (A), the camera "d435" (frame G = C rotated by pi about x; or the stereo
// endoscope's two eyes, kStereoLeftCameraName and kStereoRightCameraName), the mocap bodies
// "ring" and "charuco_target" (the ChArUco target of the practitioner's AX = XB baseline).

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/urdf_arm.h"

namespace rigidcal::sim {

inline constexpr const char* kCameraName = "d435";
/// The stereo endoscope's eyes (camera.model stereo_endoscope), in place of "d435": the left is
/// the camera frame C (G = C rotated by pi about x), the right at +camera.baseline_m along C's x.
inline constexpr const char* kStereoLeftCameraName = "endoscope_left";
inline constexpr const char* kStereoRightCameraName = "endoscope_right";
inline constexpr const char* kRingBody = "ring";
inline constexpr const char* kMarkerTextureFile = "aruco_marker.png";
/// The ChArUco target: a mocap body, a plate kCharucoThickness_m thick whose top face
/// carries kCharucoTextureFile (CharucoTexturePng), the chessboard with a white margin of half a
/// square all round. Hidden under the table until the simulator places it.
inline constexpr const char* kCharucoBody = "charuco_target";
inline constexpr const char* kCharucoTextureFile = "charuco_target.png";
inline constexpr double kCharucoThickness_m = 0.003;
/// Texture pixels per chessboard square: 8 per millimetre for 25 mm squares, 3 times finer than
/// the D435 samples the target at 0.37 m (0.4 mm per pixel), so the print is never the limit.
inline constexpr int kCharucoTexturePxPerSquare = 200;
/// The board's top, the marker's and the ring's resting surface are W's x-y plane: the board is
/// four boxes around the marker's square, which fills the hole flush, so that no two faces overlap
/// in depth anywhere the camera looks (no coplanar faces for the renderer to decide between, and
/// no step between the print and the board for a plane fitted around the marker or the ring: with
/// the board's top 50 um below the marker, as before, that fit came out 0.04 to 0.05 mm low,
/// docs/benchmarks.md "The zero-noise floor"). Only the dots are printed on top, this thick; the
/// camera never measures them (it generates the dots from the marker), and they cover 0.2 % of the
/// board region the depth plane is fitted to.
inline constexpr double kPrintThickness_m = 5e-5;
/// Near and far clipping planes (metres); the depth buffer's linearisation depends on them.
inline constexpr double kNearClip_m = 0.01;
inline constexpr double kFarClip_m = 5.0;

/// What the MJCF needs that the configuration does not hold: the arms as they truly are.
struct CellTruthGeometry {
  std::map<std::string, UrdfArm> arms;            ///< The true arms (perturbed), from URDF.
  std::map<std::string, Eigen::Isometry3d> X_WB;  ///< Their true base placements.
  Eigen::Isometry3d X_KA = Eigen::Isometry3d::Identity();  ///< The true adapter tip.
  /// The stereo endoscope's true right eye in the left's frame C (sim/stereo_camera.h's
  /// TrueRightEyeInLeft); unused for the D435.
  Eigen::Isometry3d X_CR = Eigen::Isometry3d::Identity();
};

/// The MJCF text of the cell. It names kMarkerTextureFile, to be given to LoadModelFromXml with the
/// bytes of MarkerTexturePng.
std::string CellMjcf(const CellConfig& cell, const CameraConfig& camera,
                     const CellTruthGeometry& truth);

/// The ArUco marker of `board` as a PNG image (cv::aruco::drawMarker), 100 pixels per marker cell;
/// with the ChArUco pattern its patch (vision::CharucoTargetImage, no margin,
/// kCharucoTexturePxPerSquare a square). Throws std::invalid_argument for an unknown dictionary
/// name.
std::vector<std::uint8_t> MarkerTexturePng(const Board& board);

/// The ChArUco target's print as a PNG (OpenCV 4.6 CharucoBoard::draw through
/// vision::CharucoTargetImage), kCharucoTexturePxPerSquare a square and half a square of white
/// margin. Throws std::invalid_argument for an invalid target or unknown dictionary.
std::vector<std::uint8_t> CharucoTexturePng(const CharucoTarget& target);

/// Where the plate's body (its centre, kCharucoThickness_m / 2 under the printed face) is in W when
/// its frame T is at X_WT.
Eigen::Isometry3d CharucoBodyPose(const CharucoTarget& target, const Eigen::Isometry3d& X_WT);

/// OpenCV's predefined dictionary number of a name such as "DICT_4X4_50"; throws
/// std::invalid_argument for an unknown name.
int ArucoDictionaryId(const std::string& name);

/// The joint's name in the model.
std::string MjcfJointName(const std::string& arm, const std::string& urdf_joint);

}  // namespace rigidcal::sim
