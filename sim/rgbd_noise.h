#pragma once
// The D435's noise, applied to an exact rendered frame (../shared/facts.md, "RealSense D435"), and
// the conversion to what the RealSense ROS driver publishes (depth as uint16 millimetres, 0 for no
// data). In order: pixels the D435 would not measure are invalidated on the exact depth (grazing
// incidence, depth edges, nearer than the minimum range); then the scale bias, the white depth
// noise with RMS_z = Z^2 s / (f B) (not squared), the quantisation; colour noise is independent
// Gaussian per channel. Every knob at zero leaves the data exact. The camera unit's systematic
// errors (camera_error.h: the true intrinsics' remap, edge fattening, the ripple and the drift)
// act on the frame before this model, so that its masks and its quantisation see them.
//
// The draws are counter-based (counter_random.h): a frame's noise is a pure function of one 64-bit
// key per frame and the pixel's index, so the passes are whole-image loops with no per-pixel branch
// (they vectorise, and run on AVX2 where the processor has it) and the same key gives the same
// bytes whatever the number of threads. Pixel i = v W + u draws the normal deviate number i of its
// key (NormalDeviate), whether or not it is valid; colour channel c = 3 i + k draws the 16 bits
// (c mod 4) of CounterBits(key, c / 4). The functions taking a std::mt19937_64 draw the frame's key
// from it (one draw per frame), which is how the simulator seeds each capture from its stream.
//
// Counter-based draws make the passes branch-free and vectorisable (docs/performance.md).

#include <cstdint>
#include <random>
#include <vector>

#include "calib/camera_model.h"
#include "sim/config.h"
#include "sim/renderer.h"

namespace rigidcal::sim {

/// RMS_z = Z^2 s / (f_px B), metres, at depth z_m.
double DepthNoiseRms(const NoiseConfig& noise, double z_m);

/// Z_min = f_px B / disparity_search_px, metres (0 when disparity_search_px is 0: no minimum).
double MinimumRange(const NoiseConfig& noise);

/// Applies the depth model to frame.depth_m (metres, 0 = no data) in place, with the draws of
/// `key`. `camera` gives the rays for the incidence angle. Throws std::invalid_argument when the
/// frame's depth is not width x height. Splits the rows over `threads` threads (the result does not
/// depend on it).
void ApplyDepthNoise(const NoiseConfig& noise, const CameraIntrinsics& camera, RenderedFrame& frame,
                     std::uint64_t key, int threads = 1);
/// The same with the frame's key drawn from `rng`.
void ApplyDepthNoise(const NoiseConfig& noise, const CameraIntrinsics& camera, RenderedFrame& frame,
                     std::mt19937_64& rng, int threads = 1);

/// Adds Gaussian noise of color_noise_sigma levels to every channel, rounded and clamped to 0..255,
/// with the draws of `key` (the integer offset k of a channel has the probability
/// Phi((k + 1/2)/sigma) - Phi((k - 1/2)/sigma) to 2^-16, by inverse CDF from 16 bits).
void ApplyColorNoise(const NoiseConfig& noise, RenderedFrame& frame, std::uint64_t key,
                     int threads = 1);
/// The same with the frame's key drawn from `rng`.
void ApplyColorNoise(const NoiseConfig& noise, RenderedFrame& frame, std::mt19937_64& rng,
                     int threads = 1);

/// One frame's draws, made from its two keys before the frame exists: they depend on the keys,
/// the noise knobs and the image size alone, so a capture makes them in a second thread while the
/// scene renders (Simulator's camera). Applying them gives the same bytes as applying the keys.
struct FrameDraws {
  int width = 0, height = 0;
  std::uint64_t depth_key = 0, colour_key = 0;
  std::vector<float> depth_normal;          ///< NormalDeviate(depth_key, i) per pixel i, or empty.
  std::vector<std::int16_t> colour_offset;  ///< The level offset per channel, or empty.
};

/// Fills `draws` for a width x height frame (reusing its buffers): the depth deviates where the
/// noise has depth_subpixel > 0, the colour offsets where color_noise_sigma > 0. Throws
/// std::invalid_argument for a negative size.
void DrawFrameNoise(const NoiseConfig& noise, int width, int height, std::uint64_t depth_key,
                    std::uint64_t colour_key, FrameDraws& draws);

/// ApplyDepthNoise and ApplyColorNoise with the draws made beforehand by DrawFrameNoise (with the
/// same noise knobs). Throw std::invalid_argument where the draws are for another image size or
/// lack what the noise needs.
void ApplyDepthNoise(const NoiseConfig& noise, const CameraIntrinsics& camera, RenderedFrame& frame,
                     const FrameDraws& draws, int threads = 1);
void ApplyColorNoise(const NoiseConfig& noise, RenderedFrame& frame, const FrameDraws& draws,
                     int threads = 1);

/// Depth in millimetres, rounded to the nearest (halves away from zero); 0 where no data or beyond
/// 65.535 m.
std::vector<std::uint16_t> DepthToMillimetres(const std::vector<float>& depth_m);

/// The threads the simulator's pixel passes use: 2 where the machine has at least 2 cores, else 1
/// (measured in docs/performance.md).
int PixelPassThreads();

}  // namespace rigidcal::sim
