#include "scenarios/plausibility.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <vector>

#include "calib/frames.h"
#include "calib/units.h"
#include "dataset/yaml_io.h"
#include "kinematics/dvrk_kinematics.h"

namespace rigidcal::scenarios {
namespace {

// A number for a message: 4 significant digits, so that 1e300 and 0.0123 both read.
std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string Millimetres(double value_m) { return Number(value_m * 1e3) + " mm"; }

std::string Position(const Eigen::Vector3d& p_m) {
  return "(" + Number(p_m.x()) + ", " + Number(p_m.y()) + ", " + Number(p_m.z()) + ") m";
}

// One key of the YAML file: its name (with its unit) and how it reads into and out of the bounds.
struct Key {
  const char* name;
  std::function<double&(PlausibilityBounds&)> field;
  double scale;  // file value = SI value * scale
};

const std::vector<Key>& Keys() {
  static const std::vector<Key> keys = {
      {"reach_margin_m", [](PlausibilityBounds& b) -> double& { return b.reach_margin_m; }, 1},
      {"max_camera_offset_m",
       [](PlausibilityBounds& b) -> double& { return b.max_camera_offset_m; }, 1},
      {"max_adapter_offset_m",
       [](PlausibilityBounds& b) -> double& { return b.max_adapter_offset_m; }, 1},
      {"touch_error_m", [](PlausibilityBounds& b) -> double& { return b.touch_error_m; }, 1},
      {"layout_rms_factor", [](PlausibilityBounds& b) -> double& { return b.layout_rms_factor; },
       1},
      {"layout_max_factor", [](PlausibilityBounds& b) -> double& { return b.layout_max_factor; },
       1},
      {"max_hand_eye_rotation_residual_deg",
       [](PlausibilityBounds& b) -> double& { return b.max_hand_eye_rotation_residual_rad; },
       kDegPerRad},
      {"max_hand_eye_translation_residual_m",
       [](PlausibilityBounds& b) -> double& { return b.max_hand_eye_translation_residual_m; }, 1},
      {"disagreement_factor",
       [](PlausibilityBounds& b) -> double& { return b.disagreement_factor; }, 1},
      {"max_camera_disagreement_m",
       [](PlausibilityBounds& b) -> double& { return b.max_camera_disagreement_m; }, 1},
      {"max_hand_eye_disagreement_m",
       [](PlausibilityBounds& b) -> double& { return b.max_hand_eye_disagreement_m; }, 1},
  };
  return keys;
}

}  // namespace

PlausibilityBounds ReadPlausibilityBounds(const std::filesystem::path& file) {
  const YAML::Node root = dataset::LoadYamlFile(file);
  const dataset::YamlContext context{file, ""};
  const YAML::Node map = dataset::Require(root, "plausibility", context);
  const dataset::YamlContext inner = context.Child("plausibility");
  if (!map.IsMap()) inner.Fail(map, "expected a map of bounds (docs/plausibility.md)");
  std::vector<std::string> allowed;
  for (const Key& key : Keys()) allowed.emplace_back(key.name);
  dataset::RejectUnknownKeys(map, allowed, inner);
  std::vector<std::string> top = {"plausibility"};
  dataset::RejectUnknownKeys(root, top, context);
  PlausibilityBounds bounds;
  for (const Key& key : Keys()) {
    const YAML::Node node = map[key.name];
    if (!node) continue;
    const dataset::YamlContext where = inner.Child(key.name);
    const double value = dataset::ReadNumber(node, where);
    if (!(value > 0)) where.Fail(node, "must be positive, not " + node.Scalar());
    key.field(bounds) = value / key.scale;
  }
  return bounds;
}

dataset::Provenance PlausibilityMeta(const PlausibilityBounds& bounds) {
  PlausibilityBounds copy = bounds;
  dataset::Provenance meta;
  for (const Key& key : Keys()) {
    meta.emplace_back(std::string("plausibility.") + key.name,
                      dataset::YamlNumber(key.field(copy) * key.scale));
  }
  return meta;
}

std::string WhyOutOfReach(const std::string& arm, const Eigen::Isometry3d& X_BTip,
                          const std::string& where, const PlausibilityBounds& bounds) {
  if (!IsKnownArm(arm)) throw std::invalid_argument("WhyOutOfReach: unknown arm '" + arm + "'");
  const kinematics::ArmModel model =
      arm == kEcm ? kinematics::NominalEcm() : kinematics::NominalPsm(arm);
  const Eigen::Vector3d p_BTip = X_BTip.translation();
  if (!X_BTip.matrix().allFinite()) return where + ": " + arm + "'s reading is not finite";
  const double nominal_m = kinematics::MaxTipDistance_m(model);
  const double reach_m = nominal_m + bounds.reach_margin_m;
  const double distance_m = p_BTip.stableNorm();  // 1e300 m reads as such, not inf
  if (distance_m <= reach_m) return {};
  return where + ": " + arm + "'s tip at " + Position(p_BTip) + " is " + Number(distance_m) +
         " m from its base (the RCM), beyond the arm's reach of " + Number(reach_m) + " m (" +
         Number(nominal_m) +
         " m within its joint limits, facts.md, + plausibility.reach_margin_m " +
         Number(bounds.reach_margin_m) +
         " m): not a reading of this arm relative to its RCM (a wrong value, or a base frame set "
         "in the "
         "dVRK configuration: docs/plausibility.md)";
}

std::string WhyAdapterImplausible(const Eigen::Isometry3d& X_KA, const PlausibilityBounds& bounds) {
  if (!X_KA.matrix().allFinite()) return "the ECM adapter offset X_KA is not finite";
  const double offset_m = X_KA.translation().norm();
  if (offset_m <= bounds.max_adapter_offset_m) return {};
  return "the ECM adapter tip is " + Number(offset_m) + " m from the ECM tip (X_KA " +
         Position(X_KA.translation()) + "), beyond plausibility.max_adapter_offset_m " +
         Number(bounds.max_adapter_offset_m) +
         " m: check ecm_adapter.X_KA in dataset.yaml (metres)";
}

std::string WhyCameraOffsetImplausible(const Eigen::Isometry3d& X_KC,
                                       const PlausibilityBounds& bounds) {
  if (!X_KC.matrix().allFinite()) return "X_KC is not finite";
  const double offset_m = X_KC.translation().norm();
  if (offset_m <= bounds.max_camera_offset_m) return {};
  return "X_KC puts the camera " + Number(offset_m) + " m from the ECM tip (p_KC " +
         Position(X_KC.translation()) + "), beyond plausibility.max_camera_offset_m " +
         Number(bounds.max_camera_offset_m) + " m for a camera on the endoscope";
}

std::string WhyHandEyeResidualsImplausible(double rotation_residual_rad,
                                           double translation_residual_m,
                                           const PlausibilityBounds& bounds) {
  if (rotation_residual_rad <= bounds.max_hand_eye_rotation_residual_rad &&
      translation_residual_m <= bounds.max_hand_eye_translation_residual_m) {
    return {};
  }
  return "the solution does not fit the motions: RMS residual " +
         Number(rotation_residual_rad * kDegPerRad) + " degrees and " +
         Number(translation_residual_m * 1e3) + " mm, against at most " +
         Number(bounds.max_hand_eye_rotation_residual_rad * kDegPerRad) + " degrees and " +
         Number(bounds.max_hand_eye_translation_residual_m * 1e3) +
         " mm (plausibility.max_hand_eye_*_residual): an ECM reading or a marker pose of the "
         "captures is wrong";
}

double LayoutTouchError_m(std::optional<double> stated_touch_fle_m,
                          const PlausibilityBounds& bounds) {
  return std::max(stated_touch_fle_m.value_or(0.0), bounds.touch_error_m);
}

std::string WhyLayoutImplausible(double layout_rms_m, double layout_max_m, int dots, double fle_m,
                                 const PlausibilityBounds& bounds) {
  if (dots < 3) throw std::invalid_argument("WhyLayoutImplausible: fewer than 3 dots");
  const double expected_fre_m = std::sqrt(1.0 - 2.0 / dots) * fle_m;
  const double max_rms_m = bounds.layout_rms_factor * expected_fre_m;
  const double max_one_m = bounds.layout_max_factor * fle_m;
  if (layout_rms_m <= max_rms_m && layout_max_m <= max_one_m) return {};
  return "the touches do not fit the board's layout: all-dots residual RMS " +
         Millimetres(layout_rms_m) + ", largest " + Millimetres(layout_max_m) +
         ", against at most " + Millimetres(max_rms_m) + " and " + Millimetres(max_one_m) +
         " for a touch error of " + Millimetres(fle_m) +
         " (Fitzpatrick-West FRE; docs/plausibility.md): a touch, the arm's readings or the "
         "adapter offset is wrong";
}

}  // namespace rigidcal::scenarios
