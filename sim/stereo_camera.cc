#include "sim/stereo_camera.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "calib/units.h"
#include "sim/counter_random.h"
#include "sim/pixel_pass.h"
#include "sim/rgbd_noise.h"

namespace rigidcal::sim {

Eigen::Isometry3d TrueRightEyeInLeft(const CameraConfig& camera, const NoiseConfig& noise) {
  const double fy_px = camera.height / 2.0 / std::tan(camera.fovy_deg * kRadPerDeg / 2);
  return Eigen::Translation3d(camera.baseline_m, 0.0, 0.0) *
         Eigen::AngleAxisd(std::atan(noise.stereo_epipolar_px / fy_px), Eigen::Vector3d::UnitX());
}

void ApplyLensBlur(double sigma_px, RenderedFrame& frame) {
  if (sigma_px <= 0) return;
  cv::Mat rgb(frame.height, frame.width, CV_8UC3, frame.rgb.data());
  // The kernel out to 4 sigma (odd); the border reflected, as a lens sees past the sensor's edge.
  const int half = static_cast<int>(std::ceil(4 * sigma_px));
  cv::GaussianBlur(rgb.clone(), rgb, cv::Size(2 * half + 1, 2 * half + 1), sigma_px, sigma_px,
                   cv::BORDER_REFLECT_101);
}

WarpField ImageWarpField(int width, int height, double rms_px, std::uint64_t key) {
  if (width < 2 || height < 2) throw std::invalid_argument("ImageWarpField: an image below 2 px");
  if (!(rms_px >= 0)) throw std::invalid_argument("ImageWarpField: a negative or NaN rms");
  WarpField field;
  field.width = width;
  field.height = height;
  const size_t pixels = static_cast<size_t>(width) * height;
  if (rms_px == 0) {
    field.dx.assign(pixels, 0.0f);
    field.dy.assign(pixels, 0.0f);
    return field;
  }
  // Nodes from one spacing before the first pixel to one after the last (cv::resize maps the
  // grid's extent onto the image's).
  const int nodes_u = (width + kImageWarpSpacing_px - 1) / kImageWarpSpacing_px + 3;
  const int nodes_v = (height + kImageWarpSpacing_px - 1) / kImageWarpSpacing_px + 3;
  std::uint64_t n = 0;
  const auto axis = [&](std::vector<float>& out) {
    cv::Mat grid(nodes_v, nodes_u, CV_32F);
    for (int v = 0; v < nodes_v; ++v) {
      for (int u = 0; u < nodes_u; ++u) grid.at<float>(v, u) = NormalDeviate(key, n++);
    }
    cv::Mat dense;
    cv::resize(grid, dense, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
    double squares = 0;
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) squares += std::pow(dense.at<float>(v, u), 2);
    }
    const double scale = rms_px / std::sqrt(squares / static_cast<double>(pixels));
    out.resize(pixels);
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u)
        out[static_cast<size_t>(v) * width + u] = static_cast<float>(dense.at<float>(v, u) * scale);
    }
  };
  axis(field.dx);
  axis(field.dy);
  return field;
}

