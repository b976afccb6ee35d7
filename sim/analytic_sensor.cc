#include "sim/analytic_sensor.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "sim/mjcf.h"
#include "sim/renderer.h"
#include "sim/rgbd_noise.h"
#include "vision/aruco_detection.h"
#include "vision/depth_alignment.h"

namespace rigidcal::sim {
namespace {

// --- the corner noise (AnalyticSensorModelOf) ---------------------------------------------------
// cornerSubPix puts a corner where the image gradients of its two edges, inside its window, are
// orthogonal to the offsets from it; each edge's pixels fix the corner across that edge. The
// Cramer-Rao bound of a straight step edge's position, contrast C (grey levels), blurred by a
// Gaussian of blur_px, with white grey noise sigma_gray per pixel, from the pixels along edge_px
// of it (e.g. Kanatani, "Statistical Optimization for Geometric Computation"; the information per
// unit of edge length is integral (dI/dx)^2 dx = C^2 / (2 sqrt(pi) blur)):
//   sigma_edge = sigma_gray sqrt(2 sqrt(pi) blur_px / edge_px) / C.
// The factors, for the rendered cell:
//   sigma_gray  the grey image is 0.299 R + 0.587 G + 0.114 B (cv::COLOR_RGB2GRAY) of channels with
//               independent noise color_noise_sigma: sigma_gray = 0.668 sigma.
//   C           the marker's black against its white in the rendered image (kContrastLevels).
//   blur_px     MuJoCo's 4x multisampling and the texture's minification (the 600 px texture drawn
//               at about 80 px): about half a pixel (kBlurPx).
//   edge_px     ArUco's cornerSubPix window reaches 5 px (cornerRefinementWinSize) from the corner
//               along each edge (kEdgePx).
//   efficiency  cornerSubPix is not the efficient estimator the bound describes (it weights the
//               gradient products, and its noise enters squared): kEfficiency scales the bound to
//               the spread measured on rendered frames: 24 frames of seed 7's calibration view at
//               color_noise_sigma 24 gave 0.0805 px per coordinate against the bound's 0.0408 px
//               (contrast 234 measured on the same frames), a factor 1.97.
//               sim/test/analytic_sensor_rendered_test.cc checks the model at another noise level.
constexpr double kGreyWeight = 0.6683;   // sqrt(0.299^2 + 0.587^2 + 0.114^2)
constexpr double kContrastLevels = 234;  // measured: white 244.7, black 11.0 (grey levels)
constexpr double kBlurPx = 0.5;
constexpr double kEdgePx = 5;
constexpr double kEfficiency = 1.97;  // measured: 0.0805 px at sigma 24, the bound 0.0408 px

std::string Px(const Eigen::Vector2d& pixel) {
  std::ostringstream text;
  text.precision(4);
  text << "(" << pixel.x() << ", " << pixel.y() << ") px";
  return text.str();
}

bool InImage(const CameraIntrinsics& camera, const Eigen::Vector2d& pixel) {
  return pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() <= camera.width - 1 &&
         pixel.y() <= camera.height - 1;
}

AnalyticMarkerPose Unusable(const std::string& reason, const Eigen::Isometry3d& X_CM) {
  return {false, reason, X_CM};
}

// Draws n standard normals: always all of them, so the stream keeps its pace.
template <size_t n>
std::array<double, n> Draw(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::array<double, n> values{};
  for (double& v : values) v = gauss(rng);
  return values;
}

// The pixels of a disc of radius r (metres) whose normal makes cos_incidence with the ray at depth
// z: its projected area (pi r^2 (f/z)^2 cos) less the one-pixel erosion of the finders' masks
// (its outline, 2 pi r f/z), at least 0.
int FinderPixels(const CameraIntrinsics& camera, double area_m2, double outline_m, double z_m,
                 double cos_incidence) {
  const double f = camera.fx / z_m;
  return static_cast<int>(std::max(0.0, area_m2 * f * f * cos_incidence - outline_m * f));
}

}  // namespace

CornerFrame CornerFrameOf(const std::array<Eigen::Vector2d, 4>& corners_px, int k) {
  const Eigen::Vector2d& corner = corners_px[static_cast<size_t>(k)];
  const Eigen::Vector2d to_next =
      (corners_px[static_cast<size_t>((k + 1) % 4)] - corner).normalized();
  const Eigen::Vector2d to_previous =
      (corners_px[static_cast<size_t>((k + 3) % 4)] - corner).normalized();
  CornerFrame frame;
  frame.inward = (to_next + to_previous).normalized();
  frame.tangential = Eigen::Vector2d(-frame.inward.y(), frame.inward.x());
  const double turn = std::atan2(to_next.y(), to_next.x());
  frame.grid_turn_rad = turn - 0.5 * std::numbers::pi * std::round(turn / (0.5 * std::numbers::pi));
  return frame;
}

// The rendered pipeline's corner error, measured by sim/tools/corner_error.cc (docs/fast-mode.md,
// "The rendered corner error"): over 1260 corners (seeds 1..40 of the default cell, 5 procedure
// captures and 5 further views each, marker sides 60 to 95 px, viewing angles 5 to 30 degrees,
// colour noise off, so the renderer and OpenCV alone):
//   inward      mean 0.122 px, sd 0.079 px; weakly smaller on larger markers (-0.002 px per px of
//               side) and at larger sub-pixel phase (0.16 px near a pixel centre to 0.09 px half a
//               pixel off), both inside the sd and drawn as its residual;
//   tangential  -0.204 sin(4 theta) px (theta the marker's turn against the pixel grid: zero along
//               the grid and along its diagonal, 0.2 px at 22.5 degrees, the same sense at all four
//               corners, so it turns the colour pose about the marker's normal by up to 0.2 deg),
//               residual sd 0.097 px.
// The residuals' correlation between a view's corners is +0.04 to +0.10, between the same capture
// of consecutive seeds +0.05: independent draws. Colour noise at the default 2 levels changes
// every figure by under 0.001 px.
Eigen::Vector2d RenderedCornerError(const AnalyticSensorModel& model,
                                    const std::array<Eigen::Vector2d, 4>& true_corners_px, int k,
                                    double g_inward, double g_tangential) {
  const CornerFrame frame = CornerFrameOf(true_corners_px, k);
  const double inward = model.corner_inward_bias_px + model.corner_inward_sd_px * g_inward;
  const double tangential = -model.corner_turn_amplitude_px * std::sin(4 * frame.grid_turn_rad) +
                            model.corner_tangential_sd_px * g_tangential;
  return inward * frame.inward + tangential * frame.tangential;
}

double AnalyticSensorModel::DepthReadingRms_m(double z_m) const {
  const double stereo = depth_stereo_rms_per_m2 * z_m * z_m;
  return std::sqrt(stereo * stereo + depth_step_m * depth_step_m / 12.0);
}

double AnalyticSensorModel::FinderDepthReadingRms_m(double z_m) const {
  const double stereo = depth_stereo_rms_per_m2 * z_m * z_m;
  return std::sqrt(stereo * stereo + finder_depth_step_m * finder_depth_step_m / 12.0);
}

AnalyticSensorModel AnalyticSensorModelOf(const SimulationConfig& config) {
  const NoiseConfig& noise = config.noise;
  AnalyticSensorModel model;
  // The rendered camera's intrinsics.
  model.camera = PinholeIntrinsicsFromFovy(kCameraName, config.camera.width, config.camera.height,
                                           config.camera.fovy_deg);
  model.board = config.cell.board;
  model.true_marker_size_m = TrueBoardOf(config.cell.board, noise.board_print_scale).marker_size_m;
  model.corner_sigma_px = kEfficiency * kGreyWeight * noise.color_noise_sigma *
                          std::sqrt(2 * std::sqrt(std::numbers::pi) * kBlurPx / kEdgePx) /
                          kContrastLevels;
  model.depth_scale_bias = noise.depth_scale_bias;
  model.depth_drift_sigma_m = noise.depth_drift_mm * 1e-3;
  model.depth_stereo_rms_per_m2 = DepthNoiseRms(noise, 1.0);
  // The dataset's 16UC1 images round to 1 mm whatever the quantisation knob (sim/rgbd_noise.h
  // DepthToMillimetres); a coarser knob rounds first. The benchmark's in-memory frames keep the
  // depth as the knob rounded it (rig::RgbdFrame::depth_m), which is what the finders read.
  model.depth_step_m = std::max(1e-3, noise.depth_quantisation_mm * 1e-3);
  model.finder_depth_step_m = std::max(0.0, noise.depth_quantisation_mm * 1e-3);
  model.min_range_m = MinimumRange(noise);
  const vision::AlignmentOptions alignment;
  model.region_radius_m = config.cell.board.dot_radius_m + alignment.region_margin_m;
  model.min_valid_fraction = alignment.min_valid_fraction;
  model.min_points = alignment.min_points;
  model.max_correction_fraction = alignment.max_correction_fraction;
  model.ring_outer_diameter_m = config.cell.ring_outer_diameter_m;
  model.ring_tube_diameter_m = config.cell.ring_tube_diameter_m;
  model.tip_sphere_radius_m = config.cell.psm1_marker_diameter_m / 2;
  return model;
}

std::vector<std::string> KnobsWithoutEffectInAnalyticMode() {
  // grazing_margin_deg: the only surfaces the model measures are the flat board around the marker,
  // the ring and the sphere, and it invalidates no pixel by incidence. depth_edge_jump_mm: it has
  // no depth edges (the rendered mode loses the ring's and sphere's outline pixels to it).
  // depth_edge_window_px: the same edges; what fattening moves there is the board round the ring
  // and behind the sphere (foreground depth spread onto it), which the finders, fitting the
  // object's own pixels, do not read.
  return {"grazing_margin_deg", "depth_edge_jump_mm", "depth_edge_window_px"};
}

AnalyticMarkerObservation ObserveMarker(const AnalyticSensorModel& model,
                                        const Eigen::Isometry3d& X_CM_true, std::mt19937_64& rng,
                                        double drift_m) {
  const std::array<double, 8> corner_noise = Draw<8>(rng);
  const std::array<double, 3> plane_noise = Draw<3>(rng);
  const std::array<double, 8> corner_residual = Draw<8>(rng);
  AnalyticMarkerObservation observation;
  const CameraIntrinsics& camera = model.camera;
  observation.expected_rms_m = model.DepthReadingRms_m(X_CM_true.translation().z());

  // Step 2.1: the corners, projected with their noise, and the pose from them as vision/ solves it.
  const Eigen::Matrix<double, 3, 4> p_CCorner =
      X_CM_true * MarkerCornersInMarker(model.true_marker_size_m);
  auto not_found = [&](const std::string& why) {
    observation.colour_only = observation.depth_plane = observation.colour_range =
        Unusable("marker not found: " + why, Eigen::Isometry3d::Identity());
    return observation;
  };
  std::array<Eigen::Vector2d, 4> true_px, corners_px;
  for (int k = 0; k < 4; ++k) {
    if (!(p_CCorner(2, k) > 0)) return not_found("the marker is behind the camera");
    // The true camera makes the pixels (camera_error.h); the pose is solved with the nominal one.
    true_px[static_cast<size_t>(k)] =
        model.camera_error.intrinsics_error
            ? ProjectWithTrueCamera(model.camera_error, p_CCorner.col(k))
            : ProjectToPixel(camera, p_CCorner.col(k));
  }
  for (int k = 0; k < 4; ++k) {
    corners_px[static_cast<size_t>(k)] =
        true_px[static_cast<size_t>(k)] +
        RenderedCornerError(model, true_px, k, corner_residual[2 * k], corner_residual[2 * k + 1]) +
        model.corner_sigma_px * Eigen::Vector2d(corner_noise[2 * k], corner_noise[2 * k + 1]);
    if (!InImage(camera, corners_px[static_cast<size_t>(k)])) {
      return not_found("its corner " + std::to_string(k) + " at " +
                       Px(corners_px[static_cast<size_t>(k)]) + " is outside the colour image");
    }
  }
  vision::MarkerDetection detection;
  detection.found = true;
  vision::EstimateMarkerPoseFromCorners(corners_px, camera, model.board, {}, &detection);
  observation.marker_found = true;
  observation.corners_px = detection.corners_px;
  observation.reprojection_rms_px = detection.reprojection_rms_px;
  observation.min_side_px = detection.min_side_px;
  observation.viewing_angle_rad = detection.viewing_angle_rad;
  const Eigen::Isometry3d X_CM_colour = detection.X_CM;
  if (!detection.usable) {
    observation.colour_only = observation.depth_plane = observation.colour_range =
        Unusable(detection.reason, X_CM_colour);
    return observation;
  }
  observation.colour_only = {true, "", X_CM_colour};

  // Step 2.2's board region about the colour pose's centre: which of it has depth (in the image,
  // in front, beyond the minimum range), sampled evenly over the disc's area, and how many pixels
  // it covers (the area of its projected outline times the in-image fraction).
  const double R = model.region_radius_m;
  constexpr int kRings = 10, kSpokes = 24, kOutline = 72;
  int inside = 0, valid = 0;
  // With the camera unit's errors or a drift, the valid points as the pipeline back-projects them.
  const bool systematic = model.camera_error.any() || drift_m != 0;
  std::vector<Eigen::Vector3d> pipeline_points;
  for (int i = 0; i < kRings; ++i) {
    const double r = R * std::sqrt((i + 0.5) / kRings);
    for (int j = 0; j < kSpokes; ++j) {
      const double a = 2 * std::numbers::pi * (j + 0.5 * (i % 2)) / kSpokes;
      const Eigen::Vector3d p_M(r * std::cos(a), r * std::sin(a), 0);
      const Eigen::Vector3d p_C = X_CM_colour * p_M;
      if (!(p_C.z() > 0) || !InImage(camera, ProjectToPixel(camera, p_C))) continue;
      ++inside;
      if ((X_CM_true * p_M).z() >= model.min_range_m) {
        ++valid;
        if (systematic) {
          pipeline_points.push_back(
              PipelinePoint(model.camera_error, X_CM_true * p_M, model.depth_scale_bias, drift_m));
        }
      }
    }
  }
  double area_px = 0;
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  bool outline_in_front = true;
  for (int k = 0; k <= kOutline; ++k) {
    const double a = 2 * std::numbers::pi * k / kOutline;
    const Eigen::Vector3d p_C = X_CM_colour * Eigen::Vector3d(R * std::cos(a), R * std::sin(a), 0);
    if (!(p_C.z() > 0)) outline_in_front = false;
    const Eigen::Vector2d pixel = ProjectToPixel(camera, p_C);
    if (k > 0) area_px += previous.x() * pixel.y() - pixel.x() * previous.y();
    previous = pixel;
  }
  area_px = outline_in_front ? std::abs(area_px) / 2 : 0;
  const double in_image_fraction = double(inside) / (kRings * kSpokes);
  observation.region_pixels = static_cast<int>(area_px * in_image_fraction);
  observation.valid_fraction = inside > 0 ? double(valid) / inside : 0.0;
  const int valid_points = static_cast<int>(observation.region_pixels * observation.valid_fraction);
  if (observation.valid_fraction < model.min_valid_fraction || valid_points < model.min_points) {
    std::ostringstream why;
    why.precision(3);
    why << "the board region has too little valid depth: about " << valid_points << " of "
        << observation.region_pixels << " pixels within " << R * 1e3 << " mm of the marker centre ("
        << 100 * observation.valid_fraction << " %; at least " << 100 * model.min_valid_fraction
        << " % and " << model.min_points << " points are needed)";
    observation.depth_plane = observation.colour_range = Unusable(why.str(), X_CM_colour);
    return observation;
  }

  // The plane as the depth gives it: the true board plane (M's x-y plane) with every point scaled
  // by 1 + bias about the camera, which moves its point along the ray and keeps its normal; and the
  // least-squares fit's white noise over the valid points. A reading's noise is along its ray in
  // depth; across the plane it is sigma_z |n . r| / r_z. Over N points spread uniformly on a disc
  // of radius R (in-plane variance R^2 / 4 per axis) the fit's offset has sigma_n / sqrt(N) and its
  // normal tilts by sigma_n / (sqrt(N) R / 2) about each in-plane axis.
  const Eigen::Vector3d p_CM = X_CM_true.translation();
  Eigen::Vector3d n_C = X_CM_true.linear().col(2);
  if (n_C.dot(p_CM) > 0) n_C = -n_C;
  const Eigen::Vector3d ray = p_CM.normalized();
  const double sigma_n = observation.expected_rms_m * std::abs(n_C.dot(ray)) / ray.z();
  const double sqrt_n = std::sqrt(static_cast<double>(valid_points));
  const double tilt_sigma = sigma_n / (sqrt_n * R / 2);
  // The plane without the white noise: the true one scaled by the bias, or, with systematic
  // errors, the least-squares plane through the pipeline's points (centroid, and the direction
  // of least spread, turned to face the camera).
  Eigen::Vector3d n_plane = n_C, p_plane_exact = (1 + model.depth_scale_bias) * p_CM;
  if (systematic && pipeline_points.size() >= 3) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : pipeline_points) centroid += p;
    centroid /= static_cast<double>(pipeline_points.size());
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : pipeline_points) {
      scatter += (p - centroid) * (p - centroid).transpose();
    }
    n_plane = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
    if (n_plane.dot(n_C) < 0) n_plane = -n_plane;
    p_plane_exact = centroid;
  }
  const Eigen::Vector3d n_fit = (n_plane + tilt_sigma * plane_noise[1] * X_CM_true.linear().col(0) +
                                 tilt_sigma * plane_noise[2] * X_CM_true.linear().col(1))
                                    .normalized();
  const Eigen::Vector3d p_plane = p_plane_exact + sigma_n / sqrt_n * plane_noise[0] * n_C;
  const double range_m = X_CM_colour.translation().norm();
  auto aligned = [&](const Eigen::Vector3d& p_CP) {
    const Eigen::Isometry3d X_CM = vision::AlignPoseOnPlane(X_CM_colour, p_CP, n_fit);
    const double correction = (X_CM.translation() - X_CM_colour.translation()).norm();
    if (correction > model.max_correction_fraction * range_m) {
      std::ostringstream why;
      why.precision(3);
      why << "depth and colour disagree: the depth plane moves the marker centre by "
          << correction * 1e3 << " mm, more than " << 100 * model.max_correction_fraction
          << " % of its " << range_m * 1e3 << " mm range";
      return Unusable(why.str(), X_CM_colour);
    }
    return AnalyticMarkerPose{true, "", X_CM};
  };
  observation.depth_plane = aligned(p_plane);
  observation.colour_range = aligned(X_CM_colour.translation());
  observation.correction_translation_m =
      (observation.depth_plane.X_CM.translation() - X_CM_colour.translation()).norm();
  return observation;
}

