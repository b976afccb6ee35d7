#include "bench/camera_measurements.h"

#include <numbers>
#include <utility>

#include "calib/units.h"
#include "scenarios/record_dataset.h"
#include "scenarios/simulate.h"
#include "vision/stereo_object_finders.h"

namespace rigidcal::bench {
namespace {

std::optional<Eigen::Isometry3d> PoseOf(const sim::AnalyticMarkerPose& pose) {
  return pose.usable ? std::optional(pose.X_CM) : std::nullopt;
}

scenarios::CameraMeasurement CalibrationMeasurement(const scenarios::AnalyticCapture& capture,
                                                    const std::string& method) {
  const sim::AnalyticMarkerObservation& o = capture.marker;
  const bool depth_plane = method == scenarios::kCameraMethodDepthPlane;
  const sim::AnalyticMarkerPose& pose = depth_plane ? o.depth_plane : o.colour_range;
  scenarios::CameraMeasurement measurement;
  measurement.method = method;
  measurement.source =
      std::string("analytic sensor model (fast mode): ") +
      (depth_plane ? "marker aligned on the depth plane (method.md Step 2.2)"
                   : "orientation from the depth plane, range from the colour pose");
  measurement.diagnostics = {
      {"marker_found", o.marker_found},
      {"corner_reprojection_rms_px", o.reprojection_rms_px},
      {"marker_side_px", o.min_side_px},
      {"viewing_angle_deg", o.viewing_angle_rad * kDegPerRad},
      {"depth_valid_fraction", o.valid_fraction},
      {"depth_plane_inliers", static_cast<int>(o.region_pixels * o.valid_fraction)},
      {"expected_depth_rms_mm", o.expected_rms_m * kMmPerM},
      {"depth_correction_mm", o.correction_translation_m * kMmPerM}};
  if (pose.usable) {
    measurement.X_CM = pose.X_CM;
  } else {
    measurement.reason = "capture " + std::to_string(capture.id) + " (analytic): " + pose.reason;
  }
  return measurement;
}

}  // namespace

std::string SensorModeName(SensorMode mode) {
  return mode == SensorMode::kAnalytic ? "analytic" : "rendered";
}

CameraMeasurements::~CameraMeasurements() = default;

vision::RingDetection ImageMeasurements::MeasureRing(BenchCell& cell) {
  last_ = cell.rig().camera().capture();
  return vision::FindRing(scenarios::ImagesOf(last_), last_.camera, cell.ring());
}

TipMarkerMeasurement ImageMeasurements::MeasureTipMarker(BenchCell& cell) {
  last_ = cell.rig().camera().capture();
  const vision::RgbdImages images = scenarios::ImagesOf(last_);
  return {vision::FindTipMarker(images, last_.camera, cell.tip_marker_radius_m()),
          vision::FindTipMarkerAtCentroid(images, last_.camera, cell.tip_marker_radius_m())};
}

rig::RgbdFrame ImageMeasurements::TakeLastFrame() { return std::move(last_); }

StereoImageMeasurements::StereoImageMeasurements(RectifiedStereo stereo)
    : stereo_(std::move(stereo)) {}

void StereoImageMeasurements::Capture(BenchCell& cell) {
  last_ = cell.rig().camera().capture();
  if (scenarios::RightEyeOf(last_).empty() || scenarios::ImagesOf(last_).color_rgb8.empty()) {
    throw std::runtime_error("StereoImageMeasurements: the camera's frame has no right eye");
  }
}

vision::RingDetection StereoImageMeasurements::MeasureRing(BenchCell& cell) {
  Capture(cell);
  return vision::FindRingStereo(scenarios::ImagesOf(last_).color_rgb8, scenarios::RightEyeOf(last_),
                                stereo_);
}

TipMarkerMeasurement StereoImageMeasurements::MeasureTipMarker(BenchCell& cell) {
  Capture(cell);
  TipMarkerMeasurement measurement;
  measurement.sphere_fit = vision::FindTipMarkerStereo(scenarios::ImagesOf(last_).color_rgb8,
                                                       scenarios::RightEyeOf(last_), stereo_,
                                                       cell.tip_marker_radius_m());
  measurement.centroid.reason =
      "the paper's centroid observable reads a depth image, which a stereo pair does not have";
  return measurement;
}

rig::RgbdFrame StereoImageMeasurements::TakeLastFrame() { return std::move(last_); }

AnalyticMeasurements::AnalyticMeasurements(sim::AnalyticSensorModel model, std::mt19937_64 rng,
                                           std::mt19937_64 drift_rng)
    : model_(std::move(model)), rng_(std::move(rng)), drift_rng_(std::move(drift_rng)) {}

vision::RingDetection AnalyticMeasurements::MeasureRing(BenchCell& cell) {
  const Eigen::Isometry3d X_CW = cell.TrueCameraInW().inverse();
  const Eigen::Vector3d p_W = cell.TrueRingCentreInW();
  const Eigen::Vector3d p_C = X_CW * p_W;
  Eigen::Vector3d n_C = X_CW.linear() * Eigen::Vector3d::UnitZ();
  if (n_C.dot(p_C) > 0) n_C = -n_C;
  // Drawn whatever the outcome, so that every capture takes the same share of the stream.
  const double drift_m = sim::DrawDepthDrift(model_.depth_drift_sigma_m, drift_rng_);
  const sim::AnalyticPoint point = sim::ObserveRingCentre(model_, p_C, n_C, rng_, drift_m);
  vision::RingDetection detection;
  if (p_W.z() < 0) {
    detection.reason = "no ring in view (it is under the table)";
    return detection;
  }
  detection.found = point.found;
  detection.reason = point.reason;
  detection.p_C = point.p_C;
  detection.n_C = n_C;
  detection.ring_points = point.points;
  return detection;
}

TipMarkerMeasurement AnalyticMeasurements::MeasureTipMarker(BenchCell& cell) {
  const Eigen::Isometry3d X_CW = cell.TrueCameraInW().inverse();
  const double drift_m = sim::DrawDepthDrift(model_.depth_drift_sigma_m, drift_rng_);
  const sim::AnalyticPoint point =
      sim::ObserveSphereCentre(model_, X_CW * cell.TrueTipInW("PSM1"), rng_, drift_m);
  vision::TipMarkerDetection detection;
  detection.found = point.found;
  detection.reason = point.reason;
  detection.p_C = point.p_C;
  detection.pixel = point.pixel;
  detection.points = point.points;
  vision::TipMarkerDetection centroid;
  centroid.reason =
      "not modelled by the fast mode (the analytic sensor models the sphere fit only)";
  return {detection, centroid};
}

scenarios::MarkerPoses MarkerPosesFromAnalytic(const scenarios::AnalyticDataset& analytic) {
  scenarios::MarkerPoses poses;
  for (const scenarios::AnalyticCapture& capture : analytic.captures) {
    poses.X_CM_per_capture.push_back(PoseOf(capture.marker.colour_only));
    poses.X_CM_depth_per_capture.push_back(PoseOf(capture.marker.depth_plane));
  }
  // The ChArUco session: the model's corners, and the pose the dataset's row holds from them.
  for (size_t j = 0; j < analytic.charuco.size(); ++j) {
    scenarios::CharucoObservation observation;
    observation.ids = analytic.charuco[j].ids;
    observation.corners_px = analytic.charuco[j].corners_px;
    observation.X_CT = analytic.dataset.charuco_captures.at(j).X_CT;
    if (!observation.X_CT) {
      observation.reason = "ChArUco capture " + std::to_string(j) + ": too few corners in view";
    }
    poses.charuco.push_back(observation);
  }
  if (analytic.captures.empty()) {
    poses.calibration.push_back({scenarios::kCameraMethodDepthPlane,
                                 std::nullopt,
                                 "analytic sensor model (fast mode)",
                                 {},
                                 "the dataset has no capture"});
    return poses;
  }
  poses.calibration = {
      CalibrationMeasurement(analytic.captures.front(), scenarios::kCameraMethodDepthPlane),
      CalibrationMeasurement(analytic.captures.front(), scenarios::kCameraMethodColourRange)};
  return poses;
}

SimulatedMeasurements SimulateMeasurements(const sim::SimulationConfig& config, std::uint64_t seed,
                                           SensorMode mode, const std::filesystem::path& work_dir) {
  SimulatedMeasurements out;
  if (mode == SensorMode::kAnalytic) {
    const scenarios::AnalyticDataset analytic = scenarios::SimulateDatasetAnalytic(config, seed);
    out.dataset = analytic.dataset;
    out.marker_poses = MarkerPosesFromAnalytic(analytic);
    return out;
  }
  std::filesystem::create_directories(work_dir);
  out.dataset = scenarios::SimulateDataset(config, seed, work_dir);
  out.dataset.folder = work_dir;
  out.marker_poses = scenarios::MarkerPosesFromImages(out.dataset);
  return out;
}

}  // namespace rigidcal::bench
