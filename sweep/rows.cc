#include "sweep/rows.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include "dataset/files.h"
#include "report/statistics.h"
#include "rig/rig.h"
#include "scenarios/calibrate.h"

namespace rigidcal::sweep {
namespace {

// The transforms every row scores, and what is given of each.
const std::vector<std::string>& Transforms() {
  static const std::vector<std::string> transforms = {"PSM1.X_WB", "PSM2.X_WB", "ECM.X_WB",
                                                      "camera.X_WC", "hand_eye.X_KC"};
  return transforms;
}
const std::vector<std::string>& ErrorFields() {
  static const std::vector<std::string> fields = {"rotation_deg", "translation_mm",
                                                  "board_points_mm", "predicted_board_points_mm"};
  return fields;
}
const std::vector<std::string>& StatFields() {
  static const std::vector<std::string> fields = {"mean_mm", "std_mm", "max_mm", "count",
                                                  "not_measured"};
  return fields;
}

std::vector<std::string> MakeColumns() {
  std::vector<std::string> columns = {"config_id", "trial_index", "source", "level",
                                      "trial",     "seed",        "sensor", "trial_rows"};
  for (const sim::NoiseKnob& knob : sim::NoiseKnobs())
    columns.push_back("noise." + std::string(knob.name));
  for (const char* name : {"method", "arm_method", "hand_eye_method", "usable", "reason"}) {
    columns.push_back(name);
  }
  for (const std::string& transform : Transforms()) {
    for (const std::string& field : ErrorFields()) columns.push_back(transform + "." + field);
  }
  for (const std::string& benchmark : BenchmarkNames()) {
    for (const std::string& field : StatFields()) columns.push_back(benchmark + "." + field);
  }
  columns.push_back("spiral.kinematic_vs_camera_mean_mm");
  return columns;
}

std::string Number(double value) {
  return std::isfinite(value) ? dataset::FormatNumber(value) : "";
}

// The dialect has no quoting (dataset::CsvLine refuses what it cannot hold): a reason's commas
// become semicolons, its line ends and other control characters spaces, and bytes that are not
// UTF-8 their \xNN text.
std::string Sanitised(std::string text) {
  std::replace(text.begin(), text.end(), ',', ';');
  for (char& c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 && byte != '\t') c = ' ';
  }
  return dataset::YamlSafeText(text);
}

class RowBuilder {
 public:
  RowBuilder() : row_(RowColumns().size()) {}
  void Set(const std::string& column, std::string value) {
    row_.at(ColumnIndex(column)) = std::move(value);
  }
  void Set(const std::string& column, double value) { Set(column, Number(value)); }
  void SetStats(const std::string& benchmark, const report::ErrorStats& stats, int not_measured) {
    Set(benchmark + ".mean_mm", stats.mean_mm);
    Set(benchmark + ".std_mm", stats.std_mm);
    Set(benchmark + ".max_mm", stats.max_mm);
    Set(benchmark + ".count", std::to_string(stats.count));
    Set(benchmark + ".not_measured", std::to_string(not_measured));
  }
  Row Take() { return std::move(row_); }

 private:
  Row row_;
};

void SetTrial(RowBuilder& row, const SweepConfig& config, const Trial& trial, int trial_rows) {
  row.Set("config_id", ConfigId(config));
  row.Set("trial_index", std::to_string(trial.index));
  row.Set("source", trial.source);
  row.Set("level", dataset::FormatNumber(trial.level));
  row.Set("trial", std::to_string(trial.trial));
  row.Set("seed", std::to_string(trial.seed));
  row.Set("sensor", bench::SensorModeName(config.sensor));
  row.Set("trial_rows", std::to_string(trial_rows));
  const sim::SimulationConfig cell = TrialCell(config, trial.source, trial.level);
  for (const sim::NoiseKnob& knob : sim::NoiseKnobs()) {
    row.Set("noise." + std::string(knob.name), dataset::FormatNumber(cell.noise.*knob.member));
  }
}

// The camera registration whose X_WC a method's chain uses: the dataset's first camera method
// (the depth plane, or stereo_aruco for a stereo cell) for the arm methods' chains, the named one
// for the other camera methods' chains; the AX = XB methods have none of their own (they estimate
// X_KC only).
std::string CameraMethodOf(const bench::Method& method, const std::string& first_camera_method) {
  if (method.name == scenarios::kArmMethodDotOne ||
      method.name == scenarios::kArmMethodProcrustes) {
    return first_camera_method;
  }
  if (scenarios::IsChainHandEye(method.name)) return method.name;
  return "";
}

template <typename Rows, typename ErrorOf>
void SetBenchmark(RowBuilder& row, const std::string& benchmark, bool ran, const Rows& rows,
                  const std::string& method, ErrorOf error_of) {
  if (!ran) return;
  std::vector<double> errors_m;
  int not_measured = 0;
  for (const auto& r : rows) {
    if (r.method != method) continue;
    const double e = error_of(r);
    if (std::isfinite(e)) {
      errors_m.push_back(e);
    } else {
      ++not_measured;
    }
  }
  row.SetStats(benchmark, report::StatsOf(errors_m), not_measured);
}

bool Runs(const SweepConfig& config, const std::string& benchmark) {
  return std::find(config.benchmarks.begin(), config.benchmarks.end(), benchmark) !=
         config.benchmarks.end();
}

}  // namespace

