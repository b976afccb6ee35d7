#include "sim/config.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <sstream>

#include "calib/frames.h"
#include "calib/units.h"
#include "dataset/dataset.h"
#include "dataset/yaml_io.h"
#include "sim/urdf_arm.h"

namespace rigidcal::sim {
namespace {

Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy_rad) {
  return (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0);
  return {ypr.z(), ypr.y(), ypr.x()};
}

Eigen::VectorXd Joints(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q[i++] = v;
  return q;
}

// Reads one YAML mapping, remembering which keys were used, so that unknown ones can be refused.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string file, std::string path)
      : node_(node),
        file_(std::move(file)),
        path_(std::move(path)),
        present_(node.IsDefined() && !node.IsNull()) {
    if (present_ && !node_.IsMap()) Fail(path_, "expected a mapping");
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    throw ConfigError(file_ + ": " + key + ": " + message);
  }
  std::string Key(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  template <typename T>
  void Read(const std::string& key, T& value) {
    if (!Has(key)) return;
    used_.insert(key);
    try {
      value = Get(key).as<T>();
    } catch (const YAML::Exception& e) {
      Fail(Key(key), std::string("not a valid value (") + e.what() + ")");
    }
  }
  void ReadVector(const std::string& key, Eigen::VectorXd& value, int size = -1) {
    std::vector<double> numbers;
    if (!Has(key)) return;
    Read(key, numbers);
    if (size >= 0 && static_cast<int>(numbers.size()) != size) {
      Fail(Key(key),
           "expected " + std::to_string(size) + " numbers, got " + std::to_string(numbers.size()));
    }
    value = Eigen::Map<Eigen::VectorXd>(numbers.data(), static_cast<Eigen::Index>(numbers.size()));
  }
  void ReadVector3(const std::string& key, Eigen::Vector3d& value) {
    Eigen::VectorXd v = value;
    ReadVector(key, v, 3);
    value = v;
  }
  bool Has(const std::string& key) const { return present_ && Get(key).IsDefined(); }
  MapReader Child(const std::string& key) {
    if (!Has(key)) return MapReader(YAML::Node(YAML::NodeType::Undefined), file_, Key(key));
    used_.insert(key);
    return MapReader(Get(key), file_, Key(key));
  }
  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    if (!present_) return keys;
    for (const auto& entry : node_) keys.push_back(entry.first.as<std::string>());
    return keys;
  }
  // Throws for any key of this mapping that no Read asked for.
  void RefuseUnknown() const {
    for (const std::string& key : Keys()) {
      if (!used_.count(key)) Fail(Key(key), "unknown key");
    }
  }

 private:
  // Const access: looking a key up must not insert it.
  YAML::Node Get(const std::string& key) const {
    const YAML::Node& node = node_;
    return node[key];
  }
  YAML::Node node_;
  std::string file_, path_;
  bool present_;
  std::set<std::string> used_;
};

std::string Number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.12g", value);
  return text;
}

std::string List(const Eigen::VectorXd& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i ? ", " : "") + Number(v[i]);
  return text + "]";
}

}  // namespace

NoiseConfig NoiseConfig::Zero() {
  NoiseConfig zero;
  for (const NoiseKnob& knob : NoiseKnobs()) {
    if (!knob.must_be_positive) zero.*knob.member = 0;
  }
  return zero;
}

