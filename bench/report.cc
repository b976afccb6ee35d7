#include "bench/report.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "bench/seeds.h"
#include "calib/units.h"
#include "dataset/calibration_file.h"
#include "dataset/csv.h"
#include "dataset/files.h"
#include "report/statistics.h"
#include "sim/config.h"

namespace rigidcal::bench {
namespace {

using nlohmann::json;

std::string Mm(double metres) {
  if (!std::isfinite(metres)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", metres * kMmPerM);
  return text;
}

std::string Fixed(double value, int decimals = 3) {
  if (!std::isfinite(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

json StatsJson(const std::vector<double>& errors_m) {
  const report::ErrorStats s = report::StatsOf(errors_m);
  return {{"max_mm", s.max_mm}, {"mean_mm", s.mean_mm}, {"std_mm", s.std_mm}, {"count", s.count}};
}

std::string RadiusKey(double radius_m) {
  return "r" + std::to_string(std::lround(radius_m * kMmPerM));
}

/// Which score of a reach a grasping section holds.
enum class GraspScore { kTruth, kKnownLocation };

double ScoreOf(const GraspRow& row, GraspScore score) {
  return score == GraspScore::kTruth ? row.error_m : row.known_location_error_m;
}

json GraspingJson(const BenchResult& result, const GraspingResult& grasping, bool per_pose,
                  GraspScore score = GraspScore::kTruth) {
  json out = json::object();
  for (const Method& method : result.methods) {
    std::vector<double> all;
    std::map<std::string, std::vector<double>> by_arm;
    std::map<int, std::vector<double>> by_location, by_pose;
    int not_measured = 0;
    for (const GraspRow& row : grasping.rows) {
      if (row.method != method.name) continue;
      if (!row.reached) {
        ++not_measured;
        continue;
      }
      const double error_m = ScoreOf(row, score);
      all.push_back(error_m);
      by_arm[row.arm].push_back(error_m);
      by_location[row.location].push_back(error_m);
      by_pose[row.ecm_pose].push_back(error_m);
    }
    json entry = StatsJson(all);
    entry["usable"] = method.usable;
    entry["reason"] = method.reason;
    entry["not_measured"] = not_measured;
    for (const auto& [arm, errors] : by_arm) entry["per_arm"][arm] = StatsJson(errors);
    for (const auto& [location, errors] : by_location)
      entry["per_location"][std::to_string(location)] = StatsJson(errors);
    if (per_pose) {
      for (const auto& [pose, errors] : by_pose)
        entry["per_ecm_pose"][std::to_string(pose + 1)] = StatsJson(errors);
    }
    out[method.name] = entry;
  }
  return out;
}

json DualArmJson(const BenchResult& result) {
  json out = json::object();
  for (const Method& method : result.methods) {
    json entry = {{"usable", method.usable}, {"reason", method.reason}};
    for (double radius : result.options.dual_arm.radii_m) {
      std::vector<double> deviations;
      int unreached = 0;
      for (const DualArmRow& row : result.dual_arm) {
        if (row.method != method.name || row.waypoint.radius_m != radius) continue;
        if (row.reached) {
          deviations.push_back(row.deviation_m);
        } else if (method.usable) {
          ++unreached;
        }
      }
      json stats = StatsJson(deviations);
      stats["unreached"] = unreached;
      entry[RadiusKey(radius)] = stats;
    }
    out[method.name] = entry;
  }
  return out;
}

json SpiralJson(const BenchResult& result, const std::vector<SpiralRow>& rows) {
  json out = json::object();
  for (const Method& method : result.methods) {
    std::vector<double> kc, kt, ct;
    int not_measured = 0;
    for (const SpiralRow& row : rows) {
      if (row.method != method.name) continue;
      if (!row.measured) ++not_measured;
      kc.push_back(row.kinematic_vs_camera_m);
      kt.push_back(row.kinematic_vs_true_m);
      ct.push_back(row.camera_vs_true_m);
    }
    json entry = StatsJson(kc);
    entry["usable"] = method.usable;
    entry["reason"] = method.reason;
    entry["not_measured"] = not_measured;
    entry["kinematic_vs_true"] = StatsJson(kt);
    entry["camera_vs_true"] = StatsJson(ct);
    out[method.name] = entry;
  }
  return out;
}

json FindersJson(const BenchResult& result) {
  std::vector<double> ring, marker, centroid;
  int ring_missed = 0, marker_missed = 0, centroid_missed = 0;
  for (const auto* grasping : {&result.grasping, &result.moving_ecm}) {
    for (const RingObservation& o : grasping->observations) {
      ring.push_back(o.finder_error_m());
      ring_missed += o.ring.found ? 0 : 1;
    }
  }
  for (const SpiralFrame& f : result.spiral.frames) {
    if (!f.reached) continue;
    marker.push_back(f.finder_error_m());
    marker_missed += f.marker.found ? 0 : 1;
    centroid.push_back(f.marker_at_centroid.found
                           ? (f.X_WC_true * f.marker_at_centroid.p_C - f.p_W_true).norm()
                           : std::numeric_limits<double>::quiet_NaN());
    centroid_missed += f.marker_at_centroid.found ? 0 : 1;
  }
  json out;
  out["ring"] = StatsJson(ring);
  out["ring"]["not_found"] = ring_missed;
  out["marker"] = StatsJson(marker);
  out["marker"]["not_found"] = marker_missed;
  out["marker_centroid"] = StatsJson(centroid);
  out["marker_centroid"]["not_found"] = centroid_missed;
  return out;
}

json MetaJson(const BenchResult& result, double report_seconds) {
  const BenchOptions& o = result.options;
  json meta;
  meta["generator"] = "rigidcal bench";
  meta["version"] = result.version;
  meta["source_revision"] = result.source_revision;
  meta["seed"] = o.seed;
  if (!result.seeds.empty()) meta["seeds"] = result.seeds;
  meta["quick"] = o.quick;
  meta["config_yaml"] = sim::SimulationConfigYaml(o.config);
  json bench;
  bench["grasping"] = {{"locations", o.grasping.locations},
                       {"reaches_per_location", o.grasping.reaches_per_location}};
  json poses = json::array();
  for (const Eigen::VectorXd& q : o.moving_ecm.ecm_jp) {
    poses.push_back(std::vector<double>(q.data(), q.data() + q.size()));
  }
  bench["moving_ecm"] = {{"locations", o.moving_ecm.locations},
                         {"reaches_per_location", o.moving_ecm.reaches_per_location},
                         {"ecm_jp", poses}};
  std::vector<double> radii_mm;
  for (double r : o.dual_arm.radii_m) radii_mm.push_back(r * kMmPerM);
  bench["dual_arm"] = {{"radii_mm", radii_mm},
                       {"centre_height_mm", o.dual_arm.centre_height_m * kMmPerM},
                       {"plane_step_deg", o.dual_arm.plane_step_deg},
                       {"circle_step_deg", o.dual_arm.circle_step_deg}};
  bench["spiral"] = {{"frames", o.spiral.frames},
                     {"k_mm", o.spiral.k_m * kMmPerM},
                     {"w_rad", o.spiral.w_rad},
                     {"t_start", o.spiral.t_start},
                     {"t_end", o.spiral.t_end}};
  meta["bench"] = bench;
  json timings = json::object();
  double total = 0;
  for (const auto& [stage, seconds] : result.timings_s) {
    timings[stage] = seconds;
    total += seconds;
  }
  timings["report"] = report_seconds;
  timings["total"] = total + report_seconds;
  meta["timings_s"] = timings;
  json captures = json::object();
  for (const auto& c : result.capture_timings) {
    captures[c.stage] = {{"captures", c.captures},
                         {"capture_seconds", c.seconds},
                         {"frames_per_second", c.seconds > 0 ? c.captures / c.seconds : 0.0}};
  }
  meta["capture_timings"] = captures;
  meta["calibration_failures"] = result.calibration_failures;
  return meta;
}

// --- CSV -------------------------------------------------------------------------------------------

/// Free text as one CSV field (the dialect has no quoting: commas become semicolons).
std::string CsvText(std::string text) {
  for (char& c : text) c = (c == ',' || c == '\n') ? ';' : c;
  return text;
}

std::string GraspingCsv(const GraspingResult& grasping) {
  std::string text = dataset::CsvLine({"ecm_pose", "location", "reach", "method", "arm", "reached",
                                       "error_mm", "goal_x_mm", "goal_y_mm", "goal_z_mm",
                                       "tip_x_mm", "tip_y_mm", "tip_z_mm", "ring_x_mm", "ring_y_mm",
                                       "ring_z_mm", "known_location_error_mm", "reason"});
  for (const GraspRow& r : grasping.rows) {
    const bool goal = r.reached || r.reason.rfind("unreachable", 0) == 0;
    text += dataset::CsvLine(
        {std::to_string(r.ecm_pose + 1), std::to_string(r.location), std::to_string(r.reach),
         r.method, r.arm, r.reached ? "1" : "0", Mm(r.error_m), goal ? Mm(r.p_W_goal.x()) : "",
         goal ? Mm(r.p_W_goal.y()) : "", goal ? Mm(r.p_W_goal.z()) : "",
         r.reached ? Mm(r.p_W_tip_true.x()) : "", r.reached ? Mm(r.p_W_tip_true.y()) : "",
         r.reached ? Mm(r.p_W_tip_true.z()) : "", Mm(r.p_W_ring_true.x()), Mm(r.p_W_ring_true.y()),
         Mm(r.p_W_ring_true.z()), Mm(r.known_location_error_m),
         r.reached ? "" : CsvText(r.reason)});
  }
  return text;
}

std::string ObservationsCsv(const BenchResult& result) {
  std::string text = dataset::CsvLine({"benchmark", "ecm_pose", "location", "reach", "found",
                                       "ring_points", "board_points", "fit_rms_mm",
                                       "finder_error_mm", "p_C_x_mm", "p_C_y_mm", "p_C_z_mm"});
  for (const auto& [name, grasping] : std::vector<std::pair<std::string, const GraspingResult*>>{
           {"grasping", &result.grasping}, {"moving_ecm", &result.moving_ecm}}) {
    for (const RingObservation& o : grasping->observations) {
      text += dataset::CsvLine(
          {name, std::to_string(o.ecm_pose + 1), std::to_string(o.location),
           std::to_string(o.reach), o.ring.found ? "1" : "0", std::to_string(o.ring.ring_points),
           std::to_string(o.ring.board_points), Mm(o.ring.fit_rms_m), Mm(o.finder_error_m()),
           Mm(o.ring.p_C.x()), Mm(o.ring.p_C.y()), Mm(o.ring.p_C.z())});
    }
  }
  return text;
}

std::string DualArmCsv(const BenchResult& result) {
  std::string text = dataset::CsvLine({"method", "radius_mm", "plane_deg", "circle_deg",
                                       "longitude_deg", "sin_latitude", "reached", "d_x_mm",
                                       "d_y_mm", "d_z_mm", "deviation_mm", "reason"});
  for (const DualArmRow& r : result.dual_arm) {
    const Eigen::Vector3d d = r.p_W_E1 - r.p_W_E2;
    char angle[64];
    std::snprintf(angle, sizeof angle, "%.1f", r.waypoint.longitude_rad * 180 / M_PI);
    char latitude[32];
    std::snprintf(latitude, sizeof latitude, "%.5f", r.waypoint.sin_latitude);
    std::string reason;
    if (!r.reached) {
      reason = r.reason.rfind("unreachable", 0) == 0
                   ? (r.reason.find("PSM2") != std::string::npos &&
                              r.reason.find("PSM1") == std::string::npos
                          ? "unreachable PSM2"
                          : "unreachable")
                   : "method unusable";
    }
    // Micrometres are enough here (the file is the largest of the outputs).
    const auto um = [](double m) {
      return std::isfinite(m) ? Fixed(m * kMmPerM, 3) : std::string();
    };
    text += dataset::CsvLine({r.method, Fixed(r.waypoint.radius_m * kMmPerM, 0),
                              Fixed(r.waypoint.plane_deg, 0), Fixed(r.waypoint.circle_deg, 0),
                              angle, latitude, r.reached ? "1" : "0", r.reached ? um(d.x()) : "",
                              r.reached ? um(d.y()) : "", r.reached ? um(d.z()) : "",
                              um(r.deviation_m), reason});
  }
  return text;
}

std::string SpiralRowsCsv(const std::vector<SpiralRow>& rows) {
  std::string text = dataset::CsvLine({"method", "frame", "measured", "kin_x_mm", "kin_y_mm",
                                       "kin_z_mm", "cam_x_mm", "cam_y_mm", "cam_z_mm", "true_x_mm",
                                       "true_y_mm", "true_z_mm", "kinematic_vs_camera_mm",
                                       "kinematic_vs_true_mm", "camera_vs_true_mm", "reason"});
  for (const SpiralRow& r : rows) {
    const bool kin = std::isfinite(r.kinematic_vs_true_m);
    text += dataset::CsvLine(
        {r.method, std::to_string(r.frame), r.measured ? "1" : "0",
         kin ? Mm(r.p_W_kinematic.x()) : "", kin ? Mm(r.p_W_kinematic.y()) : "",
         kin ? Mm(r.p_W_kinematic.z()) : "", r.measured ? Mm(r.p_W_camera.x()) : "",
         r.measured ? Mm(r.p_W_camera.y()) : "", r.measured ? Mm(r.p_W_camera.z()) : "",
         Mm(r.p_W_true.x()), Mm(r.p_W_true.y()), Mm(r.p_W_true.z()), Mm(r.kinematic_vs_camera_m),
         Mm(r.kinematic_vs_true_m), Mm(r.camera_vs_true_m),
         r.measured ? "" : r.reason.substr(0, r.reason.find(':'))});
  }
  return text;
}

std::string SpiralCsv(const BenchResult& result) { return SpiralRowsCsv(result.spiral.rows); }
std::string SpiralCentroidCsv(const BenchResult& result) {
  return SpiralRowsCsv(result.spiral.centroid_rows);
}

std::string CalibrationCsv(const BenchResult& result) {
  std::string text =
      dataset::CsvLine({"transform", "method", "usable", "rotation_deg", "translation_mm",
                        "board_points_rms_mm", "predicted_board_points_rms_mm", "reason"});
  for (const scenarios::ErrorRow& r : result.calibration_errors) {
    std::string reason = r.reason;
    for (char& c : reason) c = c == ',' ? ';' : c;
    text += dataset::CsvLine(
        {r.transform, r.method, r.usable ? "1" : "0", r.usable ? Fixed(r.rotation_deg, 5) : "",
         r.usable ? Fixed(r.translation_mm, 4) : "",
         std::isfinite(r.board_points_rms_mm) ? Fixed(r.board_points_rms_mm, 4) : "",
         std::isfinite(r.predicted_board_points_rms_mm) ? Fixed(r.predicted_board_points_rms_mm, 4)
                                                        : "",
         reason});
  }
  return text;
}

// --- report.md ---------------------------------------------------------------------------------

// "seed 7", or "seeds 1..20 (... pooled: every table is over all their trials; the figures and
// calibration.yaml are seed 1's)".
std::string SeedsText(const BenchResult& result) {
  if (result.seeds.empty()) return "seed " + std::to_string(result.options.seed);
  return "seeds " + std::to_string(result.seeds.front()) + ".." +
         std::to_string(result.seeds.back()) + " (" + std::to_string(result.seeds.size()) +
         " independent cells, pooled: every table is over all their trials; the figures and "
         "calibration.yaml are seed " +
         std::to_string(result.seeds.front()) + "'s)";
}

// A table's method cell: the row's name and the setup its X_KC came from (bench/methods.h SetupOf),
// so that every table says which data each row used.
std::string MethodLabel(const Method& method) {
  return method.setup.empty() ? method.name : method.name + " (" + method.setup + ")";
}

std::string IntervalText(const json& interval) {
  if (!interval.is_array()) return "-";
  return "[" + Fixed(interval[0].get<double>()) + ", " + Fixed(interval[1].get<double>()) + "]";
}

// The table of one figure over seeds: the mean of the seeds' means with its 95 % interval, and
// each method minus rigidcal seed by seed.
void SeedTable(std::ostringstream& md, const BenchResult& result, const json& section,
               const std::string& radius) {
  md << "| method | mean over seeds [mm] | 95 % interval | minus rigidcal, paired [mm] | 95 % "
        "interval | seeds |\n| --- | ---: | --- | ---: | --- | ---: |\n";
  for (const Method& method : result.methods) {
    const json& e = radius.empty() ? section.at(method.name) : section.at(method.name).at(radius);
    std::vector<double> values;
    for (const json& v : e.at("per_seed_mean_mm"))
      values.push_back(v.is_number() ? v.get<double>() : NAN);
    const report::MeanInterval over = report::MeanInterval95(values);
    md << "| " << MethodLabel(method) << " | " << Fixed(over.mean) << " | "
       << IntervalText(e.at("mean_ci95_mm")) << " | ";
    if (e.contains("paired_diff_vs_rigidcal_mm")) {
      const json& d = e["paired_diff_vs_rigidcal_mm"];
      md << (d.at("mean").is_number() ? Fixed(d["mean"].get<double>()) : "-") << " | "
         << IntervalText(d.at("ci95"));
    } else {
      md << "(reference) | ";
    }
    md << " | " << over.count << " |\n";
  }
}

void SeedSection(std::ostringstream& md, const BenchResult& result, const json& summary) {
  md << "## Over seeds: intervals and paired differences\n\n"
     << "Each seed is an independent simulated cell (its own kinematic error, bases, noise and "
        "calibration). The mean over seeds is the mean of the seeds' means with its 95 % interval "
        "(Student t over "
     << result.seeds.size()
     << " seeds); the paired difference is each "
        "method's mean minus `rigidcal`'s on the same seed, so an interval that excludes 0 says "
        "the two methods differ on cells like these.\n\n";
  md << "### 1. Grasping\n\n";
  SeedTable(md, result, summary.at("grasping"), "");
  if (!result.options.dual_arm.radii_m.empty()) {
    const std::string radius = RadiusKey(result.options.dual_arm.radii_m.back());
    md << "\n### 2. Dual-arm, " << radius << "\n\n";
    SeedTable(md, result, summary.at("dual_arm"), radius);
  }
  md << "\n### 1b. Grasping against the ring's known location (reported tip)\n\n";
  SeedTable(md, result, summary.at("grasping_known_location"), "");
  md << "\n### 3. Spiral (kinematic vs camera)\n\n";
  SeedTable(md, result, summary.at("spiral"), "");
  md << "\n### 3b. Spiral, the paper's centroid finder (kinematic vs camera)\n\n";
  SeedTable(md, result, summary.at("spiral_centroid"), "");
  md << "\n### 4. Moving endoscope\n\n";
  SeedTable(md, result, summary.at("moving_ecm"), "");
  md << "\n";
}

std::string Cell(const json& stats, const char* key) {
  const json& v = stats.at(key);
  return v.is_number() ? Fixed(v.get<double>()) : "-";
}

std::string UnusableNote(const json& entry) {
  return entry.at("usable").get<bool>() ? "" : "unusable: " + entry.at("reason").get<std::string>();
}

void GraspingTable(std::ostringstream& md, const BenchResult& result, const json& section) {
  md << "| method | max [mm] | mean [mm] | std [mm] | PSM1 mean | PSM2 mean | reaches | note |\n"
     << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  for (const Method& method : result.methods) {
    const json& e = section.at(method.name);
    const auto arm_mean = [&](const char* arm) {
      return e.contains("per_arm") && e["per_arm"].contains(arm)
                 ? Cell(e["per_arm"][arm], "mean_mm")
                 : "-";
    };
    std::string note = UnusableNote(e);
    if (note.empty() && e.at("not_measured").get<int>() > 0)
      note = std::to_string(e.at("not_measured").get<int>()) + " reaches not measured (see CSV)";
    md << "| " << MethodLabel(method) << " | " << Cell(e, "max_mm") << " | " << Cell(e, "mean_mm")
       << " | " << Cell(e, "std_mm") << " | " << arm_mean("PSM1") << " | " << arm_mean("PSM2")
       << " | " << e.at("count").get<int>() << " | " << note << " |\n";
  }
}

void SpiralTable(std::ostringstream& md, const BenchResult& result, const json& section) {
  for (const Method& method : result.methods) {
    const json& e = section.at(method.name);
    md << "| " << MethodLabel(method) << " | " << Cell(e, "max_mm") << " | " << Cell(e, "mean_mm")
       << " | " << Cell(e, "std_mm") << " | " << Cell(e.at("kinematic_vs_true"), "mean_mm") << " | "
       << Cell(e.at("camera_vs_true"), "mean_mm") << " | " << Cell(e.at("camera_vs_true"), "max_mm")
       << " | " << e.at("count").get<int>() << " | " << UnusableNote(e) << " |\n";
  }
}

}  // namespace

json SummaryJson(const BenchResult& result, double report_seconds) {
  json summary;
  summary["grasping"] = GraspingJson(result, result.grasping, false);
  summary["grasping_known_location"] =
      GraspingJson(result, result.grasping, false, GraspScore::kKnownLocation);
  summary["dual_arm"] = DualArmJson(result);
  summary["spiral"] = SpiralJson(result, result.spiral.rows);
  summary["spiral_centroid"] = SpiralJson(result, result.spiral.centroid_rows);
  summary["moving_ecm"] = GraspingJson(result, result.moving_ecm, true);
  summary["calibration"] = scenarios::ErrorsJson(result.calibration_errors, {})["errors"];
  summary["finders"] = FindersJson(result);
  summary["meta"] = MetaJson(result, report_seconds);
  return summary;
}

std::string ReportMarkdown(const BenchResult& result, const json& summary,
                           const std::vector<Figure>& figures) {
  std::ostringstream md;
  const json& meta = summary.at("meta");
  md << "# rigidcal bench: the published validation in the simulated cell\n\n"
     << "Generated by `rigidcal bench` (" << result.version << ", " << result.source_revision
     << "), " << SeedsText(result) << (result.options.quick ? ", **quick** run" : "")
     << ". Every error is against the simulator's ground truth, in millimetres. How each number is "
        "computed: docs/benchmarks.md. Configuration: `summary.json` meta.config_yaml (defaults: "
        "models/cell.yaml).\n\n";
  md << "Methods: `rigidcal` (the paper: touches + RGB-D, its own ECM registration), "
        "`rigidcal_procrustes` (all dots registered at once), and the AX = XB hand-eye solvers "
        "(`tsai`, OpenCV's, `tsai_depth`) combined with the `rigidcal` touch registration of the "
        "arms. Each row names its setup in brackets: `chain` (the paper's method: the touches and "
        "the RGB-D capture 0), `paper` (AX = XB on the paper's protocol: the captures.csv poses "
        "of the board's 30 mm marker) or `ChArUco` (the practitioner's AX = XB baseline: N ECM "
        "poses of the ChArUco target chosen by rig/charuco_poses.h's rule; `tsai_charuco`, "
        "`opencv_park_charuco`, and `refined_charuco`, the reprojection refinement after outlier "
        "rejection).\n\n";

  if (!result.seeds.empty()) SeedSection(md, result, summary);
  md << "## Calibration: ground-truth error of every estimate\n\n"
     << "| transform | method | rotation [deg] | translation [mm] | board points RMS [mm] | "
        "predicted [mm] | note |\n| --- | --- | ---: | ---: | ---: | ---: | --- |\n";
  if (result.seeds.empty()) {
    for (const scenarios::ErrorRow& r : result.calibration_errors) {
      md << "| " << r.transform << " | " << r.method << " | "
         << (r.usable ? Fixed(r.rotation_deg, 4) : "-") << " | "
         << (r.usable ? Fixed(r.translation_mm, 3) : "-") << " | " << Fixed(r.board_points_rms_mm)
         << " | " << Fixed(r.predicted_board_points_rms_mm) << " | "
         << (r.usable ? "" : "unusable: " + r.reason) << " |\n";
    }
  } else {
    // Pooled seeds: each estimate's mean over the seeds where it was usable.
    std::vector<std::pair<std::string, std::string>> order;
    std::map<std::pair<std::string, std::string>, std::vector<const scenarios::ErrorRow*>> rows;
    for (const scenarios::ErrorRow& r : result.calibration_errors) {
      const auto key = std::make_pair(r.transform, r.method);
      if (!rows.count(key)) order.push_back(key);
      rows[key].push_back(&r);
    }
    for (const auto& key : order) {
      std::vector<double> rotation, translation, board, predicted;
      for (const scenarios::ErrorRow* r : rows[key]) {
        if (!r->usable) continue;
        rotation.push_back(r->rotation_deg);
        translation.push_back(r->translation_mm);
        board.push_back(r->board_points_rms_mm);
        predicted.push_back(r->predicted_board_points_rms_mm);
      }
      const int unusable = static_cast<int>(rows[key].size() - rotation.size());
      md << "| " << key.first << " | " << key.second << " | "
         << Fixed(report::SampleStatsOf(rotation).mean, 4) << " | "
         << Fixed(report::SampleStatsOf(translation).mean, 3) << " | "
         << Fixed(report::SampleStatsOf(board).mean) << " | "
         << Fixed(report::SampleStatsOf(predicted).mean) << " | "
         << (unusable ? "unusable on " + std::to_string(unusable) + " seeds" : "") << " |\n";
    }
    md << "\n(Means over the seeds where the estimate was usable; every seed's row is in "
          "calibration_errors.csv.)\n";
  }
  md << "\n(The translation of an arm's X_WB is that of its base origin at the RCM, far from the "
        "board: the board-points column is what matters for reaching.)\n\n";

  md << "## 1. Localization and grasping\n\n"
     << "Ring at " << result.options.grasping.locations.size() << " locations x "
     << result.options.grasping.reaches_per_location
     << " reaches (fresh capture and reading noise each), both PSMs per reach. Error: true tool "
        "tip to true ring centre.\n\n";
  GraspingTable(md, result, summary.at("grasping"));
  md << "\nThe same reaches scored as a lab can without a tracker: the tip as the arm reports it, "
        "mapped into W through the method's own X_WB, against the ring's known location on the "
        "board. The same X_WB maps the goal in and the tip out, so this sees the camera chain's "
        "error but neither the arm's registration nor its kinematic error: a lower bound on the "
        "table above (docs/benchmarks.md).\n\n";
  GraspingTable(md, result, summary.at("grasping_known_location"));

  md << "\n## 2. Dual-arm manipulation\n\nDeviation of p_E1 - p_E2 (true tips) from its mean, per "
        "circle radius (planes every "
     << result.options.dual_arm.plane_step_deg << " deg about z, waypoints every "
     << result.options.dual_arm.circle_step_deg << " deg, centre "
     << result.options.dual_arm.centre_height_m * kMmPerM << " mm above the board).\n\n| method |";
  for (double r : result.options.dual_arm.radii_m) {
    md << " r=" << std::lround(r * kMmPerM) << " max | mean | std |";
  }
  md << " unreached | note |\n| --- |";
  for (size_t i = 0; i < result.options.dual_arm.radii_m.size(); ++i) md << " ---: | ---: | ---: |";
  md << " ---: | --- |\n";
  for (const Method& method : result.methods) {
    const json& e = summary.at("dual_arm").at(method.name);
    md << "| " << MethodLabel(method) << " |";
    int unreached = 0;
    for (double r : result.options.dual_arm.radii_m) {
      const json& s = e.at(RadiusKey(r));
      md << " " << Cell(s, "max_mm") << " | " << Cell(s, "mean_mm") << " | " << Cell(s, "std_mm")
         << " |";
      unreached += s.at("unreached").get<int>();
    }
    md << " " << unreached << " | " << UnusableNote(e) << " |\n";
  }

  md << "\n## 3. 2-D/3-D projection (spiral)\n\nPSM1's marker along the spiral, "
     << result.options.spiral.frames
     << " frames. Kinematic: X_WB1 measured_cp; camera: X_WBk X_BkK X_KC p_C (marker centre found "
        "in each frame).\n\n"
     << "| method | kin. vs camera max [mm] | mean | std | kin. vs truth mean | camera vs truth "
        "mean | camera vs truth max | frames | note |\n"
     << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  SpiralTable(md, result, summary.at("spiral"));
  md << "\nThe same frames with the paper's finder: the colour centroid of the marker's pixels, "
        "back-projected with the depth of that one pixel, one radius further along the ray "
        "(FindTipMarkerAtCentroid; the sphere fit above uses every marker pixel). Not measured in "
        "the fast mode.\n\n"
     << "| method | kin. vs camera max [mm] | mean | std | kin. vs truth mean | camera vs truth "
        "mean | camera vs truth max | frames | note |\n"
     << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  SpiralTable(md, result, summary.at("spiral_centroid"));

  md << "\n## 4. Moving endoscope\n\nThe grasping benchmark with the ECM at "
     << result.options.moving_ecm.ecm_jp.size()
     << " poses it never had during calibration (joints in summary.json meta.bench.moving_ecm), "
     << result.options.moving_ecm.locations.size() << " locations x "
     << result.options.moving_ecm.reaches_per_location
     << " reaches each (fewer reaches than benchmark 1, to keep the rendering short).\n\n";
  GraspingTable(md, result, summary.at("moving_ecm"));
  md << "\nMean per ECM pose [mm]:\n\n| method |";
  for (size_t p = 0; p < result.options.moving_ecm.ecm_jp.size(); ++p)
    md << " pose " << p + 1 << " |";
  md << "\n| --- |";
  for (size_t p = 0; p < result.options.moving_ecm.ecm_jp.size(); ++p) md << " ---: |";
  md << "\n";
  for (const Method& method : result.methods) {
    const json& e = summary.at("moving_ecm").at(method.name);
    md << "| " << MethodLabel(method) << " |";
    for (size_t p = 0; p < result.options.moving_ecm.ecm_jp.size(); ++p) {
      const std::string key = std::to_string(p + 1);
      md << " "
         << (e.contains("per_ecm_pose") && e["per_ecm_pose"].contains(key)
                 ? Cell(e["per_ecm_pose"][key], "mean_mm")
                 : "-")
         << " |";
    }
    md << "\n";
  }

  const json& finders = summary.at("finders");
  md << "\n## The camera's finders against the truth (method-independent)\n\n"
     << "| finder | max [mm] | mean [mm] | std [mm] | measured | not found |\n"
     << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const char* name : {"ring", "marker", "marker_centroid"}) {
    const json& f = finders.at(name);
    md << "| " << name << " | " << Cell(f, "max_mm") << " | " << Cell(f, "mean_mm") << " | "
       << Cell(f, "std_mm") << " | " << f.at("count").get<int>() << " | "
       << f.at("not_found").get<int>() << " |\n";
  }

  md << "\n## Timings (this machine)\n\n| stage | seconds | captures | capture seconds | "
        "frames/s |\n| --- | ---: | ---: | ---: | ---: |\n";
  for (const auto& [stage, seconds] : meta.at("timings_s").items()) {
    md << "| " << stage << " | " << Fixed(seconds.get<double>(), 1) << " |";
    if (meta.at("capture_timings").contains(stage)) {
      const json& c = meta["capture_timings"][stage];
      md << " " << c.at("captures").get<int>() << " | "
         << Fixed(c.at("capture_seconds").get<double>(), 1) << " | "
         << Fixed(c.at("frames_per_second").get<double>(), 1) << " |\n";
    } else {
      md << " | | |\n";
    }
  }

  md << "\n## Figures\n\n";
  for (const Figure& figure : figures) {
    md << figure.caption << "\n\n![" << figure.file << "](" << figure.file << ")\n\n";
  }
  if (!result.calibration_failures.empty()) {
    md << "## Calibration failures reported\n\n";
    for (const std::string& f : result.calibration_failures) md << "- " << f << "\n";
  }
  return md.str();
}

namespace {

// Several seeds' CSVs as one: a leading `seed` column, the header once.
std::string PooledCsv(const std::vector<BenchResult>& per_seed,
                      const std::function<std::string(const BenchResult&)>& csv) {
  std::string pooled;
  for (const BenchResult& result : per_seed) {
    const std::string text = csv(result);
    const size_t header_end = text.find('\n');
    if (pooled.empty()) pooled = "seed," + text.substr(0, header_end + 1);
    const std::string seed = std::to_string(result.options.seed) + ",";
    for (size_t start = header_end + 1; start < text.size();) {
      size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      pooled += seed + text.substr(start, end - start) + "\n";
      start = end + 1;
    }
  }
  return pooled;
}

// per_seed.csv: every benchmark's mean and max per seed and method (dual-arm per radius), the
// numbers behind the intervals.
std::string PerSeedCsv(const std::vector<BenchResult>& per_seed) {
  std::string text = "seed,benchmark,method,radius_mm,mean_mm,max_mm,count\n";
  const auto number = [](const json& v) {  // empty where nothing was measured, as the other CSVs
    return v.is_number() && std::isfinite(v.get<double>()) ? Fixed(v.get<double>(), 4)
                                                           : std::string();
  };
  for (const BenchResult& result : per_seed) {
    const json summary = SummaryJson(result, 0);
    const std::string seed = std::to_string(result.options.seed);
    for (const char* section :
         {"grasping", "grasping_known_location", "moving_ecm", "spiral", "spiral_centroid"}) {
      for (const auto& [method, e] : summary.at(section).items()) {
        text += seed + "," + section + "," + method + ",," + number(e.at("mean_mm")) + "," +
                number(e.at("max_mm")) + "," + std::to_string(e.at("count").get<int>()) + "\n";
      }
    }
    for (const auto& [method, e] : summary.at("dual_arm").items()) {
      for (double r : result.options.dual_arm.radii_m) {
        const json& stats = e.at(RadiusKey(r));
        text += seed + ",dual_arm," + method + "," + std::to_string(std::lround(r * kMmPerM)) +
                "," + number(stats.at("mean_mm")) + "," + number(stats.at("max_mm")) + "," +
                std::to_string(stats.at("count").get<int>()) + "\n";
      }
    }
  }
  return text;
}

}  // namespace

json WriteSeedsOutputs(const std::vector<BenchResult>& per_seed,
                       const std::filesystem::path& out_dir) {
  const auto start = std::chrono::steady_clock::now();
  const BenchResult pooled = PoolSeeds(per_seed);
  std::filesystem::create_directories(out_dir);
  dataset::WriteFileAtomically(
      out_dir / "grasping.csv",
      PooledCsv(per_seed, [](const BenchResult& r) { return GraspingCsv(r.grasping); }));
  dataset::WriteFileAtomically(
      out_dir / "moving_ecm.csv",
      PooledCsv(per_seed, [](const BenchResult& r) { return GraspingCsv(r.moving_ecm); }));
  dataset::WriteFileAtomically(out_dir / "ring_observations.csv",
                               PooledCsv(per_seed, ObservationsCsv));
  dataset::WriteFileAtomically(out_dir / "dual_arm.csv", PooledCsv(per_seed, DualArmCsv));
  dataset::WriteFileAtomically(out_dir / "spiral.csv", PooledCsv(per_seed, SpiralCsv));
  dataset::WriteFileAtomically(out_dir / "spiral_centroid.csv",
                               PooledCsv(per_seed, SpiralCentroidCsv));
  dataset::WriteFileAtomically(out_dir / "calibration_errors.csv",
                               PooledCsv(per_seed, CalibrationCsv));
  dataset::WriteFileAtomically(out_dir / "per_seed.csv", PerSeedCsv(per_seed));
  dataset::WriteFileAtomically(out_dir / "calibration.yaml",
                               dataset::CalibrationYamlText(per_seed.front().calibration));
  const std::vector<Figure> figures = WriteFigures(per_seed.front(), out_dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json summary = SummaryJson(pooled, seconds);
  AddSeedStatistics(per_seed, &summary);
  dataset::WriteFileAtomically(out_dir / "report.md", ReportMarkdown(pooled, summary, figures));
  dataset::WriteFileAtomically(out_dir / "summary.json", summary.dump(2) + "\n");
  return summary;
}

json WriteBenchOutputs(const BenchResult& result, const std::filesystem::path& out_dir) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(out_dir);
  dataset::WriteFileAtomically(out_dir / "grasping.csv", GraspingCsv(result.grasping));
  dataset::WriteFileAtomically(out_dir / "moving_ecm.csv", GraspingCsv(result.moving_ecm));
  dataset::WriteFileAtomically(out_dir / "ring_observations.csv", ObservationsCsv(result));
  dataset::WriteFileAtomically(out_dir / "dual_arm.csv", DualArmCsv(result));
  dataset::WriteFileAtomically(out_dir / "spiral.csv", SpiralCsv(result));
  dataset::WriteFileAtomically(out_dir / "spiral_centroid.csv", SpiralCentroidCsv(result));
  dataset::WriteFileAtomically(out_dir / "calibration_errors.csv", CalibrationCsv(result));
  dataset::WriteFileAtomically(out_dir / "calibration.yaml",
                               dataset::CalibrationYamlText(result.calibration));
  const std::vector<Figure> figures = WriteFigures(result, out_dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const json summary = SummaryJson(result, seconds);
  dataset::WriteFileAtomically(out_dir / "report.md", ReportMarkdown(result, summary, figures));
  dataset::WriteFileAtomically(out_dir / "summary.json", summary.dump(2) + "\n");
  return summary;
}

}  // namespace rigidcal::bench
