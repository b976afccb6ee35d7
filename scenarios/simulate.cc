#include "scenarios/simulate.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <opencv2/core.hpp>
#include <sstream>

#include "calib/error_theory.h"
#include "calib/frames.h"
#include "calib/version.h"
#include "dataset/files.h"
#include "rig/charuco_poses.h"
#include "rig/touching.h"
#include "scenarios/record_dataset.h"
#include "sim/analytic_sensor.h"
#include "sim/camera_error.h"
#include "sim/mjcf.h"
#include "sim/simulator.h"
#include "sim/urdf_arm.h"
#include "vision/charuco_detection.h"
#include "vision/depth_alignment.h"
#include "vision/images.h"

namespace rigidcal::scenarios {

using sim::AnalyticSensorModelOf;
using sim::CameraErrorLevelsOf;
using sim::ConfigError;
using sim::DesignedBasePose;
using sim::MakeRandom;
using sim::NoiseConfig;
using sim::ObserveMarker;
using sim::RandomStream;
using sim::SimulatedOperator;
using sim::SimulationConfig;
using sim::Simulator;

namespace {

void WriteText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
}

dataset::Provenance MakeProvenance(const SimulationConfig& config, std::uint64_t seed,
                                   const std::string& generator) {
  dataset::Provenance provenance = {{"generator", generator},
                                    {"version", Version()},
                                    {"source_revision", SourceRevision()},
                                    {"seed", std::to_string(seed)}};
  // Every knob, flattened with its unit in its name, from the same text a config file would hold.
  std::istringstream yaml(SimulationConfigYaml(config));
  std::string line, section, subsection;
  while (std::getline(yaml, line)) {
    const size_t indent = line.find_first_not_of(' ');
    const size_t colon = line.find(':');
    if (indent == std::string::npos || colon == std::string::npos) continue;
    const std::string key = line.substr(indent, colon - indent);
    std::string value = colon + 1 < line.size() ? line.substr(colon + 2) : "";
    if (indent == 0) {
      section = key;
      subsection.clear();
      if (!value.empty()) provenance.emplace_back("config." + key, value);
    } else if (value.empty()) {
      subsection = key;
    } else {
      const std::string prefix =
          "config." + section + "." + (indent > 2 && !subsection.empty() ? subsection + "." : "");
      provenance.emplace_back(prefix + key, value);
    }
  }
  // What the error theory needs to predict the arms' registration error (scenarios/evaluate.h): the
  // independent part of each touch's error, as a 3-D RMS (the operator's placement, 1 sigma on each
  // of the 2 in-plane axes; the joint reading noise is three orders smaller), and the systematic
  // part, the true arm's kinematic error, which over a 10 cm board is nearly a common offset: its
  // RMS is about 1.085 times its mean for an isotropic Gaussian error (sqrt(3) / sqrt(8 / pi)).
  const NoiseConfig& noise = config.noise;
  provenance.emplace_back("predicted.touch_fle_m",
                          dataset::FormatNumber(std::sqrt(2.0) * noise.touch_placement_mm * 1e-3));
  provenance.emplace_back("predicted.touch_systematic_m",
                          dataset::FormatNumber(1.085 * noise.kinematic_error_mean_mm * 1e-3));
  return provenance;
}

rig::TouchingPlan PlanOf(const SimulationConfig& config) {
  rig::TouchingPlan plan;
  plan.arms = {std::string(kPsm1), std::string(kPsm2), std::string(kEcm)};
  plan.dot_count = config.cell.board.dot_count();
  plan.park_jp = config.procedure.park_jp;
  plan.ecm_calibration_jp = config.procedure.ecm_calibration_jp;
  plan.ecm_further_jp = config.procedure.ecm_further_jp;
  return plan;
}

// What the simulated cell's dataset says of it besides the record: the design the calibration
// knows (the adapter as designed), the intrinsics, the provenance.
DatasetHeader HeaderOf(const Simulator& simulator, const std::string& generator) {
  const SimulationConfig& config = simulator.config();
  DatasetHeader header;
  header.arms = {std::string(kPsm1), std::string(kPsm2), std::string(kEcm)};
  header.board = config.cell.board;
  header.X_KA = config.cell.X_KA;
  header.camera = simulator.intrinsics();
  if (config.camera.stereo()) {
    // The stereo endoscope's right eye: the same pinhole, B along the left's x (sim/stereo_camera.h).
    dataset::StereoRight right;
    right.camera = simulator.intrinsics();
    right.camera.camera_name = sim::kStereoRightCameraName;
    right.baseline_m = config.camera.baseline_m;
    header.camera_right = right;
  }
  header.provenance = MakeProvenance(config, simulator.seed(), generator);
  return header;
}

// The truth, and the camera's predictable error (scenarios/evaluate.h): that of the paper's
// depth-plane registration from the depth scale bias and the camera unit's systematic errors at
// the capture's true pose (calib/error_theory.h derives each term); the depth image's white noise
// averages out over the tens of thousands of board points (under 0.02 mm).
// `true_ecm_jp_at_captures`: the ECM's true joints at each capture of the procedure, capture 0
// first (the servo leaves them off the commanded ecm_calibration_jp by the backlash and the
// repeatability, sim/simulator.h).
void AddTruth(const Simulator& simulator,
              const std::vector<Eigen::VectorXd>& true_ecm_jp_at_captures,
              dataset::Dataset* dataset) {
  const SimulationConfig& config = simulator.config();
  dataset->truth =
      TruthOf(simulator, true_ecm_jp_at_captures.empty() ? config.procedure.ecm_calibration_jp
                                                         : true_ecm_jp_at_captures.front());
  // The stereo endoscope has no depth image: its registration states its own prediction.
  if (config.camera.stereo()) return;
  dataset->provenance.emplace_back(
      "predicted.camera_depth_plane_m",
      dataset::FormatNumber(
          PredictedDepthPlaneCameraError(
              config.cell.board, simulator.intrinsics(), dataset->truth->X_WC->inverse(),
              config.cell.board.dot_radius_m + vision::AlignmentOptions{}.region_margin_m,
              CameraErrorLevelsOf(config.noise))
              .rms_m));
}

// The simulator's rig for the fast mode: the same arms, and a camera that renders nothing. A
// capture returns a frame with the intrinsics and no pixels and notes where the camera truly is;
// the analytic sensor model measures from that. The arms' reading noise is drawn exactly as in the
// rendered mode (a capture draws none of it), so the touches and ECM readings are the same.
class AnalyticCaptureRig : public rig::Rig, rig::Camera {
 public:
  explicit AnalyticCaptureRig(Simulator& simulator) : simulator_(simulator) {}
  std::vector<std::string> arm_names() const override { return simulator_.arm_names(); }
  rig::Arm& arm(std::string_view name) override { return simulator_.arm(name); }
  rig::Camera& camera() override { return *this; }
  CameraIntrinsics intrinsics() const override { return simulator_.intrinsics(); }
  rig::RgbdFrame capture() override {
    X_WC_.push_back(simulator_.true_X_WC());
    true_ecm_jp_.push_back(simulator_.true_joints(std::string(kEcm)));
    rig::RgbdFrame frame;
    frame.camera = simulator_.intrinsics();
    frame.timestamp_s = simulator_.time_s();
    return frame;
  }
  const std::vector<Eigen::Isometry3d>& X_WC_at_capture() const { return X_WC_; }
  /// The ECM's true joints at each capture.
  const std::vector<Eigen::VectorXd>& true_ecm_jp_at_capture() const { return true_ecm_jp_; }

