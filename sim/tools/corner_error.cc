// Measures the rendered pipeline's ArUco corner localisation error as a physical quantity, for
// docs/fast-mode.md and the analytic sensor model's corner terms (sim/analytic_sensor.cc): for the
// captures of many seeds of the cell, each corner that vision::DetectMarker refines minus the true
// corner projected with the camera's true pose, in pixels, in the corner's own frame:
//   inward      along the corner's bisector (the sum of the unit vectors along its two edges in the
//               image), positive towards the marker's inside;
//   tangential  across the bisector, the bisector turned +90 degrees in the image (x right, y
//   down):
//               the same sense around the outline at all four corners, so a common tangential error
//               is a turn of the marker about its normal (both sim::CornerFrameOf, the model's
//               own);
//   edge_1/2    the displacement inwards, normal to each of the corner's two edges (towards corner
//               k+1 and towards k-1): what cornerSubPix fixes across each edge.
// Beside them, what it might depend on: the marker's apparent side (px), the viewing angle, the
// edges' angle to the pixel grid, and the true corner's sub-pixel phase.
//
//   rigidcal_corner_error [SEEDS [FIRST_SEED [default|colour-noise-free|noise-free [EXTRA [CSV]]]]]
//
// SEEDS seeds from FIRST_SEED (default 40 from 1) of the default cell (models/cell.yaml), each run
// through the touching procedure (rig/touching.h, the dataset's 5 captures, whose colour noise is
// the dataset's), then EXTRA further views per seed at ECM joints drawn from a seeded generator
// (the insertion and the pan/tilt spread the marker's apparent size and angle beyond the
// procedure's). colour-noise-free: every knob as configured but color_noise_sigma = 0 (the
// renderer's own corner error, on the same geometry); noise-free: every knob at zero (one cell for
// every seed). CSV: one row per corner. Prints the summary tables that docs/fast-mode.md quotes.
// RIGIDCAL_CORNER_REFINEMENT=edge_fit in the environment measures the outline fit's corners
// (vision::CornerRefinement::kEdgeFit) instead of cornerSubPix's.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "calib/camera_model.h"
#include "calib/frames.h"
#include "calib/units.h"
#include "rig/touching.h"
#include "sim/analytic_sensor.h"
#include "sim/config.h"
#include "sim/simulator.h"
#include "vision/aruco_detection.h"

namespace {

using namespace rigidcal;

// The simulator's rig, with every capture's true camera pose noted beside the rendered frame.
class NotingRig : public rig::Rig, rig::Camera {
 public:
  explicit NotingRig(sim::Simulator& simulator) : simulator_(simulator) {}
  std::vector<std::string> arm_names() const override { return simulator_.arm_names(); }
  rig::Arm& arm(std::string_view name) override { return simulator_.arm(name); }
  rig::Camera& camera() override { return *this; }
  CameraIntrinsics intrinsics() const override { return simulator_.intrinsics(); }
  rig::RgbdFrame capture() override {
    X_WC_.push_back(simulator_.true_X_WC());
    return simulator_.camera().capture();
  }
  const std::vector<Eigen::Isometry3d>& X_WC_at_capture() const { return X_WC_; }

 private:
  sim::Simulator& simulator_;
  std::vector<Eigen::Isometry3d> X_WC_;
};

struct Corner {
  std::uint64_t seed = 0;
  int view = 0;    // 0..4 the procedure's captures, 5.. the extra views
  int corner = 0;  // OpenCV's order
  Eigen::Vector2d error_px = Eigen::Vector2d::Zero();  // detected - true
  double inward_px = 0, tangential_px = 0, edge1_px = 0, edge2_px = 0;
  double side_px = 0;         // the mean of the corner's two sides
  double view_angle_deg = 0;  // the marker's, between its normal and the ray to its centre
  double edge_angle_deg = 0;  // the corner's first edge against the pixel grid, in [0, 45]
  // The marker's turn against the pixel grid, in (-45, 45] (sim::CornerFrameOf): the angle of the
  // edge from corner k to k + 1 in the image (x right, y down, positive clockwise on screen), less
  // the nearest multiple of 90 degrees; the same for all four corners of a square seen face-on.
  double grid_turn_deg = 0;
  double corner_angle_deg = 0;                      // the image angle between its two edges
  Eigen::Vector2d phase = Eigen::Vector2d::Zero();  // the true corner's sub-pixel part, [-0.5, 0.5)
};

struct Stats {
  double mean = 0, sd = 0;
  int n = 0;
};

Stats Of(const std::vector<double>& values) {
  Stats s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  for (double v : values) s.mean += v / s.n;
  double sum2 = 0;
  for (double v : values) sum2 += (v - s.mean) * (v - s.mean);
  s.sd = s.n > 1 ? std::sqrt(sum2 / (s.n - 1)) : 0;
  return s;
}

double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const Stats sa = Of(a), sb = Of(b);
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - sa.mean) * (b[i] - sb.mean);
  return sum / ((a.size() - 1) * sa.sd * sb.sd);
}

