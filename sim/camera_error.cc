#include "sim/camera_error.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace rigidcal::sim {

double CameraUnitError::Ripple_m(double u, double v) const {
  if (!(ripple_rms_m > 0)) return 0.0;
  double sum = 0;
  for (int i = 0; i < kRippleWaves; ++i) {
    const Eigen::Vector2d& k = ripple_k[static_cast<size_t>(i)];
    sum += std::cos(k.x() * u + k.y() * v + ripple_phase[static_cast<size_t>(i)]);
  }
  return ripple_rms_m * std::sqrt(2.0 / kRippleWaves) * sum;
}

CameraUnitError DrawCameraUnitError(const NoiseConfig& noise, const CameraIntrinsics& nominal,
                                    std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 2 * std::numbers::pi);
  // Every draw made whatever the knobs, in a fixed order, so that one knob's level does not move
  // another's draw.
  const Eigen::Vector3d rotation(gauss(rng), gauss(rng), gauss(rng));
  const Eigen::Vector3d translation(gauss(rng), gauss(rng), gauss(rng));
  const double dfx = gauss(rng), dfy = gauss(rng), dcx = gauss(rng), dcy = gauss(rng),
               dk1 = gauss(rng);
  CameraUnitError unit;
  unit.nominal = unit.true_camera = nominal;
  for (int i = 0; i < kRippleWaves; ++i) {
    // Random Fourier features of a Gaussian covariance exp(-r^2 / (2 L^2)): the wave vectors
    // normal with sd 1/L per axis, the phases uniform.
    const double kx = gauss(rng), ky = gauss(rng);
    unit.ripple_k[static_cast<size_t>(i)] = Eigen::Vector2d(kx, ky) / noise.depth_ripple_length_px;
    unit.ripple_phase[static_cast<size_t>(i)] = uniform(rng);
  }
  unit.ripple_rms_m = noise.depth_ripple_mm * 1e-3;

  const double angle_sigma = noise.color_depth_extrinsic_deg * std::numbers::pi / 180;
  unit.extrinsic_error = noise.color_depth_extrinsic_deg > 0 || noise.color_depth_extrinsic_mm > 0;
  if (unit.extrinsic_error) {
    const Eigen::Vector3d omega = angle_sigma * rotation;
    if (omega.norm() > 0) {
      unit.X_CD.linear() = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
    }
    unit.X_CD.translation() = noise.color_depth_extrinsic_mm * 1e-3 * translation;
  }
  unit.intrinsics_error =
      noise.intrinsics_focal_px > 0 || noise.intrinsics_principal_px > 0 || noise.intrinsics_k1 > 0;
  if (unit.intrinsics_error) {
    CameraIntrinsics& t = unit.true_camera;
    t.fx += noise.intrinsics_focal_px * dfx;
    t.fy += noise.intrinsics_focal_px * dfy;
    t.cx += noise.intrinsics_principal_px * dcx;
    t.cy += noise.intrinsics_principal_px * dcy;
    t.distortion = {noise.intrinsics_k1 * dk1, 0, 0, 0, 0};
  }
  return unit;
}

double DrawDepthDrift(double sigma_m, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  return sigma_m * gauss(rng);
}

Eigen::Vector2d ProjectWithTrueCamera(const CameraUnitError& unit, const Eigen::Vector3d& p_C) {
  return ProjectToPixel(unit.intrinsics_error ? unit.true_camera : unit.nominal, p_C);
}

Eigen::Vector3d PipelinePoint(const CameraUnitError& unit, const Eigen::Vector3d& p_C,
                              double scale_bias, double drift_m, Eigen::Vector2d* pixel) {
  const Eigen::Vector3d p_aligned = unit.X_CD * p_C;
  const Eigen::Vector2d q = ProjectWithTrueCamera(unit, p_aligned);
  if (pixel != nullptr) *pixel = q;
  const double z = (p_aligned.z() + unit.Ripple_m(q.x(), q.y()) + drift_m) * (1 + scale_bias);
  return BackProjectPixel(unit.nominal, q, z);
}

void RemapToTrueCamera(const CameraUnitError& unit, RenderedFrame& frame) {
  if (!unit.intrinsics_error) return;
  const int W = frame.width, H = frame.height;
  const CameraIntrinsics& nominal = unit.nominal;
  std::vector<std::uint8_t> rgb(frame.rgb.size(), 0);
  std::vector<float> depth(frame.depth_m.size(), 0.0f);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      // The true pixel's ray, then where the nominal pinhole rendered it.
      const Eigen::Vector3d ray = BackProjectPixel(unit.true_camera, Eigen::Vector2d(u, v), 1.0);
      const double x = nominal.fx * ray.x() + nominal.cx, y = nominal.fy * ray.y() + nominal.cy;
      const int u0 = static_cast<int>(std::floor(x)), v0 = static_cast<int>(std::floor(y));
      if (u0 < 0 || v0 < 0 || u0 + 1 >= W || v0 + 1 >= H) continue;
      const double a = x - u0, b = y - v0;
      const double w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
      const size_t s[4] = {static_cast<size_t>(v0) * W + u0, static_cast<size_t>(v0) * W + u0 + 1,
                           static_cast<size_t>(v0 + 1) * W + u0,
                           static_cast<size_t>(v0 + 1) * W + u0 + 1};
      const size_t out = static_cast<size_t>(v) * W + u;
      for (int c = 0; c < 3; ++c) {
        double level = 0;
        for (int k = 0; k < 4; ++k) level += w[k] * frame.rgb[3 * s[k] + c];
        rgb[3 * out + c] = static_cast<std::uint8_t>(std::clamp(std::round(level), 0.0, 255.0));
      }
      bool all = true;
      double inverse = 0;
      for (int k = 0; k < 4; ++k) {
        const float z = frame.depth_m[s[k]];
        all = all && z > 0;
        if (z > 0) inverse += w[k] / z;
      }
      if (all) {
        depth[out] = static_cast<float>(1.0 / inverse);
      } else {
        const int nu = static_cast<int>(std::lround(x)), nv = static_cast<int>(std::lround(y));
        depth[out] = frame.depth_m[static_cast<size_t>(nv) * W + nu];
      }
    }
  }
  frame.rgb = std::move(rgb);
  frame.depth_m = std::move(depth);
}

