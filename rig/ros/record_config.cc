#include "rig/ros/record_config.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "calib/frames.h"
#include "calib/units.h"
#include "dataset/dataset.h"
#include "dataset/yaml_io.h"

namespace rigidcal::rig::ros_backend {
namespace {

using dataset::YamlContext;

Eigen::VectorXd ToVector(const std::vector<double>& values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  for (size_t i = 0; i < values.size(); ++i) v[static_cast<Eigen::Index>(i)] = values[i];
  return v;
}

Eigen::Vector3d ReadVector3(const YAML::Node& node, const YamlContext& context) {
  const std::vector<double> values = dataset::ReadNumbers(node, context);
  if (values.size() != 3) context.Fail(node, "expected 3 numbers");
  return {values[0], values[1], values[2]};
}

bool ReadBool(const YAML::Node& node, const YamlContext& context) {
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    context.Fail(node, "expected true or false");
  }
}

void ReadNumberInto(const YAML::Node& map, const char* key, double* value,
                    const YamlContext& context) {
  if (const YAML::Node node = map[key]) *value = dataset::ReadNumber(node, context.Child(key));
}

void ReadStringInto(const YAML::Node& map, const char* key, std::string* value,
                    const YamlContext& context) {
  if (const YAML::Node node = map[key]) *value = dataset::ReadString(node, context.Child(key));
}

// R = Rz(yaw) Ry(pitch) Rx(roll), as models/cell.yaml's camera_mount.
Eigen::Isometry3d PoseFromXyzRpy(const Eigen::Vector3d& p_m, const Eigen::Vector3d& rpy_rad) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = p_m;
  return X;
}

// A pose given as `p_key` (metres) and `rpy_key` (degrees), both or neither.
std::optional<Eigen::Isometry3d> ReadPose(const YAML::Node& map, const char* p_key,
                                          const char* rpy_key, const YamlContext& context) {
  const YAML::Node p = map[p_key], rpy = map[rpy_key];
  if (!p && !rpy) return std::nullopt;
  if (!p) context.Fail(map, std::string(rpy_key) + " without " + p_key);
  if (!rpy) context.Fail(map, std::string(p_key) + " without " + rpy_key);
  return PoseFromXyzRpy(ReadVector3(p, context.Child(p_key)),
                        ReadVector3(rpy, context.Child(rpy_key)) * kRadPerDeg);
}

void ReadCharuco(const YAML::Node& node, const YamlContext& context, RosCharucoConfig* charuco) {
  if (!node.IsMap()) context.Fail(node, "expected a map");
  dataset::RejectUnknownKeys(
      node,
      {"captures", "aruco_dictionary", "squares_x", "squares_y", "square_length_m",
       "marker_length_m", "p_BkT_m", "rpy_BkT_deg", "p_K0C_m", "rpy_K0C_deg"},
      context);
  if (const YAML::Node v = node["captures"])
    charuco->captures = dataset::ReadInteger(v, context.Child("captures"));
  CharucoTarget& target = charuco->target;
  ReadStringInto(node, "aruco_dictionary", &target.aruco_dictionary, context);
  if (const YAML::Node v = node["squares_x"])
    target.squares_x = dataset::ReadInteger(v, context.Child("squares_x"));
  if (const YAML::Node v = node["squares_y"])
    target.squares_y = dataset::ReadInteger(v, context.Child("squares_y"));
  ReadNumberInto(node, "square_length_m", &target.square_length_m, context);
  ReadNumberInto(node, "marker_length_m", &target.marker_length_m, context);
  if (const std::string why = target.WhyInvalid(); !why.empty()) context.Fail(node, why);
  if (auto X = ReadPose(node, "p_BkT_m", "rpy_BkT_deg", context)) charuco->X_BkT = X;
  if (auto X = ReadPose(node, "p_K0C_m", "rpy_K0C_deg", context)) charuco->X_K0C = X;
}