const std::vector<NoiseKnob>& NoiseKnobs() {
  using N = NoiseConfig;
  static const std::vector<NoiseKnob> knobs = {
      {"kinematic_error_mean_mm", "mean tip error of the true arm over its workspace",
       &N::kinematic_error_mean_mm},
      {"joint_noise_rad", "per-reading noise of revolute joints, 1 sigma", &N::joint_noise_rad},
      {"joint_noise_m", "per-reading noise of prismatic joints, 1 sigma", &N::joint_noise_m},
      {"base_position_jitter_mm", "true RCM off its design, 1 sigma per axis",
       &N::base_position_jitter_mm},
      {"base_rotation_jitter_deg", "true base rotation off its design, 1 sigma",
       &N::base_rotation_jitter_deg},
      {"touch_placement_mm", "operator's tip placement on a dot, 1 sigma per in-plane axis",
       &N::touch_placement_mm},
      {"adapter_tolerance_mm", "true ECM adapter tip off its design, 1 sigma per axis",
       &N::adapter_tolerance_mm},
      {"hysteresis_touch_mm",
       "backlash of a clutched move (touches), tip mm at a 0.1 m lever: joint lag this / 0.1 m "
       "(rad) or this (m)",
       &N::hysteresis_touch_mm},
      {"hysteresis_reach_mm",
       "backlash of a servoed move (reaches), tip mm at a 0.1 m lever: joint lag this / 0.1 m "
       "(rad) or this (m)",
       &N::hysteresis_reach_mm},
      {"servo_repeatability_mm",
       "each servoed move's outer joints off by this / 0.1 m (rad) or this (m), 1 sigma",
       &N::servo_repeatability_mm},
      {"touch_bias_mm", "a touch lands this far past the dot along the motion's in-plane direction",
       &N::touch_bias_mm},
      {"board_print_scale", "relative scale error of the printed board (dots and marker)",
       &N::board_print_scale, true},
      {"depth_subpixel", "s in RMS_z = Z^2 s / (f B), 0 = no depth noise", &N::depth_subpixel},
      {"depth_focal_px", "f of the depth imager", &N::depth_focal_px, false, true},
      {"depth_baseline_m", "B of the depth imager", &N::depth_baseline_m, false, true},
      {"depth_scale_bias", "relative depth scale error", &N::depth_scale_bias, true},
      {"depth_quantisation_mm", "depth rounded to this step", &N::depth_quantisation_mm},
      {"disparity_search_px", "Z_min = f B / this, 0 = no minimum range", &N::disparity_search_px},
      {"grazing_margin_deg", "invalid where the incidence angle exceeds 90 - this",
       &N::grazing_margin_deg},
      {"depth_edge_jump_mm", "invalid where a 4-neighbour's depth jumps by more, 0 = off",
       &N::depth_edge_jump_mm},
      {"color_noise_sigma", "colour noise, 8-bit levels, 1 sigma per channel",
       &N::color_noise_sigma},
      // The camera's systematic errors (sim/camera_error.h).
      {"depth_ripple_mm", "correlated depth error field, RMS, fixed per unit", &N::depth_ripple_mm},
      {"depth_ripple_length_px", "the depth field's correlation length, colour pixels",
       &N::depth_ripple_length_px, false, true},
      {"depth_edge_window_px", "stereo matching window: foreground fattening, 0 = off",
       &N::depth_edge_window_px},
      {"depth_drift_mm", "depth offset drawn per capture, 1 sigma", &N::depth_drift_mm},
      {"color_depth_extrinsic_mm", "depth-to-colour extrinsic translation error, 1 sigma per axis",
       &N::color_depth_extrinsic_mm},
      {"color_depth_extrinsic_deg", "depth-to-colour extrinsic rotation error, 1 sigma per axis",
       &N::color_depth_extrinsic_deg},
      {"intrinsics_focal_px", "true fx, fy off camera.yaml's, 1 sigma each",
       &N::intrinsics_focal_px},
      {"intrinsics_principal_px", "true cx, cy off camera.yaml's, 1 sigma each",
       &N::intrinsics_principal_px},
      {"intrinsics_k1", "true radial distortion k1 (camera.yaml has none), 1 sigma",
       &N::intrinsics_k1},
      // The stereo endoscope's (sim/stereo_camera.h).
      {"stereo_epipolar_px",
       "the right eye's rows this far below the left's at the image centre (stereo calibration "
       "error)",
       &N::stereo_epipolar_px},
      {"lens_blur_px", "each eye's image blurred by a Gaussian of this sigma, px",
       &N::lens_blur_px},
      {"image_warp_px",
       "each eye's image displaced by a smooth random field of this RMS per axis, px (a stand-in "
       "for real corners' error)",
       &N::image_warp_px},
  };
  return knobs;
}

std::string WhyInvalidPrintScale(double board_print_scale) {
  if (std::abs(board_print_scale) < kMaxBoardPrintScale) return "";
  return "must lie in (-" + Number(kMaxBoardPrintScale) + ", " + Number(kMaxBoardPrintScale) +
         "), got " + Number(board_print_scale) +
         " (a relative scale error; a print off by this much is not the board)";
}