void FattenDepthEdges(double window_px, RenderedFrame& frame) {
  const int half = static_cast<int>(std::floor(window_px / 2));
  if (half < 1) return;
  const int W = frame.width, H = frame.height;
  const std::vector<float>& exact = frame.depth_m;
  std::vector<float> out = exact;
  const float step = static_cast<float>(kFatteningStep_m);
  auto at = [&](int u, int v) { return exact[static_cast<size_t>(v) * W + u]; };
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const float z = at(u, v);
      if (!(z > 0)) continue;
      // On the near side of a step: some 4-neighbour is farther by more than the step (or has no
      // data behind it).
      bool near_side = false;
      const int du[4] = {-1, 1, 0, 0}, dv[4] = {0, 0, -1, 1};
      for (int k = 0; k < 4; ++k) {
        const int nu = u + du[k], nv = v + dv[k];
        if (nu < 0 || nv < 0 || nu >= W || nv >= H) continue;
        if (at(nu, nv) > z + step) near_side = true;
      }
      if (!near_side) continue;
      // It wins every match whose window holds it: the pixels within half a window that lie
      // farther by more than the step take its depth (the nearest such, where several compete).
      for (int wv = std::max(0, v - half); wv <= std::min(H - 1, v + half); ++wv) {
        for (int wu = std::max(0, u - half); wu <= std::min(W - 1, u + half); ++wu) {
          const size_t i = static_cast<size_t>(wv) * W + wu;
          if (exact[i] > z + step && z < out[i]) out[i] = z;
        }
      }
    }
  }
  frame.depth_m = std::move(out);
}

void AddDepthErrors(const CameraUnitError& unit, double drift_m, RenderedFrame& frame) {
  if (!(unit.ripple_rms_m > 0) && drift_m == 0) return;
  const int W = frame.width, H = frame.height;
  // cos(kx u + ky v + phase) = cos(kx u) cos(ky v + phase) - sin(kx u) sin(ky v + phase): the
  // waves' column and row factors once per frame.
  const bool ripple = unit.ripple_rms_m > 0;
  const int waves = ripple ? kRippleWaves : 0;
  std::vector<double> cu(static_cast<size_t>(waves) * W), su(cu.size());
  std::vector<double> cv(static_cast<size_t>(waves) * H), sv(cv.size());
  for (int i = 0; i < waves; ++i) {
    const Eigen::Vector2d& k = unit.ripple_k[static_cast<size_t>(i)];
    for (int u = 0; u < W; ++u) {
      cu[static_cast<size_t>(u) * waves + i] = std::cos(k.x() * u);
      su[static_cast<size_t>(u) * waves + i] = std::sin(k.x() * u);
    }
    for (int v = 0; v < H; ++v) {
      const double a = k.y() * v + unit.ripple_phase[static_cast<size_t>(i)];
      cv[static_cast<size_t>(v) * waves + i] = std::cos(a);
      sv[static_cast<size_t>(v) * waves + i] = std::sin(a);
    }
  }
  const double amplitude = unit.ripple_rms_m * std::sqrt(2.0 / kRippleWaves);
  for (int v = 0; v < H; ++v) {
    const double* cvv = cv.data() + static_cast<size_t>(v) * waves;
    const double* svv = sv.data() + static_cast<size_t>(v) * waves;
    for (int u = 0; u < W; ++u) {
      float& z = frame.depth_m[static_cast<size_t>(v) * W + u];
      if (!(z > 0)) continue;
      const double* cuu = cu.data() + static_cast<size_t>(u) * waves;
      const double* suu = su.data() + static_cast<size_t>(u) * waves;
      double sum = 0;
      for (int i = 0; i < waves; ++i) sum += cuu[i] * cvv[i] - suu[i] * svv[i];
      const double moved = z + amplitude * sum + drift_m;
      z = static_cast<float>(std::max(0.0, moved));
    }
  }
}

CameraErrorLevels CameraErrorLevelsOf(const NoiseConfig& noise) {
  CameraErrorLevels levels;
  levels.depth_scale_bias = noise.depth_scale_bias;
  levels.depth_drift_m = noise.depth_drift_mm * 1e-3;
  levels.depth_ripple_m = noise.depth_ripple_mm * 1e-3;
  levels.depth_ripple_length_px = noise.depth_ripple_length_px;
  levels.extrinsic_m = noise.color_depth_extrinsic_mm * 1e-3;
  levels.extrinsic_rad = noise.color_depth_extrinsic_deg * std::numbers::pi / 180;
  levels.focal_px = noise.intrinsics_focal_px;
  levels.principal_px = noise.intrinsics_principal_px;
  levels.k1 = noise.intrinsics_k1;
  return levels;
}

}  // namespace rigidcal::sim