void ReadArms(const YAML::Node& node, const YamlContext& context, RecordConfig* config) {
  if (!node.IsMap()) context.Fail(node, "expected a map from arm name to its settings");
  config->arms.clear();
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    const YamlContext arm_context = context.Child(name);
    if (!IsKnownArm(name)) arm_context.Fail(entry.first, "unknown arm (PSM1, PSM2 or ECM)");
    const YAML::Node settings = entry.second;
    if (!settings.IsMap()) arm_context.Fail(settings, "expected a map");
    dataset::RejectUnknownKeys(
        settings,
        {"prefix", "cp_topic", "measured_cp_type", "move_cp_type", "require_operating_state"},
        arm_context);
    RosArmConfig arm;
    arm.name = name;
    arm.prefix = "/" + name;
    ReadStringInto(settings, "prefix", &arm.prefix, arm_context);
    ReadStringInto(settings, "cp_topic", &arm.cp_topic, arm_context);
    if (arm.cp_topic != "local/measured_cp" && arm.cp_topic != "measured_cp") {
      arm_context.Child("cp_topic")
          .Fail(settings["cp_topic"], "expected local/measured_cp or measured_cp");
    }
    ReadStringInto(settings, "measured_cp_type", &arm.measured_cp_type, arm_context);
    ReadStringInto(settings, "move_cp_type", &arm.move_cp_type, arm_context);
    if (arm.measured_cp_type != "auto" && arm.measured_cp_type != "PoseStamped" &&
        arm.measured_cp_type != "TransformStamped") {
      arm_context.Child("measured_cp_type")
          .Fail(settings["measured_cp_type"], "expected auto, PoseStamped or TransformStamped");
    }
    if (arm.move_cp_type != "PoseStamped" && arm.move_cp_type != "TransformStamped") {
      arm_context.Child("move_cp_type")
          .Fail(settings["move_cp_type"], "expected PoseStamped or TransformStamped");
    }
    if (const YAML::Node flag = settings["require_operating_state"]) {
      arm.require_operating_state = ReadBool(flag, arm_context.Child("require_operating_state"));
    }
    config->arms.push_back(arm);
  }
}

// A joint vector in the file: radians and metres, in the arm's joint order (as on the dVRK's
// topics and in models/cell.yaml).
Eigen::VectorXd ReadJoints(const YAML::Node& node, const kinematics::ArmModel& model,
                           const YamlContext& context) {
  const std::vector<double> values = dataset::ReadNumbers(node, context);
  if (static_cast<int>(values.size()) != model.dof()) {
    context.Fail(node,
                 "expected " + std::to_string(model.dof()) + " joint values for " + model.name);
  }
  return ToVector(values);
}

void ReadEnvelope(const YAML::Node& node, const YamlContext& context, RecordConfig* config) {
  if (!node.IsMap()) context.Fail(node, "expected a map from arm name to its envelope");
  for (const auto& entry : node) {
    const std::string name = entry.first.as<std::string>();
    const YamlContext arm_context = context.Child(name);
    if (!IsKnownArm(name)) arm_context.Fail(entry.first, "unknown arm (PSM1, PSM2 or ECM)");
    const YAML::Node settings = entry.second;
    if (!settings.IsMap()) arm_context.Fail(settings, "expected a map");
    dataset::RejectUnknownKeys(
        settings,
        {"joint_lower", "joint_upper", "tip_box_min_m", "tip_box_max_m", "max_revolute_speed_deg_s",
         "max_prismatic_speed_mm_s", "max_tip_speed_mm_s"},
        arm_context);
    const kinematics::ArmModel model = NominalModelOf(name);
    ArmEnvelope& envelope = config->envelope[name];
    if (const YAML::Node v = settings["joint_lower"]) {
      envelope.joint_lower = ReadJoints(v, model, arm_context.Child("joint_lower"));
    }
    if (const YAML::Node v = settings["joint_upper"]) {
      envelope.joint_upper = ReadJoints(v, model, arm_context.Child("joint_upper"));
    }
    if (const YAML::Node v = settings["tip_box_min_m"]) {
      envelope.p_BTip_min = ReadVector3(v, arm_context.Child("tip_box_min_m"));
    }
    if (const YAML::Node v = settings["tip_box_max_m"]) {
      envelope.p_BTip_max = ReadVector3(v, arm_context.Child("tip_box_max_m"));
    }
    double value = envelope.max_revolute_speed_rad_s / kRadPerDeg;
    ReadNumberInto(settings, "max_revolute_speed_deg_s", &value, arm_context);
    envelope.max_revolute_speed_rad_s = value * kRadPerDeg;
    value = envelope.max_prismatic_speed_m_s * 1e3;
    ReadNumberInto(settings, "max_prismatic_speed_mm_s", &value, arm_context);
    envelope.max_prismatic_speed_m_s = value * 1e-3;
    value = envelope.max_tip_speed_m_s * 1e3;
    ReadNumberInto(settings, "max_tip_speed_mm_s", &value, arm_context);
    envelope.max_tip_speed_m_s = value * 1e-3;
    // The model's limits always apply: the configured box can only narrow them.
    for (int i = 0; i < model.dof() && envelope.joint_lower.size() == model.dof() &&
                    envelope.joint_upper.size() == model.dof();
         ++i) {
      envelope.joint_lower[i] =
          std::max(envelope.joint_lower[i], model.joints[static_cast<size_t>(i)].lower);
      envelope.joint_upper[i] =
          std::min(envelope.joint_upper[i], model.joints[static_cast<size_t>(i)].upper);
    }
  }
}