Eigen::Vector2d Perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

vision::MarkerDetectionOptions DetectionOptions() {
  vision::MarkerDetectionOptions options;
  const char* refinement = std::getenv("RIGIDCAL_CORNER_REFINEMENT");
  if (refinement != nullptr && std::string(refinement) == "edge_fit")
    options.corner_refinement = vision::CornerRefinement::kEdgeFit;
  return options;
}

// The corners of one view, measured.
std::vector<Corner> Measure(const rig::RgbdFrame& frame, const Eigen::Isometry3d& X_WC,
                            const Board& board, std::uint64_t seed, int view) {
  const cv::Mat rgb(frame.camera.height, frame.camera.width, CV_8UC3,
                    const_cast<std::uint8_t*>(frame.rgb.data()));
  const vision::MarkerDetection detection =
      vision::DetectMarker(rgb, frame.camera, board, DetectionOptions());
  if (!detection.usable) {
    std::fprintf(stderr, "seed %llu view %d: %s\n", static_cast<unsigned long long>(seed), view,
                 detection.reason.c_str());
    return {};
  }
  // The marker frame M is W (calib/board.h; the MJCF prints the marker's top at W's z = 0).
  const Eigen::Isometry3d X_CM = X_WC.inverse();
  const Eigen::Matrix<double, 3, 4> p_CCorner = X_CM * MarkerCornersInMarker(board.marker_size_m);
  std::array<Eigen::Vector2d, 4> truth;
  for (int k = 0; k < 4; ++k) truth[k] = ProjectToPixel(frame.camera, p_CCorner.col(k));
  const Eigen::Vector3d n_C = X_CM.linear().col(2);
  const double view_angle =
      std::acos(std::min(1.0, std::abs(n_C.dot(X_CM.translation().normalized()))));
  std::vector<Corner> out;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d t = truth[k], next = truth[(k + 1) % 4], prev = truth[(k + 3) % 4];
    const Eigen::Vector2d u1 = (next - t).normalized(), u2 = (prev - t).normalized();
    // The analytic sensor model's own corner frame, so that the tool measures what it models.
    const sim::CornerFrame corner_frame = sim::CornerFrameOf(truth, k);
    // Each edge's normal towards the marker's inside (towards the corner's other edge).
    Eigen::Vector2d n1 = Perp(u1), n2 = Perp(u2);
    if (n1.dot(u2) < 0) n1 = -n1;
    if (n2.dot(u1) < 0) n2 = -n2;
    Corner c;
    c.seed = seed;
    c.view = view;
    c.corner = k;
    c.error_px = detection.corners_px[k] - t;
    c.inward_px = c.error_px.dot(corner_frame.inward);
    c.tangential_px = c.error_px.dot(corner_frame.tangential);
    c.edge1_px = c.error_px.dot(n1);
    c.edge2_px = c.error_px.dot(n2);
    c.side_px = 0.5 * ((next - t).norm() + (prev - t).norm());
    c.view_angle_deg = view_angle * kDegPerRad;
    double a = std::fmod(std::abs(std::atan2(u1.y(), u1.x())) * kDegPerRad, 90.0);
    c.edge_angle_deg = std::min(a, 90.0 - a);
    c.grid_turn_deg = corner_frame.grid_turn_rad * kDegPerRad;
    c.corner_angle_deg = std::acos(std::clamp(u1.dot(u2), -1.0, 1.0)) * kDegPerRad;
    c.phase = t - t.array().round().matrix();
    out.push_back(c);
  }
  return out;
}

