#include "vision/corner_edge_fit.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rigidcal::vision {

namespace {

using Polygon = std::vector<Eigen::Vector2d>;

// Sutherland-Hodgman: the part of `in` where n . p <= c.
Polygon Clip(const Polygon& in, const Eigen::Vector2d& n, double c) {
  Polygon out;
  const size_t count = in.size();
  for (size_t i = 0; i < count; ++i) {
    const Eigen::Vector2d& a = in[i];
    const Eigen::Vector2d& b = in[(i + 1) % count];
    const double da = n.dot(a) - c, db = n.dot(b) - c;
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

double Area(const Polygon& p) {
  double twice = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return std::abs(twice) / 2;
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

bool IsConvex(const std::array<Eigen::Vector2d, 4>& q) {
  int sign = 0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d e1 = q[(k + 1) % 4] - q[k], e2 = q[(k + 2) % 4] - q[(k + 1) % 4];
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    const int s = cross > 0 ? 1 : cross < 0 ? -1 : 0;
    if (s == 0 || (sign != 0 && s != sign)) return false;
    sign = s;
  }
  return true;
}

struct BandPixel {
  int u, v;
  double value;
};

}  // namespace

double PixelCoverage(const std::array<Eigen::Vector2d, 4>& quad, int u, int v) {
  Polygon p(quad.begin(), quad.end());
  p = Clip(p, {1, 0}, u + 0.5);
  p = Clip(p, {-1, 0}, -(u - 0.5));
  p = Clip(p, {0, 1}, v + 0.5);
  p = Clip(p, {0, -1}, -(v - 0.5));
  return p.size() < 3 ? 0.0 : Area(p);
}

EdgeFitResult FitMarkerOutline(const cv::Mat& gray, const std::array<Eigen::Vector2d, 4>& start_px,
                               const EdgeFitOptions& options) {
  if (gray.type() != CV_8UC1) throw std::invalid_argument("FitMarkerOutline: gray must be CV_8UC1");
  for (const Eigen::Vector2d& c : start_px) {
    if (!c.allFinite()) throw std::invalid_argument("FitMarkerOutline: a corner is not finite");
  }
  EdgeFitResult result;
  result.corners_px = start_px;
  if (!IsConvex(start_px)) {
    result.reason = "the corners do not make a convex quadrilateral";
    return result;
  }
  double side = 0;
  for (int k = 0; k < 4; ++k) side += (start_px[(k + 1) % 4] - start_px[k]).norm() / 4;
  const double band = std::min(options.band_cells * side / 6, options.max_band_px);

  // The band's pixels, chosen once about the starting outline.
  Eigen::Vector2d low = start_px[0], high = start_px[0];
  for (const Eigen::Vector2d& c : start_px) {
    low = low.cwiseMin(c);
    high = high.cwiseMax(c);
  }
  const int u0 = static_cast<int>(std::floor(low.x() - band - 1)),
            u1 = static_cast<int>(std::ceil(high.x() + band + 1)),
            v0 = static_cast<int>(std::floor(low.y() - band - 1)),
            v1 = static_cast<int>(std::ceil(high.y() + band + 1));
  if (u0 < 0 || v0 < 0 || u1 >= gray.cols || v1 >= gray.rows) {
    result.reason = "the marker's outline is too near the image's border";
    return result;
  }
  std::vector<BandPixel> pixels;
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      const Eigen::Vector2d p(u, v);
      double edge = std::numeric_limits<double>::infinity(), corner = edge;
      for (int k = 0; k < 4; ++k) {
        edge = std::min(edge, SegmentDistance(p, start_px[k], start_px[(k + 1) % 4]));
        corner = std::min(corner, (p - start_px[k]).norm());
      }
      if (edge <= band && corner > options.corner_exclusion_px)
        pixels.push_back({u, v, static_cast<double>(gray.at<std::uint8_t>(v, u))});
    }
  }
  result.pixels = static_cast<int>(pixels.size());
  if (pixels.size() < 40) {
    result.reason = "the marker is too small for an edge fit";
    return result;
  }