void ApplyWarpField(const WarpField& field, RenderedFrame& frame, int threads) {
  if (frame.width < 2 || frame.height < 2) {
    throw std::invalid_argument("ApplyWarpField: an image below 2 px");  // nothing to reflect
  }
  const size_t pixels = static_cast<size_t>(frame.width) * frame.height;
  if (field.width != frame.width || field.height != frame.height || field.dx.size() != pixels ||
      field.dy.size() != pixels) {
    throw std::invalid_argument("ApplyWarpField: the field is " + std::to_string(field.width) +
                                " x " + std::to_string(field.height) + ", the image " +
                                std::to_string(frame.width) + " x " + std::to_string(frame.height));
  }
  // Keys's cubic convolution (a = -0.5, Catmull-Rom) in double precision, each output pixel from
  // the 4 x 4 input pixels round p - d(p). It reproduces linear functions exactly, so that it moves
  // what it resamples by exactly the field (an image's centroid by d: the Lanczos kernels, which
  // do not, moved a blob by up to 14 % less; OpenCV's remap rounds the positions to 1/32 px).
  const auto keys = [](double x) {
    x = std::abs(x);
    if (x < 1) return (1.5 * x - 2.5) * x * x + 1;
    if (x < 2) return ((-0.5 * x + 2.5) * x - 4) * x + 2;
    return 0.0;
  };
  const std::vector<std::uint8_t> in = frame.rgb;
  const int w = frame.width, h = frame.height;
  const auto reflect = [](int i, int n) {  // BORDER_REFLECT_101
    while (i < 0 || i >= n) i = i < 0 ? -i : 2 * (n - 1) - i;
    return i;
  };
  // Each output pixel from the input alone: the same bytes whatever the number of threads.
  ForEachBand(h, threads, [&](int first_row, int end_row) {
    for (int v = first_row; v < end_row; ++v) {
      for (int u = 0; u < w; ++u) {
        const size_t i = static_cast<size_t>(v) * w + u;
        // Where the output samples the input, kept within 2 px of the image (the border is
        // reflected there anyway), so that no field, however large, takes an index out of int's
        // range.
        const double su = std::clamp(u - static_cast<double>(field.dx[i]), -2.0, w + 1.0);
        const double sv = std::clamp(v - static_cast<double>(field.dy[i]), -2.0, h + 1.0);
        const int u0 = static_cast<int>(std::floor(su)), v0 = static_cast<int>(std::floor(sv));
        double wu[4], wv[4];  // the weights sum to 1 at every phase
        for (int k = 0; k < 4; ++k) {
          wu[k] = keys(su - (u0 - 1 + k));
          wv[k] = keys(sv - (v0 - 1 + k));
        }
        // The 4 x 4 pixels' offsets in `in`: reflected at the border, plain inside (the same
        // pixels and the same sums either way).
        size_t rows[4], columns[4];
        const bool inside = u0 >= 1 && u0 + 2 < w && v0 >= 1 && v0 + 2 < h;
        for (int k = 0; k < 4; ++k) {
          rows[k] = static_cast<size_t>(inside ? v0 - 1 + k : reflect(v0 - 1 + k, h)) * w * 3;
          columns[k] = static_cast<size_t>(inside ? u0 - 1 + k : reflect(u0 - 1 + k, w)) * 3;
        }
        double out[3] = {0, 0, 0};
        for (int j = 0; j < 4; ++j) {
          const std::uint8_t* row = &in[rows[j]];
          for (int k = 0; k < 4; ++k) {
            const double weight = wv[j] * wu[k];
            const std::uint8_t* pixel = row + columns[k];
            for (int c = 0; c < 3; ++c) out[c] += weight * pixel[c];
          }
        }
        for (int c = 0; c < 3; ++c) {
          frame.rgb[i * 3 + c] =
              static_cast<std::uint8_t>(std::clamp(std::lround(out[c]), 0L, 255L));
        }
      }
    }
  });
}

void ApplyImageWarp(double rms_px, std::uint64_t eye_key, RenderedFrame& frame, int threads) {
  if (rms_px <= 0) return;
  // Its own stream of the eye's key: the colour noise's draws (CounterBits(eye_key, i)) unchanged.
  constexpr std::uint64_t kWarpStream = 0x5741525046494c44ULL;  // "WARPFILD"
  ApplyWarpField(ImageWarpField(frame.width, frame.height, rms_px, Mix64(eye_key ^ kWarpStream)),
                 frame, threads);
}

StereoFrame RenderStereoPair(Renderer& renderer, mjData& data, const TrueCell& cell,
                             std::uint64_t left_key, std::uint64_t right_key) {
  if (!cell.config().camera.stereo() || cell.right_camera_id() < 0) {
    throw std::invalid_argument("RenderStereoPair: the cell's camera is " +
                                cell.config().camera.model + ", not " + kCameraModelStereo);
  }
  const NoiseConfig& noise = cell.config().noise;
  const int threads = PixelPassThreads();
  StereoFrame out;
  out.width = renderer.width();
  out.height = renderer.height();
  RenderedFrame left = renderer.Render(data, cell.camera_id());
  ApplyImageWarp(noise.image_warp_px, left_key, left, threads);
  ApplyLensBlur(noise.lens_blur_px, left);
  ApplyColorNoise(noise, left, left_key, threads);
  out.left_rgb = std::move(left.rgb);
  RenderedFrame right = renderer.Render(data, cell.right_camera_id());
  ApplyImageWarp(noise.image_warp_px, right_key, right, threads);
  ApplyLensBlur(noise.lens_blur_px, right);
  ApplyColorNoise(noise, right, right_key, threads);
  out.right_rgb = std::move(right.rgb);
  return out;
}

}  // namespace rigidcal::sim
