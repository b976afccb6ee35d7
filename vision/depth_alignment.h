#pragma once
// Step 2.2 of ../shared/method.md: the colour marker pose aligned on the depth image's point cloud.
// The marker pose from four corners is weakest in range and tilt, where the depth image is
// strongest. The alignment (the method's "sound choice"):
//   1. the board region: the pixels within `dot_radius_m + region_margin_m` of the marker centre on
//      the colour pose's marker plane (the board around the marker, the marker itself included:
//      it is printed on the board and as flat);
//   2. its valid depth pixels back-projected into C, a plane fitted robustly: RANSAC (PCL), then
//      least squares on the inliers (calib's FitPlane, method.md Step 0), inliers re-selected with
//      the least-squares plane and fitted once more;
//   3. the marker centre moved to where its viewing ray (camera centre to the colour pose's marker
//      centre) meets that plane, the plane normal (facing the camera) taken as the marker z axis,
//      the colour pose's x axis projected onto the plane as the marker x axis.
//      (AlignmentOptions::centre can keep the colour range instead; see MarkerCentre.)

#include <Eigen/Geometry>
#include <limits>
#include <opencv2/core.hpp>
#include <string>

#include "calib/board.h"
#include "calib/camera_model.h"
#include "vision/depth_points.h"

namespace rigidcal::vision {

/// Where the aligned marker centre goes along its viewing ray.
enum class MarkerCentre {
  /// Where the ray meets the depth plane (method.md Step 2.2): the range from the depth image.
  kOnDepthPlane,
  /// Where the colour pose put it: only the orientation comes from the depth. An alternative for a
  /// depth image with an uncalibrated scale bias (the D435's absolute accuracy is 2 % of range, 7 mm
  /// at 0.35 m, where the colour range from a 79 px marker is good to about 1 mm).
  kColourRange,
};

struct AlignmentOptions {
  DepthNoiseModel noise;  ///< The sensor's expected depth noise; thresholds scale with it.
  MarkerCentre centre = MarkerCentre::kOnDepthPlane;  ///< Where the aligned marker centre goes.
  /// The region reaches this far beyond the dot circle. The board extends at least to the dots'
  /// outer edge; 5 mm is a dot's radius on the printed board. Pixels off the board are RANSAC's
  /// outliers anyway.
  double region_margin_m = 0.005;
  /// RANSAC's inlier threshold in units of the expected reading RMS at the region's median depth
  /// (DepthNoiseModel::ReadingRms_m): 3 sigma keeps 99.7 % of Gaussian noise, and all of the
  /// quantisation (at most q / 2 = 0.5 mm, under 3 x 0.29 mm).
  double ransac_threshold_sigmas = 3.0;
  int ransac_max_iterations = 500;
  double ransac_probability = 0.999;
  /// RANSAC scores planes on at most this many evenly strided points (the least-squares steps use
  /// all of them); 20000 points decide between candidate planes as surely as 80000.
  int ransac_max_points = 20000;
  /// Fewer valid depth points than this in the region cannot be told from a few stray readings.
  int min_points = 500;
  /// At least this fraction of the region must have depth. A matte board seen by a D435 in range
  /// returns depth for nearly every pixel; under half means glare, occlusion or out-of-range.
  double min_valid_fraction = 0.5;
  /// At least this fraction of the valid points must be plane inliers: the board is the region's
  /// majority by construction, so fewer means the plane found is not the board's (or the cloud is
  /// noise). It is also the breakdown point of the robust residual scale below.
  double min_inlier_fraction = 0.5;
  /// The plane is implausible for the sensor when the robust residual scale (1.4826 x the median
  /// absolute distance of all valid region points from the plane, which is the RMS for Gaussian
  /// noise and stays so with up to 50 % outliers) exceeds this many times the expected reading RMS.
  /// Checked before the inlier fraction: heavy noise fails here, a region that is mostly another
  /// surface fails either.
  /// 3 leaves room for a subpixel s up to 0.24 (the D435's range is 0.03 to 0.1) and for the
  /// spatially correlated noise of a real unit.
  double max_residual_ratio = 3.0;
  /// Depth and colour disagree implausibly when the marker centre moves by more than this fraction
  /// of its range: 5 % is 2.5 times the D435's 2 % absolute accuracy.
  double max_correction_fraction = 0.05;
};

/// The aligned pose and what the depth said (ceres-style summary; the caller decides).
struct DepthAlignment {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool usable = false;
  std::string reason;  ///< Why the alignment is not usable; empty when it is.
  /// The aligned marker pose (metres); the colour pose, unchanged, when not usable.
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  double region_radius_m = kNaN;  ///< Of the board region about the marker centre.
  int region_pixels = 0;          ///< Pixels in the board region.
  int valid_points = 0;           ///< Of them, pixels with depth.
  int plane_inliers = 0;          ///< Valid points within the inlier threshold of the final plane.
  double valid_fraction = kNaN;   ///< valid_points / region_pixels.
  double inlier_fraction = kNaN;  ///< plane_inliers / valid_points.
  double median_depth_m = kNaN;   ///< Of the valid points.
  double expected_rms_m = kNaN;   ///< DepthNoiseModel::ReadingRms_m at the median depth.
  double inlier_threshold_m = kNaN;  ///< RANSAC's and the re-selection's distance threshold.
  double plane_rms_m = kNaN;         ///< RMS distance of the inliers from the least-squares plane.
  double residual_scale_m = kNaN;    ///< 1.4826 x median distance of all valid points.
  Eigen::Vector3d plane_point_C = Eigen::Vector3d::Constant(kNaN);   ///< Centroid of the inliers.
  Eigen::Vector3d plane_normal_C = Eigen::Vector3d::Constant(kNaN);  ///< Unit, towards the camera.
  double correction_translation_m = kNaN;  ///< |p_CM aligned - p_CM colour|.
  double correction_rotation_rad = kNaN;   ///< Angle of R_CM colour^T R_CM aligned.
};

/// Aligns the colour marker pose `X_CM_colour` on `depth_mm` (CV_16UC1 aligned to `camera`, mm,
/// 0 = no data) as the file comment describes. Degenerate but valid input (too little depth in the
/// region, a residual implausible for the sensor, no dominant plane, depth far from the colour
/// pose) comes back with usable = false and the reason, with the diagnostics computed so far.
/// Throws std::invalid_argument for a depth image of the wrong type or size or invalid intrinsics.
/// Deterministic: PCL's RANSAC draws from its own generator with the fixed seed 12345.
DepthAlignment AlignMarkerOnDepth(const cv::Mat& depth_mm, const CameraIntrinsics& camera,
                                  const Board& board, const Eigen::Isometry3d& X_CM_colour,
                                  const AlignmentOptions& options = {});

/// The board region of AlignMarkerOnDepth: CV_8UC1 of the camera's size, 255 inside the projection
/// of the circle of radius `radius_m` about M's origin in M's x-y plane, 0 elsewhere.
cv::Mat BoardRegionMask(const CameraIntrinsics& camera, const Eigen::Isometry3d& X_CM,
                        double radius_m);

/// The pose with the marker centre moved along its viewing ray onto the plane (point `p_CP`, unit
/// normal `n_C`), z along the normal (turned to face the camera), x the old x projected onto the
/// plane (step 3 above). Throws std::invalid_argument if the ray is parallel to the plane or the old
/// x axis is along the normal.
Eigen::Isometry3d AlignPoseOnPlane(const Eigen::Isometry3d& X_CM, const Eigen::Vector3d& p_CP,
                                   const Eigen::Vector3d& n_C);

}  // namespace rigidcal::vision
