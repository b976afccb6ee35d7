#include "calib/charuco_target.h"

namespace rigidcal {

std::string CharucoTarget::WhyInvalid() const {
  if (squares_x < 3 || squares_y < 3) {
    return "a ChArUco target needs at least 3 x 3 squares (got " + std::to_string(squares_x) +
           " x " + std::to_string(squares_y) + ")";
  }
  if (!(square_length_m > 0)) return "square_length_m must be positive";
  if (!(marker_length_m > 0) || !(marker_length_m < square_length_m)) {
    return "marker_length_m must be positive and less than square_length_m";
  }
  return "";
}

Eigen::Matrix3Xd CharucoTarget::CornersInTarget() const {
  Eigen::Matrix3Xd p_TQ(3, corner_count());
  int k = 0;
  for (int y = 0; y < squares_y - 1; ++y) {
    for (int x = 0; x < squares_x - 1; ++x) {
      p_TQ.col(k++) << (x + 1) * square_length_m, (y + 1) * square_length_m, 0.0;
    }
  }
  return p_TQ;
}

}  // namespace rigidcal