Board TrueBoardOf(const Board& nominal, double board_print_scale) {
  Board printed = nominal;
  printed.dot_radius_m *= 1 + board_print_scale;
  printed.marker_size_m *= 1 + board_print_scale;
  return printed;
}

const NoiseKnob* FindNoiseKnob(std::string_view name) {
  for (const NoiseKnob& knob : NoiseKnobs()) {
    if (name == knob.name) return &knob;
  }
  return nullptr;
}

Eigen::Isometry3d DesignedBasePose(const ArmPlacement& placement) {
  Eigen::Matrix3d R_WB;
  if (placement.vertical) {
    R_WB = Eigen::AngleAxisd(placement.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {
    // z from the board centre to the RCM, y horizontal, then turned by yaw about z.
    const Eigen::Vector3d z = placement.p_WB.normalized();
    Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(z);
    if (y.norm() < 1e-9) y = Eigen::Vector3d::UnitY();
    y.normalize();
    const Eigen::Vector3d x = y.cross(z);
    R_WB.col(0) = x;
    R_WB.col(1) = y;
    R_WB.col(2) = z;
    R_WB = R_WB * Eigen::AngleAxisd(placement.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = R_WB;
  X_WB.translation() = placement.p_WB;
  return X_WB;
}

SimulationConfig DefaultSimulationConfig() {
  SimulationConfig config;
  CellConfig& cell = config.cell;
  for (double y : {0.07, 0.0, -0.07}) {
    for (double x : {-0.07, 0.0, 0.07}) cell.ring_locations.emplace_back(x, y);
  }
  cell.arms[std::string(kPsm1)] = {Eigen::Vector3d(0.0, -0.10, 0.09), false, 0.0};
  cell.arms[std::string(kPsm2)] = {Eigen::Vector3d(0.0, 0.10, 0.09), false, 0.0};
  cell.arms[std::string(kEcm)] = {Eigen::Vector3d(0.0, 0.0, 0.25), true, 0.0};
  cell.X_KC.linear() = RotationFromRpy(Eigen::Vector3d(0, -10, 0) * kRadPerDeg);
  cell.X_KC.translation() = Eigen::Vector3d(0.10, 0.0, -0.12);
  cell.X_KA.translation() = Eigen::Vector3d(0.0, 0.0, 0.03);
  // Face up, x along W's x: T's y and z turned down (calib/charuco_target.h).
  cell.X_WT.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  cell.X_WT.translation() = Eigen::Vector3d(-0.1, 0.075, 0.003);

  ProcedureConfig& procedure = config.procedure;
  procedure.ecm_calibration_jp = Joints({0, 0, 0, 0});
  procedure.ecm_further_jp = {Joints({0.12, 0.0, 0.0, 0.2}), Joints({0.0, 0.12, 0.0, -0.2}),
                              Joints({-0.10, -0.08, 0.02, 0.3}), Joints({0.08, -0.12, 0.0, -0.3})};
  procedure.park_jp[std::string(kPsm1)] = Eigen::VectorXd::Zero(6);
  procedure.park_jp[std::string(kPsm2)] = Eigen::VectorXd::Zero(6);
  return config;
}

SimulationConfig LoadSimulationConfig(const std::filesystem::path& file) {
  // The project's one YAML loader: UTF-8 checked, duplicate keys refused, errors with their line.
  YAML::Node root;
  try {
    root = dataset::LoadYamlFile(file);
  } catch (const dataset::InputError& e) {
    throw ConfigError(e.what());
  }
  const std::string name = file.string();
  SimulationConfig config = DefaultSimulationConfig();
  MapReader top(root, name, "");

  MapReader cell = top.Child("cell");
  {
    CellConfig& c = config.cell;
    MapReader board = cell.Child("board");
    board.Read("aruco_dictionary", c.board.aruco_dictionary);
    board.Read("marker_id", c.board.marker_id);
    board.Read("marker_size_m", c.board.marker_size_m);
    board.Read("dot_radius_m", c.board.dot_radius_m);
    board.Read("above_height_m", c.board.above_height_m);
    if (board.Has("pattern")) {
      std::string pattern;
      board.Read("pattern", pattern);
      const std::optional<BoardPattern> known = BoardPatternFromName(pattern);
      if (!known) board.Fail("cell.board.pattern", "'" + pattern + "' is not aruco or charuco");
      c.board.pattern = *known;
    }
    board.Read("charuco_squares", c.board.charuco_squares);
    board.Read("charuco_marker_size_m", c.board.charuco_marker_size_m);
    if (board.Has("dot_angles_deg")) {
      std::vector<double> angles_deg;
      board.Read("dot_angles_deg", angles_deg);
      c.board.dot_angles_rad.clear();
      for (double a : angles_deg) c.board.dot_angles_rad.push_back(a * kRadPerDeg);
    }
    board.RefuseUnknown();
    if (const std::string why = c.board.WhyInvalid(); !why.empty()) board.Fail("cell.board", why);
    cell.Read("board_size_m", c.board_size_m);
    cell.Read("dot_diameter_m", c.dot_diameter_m);
    cell.Read("ring_outer_diameter_m", c.ring_outer_diameter_m);
    cell.Read("ring_tube_diameter_m", c.ring_tube_diameter_m);
    cell.Read("psm1_marker_diameter_m", c.psm1_marker_diameter_m);
    if (cell.Has("ring_locations_m")) {
      std::vector<std::vector<double>> locations;
      cell.Read("ring_locations_m", locations);
      c.ring_locations.clear();
      for (const auto& xy : locations) {
        if (xy.size() != 2) cell.Fail("cell.ring_locations_m", "each location is [x, y]");
        c.ring_locations.emplace_back(xy[0], xy[1]);
      }
    }
    MapReader arms = cell.Child("arms");
    for (const std::string& arm : arms.Keys()) {
      if (!IsKnownArm(arm)) arms.Fail("cell.arms." + arm, "unknown arm (PSM1, PSM2, ECM)");
      MapReader placement = arms.Child(arm);
      ArmPlacement& p = c.arms[arm];
      placement.ReadVector3("rcm_m", p.p_WB);
      placement.Read("vertical", p.vertical);
      double yaw_deg = p.yaw_rad / kRadPerDeg;
      placement.Read("yaw_deg", yaw_deg);
      p.yaw_rad = yaw_deg * kRadPerDeg;
      placement.RefuseUnknown();
    }
    arms.RefuseUnknown();
    MapReader mount = cell.Child("camera_mount");
    Eigen::Vector3d p_KC = c.X_KC.translation(),
                    rpy_deg = RpyFromRotation(c.X_KC.linear()) / kRadPerDeg;
    mount.ReadVector3("p_KC_m", p_KC);
    mount.ReadVector3("rpy_KC_deg", rpy_deg);
    mount.RefuseUnknown();
    c.X_KC.linear() = RotationFromRpy(rpy_deg * kRadPerDeg);
    c.X_KC.translation() = p_KC;
    MapReader adapter = cell.Child("adapter");
    Eigen::Vector3d p_KA = c.X_KA.translation();
    adapter.ReadVector3("p_KA_m", p_KA);
    adapter.RefuseUnknown();
    c.X_KA.translation() = p_KA;
    MapReader charuco = cell.Child("charuco");
    charuco.Read("aruco_dictionary", c.charuco.aruco_dictionary);
    charuco.Read("squares_x", c.charuco.squares_x);
    charuco.Read("squares_y", c.charuco.squares_y);
    charuco.Read("square_length_m", c.charuco.square_length_m);
    charuco.Read("marker_length_m", c.charuco.marker_length_m);
    Eigen::Vector3d p_WT = c.X_WT.translation();
    double yaw_WT_deg = std::atan2(c.X_WT.linear()(1, 0), c.X_WT.linear()(0, 0)) / kRadPerDeg;
    charuco.ReadVector3("p_WT_m", p_WT);
    charuco.Read("yaw_deg", yaw_WT_deg);
    charuco.RefuseUnknown();
    if (const std::string why = c.charuco.WhyInvalid(); !why.empty())
      charuco.Fail("cell.charuco", why);
    c.X_WT.linear() =
        Eigen::AngleAxisd(yaw_WT_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        Eigen::Vector3d(1, -1, -1).asDiagonal();
    c.X_WT.translation() = p_WT;
    cell.RefuseUnknown();
  }

  MapReader camera = top.Child("camera");
  camera.Read("width_px", config.camera.width);
  camera.Read("height_px", config.camera.height);
  camera.Read("fovy_deg", config.camera.fovy_deg);
  camera.Read("model", config.camera.model);
  camera.Read("baseline_m", config.camera.baseline_m);
  camera.RefuseUnknown();
  if (config.camera.model != kCameraModelRgbd && config.camera.model != kCameraModelStereo) {
    camera.Fail(camera.Key("model"), "'" + config.camera.model + "' is not a camera model (" +
                                         kCameraModelRgbd + " or " + kCameraModelStereo + ")");
  }
  // A baseline of a few millimetres (the Xi's 4.14-4.36 mm, simulators' 4-6 mm; facts.md) and at
  // most a RealSense's 50 mm.
  if (!(config.camera.baseline_m > 0 && config.camera.baseline_m <= 0.05)) {
    camera.Fail(camera.Key("baseline_m"), "must be in (0, 0.05] metres");
  }
  // The RGB-D camera's methods read the single marker (the depth alignment about it): a patch
  // would be found in no capture.
  if (config.cell.board.pattern == BoardPattern::kCharuco && !config.camera.stereo()) {
    camera.Fail(camera.Key("model"),
                "the board's ChArUco patch (cell.board.pattern: charuco) is read by the stereo "
                "camera's methods only: use camera.model " +
                    std::string(kCameraModelStereo) + " or the single marker");
  }
  if (config.camera.width <= 0 || config.camera.height <= 0 || config.camera.fovy_deg <= 0 ||
      config.camera.fovy_deg >= 180) {
    camera.Fail("camera", "width_px, height_px must be positive and fovy_deg in (0, 180)");
  }
  // The off-screen framebuffer's limit (GL_MAX_RENDERBUFFER_SIZE is 8192 or more on every
  // renderer this runs on) and far above any RGB-D camera (a D435's colour is 1920 x 1080).
  constexpr int kMaxImageSidePx = 8192;
  if (config.camera.width > kMaxImageSidePx || config.camera.height > kMaxImageSidePx) {
    camera.Fail("camera", "width_px and height_px must be at most " +
                              std::to_string(kMaxImageSidePx) +
                              " (the simulated camera renders off-screen)");
  }

  MapReader noise = top.Child("noise");
  {
    NoiseConfig& n = config.noise;
    // The stereo endoscope takes the colour noise; the D435's systematic errors (its depth, its
    // colour-to-depth extrinsic, its colour camera's intrinsics) are not modelled for it yet. Their
    // defaults are a typical D435's, so a stereo cell starts them at 0 (`camera: {model:
    // stereo_endoscope}` alone is a valid cell); one set for it would be silently ignored, so it
    // is refused below.
    static constexpr std::array<const char*, 8> kD435Only = {"depth_ripple_mm",
                                                             "depth_edge_window_px",
                                                             "depth_drift_mm",
                                                             "color_depth_extrinsic_mm",
                                                             "color_depth_extrinsic_deg",
                                                             "intrinsics_focal_px",
                                                             "intrinsics_principal_px",
                                                             "intrinsics_k1"};
    if (config.camera.stereo()) {
      for (const char* knob : kD435Only) n.*FindNoiseKnob(knob)->member = 0;
    }
    for (const NoiseKnob& knob : NoiseKnobs()) noise.Read(knob.name, n.*knob.member);
    noise.RefuseUnknown();
    for (const NoiseKnob& knob : NoiseKnobs()) {
      const double value = n.*knob.member;
      if (knob.must_be_positive && !(value > 0 && std::isfinite(value))) {
        noise.Fail(noise.Key(knob.name), "must be a finite value > 0");
      }
      if (!std::isfinite(value) || (!knob.may_be_negative && value < 0)) {
        noise.Fail(noise.Key(knob.name),
                   knob.may_be_negative ? "must be finite" : "must be a finite value >= 0");
      }
    }
    if (const std::string why = WhyInvalidPrintScale(n.board_print_scale); !why.empty()) {
      noise.Fail(noise.Key("board_print_scale"), why);
    }
    // The stereo endoscope's knobs, modelled for it only.
    for (const char* knob : {"stereo_epipolar_px", "lens_blur_px", "image_warp_px"}) {
      if (!config.camera.stereo() && n.*FindNoiseKnob(knob)->member != 0) {
        noise.Fail(noise.Key(knob), "must be 0 with camera.model " + config.camera.model +
                                        " (modelled for the stereo endoscope only: camera.model " +
                                        kCameraModelStereo + ")");
      }
    }
    if (config.camera.stereo()) {
      for (const char* knob : kD435Only) {
        if (n.*FindNoiseKnob(knob)->member != 0) {
          noise.Fail(noise.Key(knob), "must be 0 with camera.model " +
                                          std::string(kCameraModelStereo) +
                                          " (not modelled for the stereo endoscope)");
        }
      }
    }
  }

  MapReader procedure = top.Child("procedure");
  {
    ProcedureConfig& p = config.procedure;
    procedure.ReadVector("ecm_calibration_jp", p.ecm_calibration_jp, 4);
    if (procedure.Has("ecm_further_jp")) {
      std::vector<std::vector<double>> goals;
      procedure.Read("ecm_further_jp", goals);
      p.ecm_further_jp.clear();
      for (auto& goal : goals) {
        if (goal.size() != 4) procedure.Fail("procedure.ecm_further_jp", "each goal has 4 joints");
        p.ecm_further_jp.push_back(Eigen::Map<Eigen::VectorXd>(goal.data(), 4));
      }
      // Each capture holds its images in memory until the dataset is written (about 6 MB at the
      // D435's 1280 x 720); 100 poses is ten times what a hand-eye protocol uses.
      constexpr size_t kMaxFurtherPoses = 100;
      if (p.ecm_further_jp.size() > kMaxFurtherPoses) {
        procedure.Fail("procedure.ecm_further_jp",
                       std::to_string(p.ecm_further_jp.size()) + " poses; at most " +
                           std::to_string(kMaxFurtherPoses) + " (each is a rendered capture)");
      }
    }
    procedure.Read("charuco_captures", p.charuco_captures);
    if (procedure.Has("charuco_reference_jp")) {
      Eigen::VectorXd q;
      procedure.ReadVector("charuco_reference_jp", q, 4);
      p.charuco_reference_jp = q;
    }
    // Each capture is a rendered frame held until the dataset is written (see ecm_further_jp).
    if (p.charuco_captures < 0 || p.charuco_captures == 1 || p.charuco_captures == 2 ||
        p.charuco_captures > 100) {
      procedure.Fail("procedure.charuco_captures",
                     std::to_string(p.charuco_captures) +
                         ": 0 (no ChArUco session) or 3 to 100 poses (AX = XB needs 3)");
    }
    MapReader park = procedure.Child("park_jp");
    for (const std::string& arm : park.Keys()) {
      if (arm != kPsm1 && arm != kPsm2) park.Fail("procedure.park_jp." + arm, "only PSMs park");
      park.ReadVector(arm, p.park_jp[arm], 6);
    }
    park.RefuseUnknown();
    procedure.RefuseUnknown();
  }
  top.RefuseUnknown();
  return config;
}

std::string SimulationConfigYaml(const SimulationConfig& config) {
  std::ostringstream y;
  const CellConfig& c = config.cell;
  y << "cell:\n  board:\n"
    << "    aruco_dictionary: " << c.board.aruco_dictionary << "\n"
    << "    marker_id: " << c.board.marker_id << "\n"
    << "    marker_size_m: " << Number(c.board.marker_size_m) << "\n"
    << "    dot_radius_m: " << Number(c.board.dot_radius_m) << "\n"
    << "    above_height_m: " << Number(c.board.above_height_m) << "\n"
    << "    dot_angles_deg: [";
  for (size_t i = 0; i < c.board.dot_angles_rad.size(); ++i) {
    y << (i ? ", " : "") << Number(c.board.dot_angles_rad[i] / kRadPerDeg);
  }
  y << "]\n";
  if (c.board.pattern == BoardPattern::kCharuco) {
    y << "    pattern: charuco\n"
      << "    charuco_squares: " << c.board.charuco_squares << "\n"
      << "    charuco_marker_size_m: " << Number(c.board.charuco_marker_size_m) << "\n";
  }
  y << "  board_size_m: " << Number(c.board_size_m) << "\n"
    << "  dot_diameter_m: " << Number(c.dot_diameter_m) << "\n"
    << "  ring_outer_diameter_m: " << Number(c.ring_outer_diameter_m) << "\n"
    << "  ring_tube_diameter_m: " << Number(c.ring_tube_diameter_m) << "\n"
    << "  psm1_marker_diameter_m: " << Number(c.psm1_marker_diameter_m) << "\n"
    << "  ring_locations_m: [";
  for (size_t i = 0; i < c.ring_locations.size(); ++i) {
    y << (i ? ", " : "") << "[" << Number(c.ring_locations[i].x()) << ", "
      << Number(c.ring_locations[i].y()) << "]";
  }
  y << "]\n  arms:\n";
  for (const auto& [arm, p] : c.arms) {
    y << "    " << arm << ": {rcm_m: " << List(p.p_WB)
      << ", vertical: " << (p.vertical ? "true" : "false")
      << ", yaw_deg: " << Number(p.yaw_rad / kRadPerDeg) << "}\n";
  }
  y << "  camera_mount: {p_KC_m: " << List(c.X_KC.translation())
    << ", rpy_KC_deg: " << List(RpyFromRotation(c.X_KC.linear()) / kRadPerDeg) << "}\n"
    << "  adapter: {p_KA_m: " << List(c.X_KA.translation()) << "}\n"
    << "  charuco:\n"
    << "    aruco_dictionary: " << c.charuco.aruco_dictionary << "\n"
    << "    squares_x: " << c.charuco.squares_x << "\n"
    << "    squares_y: " << c.charuco.squares_y << "\n"
    << "    square_length_m: " << Number(c.charuco.square_length_m) << "\n"
    << "    marker_length_m: " << Number(c.charuco.marker_length_m) << "\n"
    << "    p_WT_m: " << List(c.X_WT.translation()) << "\n"
    << "    yaw_deg: "
    << Number(std::atan2(c.X_WT.linear()(1, 0), c.X_WT.linear()(0, 0)) / kRadPerDeg) << "\n";
  y << "camera: {width_px: " << config.camera.width << ", height_px: " << config.camera.height
    << ", fovy_deg: " << Number(config.camera.fovy_deg);
  // The stereo endoscope's keys only where it is the camera: an RGB-D cell's text (every
  // recorded result's provenance) stays as it was.
  if (config.camera.stereo()) {
    y << ", model: " << config.camera.model << ", baseline_m: " << Number(config.camera.baseline_m);
  }
  y << "}\n";
  const NoiseConfig& n = config.noise;
  y << "noise:\n";
  for (const NoiseKnob& knob : NoiseKnobs()) {
    y << "  " << knob.name << ": " << Number(n.*knob.member) << "\n";
  }
  const ProcedureConfig& p = config.procedure;
  y << "procedure:\n  ecm_calibration_jp: " << List(p.ecm_calibration_jp) << "\n"
    << "  ecm_further_jp: [";
  for (size_t i = 0; i < p.ecm_further_jp.size(); ++i) {
    y << (i ? ", " : "") << List(p.ecm_further_jp[i]);
  }
  y << "]\n  charuco_captures: " << p.charuco_captures << "\n";
  if (p.charuco_reference_jp)
    y << "  charuco_reference_jp: " << List(*p.charuco_reference_jp) << "\n";
  y << "  park_jp:\n";
  for (const auto& [arm, q] : p.park_jp) y << "    " << arm << ": " << List(q) << "\n";
  return y.str();
}

std::filesystem::path DefaultConfigPath() { return ModelsDirectory() / "cell.yaml"; }

}  // namespace rigidcal::sim