void ReadBoard(const YAML::Node& node, const YamlContext& context, Board* board) {
  if (!node.IsMap()) context.Fail(node, "expected a map");
  dataset::RejectUnknownKeys(
      node,
      {"aruco_dictionary", "marker_id", "marker_size_m", "dot_radius_m", "above_height_m",
       "dot_angles_deg", "pattern", "charuco_squares", "charuco_marker_size_m"},
      context);
  ReadStringInto(node, "aruco_dictionary", &board->aruco_dictionary, context);
  if (const YAML::Node v = node["marker_id"]) {
    board->marker_id = dataset::ReadInteger(v, context.Child("marker_id"));
  }
  ReadNumberInto(node, "marker_size_m", &board->marker_size_m, context);
  ReadNumberInto(node, "dot_radius_m", &board->dot_radius_m, context);
  ReadNumberInto(node, "above_height_m", &board->above_height_m, context);
  if (const YAML::Node v = node["pattern"]) {
    const std::string name = dataset::ReadString(v, context.Child("pattern"));
    const std::optional<BoardPattern> known = BoardPatternFromName(name);
    if (!known) context.Child("pattern").Fail(v, "'" + name + "' is not aruco or charuco");
    board->pattern = *known;
  }
  if (const YAML::Node v = node["charuco_squares"]) {
    board->charuco_squares = dataset::ReadInteger(v, context.Child("charuco_squares"));
  }
  ReadNumberInto(node, "charuco_marker_size_m", &board->charuco_marker_size_m, context);
  if (const YAML::Node v = node["dot_angles_deg"]) {
    board->dot_angles_rad.clear();
    for (double angle_deg : dataset::ReadNumbers(v, context.Child("dot_angles_deg"))) {
      board->dot_angles_rad.push_back(angle_deg * kRadPerDeg);
    }
  }
  if (const std::string why = board->WhyInvalid(); !why.empty()) context.Fail(node, why);
}

}  // namespace

kinematics::ArmModel NominalModelOf(const std::string& arm, kinematics::EndoscopeType endoscope) {
  if (arm == kEcm) return kinematics::NominalEcm(endoscope);
  return kinematics::NominalPsm(arm);
}

RecordConfig DefaultRecordConfig() {
  RecordConfig config;
  for (std::string_view name : kArmNames) {
    RosArmConfig arm;
    arm.name = std::string(name);
    arm.prefix = "/" + arm.name;
    config.arms.push_back(arm);
    const kinematics::ArmModel model = NominalModelOf(arm.name);
    ArmEnvelope envelope = DefaultEnvelope(model);
    if (name == kEcm) {
      // The ECM moves the camera through small rotations about its RCM for AX = XB; nothing more.
      envelope.joint_lower = ToVector({-0.35, -0.35, 0.0, -0.5});
      envelope.joint_upper = ToVector({0.35, 0.35, 0.05, 0.5});
      envelope.p_BTip_min = Eigen::Vector3d(-0.05, -0.05, -0.06);
      envelope.p_BTip_max = Eigen::Vector3d(0.05, 0.05, 0.06);
      envelope.max_revolute_speed_rad_s = 10 * kRadPerDeg;
      envelope.max_prismatic_speed_m_s = 0.01;
      envelope.max_tip_speed_m_s = 0.02;
    } else {
      // The PSMs are commanded only to park (retracted towards the RCM).
      envelope.p_BTip_min = Eigen::Vector3d(-0.25, -0.25, -0.25);
      envelope.p_BTip_max = Eigen::Vector3d(0.25, 0.25, 0.25);
      envelope.max_revolute_speed_rad_s = 20 * kRadPerDeg;
      envelope.max_prismatic_speed_m_s = 0.02;
      envelope.max_tip_speed_m_s = 0.05;
    }
    config.envelope[arm.name] = envelope;
  }
  config.X_K0A.translation() = Eigen::Vector3d(0, 0, 0.03);
  config.park_jp = {{std::string(kPsm1), Eigen::VectorXd::Zero(6)},
                    {std::string(kPsm2), Eigen::VectorXd::Zero(6)}};
  config.ecm_calibration_jp = Eigen::VectorXd::Zero(4);
  config.ecm_further_jp = {ToVector({0.12, 0, 0, 0.2}), ToVector({0, 0.12, 0, -0.2}),
                           ToVector({-0.1, -0.08, 0.02, 0.3}), ToVector({0.08, -0.12, 0, -0.3})};
  return config;
}

