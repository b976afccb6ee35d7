#include "calib/board.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

namespace rigidcal {

std::vector<double> Board::DefaultDotAngles() {
  std::vector<double> angles;
  for (int i = 0; i < 8; ++i) angles.push_back(i * std::numbers::pi / 4.0);
  return angles;
}

Eigen::Matrix3Xd Board::DotsInBoard() const {
  Eigen::Matrix3Xd p_WD(3, dot_count());
  for (int i = 0; i < dot_count(); ++i) {
    const double t = dot_angles_rad[static_cast<size_t>(i)];
    p_WD.col(i) << dot_radius_m * std::cos(t), dot_radius_m * std::sin(t), 0.0;
  }
  return p_WD;
}

const char* BoardPatternName(BoardPattern pattern) {
  return pattern == BoardPattern::kCharuco ? "charuco" : "aruco";
}

std::optional<BoardPattern> BoardPatternFromName(const std::string& name) {
  for (BoardPattern pattern : {BoardPattern::kAruco, BoardPattern::kCharuco}) {
    if (name == BoardPatternName(pattern)) return pattern;
  }
  return std::nullopt;
}

CharucoTarget Board::CharucoPatch() const {
  CharucoTarget patch;
  patch.aruco_dictionary = aruco_dictionary;
  patch.squares_x = patch.squares_y = charuco_squares;
  patch.square_length_m = marker_size_m / charuco_squares;
  patch.marker_length_m = charuco_marker_size_m;
  return patch;
}

Eigen::Isometry3d Board::X_MT() const {
  Eigen::Isometry3d X_MT = Eigen::Isometry3d::Identity();
  X_MT.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  X_MT.translation() = Eigen::Vector3d(-marker_size_m / 2, marker_size_m / 2, 0);
  return X_MT;
}

int ArucoDictionarySize(const std::string& name) {
  // OpenCV 4.6's PREDEFINED_DICTIONARY_NAME (aruco/dictionary.hpp) and their sizes.
  static const std::pair<const char*, int> kDictionaries[] = {
      {"DICT_4X4_50", 50},        {"DICT_4X4_100", 100},         {"DICT_4X4_250", 250},
      {"DICT_4X4_1000", 1000},    {"DICT_5X5_50", 50},           {"DICT_5X5_100", 100},
      {"DICT_5X5_250", 250},      {"DICT_5X5_1000", 1000},       {"DICT_6X6_50", 50},
      {"DICT_6X6_100", 100},      {"DICT_6X6_250", 250},         {"DICT_6X6_1000", 1000},
      {"DICT_7X7_50", 50},        {"DICT_7X7_100", 100},         {"DICT_7X7_250", 250},
      {"DICT_7X7_1000", 1000},    {"DICT_ARUCO_ORIGINAL", 1024}, {"DICT_APRILTAG_16h5", 30},
      {"DICT_APRILTAG_25h9", 35}, {"DICT_APRILTAG_36h10", 2320}, {"DICT_APRILTAG_36h11", 587}};
  for (const auto& [known, size] : kDictionaries) {
    if (name == known) return size;
  }
  return 0;
}

std::string Board::WhyInvalid() const {
  std::ostringstream why;
  const int dictionary_size = ArucoDictionarySize(aruco_dictionary);
  if (dictionary_size == 0) {
    why << "aruco_dictionary '" << aruco_dictionary
        << "' is not one of OpenCV's predefined dictionaries (e.g. DICT_4X4_50)";
  } else if (pattern == BoardPattern::kCharuco) {
    if (!(marker_size_m > 0) || !std::isfinite(marker_size_m)) {
      why << "marker_size_m = " << marker_size_m << " is not a positive length";
    } else if (const std::string patch = CharucoPatch().WhyInvalid(); !patch.empty()) {
      why << "the ChArUco patch (charuco_squares " << charuco_squares << ", charuco_marker_size_m "
          << charuco_marker_size_m << "): " << patch;
    } else if (const int markers = charuco_squares * charuco_squares / 2;
               markers > dictionary_size) {
      why << "the ChArUco patch has " << markers << " markers; " << aruco_dictionary << " has "
          << dictionary_size;
    }
  }
  if (!why.str().empty()) return why.str();
  if (pattern == BoardPattern::kAruco && (marker_id < 0 || marker_id >= dictionary_size)) {
    why << "marker_id " << marker_id << " is not in " << aruco_dictionary << " (ids 0.."
        << dictionary_size - 1 << ")";
  } else if (dot_count() < 3) {
    why << "the board has " << dot_count() << " dots; the method needs at least 3";
  } else if (!(dot_radius_m > 0) || !std::isfinite(dot_radius_m)) {
    why << "dot_radius_m = " << dot_radius_m << " is not a positive length";
  } else if (!(marker_size_m > 0) || !std::isfinite(marker_size_m)) {
    why << "marker_size_m = " << marker_size_m << " is not a positive length";
  } else if (!(above_height_m > 0) || !std::isfinite(above_height_m)) {
    why << "above_height_m = " << above_height_m << " is not a positive height";
  } else {
    const Eigen::Vector3d centroid = DotsInBoard().rowwise().mean();
    if (centroid.norm() > 1e-5 * dot_radius_m) {
      why << "the dots' centroid is " << centroid.norm() * 1e3
          << " mm from the centre; the method needs dots placed symmetrically about the centre";
    }
  }
  return why.str();
}

Eigen::Matrix<double, 3, 4> MarkerCornersInMarker(double marker_size_m) {
  const double h = marker_size_m / 2;
  Eigen::Matrix<double, 3, 4> p_MQ;
  p_MQ << -h, h, h, -h,  //
      h, h, -h, -h,      //
      0, 0, 0, 0;
  return p_MQ;
}

}  // namespace rigidcal