AnalyticPoint ObserveRingCentre(const AnalyticSensorModel& model, const Eigen::Vector3d& p_C_true,
                                const Eigen::Vector3d& n_C, std::mt19937_64& rng, double drift_m) {
  const std::array<double, 3> noise = Draw<3>(rng);
  AnalyticPoint point;
  const CameraIntrinsics& camera = model.camera;
  if (!(p_C_true.z() > 0)) {
    point.reason = "no ring in view (it is behind the camera)";
    return point;
  }
  point.pixel = model.camera_error.intrinsics_error
                    ? ProjectWithTrueCamera(model.camera_error, p_C_true)
                    : ProjectToPixel(camera, p_C_true);
  if (!InImage(camera, point.pixel)) {
    point.reason = "no ring in view (its centre projects to " + Px(point.pixel) +
                   ", outside the colour image)";
    return point;
  }
  if (p_C_true.z() < model.min_range_m) {
    point.reason = "no ring in view (nearer than the depth's minimum range: no depth)";
    return point;
  }
  const double outer = model.ring_outer_diameter_m / 2, tube = model.ring_tube_diameter_m / 2;
  const double inner = outer - 2 * tube;
  const Eigen::Vector3d n = n_C.dot(p_C_true) > 0 ? Eigen::Vector3d(-n_C) : n_C;
  const Eigen::Vector3d ray = p_C_true.normalized();
  point.points =
      FinderPixels(camera, std::numbers::pi * (outer * outer - inner * inner),
                   2 * std::numbers::pi * (outer + inner), p_C_true.z(), std::abs(n.dot(ray)));
  constexpr int kMinRingPoints = 30;  // FindRing's
  if (point.points < kMinRingPoints) {
    point.reason =
        "no ring in view (" + std::to_string(point.points) + " ring-coloured pixels with depth)";
    return point;
  }
  // The biased depth scales the board under the ring about the camera; the fit keeps the ring's
  // centre half a tube above that plane.
  const double sigma =
      model.FinderDepthReadingRms_m(p_C_true.z()) / std::sqrt(double(point.points));
  // With the camera unit's errors, the board under the ring as the pipeline back-projects it.
  const Eigen::Vector3d surface =
      model.camera_error.any() || drift_m != 0
          ? PipelinePoint(model.camera_error, p_C_true - tube * n, model.depth_scale_bias, drift_m)
          : Eigen::Vector3d((1 + model.depth_scale_bias) * (p_C_true - tube * n));
  point.p_C = surface + tube * n + sigma * Eigen::Vector3d(noise[0], noise[1], noise[2]);
  point.found = true;
  return point;
}