RecordConfig LoadRecordConfig(const std::filesystem::path& file) {
  const YAML::Node root = dataset::LoadYamlFile(file);
  const YamlContext context{file, ""};
  RecordConfig config = DefaultRecordConfig();
  if (root.IsNull()) return config;
  if (!root.IsMap()) context.Fail(root, "expected a map at the top level");
  dataset::RejectUnknownKeys(root,
                             {"arms", "camera", "timing", "envelope", "board", "adapter",
                              "endoscope", "procedure", "charuco", "sim_operator_prefix"},
                             context);
  if (const YAML::Node arms = root["arms"]) ReadArms(arms, context.Child("arms"), &config);
  if (const YAML::Node camera = root["camera"]) {
    const YamlContext c = context.Child("camera");
    if (!camera.IsMap()) c.Fail(camera, "expected a map");
    dataset::RejectUnknownKeys(
        camera,
        {"type", "color_topic", "depth_topic", "camera_info_topic", "left_topic", "right_topic",
         "left_camera_info_topic", "right_camera_info_topic", "rectified", "sync_tolerance_s"},
        c);
    RosCameraConfig& cam = config.camera;
    ReadStringInto(camera, "type", &cam.type, c);
    if (cam.type != "rgbd" && cam.type != "stereo")
      c.Child("type").Fail(camera["type"], "'" + cam.type + "': expected rgbd or stereo");
    ReadStringInto(camera, "color_topic", &cam.color_topic, c);
    ReadStringInto(camera, "depth_topic", &cam.depth_topic, c);
    ReadStringInto(camera, "camera_info_topic", &cam.camera_info_topic, c);
    ReadStringInto(camera, "left_topic", &cam.left_topic, c);
    ReadStringInto(camera, "right_topic", &cam.right_topic, c);
    ReadStringInto(camera, "left_camera_info_topic", &cam.left_camera_info_topic, c);
    ReadStringInto(camera, "right_camera_info_topic", &cam.right_camera_info_topic, c);
    if (const YAML::Node v = camera["rectified"]) cam.rectified = ReadBool(v, c.Child("rectified"));
    ReadNumberInto(camera, "sync_tolerance_s", &cam.sync_tolerance_s, c);
  }
  if (const YAML::Node timing = root["timing"]) {
    const YamlContext c = context.Child("timing");
    if (!timing.IsMap()) c.Fail(timing, "expected a map");
    dataset::RejectUnknownKeys(
        timing,
        {"topic_timeout_s", "arm_max_age_s", "camera_max_age_s", "motion_timeout_s",
         "revolute_tolerance_deg", "prismatic_tolerance_mm", "command_rate_hz", "still_window_s",
         "still_min_samples", "still_position_mm", "still_rotation_deg"},
        c);
    RosTiming& t = config.timing;
    ReadNumberInto(timing, "topic_timeout_s", &t.topic_timeout_s, c);
    ReadNumberInto(timing, "arm_max_age_s", &t.arm_max_age_s, c);
    ReadNumberInto(timing, "camera_max_age_s", &t.camera_max_age_s, c);
    ReadNumberInto(timing, "motion_timeout_s", &t.motion_timeout_s, c);
    double value = t.revolute_tolerance_rad / kRadPerDeg;
    ReadNumberInto(timing, "revolute_tolerance_deg", &value, c);
    t.revolute_tolerance_rad = value * kRadPerDeg;
    value = t.prismatic_tolerance_m * 1e3;
    ReadNumberInto(timing, "prismatic_tolerance_mm", &value, c);
    t.prismatic_tolerance_m = value * 1e-3;
    ReadNumberInto(timing, "command_rate_hz", &t.command_rate_hz, c);
    ReadNumberInto(timing, "still_window_s", &t.still_window_s, c);
    if (const YAML::Node v = timing["still_min_samples"]) {
      t.still_min_samples = dataset::ReadInteger(v, c.Child("still_min_samples"));
    }
    value = t.still_position_m * 1e3;
    ReadNumberInto(timing, "still_position_mm", &value, c);
    t.still_position_m = value * 1e-3;
    value = t.still_rotation_rad / kRadPerDeg;
    ReadNumberInto(timing, "still_rotation_deg", &value, c);
    t.still_rotation_rad = value * kRadPerDeg;
  }
  if (const YAML::Node envelope = root["envelope"]) {
    ReadEnvelope(envelope, context.Child("envelope"), &config);
  }
  if (const YAML::Node board = root["board"])
    ReadBoard(board, context.Child("board"), &config.board);
  if (const YAML::Node adapter = root["adapter"]) {
    const YamlContext c = context.Child("adapter");
    if (!adapter.IsMap()) c.Fail(adapter, "expected a map");
    dataset::RejectUnknownKeys(adapter, {"p_KA_m"}, c);
    if (const YAML::Node p = adapter["p_KA_m"]) {
      config.X_K0A = Eigen::Isometry3d::Identity();
      config.X_K0A.translation() = ReadVector3(p, c.Child("p_KA_m"));
    }
  }
  if (const YAML::Node endoscope = root["endoscope"]) {
    const std::string name = dataset::ReadString(endoscope, context.Child("endoscope"));
    config.endoscope = kinematics::EndoscopeTypeFromName(name);
    if (!config.endoscope)
      context.Child("endoscope")
          .Fail(endoscope, "'" + name + "': expected straight, 30_up or 30_down");
  }
  if (const YAML::Node procedure = root["procedure"]) {
    const YamlContext c = context.Child("procedure");
    if (!procedure.IsMap()) c.Fail(procedure, "expected a map");
    dataset::RejectUnknownKeys(
        procedure,
        {"command_ecm", "command_park", "park_jp", "ecm_calibration_jp", "ecm_further_jp"}, c);
    if (const YAML::Node v = procedure["command_ecm"])
      config.command_ecm = ReadBool(v, c.Child("command_ecm"));
    if (const YAML::Node v = procedure["command_park"])
      config.command_park = ReadBool(v, c.Child("command_park"));
    const kinematics::ArmModel ecm = kinematics::NominalEcm();
    if (const YAML::Node v = procedure["ecm_calibration_jp"]) {
      config.ecm_calibration_jp = ReadJoints(v, ecm, c.Child("ecm_calibration_jp"));
    }
    if (const YAML::Node v = procedure["ecm_further_jp"]) {
      if (!v.IsSequence()) c.Child("ecm_further_jp").Fail(v, "expected a list of ECM joint goals");
      config.ecm_further_jp.clear();
      for (size_t j = 0; j < v.size(); ++j) {
        config.ecm_further_jp.push_back(
            ReadJoints(v[j], ecm, c.Child("ecm_further_jp[" + std::to_string(j) + "]")));
      }
    }
    if (const YAML::Node v = procedure["park_jp"]) {
      const YamlContext p = c.Child("park_jp");
      if (!v.IsMap()) p.Fail(v, "expected a map from PSM name to joint goal");
      config.park_jp.clear();
      for (const auto& entry : v) {
        const std::string name = entry.first.as<std::string>();
        if (name != kPsm1 && name != kPsm2)
          p.Child(name).Fail(entry.first, "only PSM1 and PSM2 park");
        config.park_jp[name] = ReadJoints(entry.second, NominalModelOf(name), p.Child(name));
      }
    }
  }
  if (const YAML::Node charuco = root["charuco"])
    ReadCharuco(charuco, context.Child("charuco"), &config.charuco);
  ReadStringInto(root, "sim_operator_prefix", &config.sim_operator_prefix, context);
  if (const std::string why = WhyRecordConfigInvalid(config); !why.empty()) {
    throw dataset::InputError(file, 0, why);
  }
  return config;
}

