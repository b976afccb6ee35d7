#pragma once
// A STAND-IN for real captures: an RGB-D pair of the calibration board rendered by plain projective
// geometry (no MuJoCo, no OpenGL), so that the image pipeline is tested on images it did not render
// itself. The board is a flat square in W's x-y plane (centred at W's origin, z towards the camera):
// white, with the ArUco marker of cv::aruco::drawMarker at the centre (marker x = W x, marker y =
// W y, so M = W) and black discs at the dots. For each pixel the generator intersects its viewing
// ray (calib's camera model, distortion included) with the board plane:
//   colour: the texture sampled there (bilinear), `supersampling`^2 rays per pixel averaged
//           (cv::INTER_AREA), a uniform background off the board;
//   depth:  z along the optical axis of the pixel centre's ray, optionally scaled (bias) and with
//           Gaussian noise of the D435 model, rounded to 1 mm (16UC1), 0 off the board or out of
//           the sensor's range.
// What it does not model: lens blur, sensor noise in colour, the D435's spatially correlated depth
// noise, mixed pixels at depth edges, lighting. Reusable by the harness (rigidcal::vision_testing).

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>

#include "calib/board.h"
#include "calib/camera_model.h"
#include "calib/stereo_marker.h"
#include "vision/depth_points.h"
#include "vision/images.h"

namespace rigidcal::vision::testing {

struct SyntheticBoardOptions {
  double board_size_m = 0.16;          ///< Side of the square board.
  double texture_resolution_m = 1e-4;  ///< Texture pixel (0.1 mm; a 30 mm marker is 300 px).
  double dot_disc_radius_m = 0.003;    ///< Printed dots' radius.
  cv::Vec3b board_rgb{255, 255, 255};
  cv::Vec3b background_rgb{40, 90, 150};  ///< Not grey, so that a channel swap shows.
  int supersampling = 3;                  ///< Rays per pixel along each axis for the colour image.
  /// The marker drawn: id and dictionary; negative / empty means the board's own. No marker at all
  /// when draw_marker is false.
  int drawn_marker_id = -1;
  std::string drawn_dictionary;
  bool draw_marker = true;
  /// Depth range of the sensor: D435 minimum range f B / 126 = 0.25 m at 1280 x 720 (facts.md).
  double depth_min_m = 0.25, depth_max_m = 3.0;
  double depth_scale = 1.0;  ///< Multiplies the true depth (the D435's scale bias).
  bool depth_noise = false;  ///< Gaussian noise of `noise` (before quantisation).
  DepthNoiseModel noise;
  unsigned seed = 1;  ///< For the depth noise.
};

/// The D435 colour camera at 1280 x 720 with fx = fy = 920 px (facts.md), principal point at the
/// image centre, no distortion.
CameraIntrinsics D435ColourCamera();

/// The board texture (CV_8UC3, RGB): row r, column c is the board point
///   x = (c - (N - 1) / 2) res,  y = ((N - 1) / 2 - r) res,   N = board_size / res.
cv::Mat MakeBoardTexture(const Board& board, const SyntheticBoardOptions& options);

/// The camera pose X_CW looking at W's point `p_WTarget` from `distance_m` away, its optical axis
/// tilted by `tilt_rad` from W's -z (0: looking straight down at the board) towards azimuth
/// `azimuth_rad` about W's z, and rolled by `roll_rad` about the optical axis.
Eigen::Isometry3d CameraLookingAtBoard(double distance_m, double tilt_rad, double azimuth_rad,
                                       double roll_rad,
                                       const Eigen::Vector3d& p_WTarget = Eigen::Vector3d::Zero());

/// Renders the RGB-D pair the camera `camera` at X_CW sees (see the file comment).
RgbdImages RenderBoard(const Board& board, const CameraIntrinsics& camera,
                       const Eigen::Isometry3d& X_CW, const SyntheticBoardOptions& options = {});

/// The rectified pair `stereo` sees the board at X_CW (C the left eye): each eye rendered as
/// RenderBoard does, the right eye the left moved by the baseline along its x, with the right's
/// cx. Colour images only (CV_8UC3, RGB).
struct StereoPairImages {
  cv::Mat left_rgb8, right_rgb8;
};
StereoPairImages RenderStereoBoard(const Board& board, const RectifiedStereo& stereo,
                                   const Eigen::Isometry3d& X_CW,
                                   const SyntheticBoardOptions& options = {});

}  // namespace rigidcal::vision::testing
