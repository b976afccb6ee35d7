#include "calib/board.h"

#include <cmath>
#include <numbers>
#include <sstream>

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

std::string Board::WhyInvalid() const {
  std::ostringstream why;
  if (dot_count() < 3) {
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

}  // namespace rigidcal
