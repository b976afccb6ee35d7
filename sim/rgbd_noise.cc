#include "sim/rgbd_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sim/counter_random.h"
#include "sim/pixel_pass.h"

namespace rigidcal::sim {
namespace {

/// The largest float <= x: for a float f, f > x exactly when f > this.
float FloatAtOrBelow(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

/// The smallest float >= x: for a float f, f < x exactly when f < this.
float FloatAtOrAbove(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

/// The per-pixel constants of the measurement, held by value in the loops (a copy the compiler
/// knows no store can change, so that the loops vectorise).
struct Measurement {
  double scale, rms_per_z2, step;
  float z_min;
  bool quantise;  ///< Whether step applies (the loops take it as a template argument).
};

/// What the depth model needs per frame, computed once.
struct DepthPass {
  int width = 0, height = 0;
  const float* exact = nullptr;  ///< The rendered depth (height x width), read only.
  float* out = nullptr;          ///< The measured depth, written.
  std::vector<float> ray_x;      ///< (u - cx) / fx per column: the ray through (u, v) is
  std::vector<float> ray_y;      ///< (ray_x[u], ray_y[v], 1), (v - cy) / fy per row.
  bool edge = false, grazing = false;
  float edge_jump = 0;      ///< FloatAtOrBelow(depth_edge_jump_mm): |dz| > it is an edge.
  float grazing_cos2 = 0;   ///< sin(grazing margin)^2.
  Measurement measurement;  ///< scale 1 + bias, RMS_z / Z^2, step, FloatAtOrAbove(Z_min).
  bool draws = false;       ///< Whether there is depth noise to draw.
  /// The frame's deviates made beforehand (FrameDraws), or null: drawn row by row from `key`.
  const float* normals = nullptr;
  std::uint64_t key = 0;
};

/// The measurement of one pixel of exact depth z0 (> 0 for data) with normal deviate g, `bad`
/// where the masks invalidate it. Branch-free (selects), as in the original per-pixel model:
/// measured = z (1 + bias) + RMS_z(z) g, rounded to the step, 0 where invalid or not positive.
template <bool kQuantise>
[[gnu::always_inline]] inline float Measure(const Measurement m, float z0, float g, bool bad) {
  const double z = z0;
  const double measured = z * m.scale + z * z * m.rms_per_z2 * static_cast<double>(g);
  // measured > 0 exactly where its float is (a positive double too small for a float gives 0
  // either way): the masks stay float-wide.
  const float rounded =
      static_cast<float>(kQuantise ? m.step * std::round(measured / m.step) : measured);
  const float value = rounded > 0 ? rounded : 0.0f;
  const bool invalid = bad | (z0 < m.z_min);
  // No data (z0 <= 0) stays as it is.
  return z0 <= 0 ? z0 : (invalid ? 0.0f : value);
}

/// One interior row v (0 < v < height - 1) for the columns 1 .. width - 2: the edge and grazing
/// masks from the 4-neighbours, then the measurement. Bitwise operators, not && and ||: no branch.
template <bool kEdge, bool kGrazing, bool kQuantise>
[[gnu::always_inline]] inline void InteriorRow(const DepthPass& p, int v, const float* g) {
  const int W = p.width;
  const float* __restrict above = p.exact + static_cast<size_t>(v - 1) * W;
  const float* __restrict row = above + W;
  const float* __restrict below = row + W;
  float* __restrict out = p.out + static_cast<size_t>(v) * W;
  const float* __restrict ray_x = p.ray_x.data();
  const float by = p.ray_y[static_cast<size_t>(v)], by_above = p.ray_y[static_cast<size_t>(v - 1)],
              by_below = p.ray_y[static_cast<size_t>(v + 1)];
  const float jump = p.edge_jump, cos2 = p.grazing_cos2;
  const Measurement m = p.measurement;
  for (int u = 1; u + 1 < W; ++u) {
    const float z0 = row[u], zl = row[u - 1], zr = row[u + 1], zt = above[u], zb = below[u];
    const bool neighbours_valid = (zl > 0) & (zr > 0) & (zt > 0) & (zb > 0);
    bool bad = false;
    if constexpr (kEdge) {
      bad = !neighbours_valid | (std::abs(zl - z0) > jump) | (std::abs(zr - z0) > jump) |
            (std::abs(zt - z0) > jump) | (std::abs(zb - z0) > jump);
    }
    if constexpr (kGrazing) {
      // The surface normal n = (P(u+1) - P(u-1)) x (P(v+1) - P(v-1)) of the back-projected
      // neighbours P = z (ray_x, ray_y, 1); the incidence angle's cosine is |n . ray| / (|n| |ray|)
      // (the ray's length cancels: ray = z0 (ray_x[u], by, 1)). Grazing where it is below
      // sin(margin), compared squared.
      const float ax = ray_x[u];
      const float dx_x = ray_x[u + 1] * zr - ray_x[u - 1] * zl, dx_z = zr - zl, dx_y = by * dx_z;
      const float dy_z = zb - zt, dy_x = ax * dy_z, dy_y = by_below * zb - by_above * zt;
      const float n_x = dx_y * dy_z - dx_z * dy_y;
      const float n_y = dx_z * dy_x - dx_x * dy_z;
      const float n_z = dx_x * dy_y - dx_y * dy_x;
      const float n_dot_ray = n_x * ax + n_y * by + n_z;
      const float n2 = n_x * n_x + n_y * n_y + n_z * n_z, ray2 = ax * ax + by * by + 1.0f;
      bad = bad | (neighbours_valid & (n_dot_ray * n_dot_ray < cos2 * n2 * ray2));
    }
    out[u] = Measure<kQuantise>(m, z0, g[u], bad);
  }
}

/// Row v of the frame: the border pixels (no 4-neighbourhood: no mask applies there) and the
/// interior.
template <bool kEdge, bool kGrazing, bool kQuantise>
[[gnu::always_inline]] inline void Row(const DepthPass& p, int v, const float* g) {
  const int W = p.width;
  const float* row = p.exact + static_cast<size_t>(v) * W;
  float* out = p.out + static_cast<size_t>(v) * W;
  if (v == 0 || v + 1 == p.height || W < 3) {
    for (int u = 0; u < W; ++u) out[u] = Measure<kQuantise>(p.measurement, row[u], g[u], false);
    return;
  }
  out[0] = Measure<kQuantise>(p.measurement, row[0], g[0], false);
  out[W - 1] = Measure<kQuantise>(p.measurement, row[W - 1], g[W - 1], false);
  InteriorRow<kEdge, kGrazing, kQuantise>(p, v, g);
}

/// Rows [first_row, end_row) with the masks and the quantisation the noise asks for (each
/// combination a loop of its own, without a test inside).
template <bool... kFlags>
[[gnu::always_inline]] inline void RowsWith(const DepthPass& p, int first_row, int end_row,
                                            float* g) {  // g: zeros, or a row's deviates
  if constexpr (sizeof...(kFlags) < 3) {
    const bool flag = sizeof...(kFlags) == 0   ? p.edge
                      : sizeof...(kFlags) == 1 ? p.grazing
                                               : p.measurement.quantise;
    if (flag) {
      RowsWith<kFlags..., true>(p, first_row, end_row, g);
    } else {
      RowsWith<kFlags..., false>(p, first_row, end_row, g);
    }
  } else {
    const size_t W = static_cast<size_t>(p.width);
    for (int v = first_row; v < end_row; ++v) {
      const float* row_normals = g;
      if (p.normals != nullptr) {
        row_normals = p.normals + static_cast<size_t>(v) * W;
      } else if (p.draws) {
        FillNormals(p.key, static_cast<std::uint64_t>(v) * W, W, g);
      }
      Row<kFlags...>(p, v, row_normals);
    }
  }
}

RIGIDCAL_PIXEL_PASS void DepthRows(const DepthPass& p, int first_row, int end_row) {
  std::vector<float> g(static_cast<size_t>(p.width), 0.0f);  // the row's normal deviates
  RowsWith<>(p, first_row, end_row, g.data());
}

/// The colour noise's inverse CDF over 16-bit uniforms: the level offset k for u = 0 .. 65535 is
/// the smallest k with Phi((k + 1/2) / sigma) >= (u + 1/2) / 65536, within +-ceil(6 sigma).
std::vector<std::int16_t> ColourLevelTable(double sigma) {
  const int reach = static_cast<int>(std::ceil(6.0 * sigma));
  auto Phi = [sigma](double x) { return 0.5 * std::erfc(-x / (sigma * std::sqrt(2.0))); };
  std::vector<std::int16_t> level_of_uniform(65536);
  int k = -reach;
  double upper = Phi(k + 0.5);  // P(offset <= k)
  for (int u = 0; u < 65536; ++u) {
    const double p = (u + 0.5) / 65536.0;
    while (k < reach && upper < p) upper = Phi(++k + 0.5);
    level_of_uniform[static_cast<size_t>(u)] = static_cast<std::int16_t>(k);
  }
  return level_of_uniform;
}

/// The table for sigma, made once per thread and sigma (it costs 65536 steps).
const std::vector<std::int16_t>& CachedColourLevelTable(double sigma) {
  thread_local double cached_sigma = -1;
  thread_local std::vector<std::int16_t> table;
  if (sigma != cached_sigma) {
    table = ColourLevelTable(sigma);
    cached_sigma = sigma;
  }
  return table;
}

/// The level offsets of channels [first, first + count) (first a multiple of 4): channel c's is
/// the table's level for bits 16 (c mod 4) .. 16 (c mod 4) + 15 of CounterBits(key, c / 4).
[[gnu::always_inline]] inline void ColourOffsets(std::uint64_t key, size_t first, size_t count,
                                                 const std::int16_t* level_of_uniform,
                                                 std::int16_t* offset) {
  constexpr size_t kBlockWords = 1024;
  std::uint64_t bits[kBlockWords];
  for (size_t done = 0; done < count; done += 4 * kBlockWords) {
    const size_t channels = std::min(count - done, 4 * kBlockWords);
    const size_t words = (channels + 3) / 4, first_word = (first + done) / 4;
    for (size_t w = 0; w < words; ++w) bits[w] = CounterBits(key, first_word + w);
    // The table look-ups: a gather, scalar loads.
    std::int16_t* out = offset + done;
    const size_t whole = channels / 4;
    for (size_t w = 0; w < whole; ++w) {
      const std::uint64_t b = bits[w];
      out[4 * w] = level_of_uniform[b & 0xffff];
      out[4 * w + 1] = level_of_uniform[(b >> 16) & 0xffff];
      out[4 * w + 2] = level_of_uniform[(b >> 32) & 0xffff];
      out[4 * w + 3] = level_of_uniform[b >> 48];
    }
    for (size_t l = 0; l < channels % 4; ++l) {  // the frame's last word, in part
      out[4 * whole + l] = level_of_uniform[(bits[whole] >> (16 * l)) & 0xffff];
    }
  }
}

/// Adds the offsets to the channels, clamped to 0..255 (a loop that vectorises).
[[gnu::always_inline]] inline void AddOffsets(std::uint8_t* __restrict channel,
                                              const std::int16_t* __restrict offset, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    const int level = channel[i] + offset[i];
    channel[i] = static_cast<std::uint8_t>(std::clamp(level, 0, 255));
  }
}

/// Channels [first, end) (first a multiple of 4), drawn from `key` block by block.
RIGIDCAL_PIXEL_PASS void ColourChannels(std::uint8_t* rgb, size_t first, size_t end,
                                        const std::int16_t* level_of_uniform, std::uint64_t key) {
  constexpr size_t kBlock = 4096;
  std::int16_t offset[kBlock];
  for (size_t block = first; block < end; block += kBlock) {
    const size_t channels = std::min(end - block, kBlock);
    ColourOffsets(key, block, channels, level_of_uniform, offset);
    AddOffsets(rgb + block, offset, channels);
  }
}

RIGIDCAL_PIXEL_PASS void ColourOffsetsPass(std::uint64_t key, size_t count,
                                           const std::int16_t* level_of_uniform,
                                           std::int16_t* offset) {
  ColourOffsets(key, 0, count, level_of_uniform, offset);
}

RIGIDCAL_PIXEL_PASS void AddOffsetsPass(std::uint8_t* channel, const std::int16_t* offset,
                                        size_t count) {
  AddOffsets(channel, offset, count);
}

RIGIDCAL_PIXEL_PASS void NormalsPass(std::uint64_t key, size_t count, float* out) {
  FillNormals(key, 0, count, out);
}

RIGIDCAL_PIXEL_PASS void Millimetres(const float* depth_m, std::uint16_t* depth_mm, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    const double mm = std::round(static_cast<double>(depth_m[i]) * 1e3);
    const bool ok = depth_m[i] > 0 && mm <= 65535;
    depth_mm[i] = static_cast<std::uint16_t>(static_cast<int>(ok ? mm : 0.0));
  }
}

}  // namespace

double DepthNoiseRms(const NoiseConfig& noise, double z_m) {
  return z_m * z_m * noise.depth_subpixel / (noise.depth_focal_px * noise.depth_baseline_m);
}

double MinimumRange(const NoiseConfig& noise) {
  if (noise.disparity_search_px <= 0) return 0.0;
  return noise.depth_focal_px * noise.depth_baseline_m / noise.disparity_search_px;
}

int PixelPassThreads() { return std::thread::hardware_concurrency() >= 2 ? 2 : 1; }

namespace {

void CheckDepthSize(const RenderedFrame& frame, const char* function) {
  const int W = frame.width, H = frame.height;
  if (W < 0 || H < 0 || frame.depth_m.size() != static_cast<size_t>(W) * static_cast<size_t>(H)) {
    throw std::invalid_argument(std::string(function) + ": the depth image has " +
                                std::to_string(frame.depth_m.size()) + " pixels, not " +
                                std::to_string(W) + " x " + std::to_string(H));
  }
}

/// The depth model on the frame, its deviates from `normals` (the frame's, made beforehand) or,
/// where null, drawn row by row from `key`.
void DepthModel(const NoiseConfig& noise, const CameraIntrinsics& camera, RenderedFrame& frame,
                std::uint64_t key, const float* normals, int threads) {
  const int W = frame.width, H = frame.height;
  DepthPass p;
  p.width = W;
  p.height = H;
  p.ray_x.resize(static_cast<size_t>(W));
  p.ray_y.resize(static_cast<size_t>(H));
  for (int u = 0; u < W; ++u) {
    p.ray_x[static_cast<size_t>(u)] = static_cast<float>((u - camera.cx) / camera.fx);
  }
  for (int v = 0; v < H; ++v) {
    p.ray_y[static_cast<size_t>(v)] = static_cast<float>((v - camera.cy) / camera.fy);
  }
  p.edge = noise.depth_edge_jump_mm > 0;
  p.edge_jump = FloatAtOrBelow(noise.depth_edge_jump_mm * 1e-3);
  p.grazing = noise.grazing_margin_deg > 0;
  const double sin_margin = std::sin(noise.grazing_margin_deg * std::numbers::pi / 180);
  p.grazing_cos2 = static_cast<float>(sin_margin * sin_margin);
  p.draws = noise.depth_subpixel > 0;
  p.normals = p.draws ? normals : nullptr;
  p.measurement.z_min = FloatAtOrAbove(MinimumRange(noise));
  p.measurement.scale = 1.0 + noise.depth_scale_bias;
  p.measurement.rms_per_z2 = p.draws ? DepthNoiseRms(noise, 1.0) : 0.0;
  p.measurement.quantise = noise.depth_quantisation_mm > 0;
  p.measurement.step = p.measurement.quantise ? noise.depth_quantisation_mm * 1e-3 : 1.0;
  p.key = key;
  // The masks read the exact depth of the neighbours: it moves into a buffer kept per thread for
  // the next frame, and the measurement is written into the frame's own.
  thread_local std::vector<float> exact;
  exact.swap(frame.depth_m);
  frame.depth_m.resize(exact.size());
  p.exact = exact.data();
  p.out = frame.depth_m.data();
  ForEachBand(H, threads, [&p](int first, int end) { DepthRows(p, first, end); });
}

/// Splits a frame's channels into bands of rows whose edges fall on multiples of 4 channels (one
/// 64-bit draw), so that bands share no draw, and runs band(first_channel, end_channel).
template <typename Band>
void ForEachChannelBand(const RenderedFrame& frame, int threads, const Band& band) {
  const size_t channels = frame.rgb.size();
  const int rows = frame.height > 0 ? frame.height : 1;
  const size_t per_row = (channels + static_cast<size_t>(rows) - 1) / static_cast<size_t>(rows);
  ForEachBand(rows, threads, [&](int first, int end) {
    const size_t from = std::min(channels, (static_cast<size_t>(first) * per_row + 3) / 4 * 4);
    const size_t to = end == rows
                          ? channels
                          : std::min(channels, (static_cast<size_t>(end) * per_row + 3) / 4 * 4);
    if (from < to) band(from, to);
  });
}

}  // namespace

void ApplyDepthNoise(const NoiseConfig& noise, const CameraIntrinsics& camera, RenderedFrame& frame,
                     std::uint64_t key, int threads) {
  CheckDepthSize(frame, "ApplyDepthNoise");
  DepthModel(noise, camera, frame, key, nullptr, threads);
}

void ApplyDepthNoise(const NoiseConfig& noise, const CameraIntrinsics& camera, RenderedFrame& frame,
                     std::mt19937_64& rng, int threads) {
  ApplyDepthNoise(noise, camera, frame, rng(), threads);
}

void ApplyColorNoise(const NoiseConfig& noise, RenderedFrame& frame, std::uint64_t key,
                     int threads) {
  if (noise.color_noise_sigma <= 0) return;
  // round(c + g) = c + round(g) for an integer level c, so the noise is an integer k with
  // P(k) = Phi((k + 1/2) / sigma) - Phi((k - 1/2) / sigma), drawn by inverse CDF from 16-bit
  // uniforms: the same distribution to 2^-16 in probability, without a normal draw per channel.
  const std::vector<std::int16_t>& table = CachedColourLevelTable(noise.color_noise_sigma);
  ForEachChannelBand(frame, threads, [&](size_t from, size_t to) {
    ColourChannels(frame.rgb.data(), from, to, table.data(), key);
  });
}

void ApplyColorNoise(const NoiseConfig& noise, RenderedFrame& frame, std::mt19937_64& rng,
                     int threads) {
  ApplyColorNoise(noise, frame, rng(), threads);
}

void DrawFrameNoise(const NoiseConfig& noise, int width, int height, std::uint64_t depth_key,
                    std::uint64_t colour_key, FrameDraws& draws) {
  if (width < 0 || height < 0) {
    throw std::invalid_argument("DrawFrameNoise: a " + std::to_string(width) + " x " +
                                std::to_string(height) + " image");
  }
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  draws.width = width;
  draws.height = height;
  draws.depth_key = depth_key;
  draws.colour_key = colour_key;
  draws.depth_normal.resize(noise.depth_subpixel > 0 ? pixels : 0);
  NormalsPass(depth_key, draws.depth_normal.size(), draws.depth_normal.data());
  draws.colour_offset.resize(noise.color_noise_sigma > 0 ? 3 * pixels : 0);
  if (!draws.colour_offset.empty()) {
    ColourOffsetsPass(colour_key, draws.colour_offset.size(),
                      CachedColourLevelTable(noise.color_noise_sigma).data(),
                      draws.colour_offset.data());
  }
}

namespace {

void CheckDraws(const FrameDraws& draws, const RenderedFrame& frame, const char* function) {
  if (draws.width != frame.width || draws.height != frame.height) {
    throw std::invalid_argument(std::string(function) + ": the draws are for a " +
                                std::to_string(draws.width) + " x " + std::to_string(draws.height) +
                                " image, the frame is " + std::to_string(frame.width) + " x " +
                                std::to_string(frame.height));
  }
}

}  // namespace

void ApplyDepthNoise(const NoiseConfig& noise, const CameraIntrinsics& camera, RenderedFrame& frame,
                     const FrameDraws& draws, int threads) {
  CheckDepthSize(frame, "ApplyDepthNoise");
  CheckDraws(draws, frame, "ApplyDepthNoise");
  if (noise.depth_subpixel > 0 && draws.depth_normal.size() != frame.depth_m.size()) {
    throw std::invalid_argument("ApplyDepthNoise: the draws were made without depth noise");
  }
  DepthModel(noise, camera, frame, draws.depth_key, draws.depth_normal.data(), threads);
}

void ApplyColorNoise(const NoiseConfig& noise, RenderedFrame& frame, const FrameDraws& draws,
                     int threads) {
  if (noise.color_noise_sigma <= 0) return;
  CheckDraws(draws, frame, "ApplyColorNoise");
  if (draws.colour_offset.size() != frame.rgb.size()) {
    throw std::invalid_argument("ApplyColorNoise: the draws were made without colour noise");
  }
  ForEachChannelBand(frame, threads, [&](size_t from, size_t to) {
    AddOffsetsPass(frame.rgb.data() + from, draws.colour_offset.data() + from, to - from);
  });
}

std::vector<std::uint16_t> DepthToMillimetres(const std::vector<float>& depth_m) {
  std::vector<std::uint16_t> depth_mm(depth_m.size());
  Millimetres(depth_m.data(), depth_mm.data(), depth_m.size());
  return depth_mm;
}

}  // namespace rigidcal::sim