 private:
  Simulator& simulator_;
  std::vector<Eigen::Isometry3d> X_WC_;
  std::vector<Eigen::VectorXd> true_ecm_jp_;
};

// The ChArUco session on any rig: the target laid on the board, the ECM to each pose, one frame
// each, the ECM's reading after it arrived; the target taken away after.
std::vector<CharucoFrame> RunCharucoSession(Simulator& simulator, rig::Rig& rig) {
  std::vector<CharucoFrame> frames;
  if (simulator.config().procedure.charuco_captures == 0) return frames;
  const std::vector<Eigen::VectorXd> poses = CharucoSessionPoses(simulator);
  for (const auto& [arm, q] : simulator.config().procedure.park_jp) rig.arm(arm).move_jp(q);
  simulator.PlaceCharucoTarget(true);
  for (const Eigen::VectorXd& q : poses) {
    rig::Arm& ecm = rig.arm(kEcm);
    ecm.move_jp(q);
    CharucoFrame frame;
    frame.frame = rig.camera().capture();
    frame.X_BkK = ecm.measured_cp().X_BTip;
    frames.push_back(std::move(frame));
  }
  simulator.PlaceCharucoTarget(false);
  return frames;
}

void AddCharucoTarget(const SimulationConfig& config, dataset::Dataset* dataset) {
  if (config.procedure.charuco_captures == 0) return;
  dataset->charuco_target = config.cell.charuco;
}

}  // namespace

