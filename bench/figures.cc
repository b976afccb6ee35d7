#include "bench/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "calib/frames.h"
#include "calib/units.h"
#include "report/chart.h"
#include "report/statistics.h"

namespace rigidcal::bench {
namespace {

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::vector<const Method*> UsableMethods(const BenchResult& result) {
  std::vector<const Method*> usable;
  for (const Method& method : result.methods) {
    if (method.usable) usable.push_back(&method);
  }
  return usable;
}

int MethodIndex(const BenchResult& result, const std::string& name) {
  for (size_t i = 0; i < result.methods.size(); ++i) {
    if (result.methods[i].name == name) return static_cast<int>(i);
  }
  return 0;
}

cv::Mat PerLocationChart(const BenchResult& result, const GraspingResult& grasping,
                         const std::string& title) {
  std::vector<int> locations;
  for (const RingObservation& o : grasping.observations) {
    if (std::find(locations.begin(), locations.end(), o.location) == locations.end()) {
      locations.push_back(o.location);
    }
  }
  std::sort(locations.begin(), locations.end());
  std::vector<report::chart::Series> series;
  const std::vector<const Method*> usable = UsableMethods(result);
  const double width = 0.7;
  for (size_t m = 0; m < usable.size(); ++m) {
    report::chart::Series s;
    s.label = usable[m]->name;
    s.colour = report::chart::SeriesColour(MethodIndex(result, usable[m]->name));
    s.line = false;
    s.markers = true;
    for (int location : locations) {
      std::vector<double> errors;
      for (const GraspRow& row : grasping.rows) {
        if (row.method == usable[m]->name && row.location == location && row.reached)
          errors.push_back(row.error_m);
      }
      const report::ErrorStats stats = report::StatsOf(errors);
      double low = NAN, high = NAN;
      if (!errors.empty()) {
        low = *std::min_element(errors.begin(), errors.end()) * kMmPerM;
        high = stats.max_mm;
      }
      s.x.push_back(location - width / 2 +
                    width * (static_cast<double>(m) + 0.5) / static_cast<double>(usable.size()));
      s.y.push_back(stats.mean_mm);
      s.y_low.push_back(low);
      s.y_high.push_back(high);
    }
    series.push_back(std::move(s));
  }
  report::chart::Axes axes;
  axes.title = title;
  axes.x_label = "ring location (1..9: rows of the 3 x 3 grid, +y first; see docs/benchmarks.md)";
  axes.y_label = "tool-tip error to the ring centre [mm]  (dot: mean, bar: min..max)";
  axes.x_min = locations.empty() ? 0 : locations.front() - 0.5;
  axes.x_max = locations.empty() ? 1 : locations.back() + 0.5;
  for (int location : locations) axes.x_ticks.emplace_back(location, std::to_string(location));
  return report::chart::Chart(axes, series);
}

// --- dual-arm: Lambert cylindrical equal-area maps ------------------------------------------------

cv::Mat LambertPanel(const BenchResult& result, const std::string& method, double radius_m,
                     double scale_max_mm) {
  const cv::Size map(360, 200);  // 1 px per degree of longitude; sin(latitude) * 100
  const int left = 60, top = 36, bottom = 46;
  cv::Mat panel(top + map.height + bottom, left + map.width + 20, CV_8UC3,
                cv::Scalar(255, 255, 255));
  // The waypoints on a (plane, circle) grid: each pixel takes its nearest waypoint's deviation.
  const DualArmOptions& options = result.options.dual_arm;
  std::map<std::pair<long, long>, double> value;  // (plane step, circle step) -> mm
  for (const DualArmRow& row : result.dual_arm) {
    if (row.method != method || row.waypoint.radius_m != radius_m) continue;
    const long plane = std::lround(row.waypoint.plane_deg / options.plane_step_deg);
    const long circle = std::lround(row.waypoint.circle_deg / options.circle_step_deg);
    value[{plane, circle}] = row.reached ? row.deviation_m * kMmPerM : NAN;
  }
  const long planes = std::lround(std::ceil(180.0 / options.plane_step_deg - 1e-9));
  const long steps = std::lround(std::ceil(360.0 / options.circle_step_deg - 1e-9));
  cv::Mat area = panel(cv::Rect(left, top, map.width, map.height));
  for (int v = 0; v < map.height; ++v) {
    const double sin_latitude = 1.0 - (v + 0.5) / map.height * 2.0;
    const double latitude_deg = std::asin(sin_latitude) * kDegPerRad;
    for (int u = 0; u < map.width; ++u) {
      const double longitude = -180.0 + (u + 0.5);
      // A plane at phi covers longitudes phi (theta = latitude) and phi + 180 (theta = 180 - lat).
      double phi = longitude, theta = latitude_deg;
      if (phi < 0) phi += 180, theta = 180 - latitude_deg;
      long plane = std::lround(phi / options.plane_step_deg);
      if (plane >= planes) {  // wraps onto the plane at 0, on its other side
        plane = 0;
        theta = 180 - theta;
      }
      theta = std::fmod(theta + 360.0, 360.0);
      const long circle = std::lround(theta / options.circle_step_deg) % steps;
      const auto found = value.find({plane, circle});
      const double mm = found == value.end() ? NAN : found->second;
      area.at<cv::Vec3b>(v, u) = [&] {
        const cv::Scalar c = report::chart::Viridis(scale_max_mm > 0 ? mm / scale_max_mm : 0);
        return cv::Vec3b(static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                         static_cast<std::uint8_t>(c[2]));
      }();
    }
  }
  cv::rectangle(panel, cv::Rect(left - 1, top - 1, map.width + 2, map.height + 2),
                cv::Scalar(0, 0, 0), 1);
  for (int longitude = -180; longitude <= 180; longitude += 90) {
    const int x = left + longitude + 180;
    cv::line(panel, {x, top + map.height}, {x, top + map.height + 4}, cv::Scalar(0, 0, 0));
    report::chart::CentredText(panel, std::to_string(longitude), x, top + map.height + 18, 0.4);
  }
  for (double s : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
    const int y = top + static_cast<int>(std::lround((1.0 - s) / 2.0 * map.height));
    cv::line(panel, {left - 4, y}, {left, y}, cv::Scalar(0, 0, 0));
    report::chart::Text(panel, report::chart::TickLabel(s, 0.5), {left - 40, y + 4}, 0.4);
  }
  report::chart::CentredText(panel, "longitude [deg]", left + map.width / 2, top + map.height + 38,
                             0.42);
  report::chart::VerticalText(panel, "sin(latitude)", {12, top + map.height / 2}, 0.42);
  std::vector<double> deviations;
  for (const DualArmRow& row : result.dual_arm) {
    if (row.method == method && row.waypoint.radius_m == radius_m && row.reached)
      deviations.push_back(row.deviation_m);
  }
  const report::ErrorStats stats = report::StatsOf(deviations);
  report::chart::CentredText(panel,
                             method + "  (mean " + Format("%.3f", stats.mean_mm) + ", max " +
                                 Format("%.3f", stats.max_mm) + " mm)",
                             left + map.width / 2, 24, 0.48);
  return panel;
}

cv::Mat ColourBar(double max_mm, int width) {
  cv::Mat bar(70, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 60, right = width - 60;
  for (int x = left; x < right; ++x) {
    const cv::Scalar c = report::chart::Viridis(static_cast<double>(x - left) / (right - left));
    cv::line(bar, {x, 10}, {x, 30}, c);
  }
  cv::rectangle(bar, cv::Rect(left, 10, right - left, 20), cv::Scalar(0, 0, 0));
  const std::vector<double> ticks = report::chart::NiceTicks(0, max_mm, 6);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  for (double t : ticks) {
    if (t > max_mm) continue;
    const int x = left + static_cast<int>(std::lround(t / max_mm * (right - left)));
    cv::line(bar, {x, 30}, {x, 35}, cv::Scalar(0, 0, 0));
    report::chart::CentredText(bar, report::chart::TickLabel(t, step), x, 50, 0.42);
  }
  report::chart::CentredText(
      bar, "deviation of p_E1 - p_E2 from its mean [mm]  (grey: not reached)", width / 2, 66, 0.45);
  return bar;
}

// --- spiral: 3-D trajectories --------------------------------------------------------------------

struct View {
  double azimuth_rad = -0.6, elevation_rad = 0.5;
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const {
    const double ca = std::cos(azimuth_rad), sa = std::sin(azimuth_rad);
    const double x = ca * p.x() - sa * p.y();
    const double depth = sa * p.x() + ca * p.y();
    const double y = std::cos(elevation_rad) * p.z() - std::sin(elevation_rad) * depth;
    return {x, y};
  }
};

cv::Mat SpiralPanel(const BenchResult& result, const Method& method) {
  const cv::Size size(520, 460);
  cv::Mat panel(size, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<Eigen::Vector3d> kinematic, camera, truth;
  std::vector<double> errors;
  for (const SpiralRow& row : result.spiral.rows) {
    if (row.method != method.name || !row.measured) continue;
    kinematic.push_back(row.p_W_kinematic * kMmPerM);
    camera.push_back(row.p_W_camera * kMmPerM);
    truth.push_back(row.p_W_true * kMmPerM);
    errors.push_back(row.kinematic_vs_camera_m);
  }
  const View view;
  // The frame: a box around the data, from the board (z = 0) up.
  Eigen::Vector3d low(-60, -60, 0), high(60, 60, 60);
  for (const auto* set : {&kinematic, &camera, &truth}) {
    for (const Eigen::Vector3d& p : *set) low = low.cwiseMin(p), high = high.cwiseMax(p);
  }
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back(i & 1 ? high.x() : low.x(), i & 2 ? high.y() : low.y(),
                         i & 4 ? high.z() : low.z());
  }
  Eigen::Vector2d p_min(INFINITY, INFINITY), p_max(-INFINITY, -INFINITY);
  for (const Eigen::Vector3d& c : corners) {
    const Eigen::Vector2d q = view.Project(c);
    p_min = p_min.cwiseMin(q), p_max = p_max.cwiseMax(q);
  }
  const double scale = std::min((size.width - 90) / (p_max.x() - p_min.x()),
                                (size.height - 110) / (p_max.y() - p_min.y()));
  const auto to_pixel = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d q = view.Project(p);
    return cv::Point(static_cast<int>(std::lround(50 + (q.x() - p_min.x()) * scale)),
                     static_cast<int>(std::lround(size.height - 60 - (q.y() - p_min.y()) * scale)));
  };
  // Axes along the box's edges from its low corner, ticked in mm.
  const cv::Scalar axis_colour(60, 60, 60), grid(225, 225, 225);
  for (int i = 0; i < 8; ++i) {
    for (int bit : {1, 2, 4}) {
      if (i & bit) continue;
      cv::line(panel, to_pixel(corners[static_cast<size_t>(i)]),
               to_pixel(corners[static_cast<size_t>(i | bit)]), grid, 1, cv::LINE_AA);
    }
  }
  const char* names[3] = {"x_W [mm]", "y_W [mm]", "z_W [mm]"};
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d end = low;
    end[axis] = high[axis];
    cv::line(panel, to_pixel(low), to_pixel(end), axis_colour, 1, cv::LINE_AA);
    const std::vector<double> ticks = report::chart::NiceTicks(low[axis], high[axis], 4);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
    for (double t : ticks) {
      Eigen::Vector3d p = low;
      p[axis] = t;
      const cv::Point q = to_pixel(p);
      cv::circle(panel, q, 2, axis_colour, cv::FILLED);
      report::chart::Text(panel, report::chart::TickLabel(t, step),
                          q + cv::Point(axis == 2 ? -34 : -10, axis == 2 ? 4 : 16), 0.35,
                          axis_colour);
    }
    Eigen::Vector3d label = low;
    label[axis] = high[axis] + 0.12 * (high[axis] - low[axis]);
    report::chart::Text(panel, names[axis], to_pixel(label) + cv::Point(-20, 0), 0.42, axis_colour);
  }
  const auto polyline = [&](const std::vector<Eigen::Vector3d>& points, const cv::Scalar& colour,
                            int thickness) {
    std::vector<cv::Point> pixels;
    for (const Eigen::Vector3d& p : points) pixels.push_back(to_pixel(p));
    if (pixels.size() > 1) cv::polylines(panel, pixels, false, colour, thickness, cv::LINE_AA);
  };
  const cv::Scalar truth_colour(0, 0, 0), kinematic_colour(180, 119, 31),
      camera_colour(40, 39, 214);
  polyline(truth, truth_colour, 1);
  polyline(kinematic, kinematic_colour, 2);
  polyline(camera, camera_colour, 1);
  for (const Eigen::Vector3d& p : camera)
    cv::circle(panel, to_pixel(p), 2, camera_colour, cv::FILLED);
  const report::ErrorStats stats = report::StatsOf(errors);
  report::chart::CentredText(panel, method.name, size.width / 2, 22, 0.6);
  report::chart::CentredText(panel,
                             "|kinematic - camera|: mean " + Format("%.3f", stats.mean_mm) +
                                 ", max " + Format("%.3f", stats.max_mm) + " mm",
                             size.width / 2, 42, 0.42);
  int y = size.height - 40;
  for (const auto& [label, colour] : std::vector<std::pair<std::string, cv::Scalar>>{
           {"kinematic (X_WB1 measured_cp)", kinematic_colour},
           {"camera (X_WBk X_BkK X_KC p_C)", camera_colour},
           {"truth", truth_colour}}) {
    cv::line(panel, {20, y}, {44, y}, colour, 2, cv::LINE_AA);
    report::chart::Text(panel, label, {50, y + 4}, 0.4);
    y += 14;
  }
  return panel;
}

cv::Mat ReprojectionFigure(const BenchResult& result) {
  const SpiralResult& spiral = result.spiral;
  const rig::RgbdFrame& frame = spiral.overlay_frame;
  if (frame.rgb.empty()) return {};
  cv::Mat rgb(frame.camera.height, frame.camera.width, CV_8UC3,
              const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat image;
  cv::cvtColor(rgb, image, cv::COLOR_RGB2BGR);
  const SpiralFrame& overlay = spiral.frames.at(static_cast<size_t>(spiral.overlay_index));
  // Each method's tool positions (kinematics mapped into W by X_WB1), into the image through that
  // method's camera pose X_WC = X_WBk X_BkK X_KC: the calibration as a user would overlay it.
  std::vector<std::pair<std::string, std::vector<Eigen::Vector2d>>> tracks;
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const Method* method : UsableMethods(result)) {
    const Eigen::Isometry3d X_CW = method->CameraPoseInW(overlay.X_BkK).inverse();
    std::vector<Eigen::Vector2d> pixels;
    for (const SpiralRow& row : spiral.rows) {
      if (row.method != method->name || !std::isfinite(row.kinematic_vs_true_m)) continue;
      const Eigen::Vector3d p_C = X_CW * row.p_W_kinematic;
      if (p_C.z() <= 0) continue;
      pixels.push_back(ProjectToPixel(frame.camera, p_C));
      lo = lo.cwiseMin(pixels.back()), hi = hi.cwiseMax(pixels.back());
    }
    tracks.emplace_back(method->name, std::move(pixels));
  }
  std::vector<Eigen::Vector2d> detected, truth;
  const Eigen::Isometry3d X_CW_true = spiral.X_WC_true_overlay.inverse();
  for (const SpiralFrame& f : spiral.frames) {
    if (f.marker.found) detected.push_back(ProjectToPixel(frame.camera, f.marker.p_C));
    if (f.reached) truth.push_back(ProjectToPixel(frame.camera, X_CW_true * f.p_W_true));
  }
  for (const auto& p : truth) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (!std::isfinite(lo.x())) return {};
  // Crop around the spiral and enlarge, so that millimetres are visible.
  const int margin = 30;
  cv::Rect crop(static_cast<int>(lo.x()) - margin, static_cast<int>(lo.y()) - margin,
                static_cast<int>(hi.x() - lo.x()) + 2 * margin,
                static_cast<int>(hi.y() - lo.y()) + 2 * margin);
  crop &= cv::Rect(0, 0, image.cols, image.rows);
  const double zoom = std::clamp(800.0 / std::max(crop.width, crop.height), 1.0, 4.0);
  cv::Mat view;
  cv::resize(image(crop), view, cv::Size(), zoom, zoom, cv::INTER_CUBIC);
  const auto to_view = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround((p.x() - crop.x + 0.5) * zoom - 0.5)),
                     static_cast<int>(std::lround((p.y() - crop.y + 0.5) * zoom - 0.5)));
  };
  for (const Eigen::Vector2d& p : truth)
    cv::circle(view, to_view(p), 5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (const Eigen::Vector2d& p : detected) {
    const cv::Point q = to_view(p);
    cv::line(view, q + cv::Point(-4, -4), q + cv::Point(4, 4), cv::Scalar(40, 40, 40), 2);
    cv::line(view, q + cv::Point(-4, 4), q + cv::Point(4, -4), cv::Scalar(40, 40, 40), 2);
  }
  for (const auto& [name, pixels] : tracks) {
    std::vector<cv::Point> points;
    for (const Eigen::Vector2d& p : pixels) points.push_back(to_view(p));
    if (points.size() > 1) {
      cv::polylines(view, points, false, report::chart::SeriesColour(MethodIndex(result, name)), 1,
                    cv::LINE_AA);
    }
  }
  // Legend beside the image.
  cv::Mat out(std::max(view.rows, 60 + 22 * static_cast<int>(tracks.size() + 3)), view.cols + 330,
              CV_8UC3, cv::Scalar(255, 255, 255));
  view.copyTo(out(cv::Rect(0, 0, view.cols, view.rows)));
  int y = 24;
  const int x = view.cols + 14;
  report::chart::Text(out, "tool positions reprojected", {x, y}, 0.5);
  y += 18;
  report::chart::Text(
      out,
      "(frame " + std::to_string(spiral.overlay_index) + ", x" + Format("%.1f", zoom) + " zoom)",
      {x, y}, 0.42);
  y += 18;
  report::chart::Text(out, "lines: PSM1's kinematics through each", {x, y}, 0.42);
  y += 16;
  report::chart::Text(out, "method's X_WB1, into the image by its X_WC", {x, y}, 0.42);
  y += 24;
  for (const auto& [name, pixels] : tracks) {
    cv::line(out, {x, y}, {x + 26, y}, report::chart::SeriesColour(MethodIndex(result, name)), 2,
             cv::LINE_AA);
    report::chart::Text(out, name, {x + 32, y + 5}, 0.45);
    y += 20;
  }
  cv::circle(out, {x + 13, y}, 5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  report::chart::Text(out, "true marker centre", {x + 32, y + 5}, 0.4);
  y += 20;
  cv::line(out, {x + 9, y - 4}, {x + 17, y + 4}, cv::Scalar(40, 40, 40), 2);
  cv::line(out, {x + 9, y + 4}, {x + 17, y - 4}, cv::Scalar(40, 40, 40), 2);
  report::chart::Text(out, "marker centre found by the camera", {x + 32, y + 5}, 0.4);
  return out;
}

std::string RadiusKey(double radius_m) {
  char text[16];
  std::snprintf(text, sizeof text, "r%02ld", std::lround(radius_m * kMmPerM));
  return text;
}

}  // namespace