AnalyticPoint ObserveSphereCentre(const AnalyticSensorModel& model, const Eigen::Vector3d& p_C_true,
                                  std::mt19937_64& rng, double drift_m) {
  const std::array<double, 3> noise = Draw<3>(rng);
  AnalyticPoint point;
  const CameraIntrinsics& camera = model.camera;
  if (!(p_C_true.z() > 0)) {
    point.reason = "the marker is not in view (behind the camera)";
    return point;
  }
  point.pixel = model.camera_error.intrinsics_error
                    ? ProjectWithTrueCamera(model.camera_error, p_C_true)
                    : ProjectToPixel(camera, p_C_true);
  if (!InImage(camera, point.pixel)) {
    point.reason = "the marker is not in view (its centre projects to " + Px(point.pixel) +
                   ", outside the colour image)";
    return point;
  }
  if (p_C_true.z() < model.min_range_m) {
    point.reason = "the marker's pixels have no depth (nearer than the minimum range)";
    return point;
  }
  const double r = model.tip_sphere_radius_m;
  point.points =
      FinderPixels(camera, std::numbers::pi * r * r, 2 * std::numbers::pi * r, p_C_true.z(), 1.0);
  constexpr int kMinPixels = 12;  // FindTipMarker's
  if (point.points < kMinPixels) {
    point.reason = "the marker is not in view (" + std::to_string(point.points) + " marker pixels)";
    return point;
  }
  // The near surface as the biased depth sees it, the centre one radius behind it along the ray.
  const Eigen::Vector3d ray = p_C_true.normalized();
  const double sigma =
      model.FinderDepthReadingRms_m(p_C_true.z()) / std::sqrt(double(point.points));
  const Eigen::Vector3d surface =
      model.camera_error.any() || drift_m != 0
          ? PipelinePoint(model.camera_error, p_C_true - r * ray, model.depth_scale_bias, drift_m)
          : Eigen::Vector3d((1 + model.depth_scale_bias) * (p_C_true - r * ray));
  point.p_C = surface + r * ray + sigma * Eigen::Vector3d(noise[0], noise[1], noise[2]);
  point.found = true;
  return point;
}

}  // namespace rigidcal::sim