void PrintRow(const char* label, const std::vector<const Corner*>& cs) {
  std::vector<double> in, tan, e1, e2, dx, dy;
  for (const Corner* c : cs) {
    in.push_back(c->inward_px);
    tan.push_back(c->tangential_px);
    e1.push_back(c->edge1_px);
    e2.push_back(c->edge2_px);
    dx.push_back(c->error_px.x());
    dy.push_back(c->error_px.y());
  }
  const Stats i = Of(in), t = Of(tan), a = Of(e1), b = Of(e2), x = Of(dx), y = Of(dy);
  std::printf(
      "| %s | %d | %+.4f +- %.4f | %+.4f +- %.4f | %+.4f +- %.4f | %+.4f +- %.4f | %+.4f +- %.4f | "
      "%+.4f +- %.4f |\n",
      label, i.n, i.mean, i.sd, t.mean, t.sd, a.mean, a.sd, b.mean, b.sd, x.mean, x.sd, y.mean,
      y.sd);
}

void PrintHeader(const char* what) {
  std::printf(
      "\n| %s | corners | inward (px) | tangential (px) | edge 1 (px) | edge 2 (px) | x (px) "
      "| y (px) |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
      what);
}

// Rows binned by a quantity, at the given edges.
template <typename F>
void Binned(const char* what, const std::vector<Corner>& corners, F value,
            const std::vector<double>& edges) {
  PrintHeader(what);
  for (size_t b = 0; b + 1 < edges.size(); ++b) {
    std::vector<const Corner*> in_bin;
    for (const Corner& c : corners) {
      const double v = value(c);
      if (v >= edges[b] && v < edges[b + 1]) in_bin.push_back(&c);
    }
    if (in_bin.empty()) continue;
    char label[64];
    std::snprintf(label, sizeof label, "%.3g to %.3g", edges[b], edges[b + 1]);
    PrintRow(label, in_bin);
  }
}

// Least squares y = a + b x.
std::pair<double, double> Line(const std::vector<double>& x, const std::vector<double>& y) {
  const Stats sx = Of(x), sy = Of(y);
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - sx.mean) * (y[i] - sy.mean);
    sxx += (x[i] - sx.mean) * (x[i] - sx.mean);
  }
  const double b = sxy / sxx;
  return {sy.mean - b * sx.mean, b};
}