const std::vector<std::string>& RowColumns() {
  static const std::vector<std::string> columns = MakeColumns();
  return columns;
}

int ColumnIndex(const std::string& name) {
  static const std::map<std::string, int> index = [] {
    std::map<std::string, int> map;
    for (size_t i = 0; i < RowColumns().size(); ++i) map[RowColumns()[i]] = static_cast<int>(i);
    return map;
  }();
  const auto it = index.find(name);
  if (it == index.end()) throw std::out_of_range("no sweep column '" + name + "'");
  return it->second;
}

double RowNumber(const std::string& field) {
  if (field.empty()) return NAN;
  double value = NAN;
  const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
  if (result.ec != std::errc() || result.ptr != field.data() + field.size()) return NAN;
  return value;
}

std::vector<Row> TrialRows(const SweepConfig& config, const Trial& trial,
                           const bench::BenchResult& result) {
  std::map<std::pair<std::string, std::string>, const scenarios::ErrorRow*> errors;
  for (const scenarios::ErrorRow& e : result.calibration_errors)
    errors[{e.transform, e.method}] = &e;

  std::vector<Row> rows;
  const int trial_rows = static_cast<int>(result.methods.size());
  for (const bench::Method& method : result.methods) {
    RowBuilder row;
    SetTrial(row, config, trial, trial_rows);
    row.Set("method", method.name);
    row.Set("arm_method", method.arm_method);
    row.Set("hand_eye_method", method.hand_eye_method);
    row.Set("usable", method.usable ? "true" : "false");
    row.Set("reason", Sanitised(method.reason));
    const std::string camera_method =
        CameraMethodOf(method, scenarios::DefaultCameraMethod(result.dataset));
    for (const std::string& transform : Transforms()) {
      const std::string estimator = transform == "hand_eye.X_KC" ? method.hand_eye_method
                                    : transform == "camera.X_WC" ? camera_method
                                                                 : method.arm_method;
      const auto it = errors.find({transform, estimator});
      if (estimator.empty() || it == errors.end()) continue;
      const scenarios::ErrorRow& e = *it->second;
      if (e.usable) {
        row.Set(transform + ".rotation_deg", e.rotation_deg);
        row.Set(transform + ".translation_mm", e.translation_mm);
        row.Set(transform + ".board_points_mm", e.board_points_rms_mm);
      }
      row.Set(transform + ".predicted_board_points_mm", e.predicted_board_points_rms_mm);
    }
    SetBenchmark(row, "grasping", Runs(config, "grasping"), result.grasping.rows, method.name,
                 [](const bench::GraspRow& r) { return r.reached ? r.error_m : NAN; });
    SetBenchmark(row, "moving_ecm", Runs(config, "moving_ecm"), result.moving_ecm.rows, method.name,
                 [](const bench::GraspRow& r) { return r.reached ? r.error_m : NAN; });
    SetBenchmark(row, "dual_arm", Runs(config, "dual_arm"), result.dual_arm, method.name,
                 [](const bench::DualArmRow& r) { return r.reached ? r.deviation_m : NAN; });
    SetBenchmark(row, "spiral", Runs(config, "spiral"), result.spiral.rows, method.name,
                 [](const bench::SpiralRow& r) { return r.measured ? r.camera_vs_true_m : NAN; });
    if (Runs(config, "spiral")) {
      std::vector<double> kinematic_vs_camera;
      for (const bench::SpiralRow& r : result.spiral.rows) {
        if (r.method == method.name && r.measured)
          kinematic_vs_camera.push_back(r.kinematic_vs_camera_m);
      }
      row.Set("spiral.kinematic_vs_camera_mean_mm", report::StatsOf(kinematic_vs_camera).mean_mm);
    }
    rows.push_back(row.Take());
  }
  return rows;
}

Row FailedTrialRow(const SweepConfig& config, const Trial& trial, const std::string& why) {
  RowBuilder row;
  SetTrial(row, config, trial, 1);
  row.Set("method", "-");
  row.Set("usable", "false");
  row.Set("reason", Sanitised("trial failed: " + why));
  return row.Take();
}

std::vector<Row> RunTrial(const SweepConfig& config, const Trial& trial,
                          const std::filesystem::path& work_dir) {
  bench::BenchOptions options = bench::DefaultBenchOptions(
      TrialCell(config, trial.source, trial.level), trial.seed, config.quick_benchmarks);
  options.sensor = config.sensor;
  options.run_grasping = Runs(config, "grasping");
  options.run_dual_arm = Runs(config, "dual_arm");
  options.run_spiral = Runs(config, "spiral");
  options.run_moving_ecm = Runs(config, "moving_ecm");
  struct RemoveOnExit {
    std::filesystem::path dir;
    ~RemoveOnExit() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  } cleanup{work_dir};
  try {
    return TrialRows(config, trial, bench::RunBench(options, work_dir));
  } catch (const rig::UnreachableError& e) {
    return {FailedTrialRow(config, trial, e.what())};
  }
}

}  // namespace rigidcal::sweep
