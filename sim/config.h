#pragma once
// The configuration of the simulated cell: its layout (board, arms' RCM placements, camera mount,
// adapter, markers), the camera, the noise models and the touching plan. A plain struct loaded from
// one YAML file (models/cell.yaml documents every knob with its unit), printed into every result.
// The compiled defaults are models/cell.yaml's values, and a test keeps the two equal. Every noise
// knob at zero gives exact data.

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "calib/board.h"
#include "calib/charuco_target.h"

namespace rigidcal::sim {

/// A configuration file that is malformed or has an unknown key; what() reads "FILE: KEY: MESSAGE".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where an arm's base (its RCM) stands in W, as the cell was designed (the true placement adds the
/// setup-joint jitter of NoiseConfig).
struct ArmPlacement {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  ///< The RCM in W, metres.
  /// The base's z axis points from the board centre to the RCM ("tilt"), turned by yaw_rad about
  /// it; or, when `vertical` is set, straight up, turned by yaw_rad about W's z.
  bool vertical = false;
  double yaw_rad = 0;
};

struct CellConfig {
  Board board;                    ///< Marker, dots (calib/board.h).
  double board_size_m = 0.22;     ///< Side of the square board.
  double dot_diameter_m = 0.005;  ///< Printed dots.
  double ring_outer_diameter_m = 0.015;
  double ring_tube_diameter_m = 0.003;
  /// The 9 ring locations in W's x-y plane (metres), a 3 x 3 grid covering the board.
  std::vector<Eigen::Vector2d> ring_locations;
  std::map<std::string, ArmPlacement> arms;  ///< "PSM1", "PSM2", "ECM".
  /// The D435's optical frame C on the ECM tip K: the camera 10 cm beside the endoscope and 12 cm
  /// behind its tip, tilted towards it (the mount).
  Eigen::Isometry3d X_KC = Eigen::Isometry3d::Identity();
  /// The touching adapter's tip A on the ECM tip K, as designed (on the endoscope's axis).
  Eigen::Isometry3d X_KA = Eigen::Isometry3d::Identity();
  double psm1_marker_diameter_m = 0.006;  ///< The coloured sphere on PSM1's tip (spiral test).
  /// The ChArUco target of the practitioner's AX = XB baseline: 8 x 6 squares of 25 mm
  /// (200 x 150 mm), sized to the D435's view at the calibration pose (about 510 x 290 mm at
  /// 0.37 m), so that it stays whole in view while the ECM turns the camera.
  CharucoTarget charuco;
  /// Where the target lies while its session runs: T in W (calib/charuco_target.h: T's z into the
  /// print, so R_WT = Rz(yaw) diag(1, -1, -1) for a target lying face up). A 3 mm plate on the
  /// board, centred on it; hidden under the table otherwise.
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
};

/// The camera models the simulated cell can carry.
///   rgbd_d435         an Intel RealSense D435 on a mount beside the endoscope: colour and depth
///                     aligned to it (facts.md, "RealSense D435")
///   stereo_endoscope  the da Vinci's stereo endoscope at the ECM's tip: two rectified colour
///                     eyes, the left the camera frame C, the right at +baseline_m along C's x; no
///                     depth image (facts.md, "Stereo endoscopes"; sim/stereo_camera.h)
inline constexpr const char* kCameraModelRgbd = "rgbd_d435";
inline constexpr const char* kCameraModelStereo = "stereo_endoscope";

struct CameraConfig {
  std::string model = kCameraModelRgbd;  ///< kCameraModelRgbd or kCameraModelStereo.
  int width = 1280, height = 720;        ///< Colour (and aligned depth) resolution, pixels.
  double fovy_deg = 42.76;  ///< Vertical field of view: fy = (H/2)/tan(fovy/2) = 920 px at 720.
  /// The stereo endoscope's baseline (the right eye's optical centre at +this along the left's
  /// x), metres; unused by the RGB-D camera.
  double baseline_m = 0.0043;
  bool stereo() const { return model == kCameraModelStereo; }
};

struct NoiseConfig {
  // Arms (facts.md, "dVRK accuracy").
  double kinematic_error_mean_mm = 1.02;  ///< Mean tip error of the true arm over its workspace.
  double joint_noise_rad = 7.7e-6;        ///< Per-reading noise (1 sigma) of revolute joints.
  double joint_noise_m = 1.3e-6;          ///< Per-reading noise (1 sigma) of prismatic joints.
  double base_position_jitter_mm =
      10;  ///< Setup joints: true RCM off its design, 1 sigma per axis.
  double base_rotation_jitter_deg = 1;  ///< Setup joints: true base rotation off design, 1 sigma.
  double touch_placement_mm =
      0.25;  ///< Operator's tip placement on a dot, 1 sigma per axis in-plane.
  double adapter_tolerance_mm = 0.1;  ///< True adapter tip off its design, 1 sigma per axis.
  // The cable-driven arms and the person touching (facts.md, "dVRK accuracy"; sim/simulator.h).
  /// Backlash of a clutched move (the touches: the joint moved by hand, the motor and its encoder
  /// dragged behind), as a tip displacement at a 0.1 m lever: each revolute joint's encoder lags
  /// by this / 0.1 m (rad), the insertion's by this (m), against the direction of the motion.
  double hysteresis_touch_mm = 0.3;
  /// Backlash of a servoed move (move_jp, move_cp: the motor servoed onto the goal, the joint
  /// trailing behind it), in the same units: each joint lags its goal by this / 0.1 m or this.
  double hysteresis_reach_mm = 0.5;
  /// Where a servoed move truly leaves the arm, drawn per move: each outer joint (yaw, pitch,
  /// insertion) off by this / 0.1 m (rad) or this (m), 1 sigma, i.e. about this per axis at a tip
  /// 0.1 m from the RCM.
  double servo_repeatability_mm = 0.1;
  /// The person's touch lands this far past the dot along the in-plane direction of the motion.
  double touch_bias_mm = 0.3;
  /// Relative scale error of the printed board: its dots and marker are (1 + this) times the
  /// nominal geometry that the calibration uses.
  double board_print_scale = 0.001;
  // The D435 (facts.md, "RealSense D435").
  double depth_subpixel = 0.08;    ///< s in RMS_z = Z^2 s / (f B); 0 = no depth noise.
  double depth_focal_px = 640;     ///< f of the depth imager at 1280 x 720.
  double depth_baseline_m = 0.05;  ///< B.
  /// Relative depth scale error: a tared unit (facts.md: a few tenths of a percent after Intel's
  /// tare calibration; models/untared_d435.yaml has the out-of-box -1.93 %).
  double depth_scale_bias = -0.002;
  double depth_quantisation_mm = 1;  ///< Depth rounded to this step (the 16UC1 format is mm).
  double disparity_search_px = 126;  ///< Z_min = f B / this; 0 = no minimum range.
  double grazing_margin_deg = 5;     ///< Invalid where the incidence angle exceeds 90 - this.
  double depth_edge_jump_mm = 10;  ///< Invalid where a 4-neighbour's depth jumps by more; 0 = off.
  double color_noise_sigma = 2;    ///< Colour noise, 8-bit levels, 1 sigma per channel.
  // The camera's systematic errors (sim/camera_error.h; facts.md, "RealSense D435", or a stated
  // assumption), at a typical unit's level, as models/cell.yaml gives them with their sources
  // (calib/error_theory.h's PredictedDepthPlaneCameraError predicts what they do to the paper's
  // camera registration).
  double depth_ripple_mm = 0.5;            ///< Correlated depth error field, RMS, fixed per unit.
  double depth_ripple_length_px = 200;     ///< Its correlation length (Gaussian), colour pixels.
  double depth_edge_window_px = 10;        ///< Stereo window: foreground fattening; 0 = off.
  double depth_drift_mm = 0.3;             ///< Depth offset drawn per capture, 1 sigma.
  double color_depth_extrinsic_mm = 0.5;   ///< Factory depth-to-colour translation error, per axis.
  double color_depth_extrinsic_deg = 0.1;  ///< Its rotation error, 1 sigma per axis.
  double intrinsics_focal_px = 5;          ///< True fx, fy off camera.yaml's, 1 sigma each.
  double intrinsics_principal_px = 3;      ///< True cx, cy off camera.yaml's, 1 sigma each.
  double intrinsics_k1 = 0.02;             ///< True radial k1 (camera.yaml has none), 1 sigma.
  // The stereo endoscope's (camera.model stereo_endoscope; 0 for the D435).
  /// The stereo calibration's error: the right eye's rows this many pixels below the left's at
  /// the image centre, against the rectified pair that camera_right.yaml states (the true right
  /// eye turned about its x axis by atan(this / fy)). facts.md: below 0.1 px is ideal, about
  /// 1.3 px was reported on an old scope.
  double stereo_epipolar_px = 0;
  /// The endoscope's optics: each eye's image blurred by a Gaussian of this sigma, px, before its
  /// colour noise (no figure is published: 0, and swept).
  double lens_blur_px = 0;
  /// What makes a real image's marker corners 0.05-0.1 px off (facts.md) where the rendered ones
  /// are about 0.002 px off: each eye's image displaced by a smooth random field (sim/
  /// stereo_camera.h, ImageWarpField: 32 px correlation, drawn per capture and eye) of this RMS
  /// per axis, px, before its blur and noise. A stand-in for the residual distortion, the print's
  /// edges and the light that rendering leaves out; 0, and swept.
  double image_warp_px = 0;