dataset::Truth TruthOf(const Simulator& simulator, const Eigen::VectorXd& q_ecm_capture0) {
  dataset::Truth truth;
  for (std::string_view arm : kArmNames) {
    truth.X_WB[std::string(arm)] = simulator.true_X_WB(std::string(arm));
  }
  truth.X_WC = simulator.TrueCameraPoseAt(q_ecm_capture0);
  truth.X_KC = simulator.true_X_KC();
  return truth;
}

std::vector<Eigen::VectorXd> CharucoSessionPoses(const SimulationConfig& config,
                                                 const kinematics::ArmModel& nominal_ecm,
                                                 const CameraIntrinsics& intrinsics) {
  const std::string ecm(kEcm);
  // What the lab knows: the ECM's nominal kinematics and designed placement, the mount's design and
  // where it laid the target.
  const Eigen::Isometry3d X_BkT =
      DesignedBasePose(config.cell.arms.at(ecm)).inverse() * config.cell.X_WT;
  rig::CharucoPoseRule rule;
  rule.count = config.procedure.charuco_captures;
  // The simulated lab's envelope is rig/ros/record.yaml's, which is set about an insertion of 0,
  // moved along the shaft to the session's reference insertion (the endoscope cell works 0.1 m
  // in): its joint range by the insertion, its tip box by the tip's travel. At insertion 0 it is
  // record.yaml's as written.
  const Eigen::VectorXd& q_reference = config.procedure.CharucoReferenceJp();
  Eigen::VectorXd q_retracted = q_reference;
  q_retracted[2] = 0;
  const Eigen::Vector3d tip_travel =
      kinematics::ForwardKinematics(nominal_ecm, q_reference).translation() -
      kinematics::ForwardKinematics(nominal_ecm, q_retracted).translation();
  rule.joint_lower[2] += q_reference[2];
  rule.joint_upper[2] += q_reference[2];
  rule.p_BkK_min += tip_travel;
  rule.p_BkK_max += tip_travel;
  const rig::CharucoPosePlan plan = rig::PlanCharucoPoses(
      nominal_ecm, q_reference, config.cell.X_KC, X_BkT, config.cell.charuco, intrinsics, rule);
  if (!plan.reason.empty()) {
    throw ConfigError("procedure.charuco_captures: " + std::to_string(rule.count) +
                      " ChArUco poses cannot be chosen: " + plan.reason +
                      " (fewer captures, a larger view or a smaller cell.charuco target)");
  }
  return plan.q;
}

std::vector<Eigen::VectorXd> CharucoSessionPoses(const Simulator& simulator) {
  return CharucoSessionPoses(simulator.config(), simulator.nominal_arm(std::string(kEcm)),
                             simulator.intrinsics());
}