void Summarise(const std::vector<Corner>& corners, int procedure_views) {
  std::vector<const Corner*> all, procedure, extra;
  for (const Corner& c : corners) {
    all.push_back(&c);
    (c.view < procedure_views ? procedure : extra).push_back(&c);
  }
  PrintHeader("views");
  PrintRow("all", all);
  PrintRow("the procedure's captures", procedure);
  if (!extra.empty()) PrintRow("the extra views", extra);
  PrintHeader("corner");
  for (int k = 0; k < 4; ++k) {
    std::vector<const Corner*> of;
    for (const Corner& c : corners) {
      if (c.corner == k) of.push_back(&c);
    }
    PrintRow(std::to_string(k).c_str(), of);
  }
  PrintHeader("capture");
  for (int v = 0; v < procedure_views; ++v) {
    std::vector<const Corner*> of;
    for (const Corner& c : corners) {
      if (c.view == v) of.push_back(&c);
    }
    PrintRow(std::to_string(v).c_str(), of);
  }
  Binned("side (px)", corners, [](const Corner& c) { return c.side_px; },
         {0, 50, 60, 70, 75, 80, 85, 90, 100, 120, 1000});
  Binned("viewing angle (deg)", corners, [](const Corner& c) { return c.view_angle_deg; },
         {0, 10, 20, 30, 40, 50, 60});
  Binned("edge angle to the grid (deg)", corners, [](const Corner& c) { return c.edge_angle_deg; },
         {0, 2, 5, 10, 20, 30, 45.01});
  Binned("signed turn against the grid (deg)", corners,
         [](const Corner& c) { return c.grid_turn_deg; },
         {-45, -20, -15, -10, -6, -3, -1, 1, 3, 6, 10, 15, 20, 45.01});
  Binned("corner angle in the image (deg)", corners,
         [](const Corner& c) { return c.corner_angle_deg; }, {0, 80, 85, 88, 92, 95, 100, 180});
  Binned("|phase| along the bisector (px)", corners,
         [](const Corner& c) { return std::abs(c.phase.x()) + std::abs(c.phase.y()); },
         {0, 0.2, 0.4, 0.6, 0.8, 1.01});

  // The inward bias against the apparent side: a line in 1 / side and in side.
  std::vector<double> side, inv_side, inward;
  for (const Corner& c : corners) {
    side.push_back(c.side_px);
    inv_side.push_back(1 / c.side_px);
    inward.push_back(c.inward_px);
  }
  const auto [a0, a1] = Line(side, inward);
  const auto [b0, b1] = Line(inv_side, inward);
  std::vector<double> res_side, res_inv;
  for (size_t i = 0; i < side.size(); ++i) {
    res_side.push_back(inward[i] - a0 - a1 * side[i]);
    res_inv.push_back(inward[i] - b0 - b1 * inv_side[i]);
  }
  std::printf(
      "\ninward = %+.4f %+.6f side_px (residual sd %.4f px); inward = %+.4f %+.3f / side_px "
      "(residual sd %.4f px); sd about the mean %.4f px; corr(inward, side) %+.3f\n",
      a0, a1, Of(res_side).sd, b0, b1, Of(res_inv).sd, Of(inward).sd, Correlation(side, inward));

  // The tangential error against the marker's turn against the grid, and the inward one against
  // its size.
  std::vector<double> turn, tangential_of;
  for (const Corner& c : corners) {
    turn.push_back(c.grid_turn_deg);
    tangential_of.push_back(c.tangential_px);
  }
  const auto [t0, t1] = Line(turn, tangential_of);
  std::vector<double> res_turn;
  for (size_t i = 0; i < turn.size(); ++i) res_turn.push_back(tangential_of[i] - t0 - t1 * turn[i]);
  std::printf(
      "tangential = %+.4f %+.5f turn_deg (residual sd %.4f px; sd about the mean %.4f px; corr "
      "%+.3f)\n",
      t0, t1, Of(res_turn).sd, Of(tangential_of).sd, Correlation(turn, tangential_of));

  // The analytic sensor model's terms (sim/analytic_sensor.h, RenderedCornerError): a constant
  // inward bias b, a common tangential error -a sin(4 theta) of the grid turn theta (a
  // least-squares fit through the origin: the error must vanish, by symmetry, where an edge lies
  // along the grid or along its diagonal), and what is left, per corner, with its correlations.
  {
    double sxy = 0, sxx = 0;
    for (const Corner& c : corners) {
      const double s4 = std::sin(4 * c.grid_turn_deg / kDegPerRad);
      sxy += s4 * c.tangential_px;
      sxx += s4 * s4;
    }
    const double a = -sxy / sxx;
    const double b = Of(inward).mean;
    std::map<std::pair<std::uint64_t, int>, std::array<std::array<double, 2>, 4>> residual;
    std::map<std::pair<std::uint64_t, int>, int> count;
    std::vector<double> r_in, r_tan;
    for (const Corner& c : corners) {
      const double ri = c.inward_px - b;
      const double rt = c.tangential_px + a * std::sin(4 * c.grid_turn_deg / kDegPerRad);
      residual[{c.seed, c.view}][c.corner] = {ri, rt};
      ++count[{c.seed, c.view}];
      r_in.push_back(ri);
      r_tan.push_back(rt);
    }
    std::printf(
        "\nmodel: inward bias b = %.4f px, residual sd %.4f px; tangential -a sin(4 theta), a = "
        "%.4f px, residual sd %.4f px (mean %+.4f px); corr of a corner's two residuals %+.3f\n",
        b, Of(r_in).sd, a, Of(r_tan).sd, Of(r_tan).mean, Correlation(r_in, r_tan));
    for (int j = 0; j < 2; ++j) {
      std::vector<double> adj_a, adj_b, opp_a, opp_b, next_a, next_b, mean;
      for (const auto& [key, r] : residual) {
        if (count[key] != 4) continue;
        double m = 0;
        for (int k = 0; k < 4; ++k) {
          adj_a.push_back(r[k][j]);
          adj_b.push_back(r[(k + 1) % 4][j]);
          if (k < 2) {
            opp_a.push_back(r[k][j]);
            opp_b.push_back(r[k + 2][j]);
          }
          m += r[k][j] / 4;
        }
        mean.push_back(m);
        const auto next = residual.find({key.first + 1, key.second});
        if (key.second < procedure_views && next != residual.end() && count[next->first] == 4) {
          for (int k = 0; k < 4; ++k) {
            next_a.push_back(r[k][j]);
            next_b.push_back(next->second[k][j]);
          }
        }
      }
      std::printf(
          "  %s residual: corr adjacent corners %+.3f, opposite %+.3f; the view's 4-corner mean "
          "sd %.4f px (independent: %.4f); corr (seed s, seed s+1) at the same capture %+.3f\n",
          j == 0 ? "inward    " : "tangential", Correlation(adj_a, adj_b),
          Correlation(opp_a, opp_b), Of(mean).sd, Of(j == 0 ? r_in : r_tan).sd / 2,
          next_a.size() > 2 ? Correlation(next_a, next_b) : 0.0);
    }
  }

  // The structure within a view: each view's 4 corners, their residuals about the overall means.
  const Stats inward_all = Of(inward);
  std::vector<double> tangential;
  for (const Corner& c : corners) tangential.push_back(c.tangential_px);
  const Stats tangential_all = Of(tangential);
  std::map<std::pair<std::uint64_t, int>, std::array<const Corner*, 4>> views;
  for (const Corner& c : corners) views[{c.seed, c.view}][c.corner] = &c;
  // Pairs of corners of one view: adjacent (k, k+1) and opposite (k, k+2).
  std::vector<double> adj_a[2], adj_b[2], opp_a[2], opp_b[2];
  std::vector<double> view_mean[2];
  for (const auto& [key, v] : views) {
    double sum[2] = {0, 0};
    for (int k = 0; k < 4; ++k) {
      const double r[2] = {v[k]->inward_px - inward_all.mean,
                           v[k]->tangential_px - tangential_all.mean};
      const double s[2] = {v[(k + 1) % 4]->inward_px - inward_all.mean,
                           v[(k + 1) % 4]->tangential_px - tangential_all.mean};
      const double o[2] = {v[(k + 2) % 4]->inward_px - inward_all.mean,
                           v[(k + 2) % 4]->tangential_px - tangential_all.mean};
      for (int j = 0; j < 2; ++j) {
        adj_a[j].push_back(r[j]);
        adj_b[j].push_back(s[j]);
        if (k < 2) {
          opp_a[j].push_back(r[j]);
          opp_b[j].push_back(o[j]);
        }
        sum[j] += r[j] / 4;
      }
    }
    for (int j = 0; j < 2; ++j) view_mean[j].push_back(sum[j]);
  }
  const char* names[2] = {"inward", "tangential"};
  std::printf("\nwithin a view (%zu views), residuals about the overall mean:\n", views.size());
  for (int j = 0; j < 2; ++j) {
    const double sd = j == 0 ? inward_all.sd : tangential_all.sd;
    const Stats m = Of(view_mean[j]);
    std::printf(
        "  %-10s sd per corner %.4f px; corr adjacent corners %+.3f, opposite %+.3f; the view's "
        "4-corner mean has sd %.4f px (independent corners: %.4f px)\n",
        names[j], sd, Correlation(adj_a[j], adj_b[j]), Correlation(opp_a[j], opp_b[j]), m.sd,
        sd / 2);
  }
  // inward-tangential correlation per corner.
  std::printf("  corr(inward, tangential) of one corner %+.3f\n", Correlation(inward, tangential));

  // Between views: the same seed's procedure captures (different ECM poses, the same cell), and
  // the same capture of consecutive seeds (the same nominal pose, another jittered cell), corner by
  // corner.
  std::vector<double> same_seed_a[2], same_seed_b[2], same_view_a[2], same_view_b[2];
  for (const auto& [key, v] : views) {
    if (key.second >= procedure_views) continue;
    const auto next_view = views.find({key.first, key.second + 1});
    const auto next_seed = views.find({key.first + 1, key.second});
    for (int k = 0; k < 4; ++k) {
      const double r[2] = {v[k]->inward_px, v[k]->tangential_px};
      if (next_view != views.end() && key.second + 1 < procedure_views) {
        const double s[2] = {next_view->second[k]->inward_px, next_view->second[k]->tangential_px};
        for (int j = 0; j < 2; ++j) {
          same_seed_a[j].push_back(r[j]);
          same_seed_b[j].push_back(s[j]);
        }
      }
      if (next_seed != views.end()) {
        const double s[2] = {next_seed->second[k]->inward_px, next_seed->second[k]->tangential_px};
        for (int j = 0; j < 2; ++j) {
          same_view_a[j].push_back(r[j]);
          same_view_b[j].push_back(s[j]);
        }
      }
    }
  }
  std::printf("\nbetween views, corner by corner:\n");
  for (int j = 0; j < 2; ++j) {
    std::printf(
        "  %-10s corr(capture j, capture j+1 of the same seed) %+.3f (%zu pairs); corr(seed s, "
        "seed s+1 at the same capture) %+.3f (%zu pairs)\n",
        names[j], same_seed_a[j].size() > 2 ? Correlation(same_seed_a[j], same_seed_b[j]) : 0.0,
        same_seed_a[j].size(),
        same_view_a[j].size() > 2 ? Correlation(same_view_a[j], same_view_b[j]) : 0.0,
        same_view_a[j].size());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 40;
  const std::uint64_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const std::string noise = argc > 3 ? argv[3] : "default";
  const int extra = argc > 4 ? std::atoi(argv[4]) : 0;
  const std::string csv = argc > 5 ? argv[5] : "";
  sim::SimulationConfig config = sim::DefaultSimulationConfig();
  if (noise == "noise-free") {
    config.noise = sim::NoiseConfig::Zero();
  } else if (noise == "colour-noise-free") {
    config.noise.color_noise_sigma = 0;
  } else if (noise != "default") {
    std::fprintf(stderr, "unknown noise setting %s\n", noise.c_str());
    return 2;
  }
  rig::TouchingPlan plan;
  plan.arms = {std::string(kPsm1), std::string(kPsm2), std::string(kEcm)};
  plan.dot_count = config.cell.board.dot_count();
  plan.park_jp = config.procedure.park_jp;
  plan.ecm_calibration_jp = config.procedure.ecm_calibration_jp;
  plan.ecm_further_jp = config.procedure.ecm_further_jp;
  const int procedure_views = 1 + static_cast<int>(plan.ecm_further_jp.size());

  std::vector<Corner> corners;
  for (int s = 0; s < seeds; ++s) {
    const std::uint64_t seed = first + static_cast<std::uint64_t>(s);
    sim::Simulator simulator(config, seed);
    sim::SimulatedOperator touch_operator(simulator);
    NotingRig rig(simulator);
    const rig::TouchingRecord record = rig::RunTouchingProcedure(rig, touch_operator, plan);
    for (size_t j = 0; j < record.captures.size(); ++j) {
      for (const Corner& c : Measure(record.captures[j].frame, rig.X_WC_at_capture()[j],
                                     config.cell.board, seed, static_cast<int>(j)))
        corners.push_back(c);
    }
    // Extra views: pan and tilt within +-0.2 rad, insertion -0.05 to +0.07 m (the marker's side
    // from about 60 to 110 px), roll within +-1 rad.
    std::mt19937_64 rng(seed * 7919 + 17);
    std::uniform_real_distribution<double> pan(-0.2, 0.2), insertion(-0.05, 0.07), roll(-1, 1);
    for (int e = 0; e < extra; ++e) {
      Eigen::VectorXd q(4);
      q << pan(rng), pan(rng), insertion(rng), roll(rng);
      try {
        simulator.arm(kEcm).move_jp(q);
      } catch (const std::exception&) {
        continue;
      }
      const Eigen::Isometry3d X_WC = simulator.true_X_WC();
      for (const Corner& c : Measure(simulator.camera().capture(), X_WC, config.cell.board, seed,
                                     procedure_views + e))
        corners.push_back(c);
    }
    std::fprintf(stderr, "seed %llu done\n", static_cast<unsigned long long>(seed));
  }
  if (!csv.empty()) {
    std::ofstream out(csv);
    out << "seed,view,corner,dx_px,dy_px,inward_px,tangential_px,edge1_px,edge2_px,side_px,"
           "view_angle_deg,edge_angle_deg,grid_turn_deg,corner_angle_deg,phase_x_px,phase_y_px\n";
    for (const Corner& c : corners) {
      out << c.seed << ',' << c.view << ',' << c.corner << ',' << c.error_px.x() << ','
          << c.error_px.y() << ',' << c.inward_px << ',' << c.tangential_px << ',' << c.edge1_px
          << ',' << c.edge2_px << ',' << c.side_px << ',' << c.view_angle_deg << ','
          << c.edge_angle_deg << ',' << c.grid_turn_deg << ',' << c.corner_angle_deg << ','
          << c.phase.x() << ',' << c.phase.y() << '\n';
    }
  }
  std::printf("%s noise, %d seeds from %llu, %d extra views per seed: %zu corners\n", noise.c_str(),
              seeds, static_cast<unsigned long long>(first), extra, corners.size());
  Summarise(corners, procedure_views);
  return 0;
}