  /// Every knob at zero: exact data.
  static NoiseConfig Zero();
};

struct ProcedureConfig {
  Eigen::VectorXd ecm_calibration_jp;              ///< ECM joints at capture 0.
  std::vector<Eigen::VectorXd> ecm_further_jp;     ///< ECM joints at captures 1..m (AX = XB).
  std::map<std::string, Eigen::VectorXd> park_jp;  ///< PSM joints out of the view after touching.
  /// ECM poses of the ChArUco session (rig/charuco_poses.h's rule; 0: no session).
  int charuco_captures = 15;
  /// The ECM joints the ChArUco session starts at and plans about; unset: ecm_calibration_jp. A
  /// separate session with its own target sized for the view: a sweep of the paper's working
  /// distance (sweep/cell_parameters.h) sets it to the cell's own calibration pose, so that the
  /// session stays where its target fits the view while the paper's captures move.
  std::optional<Eigen::VectorXd> charuco_reference_jp;
  const Eigen::VectorXd& CharucoReferenceJp() const {
    return charuco_reference_jp ? *charuco_reference_jp : ecm_calibration_jp;
  }
};

struct SimulationConfig {
  CellConfig cell;
  CameraConfig camera;
  NoiseConfig noise;
  ProcedureConfig procedure;
};

/// One knob of NoiseConfig by name: its key in the configuration file (which carries its unit), a
/// word on what it is, and the member it sets. NoiseKnobs() lists all of them in the file's order;
/// the configuration file, its YAML text and the sweeps (sweep/) all go through this table.
struct NoiseKnob {
  const char* name;         ///< "touch_placement_mm"
  const char* description;  ///< "operator's tip placement on a dot, 1 sigma per in-plane axis"
  double NoiseConfig::*member;
  bool may_be_negative = false;   ///< depth_scale_bias, board_print_scale.
  bool must_be_positive = false;  ///< depth_focal_px, depth_baseline_m: parameters, not noise.
};
const std::vector<NoiseKnob>& NoiseKnobs();
/// The knob called `name`, or nullptr.
const NoiseKnob* FindNoiseKnob(std::string_view name);

/// The largest |board_print_scale| a configuration may have: 10 %, far beyond any print (a laser
/// print is off by about 0.1 %), and small enough that the scaled dots stay apart.
inline constexpr double kMaxBoardPrintScale = 0.1;
/// Empty when |board_print_scale| < kMaxBoardPrintScale, else why not.
std::string WhyInvalidPrintScale(double board_print_scale);

/// The board as printed with a relative scale error (NoiseConfig::board_print_scale): the
/// nominal board with its dot radius and marker side times (1 + board_print_scale); the same
/// board, bit for bit, at 0. What is not printed (the point above, the dictionary) is unchanged.
Board TrueBoardOf(const Board& nominal, double board_print_scale);

/// The defaults (facts.md's figures; the layout of models/cell.yaml).
SimulationConfig DefaultSimulationConfig();

/// The default configuration file, models/cell.yaml (every knob documented there, with its unit).
std::filesystem::path DefaultConfigPath();

/// Reads a configuration file: every key optional (defaults where absent), unknown keys rejected.
/// Throws ConfigError naming the file and the key.
SimulationConfig LoadSimulationConfig(const std::filesystem::path& file);

/// The configuration as YAML text in LoadSimulationConfig's format (for provenance and round
/// trips).
std::string SimulationConfigYaml(const SimulationConfig& config);

/// The true base pose X_WB of an arm placed as designed (no jitter).
Eigen::Isometry3d DesignedBasePose(const ArmPlacement& placement);

}  // namespace rigidcal::sim
