#pragma once
// The ChArUco target of the practitioner's AX = XB baseline: a chessboard of
// squares_x x squares_y squares with an ArUco marker in every white square, as OpenCV 4.6's
// cv::aruco::CharucoBoard lays it out. Its frame T is OpenCV 4.6's board frame as its detector
// reports it (vision/test/charuco_detection_test.cc checks it on a drawn target): origin at the
// outer corner of the chessboard at the drawing's top left, x along the squares_x side (the
// drawing's right), y along the squares_y side (down the drawing), z into the print (away from
// the viewer). Chessboard corner k (OpenCV's charuco id) is interior corner
// (x, y) = (k mod (squares_x - 1), k div (squares_x - 1)) at ((x + 1) s, (y + 1) s, 0), s the
// square's side (OpenCV 4.6 charuco.cpp, CharucoBoard::create, "now fill chessboardCorners").
// Eigen only: the vision layer detects it, the simulator prints it, the calibration uses its
// geometry.

#include <Eigen/Core>
#include <string>

namespace rigidcal {

struct CharucoTarget {
  std::string aruco_dictionary = "DICT_5X5_100";  ///< OpenCV's predefined dictionary name.
  int squares_x = 8;                              ///< Squares along T's x.
  int squares_y = 6;                              ///< Squares along T's y.
  double square_length_m = 0.025;                 ///< Side of a chessboard square.
  double marker_length_m = 0.0185;                ///< Side of a marker's black square.

  /// Why the layout is unusable (fewer than 3 squares a side, lengths not positive or the marker
  /// not inside its square), or empty.
  std::string WhyInvalid() const;
  int corner_count() const { return (squares_x - 1) * (squares_y - 1); }
  /// The chessboard's outer size (x, y), metres.
  Eigen::Vector2d size_m() const {
    return {squares_x * square_length_m, squares_y * square_length_m};
  }
  /// The chessboard corners in T, column k is corner id k (3 x corner_count(), metres).
  Eigen::Matrix3Xd CornersInTarget() const;
};

}  // namespace rigidcal
