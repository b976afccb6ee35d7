#include "vision/test/synthetic_rgbd.h"

#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>

#include "vision/aruco_detection.h"
#include "vision/charuco_detection.h"

namespace rigidcal::vision::testing {
namespace {

int TexturePixels(const SyntheticBoardOptions& options) {
  return static_cast<int>(std::lround(options.board_size_m / options.texture_resolution_m));
}

// Where the ray through `pixel` meets the board plane z_W = 0: the point in W, and its depth along
// C's optical axis. False when the ray does not hit the plane in front of the camera.
bool RayOnBoard(const CameraIntrinsics& camera, const Eigen::Isometry3d& X_WC,
                const Eigen::Vector2d& pixel, Eigen::Vector3d& p_WQ, double& z_C) {
  const Eigen::Vector3d ray_C = BackProjectPixel(camera, pixel, 1.0);  // z = 1
  const Eigen::Vector3d ray_W = X_WC.linear() * ray_C;
  const Eigen::Vector3d& p_WCo = X_WC.translation();
  if (std::abs(ray_W.z()) < 1e-12) return false;
  const double t = -p_WCo.z() / ray_W.z();
  if (!(t > 0)) return false;
  p_WQ = p_WCo + t * ray_W;
  z_C = t;  // ray_C.z() == 1
  return true;
}

}  // namespace

CameraIntrinsics D435ColourCamera() {
  CameraIntrinsics camera;
  camera.camera_name = "d435_colour_synthetic";
  camera.width = 1280;
  camera.height = 720;
  camera.fx = camera.fy = 920;
  camera.cx = (camera.width - 1) / 2.0;
  camera.cy = (camera.height - 1) / 2.0;
  return camera;
}

cv::Mat MakeBoardTexture(const Board& board, const SyntheticBoardOptions& options) {
  const int n = TexturePixels(options);
  const double res = options.texture_resolution_m;
  cv::Mat texture(n, n, CV_8UC3,
                  cv::Scalar(options.board_rgb[0], options.board_rgb[1], options.board_rgb[2]));
  const double centre = (n - 1) / 2.0;
  auto pixel_of = [&](double x_m, double y_m) {
    return cv::Point2d(centre + x_m / res, centre - y_m / res);
  };
  const Eigen::Matrix3Xd p_WDots = board.DotsInBoard();
  for (const Eigen::Vector3d& p_WD : p_WDots.colwise()) {
    const cv::Point2d c = pixel_of(p_WD.x(), p_WD.y());
    constexpr int kShift = 4;
    cv::circle(texture, cv::Point(int(std::lround(c.x * 16)), int(std::lround(c.y * 16))),
               int(std::lround(options.dot_disc_radius_m / res * 16)), cv::Scalar(0, 0, 0),
               cv::FILLED, cv::LINE_AA, kShift);
  }
  if (options.draw_marker) {
    const std::string dictionary =
        options.drawn_dictionary.empty() ? board.aruco_dictionary : options.drawn_dictionary;
    const int id = options.drawn_marker_id < 0 ? board.marker_id : options.drawn_marker_id;
    const int side = static_cast<int>(std::lround(board.marker_size_m / res));
    if ((n - side) % 2 != 0) {
      throw std::invalid_argument(
          "MakeBoardTexture: board and marker sides in texture pixels must "
          "have the same parity, so that the marker is centred exactly");
    }
    cv::Mat marker_rgb;
    if (board.pattern == BoardPattern::kCharuco) {
      // The patch, as the simulator prints it (sim/mjcf.h): no margin, T's origin at its top left.
      if (side % board.charuco_squares != 0)
        throw std::invalid_argument("MakeBoardTexture: the patch's squares must be whole pixels");
      marker_rgb = CharucoTargetImage(board.CharucoPatch(), side / board.charuco_squares, 0);
    } else {
      cv::Mat marker;
      cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(ArucoDictionaryId(dictionary)), id,
                            side, marker, 1);
      cv::cvtColor(marker, marker_rgb, cv::COLOR_GRAY2RGB);
    }
    // Marker columns c0 .. c0 + side - 1 centred on (n - 1) / 2: c0 = (n - side) / 2.
    const int first = (n - side) / 2;
    marker_rgb.copyTo(texture(cv::Rect(first, first, side, side)));
  }
  return texture;
}

