#pragma once
// The calibration board (../shared/method.md, "The cell"): an ArUco marker at the centre and n >= 3
// reference dots on a circle of radius R around it, placed so that their centroid is the centre;
// the marker's x axis points at dot 1. The board frame W has its origin at the dot centroid, z
// along the board normal and x towards dot 1, so the marker frame M coincides with W on a well-made
// board.
//
// The centre carries one of two patterns (`pattern`): the paper's single ArUco marker, or a
// ChArUco patch of the same outer side, charuco_squares x charuco_squares chessboard squares with
// a marker of the board's dictionary in every white one (OpenCV 4.6's CharucoBoard, ids from 0).
// The patch is for the stereo endoscope's corner triangulation (calib/stereo_target.h): its
// chessboard saddles are many and have no outline to fit. Its frame M is the single marker's:
// origin at the patch's centre, x to the print's right (towards dot 1), y up it, z out of the
// board.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "calib/charuco_target.h"

namespace rigidcal {

enum class BoardPattern { kAruco, kCharuco };

/// "aruco" and "charuco", the names the configuration and dataset files use.
const char* BoardPatternName(BoardPattern pattern);
/// The pattern named `name`, or nothing for another name.
std::optional<BoardPattern> BoardPatternFromName(const std::string& name);

struct Board {
  std::string aruco_dictionary = "DICT_4X4_50";  ///< OpenCV's name of the marker dictionary.
  int marker_id = 0;
  double marker_size_m = 0.03;  ///< Side of the marker's black square.
  double dot_radius_m = 0.05;   ///< R, the dots' distance from the centre.
  std::vector<double> dot_angles_rad = DefaultDotAngles();  ///< Angle of dot i about W's z from x.
  double above_height_m = 0.03;  ///< Height of the generated point above the board (Step 2.3).
  BoardPattern pattern = BoardPattern::kAruco;  ///< What the centre carries (the header).
  /// With the ChArUco pattern: squares a side of the patch (of side marker_size_m), and the side
  /// of each square's marker. marker_id is then unused (the patch's markers are ids 0, 1, ...).
  int charuco_squares = 6;
  double charuco_marker_size_m = 0.00375;

  /// 8 dots every 45 degrees, dot 1 at angle 0.
  static std::vector<double> DefaultDotAngles();

  int dot_count() const { return static_cast<int>(dot_angles_rad.size()); }

  /// The dots in W, one column per dot (dot i in column i - 1): (R cos t_i, R sin t_i, 0), metres.
  Eigen::Matrix3Xd DotsInBoard() const;

  /// The point above the board in W, (0, 0, above_height_m).
  Eigen::Vector3d AboveInBoard() const { return {0, 0, above_height_m}; }

  /// The ChArUco patch as a target (calib/charuco_target.h), with the ChArUco pattern.
  CharucoTarget CharucoPatch() const;
  /// The patch's frame T in M: T's origin at the patch's top-left outer corner as printed
  /// (-s/2, +s/2, 0), its y down the print and z into it.
  Eigen::Isometry3d X_MT() const;

  /// Why this board cannot be calibrated with, or empty if it can: a dictionary that is not one of
  /// OpenCV's predefined ones or a marker_id outside it (a patch with more markers than it has),
  /// a patch of fewer than 3 squares a side or whose markers do not fit their squares, fewer than
  /// 3 dots, a radius,
  /// marker size or height that is not positive, or a layout whose centroid is not the centre
  /// (within 1e-5 R, 0.5 um for R = 50 mm, which admits angles written to 6 decimals; the
  /// method assumes a symmetric layout).
  std::string WhyInvalid() const;
};

/// The number of markers of OpenCV's predefined ArUco dictionary `name` (e.g. 50 for
/// "DICT_4X4_50", 1024 for "DICT_ARUCO_ORIGINAL"), or 0 when there is no such dictionary.
int ArucoDictionarySize(const std::string& name);

/// The corners of a marker of side `marker_size_m` in M (metres, 3 x 4), in OpenCV's order: M's
/// origin at the marker centre, x to the right of the printed marker, y up, z out of it towards
/// the viewer, and corner k at
///   0 (-s/2, +s/2, 0)  1 (+s/2, +s/2, 0)  2 (+s/2, -s/2, 0)  3 (-s/2, -s/2, 0),
/// top-left, top-right, bottom-right, bottom-left as printed.
Eigen::Matrix<double, 3, 4> MarkerCornersInMarker(double marker_size_m);

}  // namespace rigidcal