Eigen::Isometry3d AdapterInEcmTip(const RecordConfig& config) {
  if (!config.endoscope)
    throw std::invalid_argument("AdapterInEcmTip: the endoscope type is not set");
  return kinematics::X_K0K(*config.endoscope).inverse() * config.X_K0A;
}

Eigen::Isometry3d CameraMountInEcmTip(const RecordConfig& config) {
  if (!config.endoscope)
    throw std::invalid_argument("CameraMountInEcmTip: the endoscope type is not set");
  if (!config.charuco.X_K0C)
    throw std::invalid_argument("CameraMountInEcmTip: charuco.p_K0C_m / rpy_K0C_deg are not set");
  return kinematics::X_K0K(*config.endoscope).inverse() * *config.charuco.X_K0C;
}

std::string WhyRecordConfigInvalid(const RecordConfig& config) {
  bool has_ecm = false;
  for (const RosArmConfig& arm : config.arms) {
    if (!IsKnownArm(arm.name)) return "unknown arm '" + arm.name + "'";
    if (arm.prefix.empty()) return arm.name + ": empty topic prefix";
    has_ecm = has_ecm || arm.name == kEcm;
    const auto envelope = config.envelope.find(arm.name);
    if (envelope == config.envelope.end()) return arm.name + ": no envelope";
    const kinematics::ArmModel model = NominalModelOf(arm.name);
    if (std::string why = WhyEnvelopeInvalid(model, envelope->second); !why.empty()) {
      return "envelope: " + why;
    }
  }
  if (!has_ecm) return "arms: the ECM is needed to move the camera";
  const RosTiming& t = config.timing;
  for (double value :
       {t.topic_timeout_s, t.arm_max_age_s, t.camera_max_age_s, t.motion_timeout_s,
        t.revolute_tolerance_rad, t.prismatic_tolerance_m, t.command_rate_hz, t.still_window_s,
        t.still_position_m, t.still_rotation_rad, config.camera.sync_tolerance_s}) {
    if (!(value > 0) || !std::isfinite(value))
      return "timing: every timeout, age, tolerance and rate must be positive";
  }
  if (t.still_min_samples < 2) return "timing.still_min_samples: at least 2 readings";
  if (std::string why = config.board.WhyInvalid(); !why.empty()) return "board: " + why;
  const kinematics::ArmModel ecm = kinematics::NominalEcm();
  const ArmEnvelope& ecm_envelope = config.envelope.at(std::string(kEcm));
  std::vector<Eigen::VectorXd> goals = {config.ecm_calibration_jp};
  goals.insert(goals.end(), config.ecm_further_jp.begin(), config.ecm_further_jp.end());
  for (size_t j = 0; j < goals.size(); ++j) {
    const std::string label =
        j == 0 ? "ecm_calibration_jp" : "ecm_further_jp[" + std::to_string(j - 1) + "]";
    if (goals[j].size() != ecm.dof())
      return "procedure." + label + ": not " + std::to_string(ecm.dof()) + " joints";
    if (std::string why = WhyOutside(ecm, ecm_envelope, goals[j]); !why.empty()) {
      return "procedure." + label + " is outside the envelope: " + why;
    }
  }
  if (config.ecm_further_jp.size() < 2) {
    return "procedure.ecm_further_jp: at least 2 further ECM poses (AX = XB needs two motions)";
  }
  const RosCharucoConfig& charuco = config.charuco;
  if (charuco.captures != 0) {
    if (charuco.captures < 3 || charuco.captures > 100) {
      return "charuco.captures: " + std::to_string(charuco.captures) +
             ": 0 (no ChArUco session) or 3 to 100 poses (AX = XB needs 3)";
    }
    if (std::string why = charuco.target.WhyInvalid(); !why.empty()) return "charuco: " + why;
    if (!charuco.X_BkT) {
      return "charuco: a session (captures " + std::to_string(charuco.captures) +
             ") needs where the target lies: p_BkT_m and rpy_BkT_deg";
    }
    if (!charuco.X_K0C) {
      return "charuco: a session (captures " + std::to_string(charuco.captures) +
             ") needs the camera mount as designed: p_K0C_m and rpy_K0C_deg";
    }
  }
  for (const auto& [arm, q] : config.park_jp) {
    const auto envelope = config.envelope.find(arm);
    if (envelope == config.envelope.end()) continue;  // an arm not recorded does not park
    if (std::string why = WhyOutside(NominalModelOf(arm), envelope->second, q); !why.empty()) {
      return "procedure.park_jp." + arm + " is outside the envelope: " + why;
    }
  }
  return {};
}

}  // namespace rigidcal::rig::ros_backend