std::pair<double, double> LambertCylindrical(double x, double y, double z) {
  const double norm = std::sqrt(x * x + y * y + z * z);
  return {std::atan2(y, x) * kDegPerRad, z / norm};
}

std::vector<Figure> WriteFigures(const BenchResult& result, const std::filesystem::path& out_dir) {
  std::vector<Figure> figures;
  report::chart::WritePng(
      out_dir / "grasping_per_location.png",
      PerLocationChart(result, result.grasping,
                       "Benchmark 1, grasping: error per ring location and method"));
  figures.push_back({"grasping_per_location.png",
                     "Benchmark 1: tool-tip error to the true ring centre per location (both PSMs, "
                     "every reach), per method."});
  report::chart::WritePng(
      out_dir / "moving_ecm_per_location.png",
      PerLocationChart(result, result.moving_ecm,
                       "Benchmark 4, moving endoscope: error per ring location and method"));
  figures.push_back({"moving_ecm_per_location.png",
                     "Benchmark 4: the same with the ECM at poses it never had during calibration "
                     "(all poses pooled)."});
  const std::vector<const Method*> usable = UsableMethods(result);
  for (double radius : result.options.dual_arm.radii_m) {
    double scale = 0;
    for (const DualArmRow& row : result.dual_arm) {
      if (row.waypoint.radius_m == radius && row.reached)
        scale = std::max(scale, row.deviation_m * kMmPerM);
    }
    std::vector<cv::Mat> panels;
    for (const Method* method : usable)
      panels.push_back(LambertPanel(result, method->name, radius, scale));
    cv::Mat tiled = report::chart::Tile(panels, 3);
    cv::Mat bar = ColourBar(scale > 0 ? scale : 1, tiled.cols);
    cv::Mat figure;
    cv::vconcat(tiled, bar, figure);
    const std::string key = RadiusKey(radius);
    figure = report::chart::WithTitle(
        figure, "Benchmark 2, dual-arm: r = " + Format("%.0f", radius * kMmPerM) +
                    " mm sphere, Lambert cylindrical equal-area map");
    report::chart::WritePng(out_dir / ("dual_arm_" + key + ".png"), figure);
    figures.push_back({"dual_arm_" + key + ".png",
                       "Benchmark 2, r = " + Format("%.0f", radius * kMmPerM) +
                           " mm: deviation of p_E1 - p_E2 from its mean over the sphere, per "
                           "method (one colour scale for all)."});
  }
  std::vector<cv::Mat> spiral_panels;
  for (const Method* method : usable) spiral_panels.push_back(SpiralPanel(result, *method));
  report::chart::WritePng(
      out_dir / "spiral_3d.png",
      report::chart::WithTitle(report::chart::Tile(spiral_panels, 3),
                               "Benchmark 3, spiral: kinematic and camera trajectories in W"));
  figures.push_back(
      {"spiral_3d.png",
       "Benchmark 3: PSM1's trajectory from its kinematics (blue) and from the camera "
       "(red), both mapped into W by each method, and the truth (black)."});
  const cv::Mat reprojection = ReprojectionFigure(result);
  if (!reprojection.empty()) {
    report::chart::WritePng(out_dir / "spiral_reprojection.png", reprojection);
    figures.push_back({"spiral_reprojection.png",
                       "Benchmark 3: the spiral's tool positions (kinematics) reprojected onto a "
                       "colour frame with each method's calibration."});
  }
  return figures;
}

}  // namespace rigidcal::bench
