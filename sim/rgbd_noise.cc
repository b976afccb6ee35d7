#include "sim/rgbd_noise.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rigidcal::sim {

double DepthNoiseRms(const NoiseConfig& noise, double z_m) {
  return z_m * z_m * noise.depth_subpixel / (noise.depth_focal_px * noise.depth_baseline_m);
}

double MinimumRange(const NoiseConfig& noise) {
  if (noise.disparity_search_px <= 0) return 0.0;
  return noise.depth_focal_px * noise.depth_baseline_m / noise.disparity_search_px;
}

void ApplyDepthNoise(const NoiseConfig& noise, const CameraIntrinsics& camera, RenderedFrame& frame,
                     std::mt19937_64& rng) {
  const int W = frame.width, H = frame.height;
  std::vector<float>& z = frame.depth_m;
  auto at = [&](int u, int v) { return z[static_cast<size_t>(v) * W + u]; };
  std::vector<std::uint8_t> invalid(z.size(), 0);
  const double edge_jump_m = noise.depth_edge_jump_mm * 1e-3;
  const double cos_limit = noise.grazing_margin_deg > 0
                               ? std::sin(noise.grazing_margin_deg * std::numbers::pi / 180)
                               : 0;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const float z0 = at(u, v);
      if (z0 <= 0) continue;
      const bool inside = u > 0 && v > 0 && u + 1 < W && v + 1 < H;
      if (edge_jump_m > 0 && inside) {
        for (float zn : {at(u - 1, v), at(u + 1, v), at(u, v - 1), at(u, v + 1)}) {
          if (zn <= 0 || std::abs(zn - z0) > edge_jump_m)
            invalid[static_cast<size_t>(v) * W + u] = 1;
        }
      }
      const bool neighbours_valid =
          inside && at(u - 1, v) > 0 && at(u + 1, v) > 0 && at(u, v - 1) > 0 && at(u, v + 1) > 0;
      if (cos_limit > 0 && neighbours_valid) {
        // The surface normal from the back-projected neighbours (pinhole rays: the rendered image
        // has no distortion); the incidence angle's cosine is |n . ray|. Grazing where it is below
        // sin(margin), i.e. where the angle exceeds 90 deg - margin.
        auto point = [&](int uu, int vv) {
          const double zz = at(uu, vv);
          return Eigen::Vector3d((uu - camera.cx) / camera.fx * zz,
                                 (vv - camera.cy) / camera.fy * zz, zz);
        };
        const Eigen::Vector3d n =
            (point(u + 1, v) - point(u - 1, v)).cross(point(u, v + 1) - point(u, v - 1));
        const Eigen::Vector3d ray = point(u, v);
        if (std::abs(n.dot(ray)) < cos_limit * n.norm() * ray.norm()) {
          invalid[static_cast<size_t>(v) * W + u] = 1;
        }
      }
    }
  }
  const double z_min = MinimumRange(noise);
  const double step_m = noise.depth_quantisation_mm * 1e-3;
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (size_t i = 0; i < z.size(); ++i) {
    if (z[i] <= 0) continue;
    if (invalid[i] || z[i] < z_min) {
      z[i] = 0;
      continue;
    }
    double measured = z[i] * (1.0 + noise.depth_scale_bias);
    if (noise.depth_subpixel > 0) measured += DepthNoiseRms(noise, z[i]) * gauss(rng);
    if (step_m > 0) measured = step_m * std::round(measured / step_m);
    z[i] = measured > 0 ? static_cast<float>(measured) : 0.0f;
  }
}

void ApplyColorNoise(const NoiseConfig& noise, RenderedFrame& frame, std::mt19937_64& rng) {
  if (noise.color_noise_sigma <= 0) return;
  // round(c + g) = c + round(g) for an integer level c, so the noise is an integer k with
  // P(k) = Phi((k + 1/2) / sigma) - Phi((k - 1/2) / sigma). It is drawn by inverse CDF from 16-bit
  // uniforms, four from each 64-bit draw: the same distribution to 2^-16 in probability, and several
  // times faster than a normal_distribution per channel (2.8 million channels a frame at 1280 x 720).
  const double sigma = noise.color_noise_sigma;
  const int reach = static_cast<int>(std::ceil(6.0 * sigma));
  auto Phi = [sigma](double x) { return 0.5 * std::erfc(-x / (sigma * std::sqrt(2.0))); };
  std::vector<std::int16_t> level_of_uniform(65536);
  int k = -reach;
  for (int u = 0; u < 65536; ++u) {
    const double p = (u + 0.5) / 65536.0;
    while (k < reach && Phi(k + 0.5) < p) ++k;
    level_of_uniform[static_cast<size_t>(u)] = static_cast<std::int16_t>(k);
  }
  std::uint64_t bits = 0;
  int left = 0;
  for (std::uint8_t& channel : frame.rgb) {
    if (left == 0) {
      bits = rng();
      left = 4;
    }
    const int offset = level_of_uniform[bits & 0xffff];
    bits >>= 16;
    --left;
    channel = static_cast<std::uint8_t>(std::clamp(channel + offset, 0, 255));
  }
}

std::vector<std::uint16_t> DepthToMillimetres(const std::vector<float>& depth_m) {
  std::vector<std::uint16_t> depth_mm(depth_m.size());
  for (size_t i = 0; i < depth_m.size(); ++i) {
    const double mm = std::round(static_cast<double>(depth_m[i]) * 1e3);
    depth_mm[i] = (depth_m[i] > 0 && mm <= 65535) ? static_cast<std::uint16_t>(mm) : 0;
  }
  return depth_mm;
}

}  // namespace rigidcal::sim