Eigen::Isometry3d CameraLookingAtBoard(double distance_m, double tilt_rad, double azimuth_rad,
                                       double roll_rad, const Eigen::Vector3d& p_WTarget) {
  const Eigen::Vector3d away(std::sin(tilt_rad) * std::cos(azimuth_rad),
                             std::sin(tilt_rad) * std::sin(azimuth_rad), std::cos(tilt_rad));
  const Eigen::Vector3d p_WCo = p_WTarget + distance_m * away;
  const Eigen::Vector3d z_C = -away;  // optical axis, towards the target
  // x_C horizontal in W (perpendicular to z_W and z_C) where it can be, then the roll.
  Eigen::Vector3d x_C = Eigen::Vector3d::UnitZ().cross(z_C);
  if (x_C.norm() < 1e-9) x_C = Eigen::Vector3d::UnitX();
  x_C.normalize();
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = x_C;
  R_WC.col(1) = z_C.cross(x_C);
  R_WC.col(2) = z_C;
  R_WC = R_WC * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WC;
  X_WC.translation() = p_WCo;
  return X_WC.inverse();
}

RgbdImages RenderBoard(const Board& board, const CameraIntrinsics& camera,
                       const Eigen::Isometry3d& X_CW, const SyntheticBoardOptions& options) {
  const cv::Mat texture = MakeBoardTexture(board, options);
  const int n = texture.cols;
  const double res = options.texture_resolution_m, centre = (n - 1) / 2.0;
  const double half_m = options.board_size_m / 2;
  const Eigen::Isometry3d X_WC = X_CW.inverse();

  // Colour: S x S rays per pixel. Sample (i, j) of the fine grid sits at pixel
  // ((i + 0.5) / S - 0.5, (j + 0.5) / S - 0.5): INTER_AREA's S x S block average is then the mean
  // over the pixel's square.
  const int s = std::max(1, options.supersampling);
  cv::Mat map_x(camera.height * s, camera.width * s, CV_32FC1);
  cv::Mat map_y(camera.height * s, camera.width * s, CV_32FC1);
  for (int j = 0; j < map_x.rows; ++j) {
    float* row_x = map_x.ptr<float>(j);
    float* row_y = map_y.ptr<float>(j);
    for (int i = 0; i < map_x.cols; ++i) {
      const Eigen::Vector2d pixel((i + 0.5) / s - 0.5, (j + 0.5) / s - 0.5);
      Eigen::Vector3d p_WQ;
      double z_C = 0;
      if (RayOnBoard(camera, X_WC, pixel, p_WQ, z_C)) {
        row_x[i] = static_cast<float>(centre + p_WQ.x() / res);
        row_y[i] = static_cast<float>(centre - p_WQ.y() / res);
      } else {
        row_x[i] = row_y[i] = -1e6f;
      }
    }
  }
  const cv::Vec3b& background = options.background_rgb;
  cv::Mat fine;
  cv::remap(texture, fine, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(background[0], background[1], background[2]));
  RgbdImages frame;
  if (s == 1) {
    frame.color_rgb8 = fine;
  } else {
    cv::resize(fine, frame.color_rgb8, cv::Size(camera.width, camera.height), 0, 0, cv::INTER_AREA);
  }

  // Depth: one ray per pixel centre.
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  frame.depth_mm = cv::Mat::zeros(camera.height, camera.width, CV_16UC1);
  for (int v = 0; v < camera.height; ++v) {
    uint16_t* row = frame.depth_mm.ptr<uint16_t>(v);
    for (int u = 0; u < camera.width; ++u) {
      Eigen::Vector3d p_WQ;
      double z_C = 0;
      if (!RayOnBoard(camera, X_WC, Eigen::Vector2d(u, v), p_WQ, z_C)) continue;
      if (std::abs(p_WQ.x()) > half_m || std::abs(p_WQ.y()) > half_m) continue;
      double z_m = z_C * options.depth_scale;
      if (options.depth_noise) z_m += options.noise.StereoRms_m(z_C) * normal(rng);
      if (z_m < options.depth_min_m || z_m > options.depth_max_m) continue;
      row[u] = static_cast<uint16_t>(std::lround(z_m * 1e3));
    }
  }
  return frame;
}

StereoPairImages RenderStereoBoard(const Board& board, const RectifiedStereo& stereo,
                                   const Eigen::Isometry3d& X_CW,
                                   const SyntheticBoardOptions& options) {
  CameraIntrinsics right = stereo.left;
  right.cx = stereo.right_cx_px;
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();
  X_RC.translation().x() = -stereo.baseline_m;
  return {RenderBoard(board, stereo.left, X_CW, options).color_rgb8,
          RenderBoard(board, right, X_RC * X_CW, options).color_rgb8};
}

}  // namespace rigidcal::vision::testing
