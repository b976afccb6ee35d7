#pragma once
// The D435's noise, applied to an exact rendered frame (../shared/facts.md, "RealSense D435"), and
// the conversion to what the RealSense ROS driver publishes (depth as uint16 millimetres, 0 for no
// data). In order: pixels the D435 would not measure are invalidated on the exact depth (grazing
// incidence, depth edges, nearer than the minimum range); then the scale bias, the white depth
// noise with RMS_z = Z^2 s / (f B) (not squared), the quantisation; colour noise is independent
// Gaussian per channel. Every knob at zero leaves the data exact.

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

/// Applies the depth model to frame.depth_m (metres, 0 = no data) in place. `camera` gives the rays
/// for the incidence angle.
void ApplyDepthNoise(const NoiseConfig& noise, const CameraIntrinsics& camera, RenderedFrame& frame,
                     std::mt19937_64& rng);

/// Adds Gaussian noise of color_noise_sigma levels to every channel, rounded and clamped to 0..255.
void ApplyColorNoise(const NoiseConfig& noise, RenderedFrame& frame, std::mt19937_64& rng);

/// Depth in millimetres, rounded to the nearest; 0 where no data or beyond 65.535 m.
std::vector<std::uint16_t> DepthToMillimetres(const std::vector<float>& depth_m);

}  // namespace rigidcal::sim
