#pragma once
// The aligned depth image as 3-D points in the camera frame C, and the D435's depth noise model
// (../shared/facts.md, "RealSense D435").

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "calib/camera_model.h"

namespace rigidcal::vision {

/// Depth noise of an active-stereo camera (Intel, "Tuning depth cameras for best performance"):
///   RMS_z = Z^2 s / (f B),
/// s the subpixel matching accuracy, f the depth imager's focal length in pixels, B the baseline;
/// plus the 1 mm quantisation of the 16UC1 image, uniform with RMS q / sqrt(12). Defaults are the
/// D435 at 1280 x 720 (s = 0.08, f = 640 px, B = 50 mm): 0.23 mm at 0.3 m, 0.63 mm at 0.5 m before
/// quantisation.
struct DepthNoiseModel {
  double subpixel = 0.08;         ///< s, pixels (0.03 to 0.1 for the D435).
  double focal_px = 640;          ///< f of the depth imager (not of the colour camera).
  double baseline_m = 0.050;      ///< B.
  double quantisation_m = 0.001;  ///< One unit of the depth image.

  /// The stereo RMS_z at depth z (metres), quantisation excluded.
  double StereoRms_m(double z_m) const { return z_m * z_m * subpixel / (focal_px * baseline_m); }
  /// The RMS of a depth reading at z: stereo noise and quantisation, independent, in quadrature.
  double ReadingRms_m(double z_m) const;
};

/// The points of `depth_mm` (CV_16UC1, aligned to the colour camera `camera`, mm, 0 = no data) in C,
/// one column per valid pixel (3 x N, metres), in row-major pixel order. Pixel (u, v) with depth z
/// becomes BackProjectPixel(camera, (u, v), z): distortion is removed as the colour camera's,
/// because the aligned depth image lives in the colour camera's pixels. Only pixels where `mask`
/// (CV_8UC1, same size) is non-zero are used; an empty mask uses them all. Throws
/// std::invalid_argument for a depth image or mask of the wrong type or size.
Eigen::Matrix3Xd DepthToPoints(const cv::Mat& depth_mm, const CameraIntrinsics& camera,
                               const cv::Mat& mask = cv::Mat());

/// The depth image as an organised point cloud in float32, one point per pixel and no copy of
/// coordinates that the rays already hold: pixel (u, v) is the point
///   p_CQ = z_m(u, v) (ray_x[u], ray_y[v], 1)   (metres, in C; z_m = 0 where no data),
/// ray_x[u] = (u - cx) / fx, ray_y[v] = (v - cy) / fy: the pinhole back-projection of
/// DepthToPoints, for a colour camera without distortion (the simulator's). A consumer that can
/// take points in this form (a median depth, distances to a plane: n . p = z (n . ray)) pays
/// for the depth's conversion alone, 2 bytes read and 4 written per pixel (docs/performance.md).
struct OrganisedPoints {
  int width = 0, height = 0;
  std::vector<float> z_m;    ///< height x width, row-major; 0 = no data.
  std::vector<float> ray_x;  ///< width.
  std::vector<float> ray_y;  ///< height.

  /// The point of pixel (u, v), metres in C (zero where no data). Precondition: u, v inside.
  Eigen::Vector3f Point(int u, int v) const {
    const float z =
        z_m[static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u)];
    return {ray_x[static_cast<size_t>(u)] * z, ray_y[static_cast<size_t>(v)] * z, z};
  }
};

/// Fills `points` from `depth_mm` (CV_16UC1, aligned to `camera`, mm, 0 = no data), reusing its
/// buffers: z_m = depth_mm times the float nearest to 1/1000 (within a unit of float's last place
/// of depth_mm / 1000). Throws std::invalid_argument for
/// a depth image of the wrong type or size, or a camera with distortion (DepthToPoints removes
/// it); `points` is then left as it was.
void DepthToOrganisedPoints(const cv::Mat& depth_mm, const CameraIntrinsics& camera,
                            OrganisedPoints& points);

}  // namespace rigidcal::vision