dataset::Dataset SimulateDataset(const SimulationConfig& config, std::uint64_t seed,
                                 const std::filesystem::path& image_dir) {
  Simulator simulator(config, seed);
  SimulatedOperator touch_operator(simulator);
  const rig::TouchingRecord record =
      rig::RunTouchingProcedure(simulator, touch_operator, PlanOf(config));
  dataset::Dataset dataset =
      DatasetOfRecord(record, HeaderOf(simulator, "rigidcal simulate"), image_dir);
  AddCharucoSession(config.cell.charuco, RunCharucoSession(simulator, simulator), image_dir,
                    &dataset);
  AddTruth(simulator, simulator.true_ecm_joints_at_captures(), &dataset);
  return dataset;
}

AnalyticDataset SimulateDatasetAnalytic(const SimulationConfig& config, std::uint64_t seed) {
  if (config.camera.stereo()) {
    throw ConfigError(std::string("camera.model: ") + sim::kCameraModelStereo +
                      ": the fast mode's analytic sensor models the D435 only (render instead)");
  }
  Simulator simulator(config, seed);
  SimulatedOperator touch_operator(simulator);
  AnalyticCaptureRig rig(simulator);
  const rig::TouchingRecord record = rig::RunTouchingProcedure(rig, touch_operator, PlanOf(config));
  AnalyticDataset out;
  out.model = AnalyticSensorModelOf(config);
  out.dataset = DatasetOfRecord(
      record, HeaderOf(simulator, "rigidcal simulate, analytic sensor model (fast mode)"), {});
  out.dataset.provenance.emplace_back(
      "camera_measurements",
      "analytic sensor model (fast mode): the true geometry projected with the intrinsics plus the "
      "configured noise, nothing rendered (sim/analytic_sensor.h, docs/fast-mode.md)");
  out.dataset.provenance.emplace_back("analytic.corner_sigma_px",
                                      dataset::FormatNumber(out.model.corner_sigma_px));
  // The rendered pipeline's corner error the model reproduces (sim/analytic_sensor.h), so that a
  // result says which corner model made it.
  out.dataset.provenance.emplace_back("analytic.corner_inward_bias_px",
                                      dataset::FormatNumber(out.model.corner_inward_bias_px));
  out.dataset.provenance.emplace_back("analytic.corner_inward_sd_px",
                                      dataset::FormatNumber(out.model.corner_inward_sd_px));
  out.dataset.provenance.emplace_back("analytic.corner_turn_amplitude_px",
                                      dataset::FormatNumber(out.model.corner_turn_amplitude_px));
  out.dataset.provenance.emplace_back("analytic.corner_tangential_sd_px",
                                      dataset::FormatNumber(out.model.corner_tangential_sd_px));
  // The camera unit's systematic errors are the true cell's (sim/camera_error.h); the depth drift
  // per capture comes from its own stream, run 0 as the rendered dataset's.
  out.model.camera_error = simulator.cell().camera_error();
  std::mt19937_64 rng = MakeRandom(seed, RandomStream::kAnalyticCamera);
  std::mt19937_64 drift_rng = MakeRandom(seed, RandomStream::kDepthDrift);
  for (size_t j = 0; j < record.captures.size(); ++j) {
    AnalyticCapture capture;
    capture.id = record.captures[j].id;
    capture.X_WC_true = rig.X_WC_at_capture().at(j);
    // The board's marker frame M is W (calib/board.h: on a well-made board they coincide; the MJCF
    // prints the marker so).
    const double drift_m = sim::DrawDepthDrift(out.model.depth_drift_sigma_m, drift_rng);
    capture.marker = ObserveMarker(out.model, capture.X_WC_true.inverse(), rng, drift_m);
    if (capture.marker.depth_plane.usable) {
      out.dataset.captures[j].X_CM = capture.marker.depth_plane.X_CM;
    }
    out.captures.push_back(capture);
  }
  // The ChArUco session: the target's corners projected from the camera's true pose, with the
  // model's corner noise (the colour noise's, corner_sigma_px per coordinate), drawn from their own
  // stream (kAnalyticCamera, index 7) so that the paper's captures draw the same as without it.
  // The rendered ChArUco corners' own error (cornerSubPix on the rendered saddle points) is not
  // modelled; docs/fast-mode.md.
  AddCharucoTarget(config, &out.dataset);
  AnalyticCaptureRig session_rig(simulator);
  const std::vector<CharucoFrame> session = RunCharucoSession(simulator, session_rig);
  std::mt19937_64 charuco_rng = MakeRandom(seed, RandomStream::kAnalyticCamera, 7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const CharucoTarget& target = config.cell.charuco;
  const Eigen::Matrix3Xd p_TQ = target.CornersInTarget();
  for (size_t j = 0; j < session.size(); ++j) {
    AnalyticCharucoCapture capture;
    capture.X_WC_true = session_rig.X_WC_at_capture().at(j);
    const Eigen::Isometry3d X_CT = capture.X_WC_true.inverse() * simulator.true_X_WT();
    std::vector<Eigen::Vector2d> seen;
    for (Eigen::Index q = 0; q < p_TQ.cols(); ++q) {
      const Eigen::Vector3d p_CQ = X_CT * Eigen::Vector3d(p_TQ.col(q));
      const Eigen::Vector2d noise(gauss(charuco_rng), gauss(charuco_rng));
      // The true camera makes the pixels (sim/camera_error.h).
      const Eigen::Vector2d projected =
          out.model.camera_error.intrinsics_error
              ? sim::ProjectWithTrueCamera(out.model.camera_error, p_CQ)
              : ProjectToPixel(out.model.camera, p_CQ);
      const Eigen::Vector2d uv = projected + out.model.corner_sigma_px * noise;
      if (p_CQ.z() <= 0 || uv.x() < 0 || uv.y() < 0 || uv.x() > out.model.camera.width - 1 ||
          uv.y() > out.model.camera.height - 1) {
        continue;
      }
      capture.ids.push_back(static_cast<int>(q));
      seen.push_back(uv);
    }
    capture.corners_px.resize(2, static_cast<Eigen::Index>(seen.size()));
    for (size_t k = 0; k < seen.size(); ++k)
      capture.corners_px.col(static_cast<Eigen::Index>(k)) = seen[k];
    dataset::CharucoCapture row;
    row.id = static_cast<int>(j);
    row.X_BkK = session[j].X_BkK;
    vision::CharucoDetection detection;
    vision::EstimateCharucoPoseFromCorners(capture.ids, capture.corners_px, out.model.camera,
                                           target, {}, &detection);
    if (detection.usable) row.X_CT = detection.X_CT;
    out.dataset.charuco_captures.push_back(row);
    out.charuco.push_back(std::move(capture));
  }
  AddTruth(simulator, rig.true_ecm_jp_at_capture(), &out.dataset);
  return out;
}

void RenderCalibrationView(const SimulationConfig& config, std::uint64_t seed,
                           const std::filesystem::path& out_dir) {
  Simulator simulator(config, seed);
  for (const auto& [arm, q] : config.procedure.park_jp) simulator.arm(arm).move_jp(q);
  simulator.arm(kEcm).move_jp(config.procedure.ecm_calibration_jp);
  const rig::RgbdFrame frame = simulator.camera().capture();
  std::filesystem::create_directories(out_dir);
  if (config.camera.stereo()) {
    // The stereo endoscope: both eyes and the right eye's calibration, no depth.
    WriteStereoFrame(frame, out_dir / "color.png", out_dir / "right.png");
    WriteText(out_dir / "camera_right.yaml",
              dataset::StereoRightYamlText(*HeaderOf(simulator, "").camera_right));
  } else {
    WriteRgbdFrame(frame, out_dir / "color.png", out_dir / "depth.png");
  }
  WriteText(out_dir / "camera.yaml", dataset::CameraYamlText(frame.camera));
  WriteText(out_dir / "truth.yaml",
            dataset::TruthYamlText(TruthOf(simulator, config.procedure.ecm_calibration_jp)));
}

}  // namespace rigidcal::scenarios
