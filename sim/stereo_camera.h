#pragma once
// The simulated stereo endoscope (camera.model stereo_endoscope, sim/config.h; facts.md, "Stereo
// endoscopes"): two MuJoCo cameras at the ECM's tip (sim/mjcf.h's kStereoLeftCameraName and
// kStereoRightCameraName), the left the camera frame C, the right at +B along C's x with the same
// orientation and the same pinhole (fx = fy = (H/2)/tan(fovy/2), principal point at the image
// centre): a pair that is rectified as rendered. A ray through pixel (u, v) of the left eye meets
// the point p_C = (X, Y, Z), which the right eye sees at (u - fx B / Z, v): the disparity
// d = fx B / Z. Colour only: a stereo endoscope has no depth sensor. Each eye gets the image warp
// (NoiseConfig::image_warp_px), the lens's blur (NoiseConfig::lens_blur_px) and then the colour
// noise of rgbd_noise.h (NoiseConfig::color_noise_sigma), each drawn from the eye's own key.

#include <cstdint>
#include <vector>

#include "sim/renderer.h"
#include "sim/true_cell.h"

namespace rigidcal::sim {

/// Where the right eye truly is in the left's frame C: +baseline along C's x, parallel to C (the
/// rectified pair that camera_right.yaml states), turned about its x axis by
/// atan(noise.stereo_epipolar_px / fy), so that a point straight ahead shows that many rows lower
/// in it than the pair says; fy = (height / 2) / tan(fovy / 2). Exactly the translation at 0.
Eigen::Isometry3d TrueRightEyeInLeft(const CameraConfig& camera, const NoiseConfig& noise);

/// One stereo capture, rows top-first, rgb8, each eye width x height x 3.
struct StereoFrame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> left_rgb, right_rgb;
};

/// Blurs `frame`'s colour image by a Gaussian of sigma_px (NoiseConfig::lens_blur_px), rounded to
/// 8 bits; nothing at 0.
void ApplyLensBlur(double sigma_px, RenderedFrame& frame);

/// The grid spacing of ImageWarpField, px: the field's correlation length, a quarter of the
/// endoscope board's marker side at 120 mm (129 px), so that each edge of the marker is displaced
/// by several independent draws and its four corners independently of each other.
inline constexpr int kImageWarpSpacing_px = 32;

/// NoiseConfig::image_warp_px's displacement field for one eye's image: where the content at each
/// pixel moves, (dx, dy) px, row-major, width x height each. Normal deviates of `key`
/// (counter_random.h) on a grid about kImageWarpSpacing_px apart, reaching past each border,
/// interpolated bicubically to every pixel, then scaled so that each axis's RMS over the image is
/// exactly rms_px. Zero everywhere at rms_px 0. Throws std::invalid_argument for a size below 2 px
/// or a negative rms.
struct WarpField {
  int width = 0, height = 0;
  std::vector<float> dx, dy;
};
WarpField ImageWarpField(int width, int height, double rms_px, std::uint64_t key);

/// Moves `frame`'s colour image by `field`: the output at p is the input at p - d(p) (Keys's cubic
/// convolution over 4 x 4 pixels in double precision, which reproduces linear functions, the
/// border reflected), so that what was at p appears at p + d(p) to first order in the field's
/// gradient. The rows are split over up to `threads` threads (the same bytes for any number).
/// Throws std::invalid_argument when the sizes differ or the image is below 2 px.
void ApplyWarpField(const WarpField& field, RenderedFrame& frame, int threads = 1);

/// ApplyWarpField of ImageWarpField(rms_px, the key derived from `eye_key`); nothing at 0.
void ApplyImageWarp(double rms_px, std::uint64_t eye_key, RenderedFrame& frame, int threads = 1);

/// Renders both eyes of `cell`'s stereo endoscope in state `data` (positions computed) and adds
/// each its colour noise, the left's from `left_key`, the right's from `right_key` (rgbd_noise.h's
/// keys). Throws std::invalid_argument when the cell's camera is not the stereo endoscope.
StereoFrame RenderStereoPair(Renderer& renderer, mjData& data, const TrueCell& cell,
                             std::uint64_t left_key, std::uint64_t right_key);

}  // namespace rigidcal::sim