  // Parameters: the 8 corner coordinates, then W and B.
  std::array<Eigen::Vector2d, 4> q = start_px;
  const int n = static_cast<int>(pixels.size());
  Eigen::VectorXd coverage(n);
  auto covered = [&](const std::array<Eigen::Vector2d, 4>& quad, Eigen::VectorXd* out) {
    for (int i = 0; i < n; ++i) (*out)(i) = PixelCoverage(quad, pixels[i].u, pixels[i].v);
  };
  covered(q, &coverage);
  // The levels for the starting outline: linear least squares, I = W (1 - A) + B A.
  {
    Eigen::MatrixXd A(n, 2);
    Eigen::VectorXd I(n);
    for (int i = 0; i < n; ++i) {
      A(i, 0) = 1 - coverage(i);
      A(i, 1) = coverage(i);
      I(i) = pixels[i].value;
    }
    const Eigen::Vector2d levels = (A.transpose() * A).ldlt().solve(A.transpose() * I);
    result.white = levels(0);
    result.black = levels(1);
  }
  if (!(result.white - result.black > 20)) {
    result.reason = "the marker's edges have no contrast";
    return result;
  }
  constexpr double h = 1e-3;  // px; coverage is piecewise quadratic in the corners
  Eigen::MatrixXd J(n, 10);
  Eigen::VectorXd r(n), plus(n), minus(n);
  double moved = 0;
  auto cost_of = [&](const Eigen::VectorXd& a, double white, double black) {
    double sum = 0;
    for (int i = 0; i < n; ++i)
      sum += std::pow(pixels[i].value - (white - (white - black) * a(i)), 2);
    return sum;
  };
  double cost = cost_of(coverage, result.white, result.black);
  Eigen::VectorXd trial(n);
  for (result.iterations = 0; result.iterations < options.max_iterations; ++result.iterations) {
    for (int i = 0; i < n; ++i) {
      r(i) = pixels[i].value - (result.white - (result.white - result.black) * coverage(i));
      J(i, 8) = 1 - coverage(i);
      J(i, 9) = coverage(i);
    }
    for (int j = 0; j < 8; ++j) {
      std::array<Eigen::Vector2d, 4> qp = q, qm = q;
      qp[j / 2][j % 2] += h;
      qm[j / 2][j % 2] -= h;
      covered(qp, &plus);
      covered(qm, &minus);
      J.col(j) = -(result.white - result.black) * (plus - minus) / (2 * h);
    }
    Eigen::VectorXd step = (J.transpose() * J).ldlt().solve(J.transpose() * r);
    if (!step.allFinite()) {
      result.reason = "the edge fit's normal equations are singular";
      return result;
    }
    moved = step.head<8>().cwiseAbs().maxCoeff();
    if (moved > 2) {
      result.reason = "the edge fit moved a corner by more than 2 px";
      return result;
    }
    // Gauss-Newton's step, halved until it lowers the cost. A pixel's coverage has kinks where an
    // edge parallel to the pixel grid crosses a pixel's side, so near such an edge the linear
    // model can promise a decrease that no step gives: then the fit is at its minimum to within
    // the step, which the test below accepts.
    bool lowered = false;
    for (int halving = 0; halving < 12 && !lowered; ++halving, step /= 2) {
      std::array<Eigen::Vector2d, 4> q_try = q;
      for (int j = 0; j < 8; ++j) q_try[j / 2][j % 2] += step(j);
      covered(q_try, &trial);
      const double cost_try = cost_of(trial, result.white + step(8), result.black + step(9));
      if (cost_try < cost) {
        lowered = true;
        const double gain = cost - cost_try;
        q = q_try;
        coverage = trial;
        result.white += step(8);
        result.black += step(9);
        cost = cost_try;
        moved = step.head<8>().cwiseAbs().maxCoeff();
        if (gain <= 1e-12 * cost) moved = 0;  // no longer worth a step
      }
    }
    // Converged: the corners move by under 1e-5 px, or no step lowers the cost (the minimum to
    // within 2^-12 of Gauss-Newton's step, itself under 2 px: 5e-4 px).
    if (!lowered || moved < 1e-5) {
      result.converged = true;
      break;
    }
  }
  // A blurred image (a real lens; the stereo cell's lens_blur_px) is not the sharp edge the model
  // draws: its cost has no exact zero, and Gauss-Newton crawls towards the blurred edge's half-way
  // line by steps of 1e-3 to 1e-5 px (a 1 px blur: not within 1e-5 px in 20 iterations). After
  // max_iterations, a last step under 1e-3 px is converged for any use of the corners.
  if (!result.converged && moved < 1e-3) result.converged = true;
  if (!result.converged) {
    std::ostringstream why;
    why << "the edge fit did not converge in " << options.max_iterations
        << " iterations (its last step moved a corner by " << moved << " px)";
    result.reason = why.str();
    return result;
  }
  double squared = 0;
  for (int i = 0; i < n; ++i) {
    squared +=
        std::pow(pixels[i].value - (result.white - (result.white - result.black) * coverage(i)), 2);
  }
  result.residual_rms = std::sqrt(squared / n);
  result.corners_px = q;
  return result;
}

}  // namespace rigidcal::vision
