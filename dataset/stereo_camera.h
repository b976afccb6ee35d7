#pragma once
// The stereo endoscope's calibration in ROS camera_calibration's left/right YAML (facts.md,
// "Stereo endoscopes"; `cameracalibrator.py` writes left.yaml and right.yaml, camera_info_url
// loads them). The dataset's images are the rectified pair (the simulated pair is rectified as
// rendered; a real one is `stereo_image_proc`'s image_rect_color): the left eye is the camera frame
// C and its file is the dataset's camera.yaml (projection_matrix [fx 0 cx 0; 0 fy cy 0; 0 0 1 0]);
// the right eye's file holds the same kind of camera and, in its projection_matrix, P[0][3] =
// Tx = -fx B, B the baseline (metres): the right optical centre at +B along C's x.

#include <filesystem>
#include <string>

#include "calib/camera_model.h"
#include "calib/stereo_marker.h"

namespace rigidcal::dataset {

/// The right eye of a rectified pair: its rectified intrinsics (the projection matrix's 3 x 3
/// part: fx, fy, cx, cy; no distortion left after rectification) and the baseline.
struct StereoRight {
  CameraIntrinsics camera;
  double baseline_m = 0;  ///< B = -Tx / fx, metres, > 0.
};

/// The right eye of a rectified pair: the left's camera named "right" with the right's principal
/// point column, and the baseline.
StereoRight StereoRightOf(const RectifiedStereo& pair);

/// Reads the right eye's YAML and checks it against the left eye's intrinsics `left` (camera.yaml):
/// the ROS keys as ReadCameraYaml reads them, then projection_matrix (3 x 4, row-major) with
/// P[0][3] = Tx = -fx B < 0, and the pair rectified: the same image size, and P's fx, fy and cy
/// those of the left (rows aligned, one focal length). Throws InputError naming the file and the
/// key (projection_matrix.data, image_width, ...) and the values.
StereoRight ReadStereoRightYaml(const std::filesystem::path& file, const CameraIntrinsics& left);

/// The right eye's YAML text: ROS camera_calibration's keys, camera_matrix and projection_matrix
/// both the rectified intrinsics, P[0][3] = -fx B, an identity rectification_matrix, zero
/// distortion. Throws std::invalid_argument for invalid intrinsics or a baseline that is not
/// finite and > 0.
std::string StereoRightYamlText(const StereoRight& right);

}  // namespace rigidcal::dataset
