#include "scenarios/calibrate.h"

#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "calib/board_frame.h"
#include "calib/camera_registration.h"
#include "calib/error_theory.h"
#include "calib/frames.h"
#include "calib/hand_eye.h"
#include "calib/hand_eye_refinement.h"
#include "calib/opencv/opencv_hand_eye.h"
#include "calib/units.h"
#include "calib/version.h"
#include "scenarios/evaluate.h"
#include "scenarios/stereo_calibrate.h"
#include "vision/camera_pipeline.h"
#include "vision/charuco_detection.h"
#include "vision/images.h"
#include "vision/report_image.h"
#include "vision/stereo_depth.h"

namespace rigidcal::scenarios {

namespace {

// A camera method other than the dataset's first (rigidcal, stereo_aruco): its chain is named by
// it and goes through the paper's ECM registration whatever the arm method.
bool IsOtherCameraMethod(const std::string& camera_method) {
  return camera_method == kCameraMethodColourRange || camera_method == kCameraMethodStereoDense ||
         camera_method == kCameraMethodStereoLeft || camera_method == kCameraMethodStereoJoint;
}

}  // namespace

bool IsChainHandEye(const std::string& hand_eye_method) {
  return hand_eye_method == kArmMethodDotOne || hand_eye_method == kArmMethodProcrustes ||
         IsOtherCameraMethod(hand_eye_method);
}

std::string DefaultCameraMethod(const dataset::Dataset& dataset) {
  if (!dataset.camera_right) return kCameraMethodDepthPlane;
  return dataset.board.pattern == BoardPattern::kCharuco ? kCameraMethodStereoCharuco
                                                         : kCameraMethodStereo;
}

std::string SelectedHandEyeName(const std::string& arm_method, const std::string& camera_method) {
  return IsOtherCameraMethod(camera_method) ? camera_method : arm_method;
}

namespace {

using dataset::Diagnostics;
using dataset::Estimate;

// The points an arm recorded, in its base frame. The ECM touches with its adapter: p = X_BkK p_KA.
BoardPoints ArmPoints(const dataset::Dataset& dataset, const std::string& arm) {
  const std::vector<dataset::Touch> touches = dataset.TouchesOf(arm);
  BoardPoints points;
  points.p_FD.resize(3, dataset.board.dot_count());
  for (const dataset::Touch& touch : touches) {
    const Eigen::Vector3d p_B = arm == kEcm ? AdapterTipInBase(touch.X_BTip, dataset.X_KA)
                                            : Eigen::Vector3d(touch.X_BTip.translation());
    if (touch.dot == 0) {
      points.p_FAbove = p_B;
    } else {
      points.p_FD.col(touch.dot - 1) = p_B;
    }
  }
  return points;
}

Diagnostics BoardFrameDiagnostics(const BoardFrameSummary& s) {
  return {{"dots_used", s.dots_used},
          {"plane_rms_mm", s.plane_rms_m * kMmPerM},
          {"singular_value_1_mm", s.singular_values_m[0] * kMmPerM},
          {"singular_value_2_mm", s.singular_values_m[1] * kMmPerM},
          {"singular_value_3_mm", s.singular_values_m[2] * kMmPerM},
          {"layout_rms_mm", s.layout_rms_m * kMmPerM},
          {"layout_max_mm", s.layout_max_m * kMmPerM},
          {"above_distance_mm", s.above_distance_m * kMmPerM}};
}

// The file's estimate of a board-frame fit: X_FW inverted, so that it holds the frame in W (an arm's
// X_WB, the camera's X_WC).
Estimate ToEstimate(const BoardFrameEstimate& estimate) {
  Estimate out;
  out.usable = estimate.summary.usable;
  out.reason = estimate.summary.reason;
  if (out.usable) out.X = estimate.X_FW.inverse();
  out.diagnostics = BoardFrameDiagnostics(estimate.summary);
  return out;
}

Estimate ToEstimate(const HandEyeEstimate& estimate) {
  Estimate out;
  out.usable = estimate.summary.usable;
  out.reason = estimate.summary.reason;
  if (out.usable) out.X = estimate.X_KC;
  const HandEyeSummary& s = estimate.summary;
  out.diagnostics = {{"captures_used", s.captures_used},
                     {"pairs_used", s.pairs_used},
                     {"rotation_condition", s.rotation_condition},
                     {"rotation_residual_deg", s.rotation_residual_rad * kDegPerRad},
                     {"translation_residual_mm", s.translation_residual_m * kMmPerM}};
  return out;
}

// Adds the error the data themselves predict: the localisation error estimated from the
// all-dots fit's residual (<FRE^2> = (1 - 2/N) <FLE^2>, Fitzpatrick et al.), and the target
// registration error that FLE implies at the board centre and at a dot (facts.md).
// Which fit's target registration error is predicted: the all-dots Procrustes fit's, or the
// paper's dot-1 construction's (calib/error_theory.h).
enum class TreOf { kProcrustes, kDotOne };

void AddPredictedErrors(const Board& board, const BoardFrameSummary& procrustes, TreOf fit,
                        Estimate* estimate) {
  if (!procrustes.usable) return;
  const int n = board.dot_count();
  const double fle_m = procrustes.layout_rms_m / std::sqrt(1.0 - 2.0 / n);
  const Eigen::Vector3d dot_1 = board.DotsInBoard().col(0);
  auto predict = [&](const Eigen::Vector3d& target) {
    return fit == TreOf::kDotOne ? PredictedTreRmsDotOne(board, fle_m, target)
                                 : PredictedTreRms(board.DotsInBoard(), fle_m, target);
  };
  estimate->diagnostics.emplace_back("fle_estimate_mm", fle_m * kMmPerM);
  estimate->diagnostics.emplace_back("predicted_tre_centre_mm",
                                     predict(Eigen::Vector3d::Zero()) * kMmPerM);
  estimate->diagnostics.emplace_back("predicted_tre_dot_1_mm", predict(dot_1) * kMmPerM);
}

Estimate NotRun(const std::string& reason) { return Estimate{false, reason, std::nullopt, {}}; }

// A row of a CSV file for messages: "touches.csv:5", or the file alone for a dataset made in memory.
std::string Row(const char* file, int line) {
  return line > 0 ? std::string(file) + ":" + std::to_string(line) : std::string(file);
}

// The plausibility gates on one hand-eye estimate: X_KC within the camera offset bound, and for an
// AX = XB solution (`residuals`) its residuals finite and within theirs. An estimate that fails is
// made unusable with the reason, its X dropped.
// Returns whether it refused the estimate.
bool GateHandEye(const PlausibilityBounds& bounds, const HandEyeSummary* residuals,
                 Estimate* estimate) {
  if (!estimate->usable || !estimate->X) return false;
  std::string why = residuals
                        ? WhyHandEyeResidualsImplausible(residuals->rotation_residual_rad,
                                                         residuals->translation_residual_m, bounds)
                        : std::string();
  if (why.empty()) why = WhyCameraOffsetImplausible(*estimate->X, bounds);
  if (why.empty()) return false;
  estimate->usable = false;
  estimate->reason = why;
  estimate->X.reset();
  return true;
}

Estimate GatedAxXb(const HandEyeEstimate& solution, const PlausibilityBounds& bounds) {
  Estimate estimate = ToEstimate(solution);
  GateHandEye(bounds, &solution.summary, &estimate);
  return estimate;
}

// Marks a board-frame estimate unusable for a gate's `reason`, which replaces any other (a reading
// out of reach or a wrong adapter offset is why the estimator failed too, if it did).
void MakeUnusable(const std::string& reason, BoardFrameEstimate* estimate) {
  estimate->summary.usable = false;
  estimate->summary.reason = reason;
}

// The captures' ECM poses with the given marker poses; why they cannot be used for AX = XB (a
// capture without a marker pose, or no motion at all), or empty.
std::string CollectMotions(const dataset::Dataset& dataset,
                           const std::vector<std::optional<Eigen::Isometry3d>>& X_CM,
                           HandEyeMotions* motions) {
  if (dataset.captures.size() <= 1)
    return "not run: captures.csv has no ECM motions (AX = XB needs at least 3 captures)";
  for (size_t j = 0; j < dataset.captures.size(); ++j) {
    if (j >= X_CM.size() || !X_CM[j])
      return "capture " + std::to_string(j) + " has no usable marker pose";
    motions->X_BkK.push_back(dataset.captures[j].X_BkK);
    motions->X_CM.push_back(*X_CM[j]);
  }
  return {};
}

}  // namespace

const std::vector<std::string>& HandEyeMethods() {
  static const std::vector<std::string> methods = [] {
    std::vector<std::string> all = {kArmMethodDotOne, kArmMethodProcrustes, "tsai"};
    for (OpenCvHandEyeMethod method : AllOpenCvHandEyeMethods())
      all.emplace_back(OpenCvHandEyeKey(method));
    return all;
  }();
  return methods;
}

MarkerPoses MarkerPosesFromCaptures(const dataset::Dataset& dataset) {
  MarkerPoses poses;
  for (const dataset::Capture& capture : dataset.captures)
    poses.X_CM_per_capture.push_back(capture.X_CM);
  for (const dataset::CharucoCapture& capture : dataset.charuco_captures) {
    CharucoObservation observation;
    observation.X_CT = capture.X_CT;
    if (!capture.X_CT)
      observation.reason = "ChArUco capture " + std::to_string(capture.id) + " has no target pose";
    poses.charuco.push_back(observation);
  }
  CameraMeasurement given{
      kCameraMethodDepthPlane, std::nullopt, "captures.csv marker columns", {}, ""};
  if (dataset.captures.empty()) {
    given.reason = "captures.csv has no capture";
  } else {
    given.X_CM = dataset.captures[0].X_CM;
    if (!given.X_CM) given.reason = "capture 0 has no marker pose";
  }
  poses.calibration.push_back(given);
  return poses;
}

namespace {

// The marker pose of one capture by one camera method, with the pipeline's diagnostics: the RGB-D
// methods on the camera's depth image, stereo_sgbm on the depth of the rectified pair (`frame`'s
// depth, from DepthFromRectifiedPair) with the noise model of stereo matching.
CameraMeasurement MeasureCapture(const vision::RgbdImages& frame, const dataset::Dataset& dataset,
                                 const dataset::Capture& capture, const std::string& method,
                                 vision::CameraEstimate* estimate) {
  vision::CameraPipelineOptions options;
  options.alignment.centre = method == kCameraMethodColourRange
                                 ? vision::MarkerCentre::kColourRange
                                 : vision::MarkerCentre::kOnDepthPlane;
  if (method == kCameraMethodStereoDense) {
    options.alignment.noise = vision::StereoDepthNoise(RectifiedStereoOf(dataset));
    // Dense matching drops the textureless white's ambiguous matches (uniqueness, speckles): on
    // the simulated board 60 % of the dot circle kept depth, where a D435 keeps nearly all
    // (AlignmentOptions' 0.5). A quarter of the region is still over 50,000 points at 120 mm.
    options.alignment.min_valid_fraction = 0.25;
  }
  *estimate = vision::EstimateCameraFromRgbd(frame, *dataset.camera, dataset.board, options);
  const vision::MarkerDetection& d = estimate->marker.detection;
  const vision::DepthAlignment& a = estimate->marker.alignment;
  CameraMeasurement measurement;
  measurement.method = method;
  measurement.source =
      method == kCameraMethodDepthPlane
          ? "images: marker aligned on the depth plane (method.md Step 2.2)"
      : method == kCameraMethodStereoDense
          ? "images: marker aligned on the depth plane of the rectified pair's dense matching "
            "(StereoSGBM)"
          : "images: orientation from the depth plane, range from the colour pose";
  measurement.diagnostics = {{"marker_found", d.found},
                             {"corner_reprojection_rms_px", d.reprojection_rms_px},
                             {"marker_side_px", d.min_side_px},
                             {"viewing_angle_deg", d.viewing_angle_rad * kDegPerRad},
                             {"depth_valid_fraction", a.valid_fraction},
                             {"depth_plane_inliers", a.plane_inliers},
                             {"depth_plane_rms_mm", a.plane_rms_m * kMmPerM},
                             {"expected_depth_rms_mm", a.expected_rms_m * kMmPerM},
                             {"depth_correction_mm", a.correction_translation_m * kMmPerM},
                             {"depth_correction_deg", a.correction_rotation_rad * kDegPerRad}};
  if (estimate->usable) {
    measurement.X_CM = estimate->marker.X_CM;
  } else {
    measurement.reason = "capture " + std::to_string(capture.id) + " (" + capture.color_file +
                         "): " + estimate->reason;
  }
  return measurement;
}

}  // namespace

// The paper's captures (captures.csv) measured on their images.
MarkerPoses PaperMarkerPosesFromImages(const dataset::Dataset& dataset,
                                       const std::filesystem::path& report_image);

MarkerPoses MarkerPosesFromImages(const dataset::Dataset& dataset,
                                  const std::filesystem::path& report_image) {
  MarkerPoses poses = PaperMarkerPosesFromImages(dataset, report_image);
  for (size_t j = 0; j < dataset.charuco_captures.size(); ++j) {
    const dataset::CharucoCapture& capture = dataset.charuco_captures[j];
    if (capture.color_file.empty()) continue;
    const cv::Mat color =
        vision::ReadColorPng(dataset.folder / capture.color_file, *dataset.camera);
    const vision::CharucoDetection detection =
        vision::DetectCharuco(color, *dataset.camera, *dataset.charuco_target);
    CharucoObservation& observation = poses.charuco[j];
    observation.ids = detection.ids;
    observation.corners_px = detection.corners_px;
    observation.X_CT.reset();
    observation.reason.clear();
    if (detection.usable) {
      observation.X_CT = detection.X_CT;
    } else {
      observation.reason = "ChArUco capture " + std::to_string(capture.id) + " (" +
                           capture.color_file + "): " + detection.reason;
    }
  }
  return poses;
}

MarkerPoses PaperMarkerPosesFromImages(const dataset::Dataset& dataset,
                                       const std::filesystem::path& report_image) {
  MarkerPoses poses = MarkerPosesFromCaptures(dataset);
  bool any_depth = false;
  for (size_t j = 0; j < dataset.captures.size(); ++j) {
    const dataset::Capture& capture = dataset.captures[j];
    poses.X_CM_depth_per_capture.push_back(capture.X_CM);
    if (capture.color_file.empty()) continue;
    if (!capture.right_file.empty()) {
      // A stereo capture: the pair gives Step 2 (capture 0), the left eye the colour-only pose.
      vision::RgbdImages frame;
      frame.color_rgb8 = vision::ReadColorPng(dataset.folder / capture.color_file, *dataset.camera);
      const cv::Mat right =
          vision::ReadColorPng(dataset.folder / capture.right_file, dataset.camera_right->camera);
      StereoCaptureMeasurements stereo =
          MeasureStereoCapture(dataset, capture, frame.color_rgb8, right);
      poses.X_CM_per_capture[j] = stereo.colour_only_X_CM;
      if (j != 0) continue;
      // Capture 0 is the calibration pose: the dense method measures it too, on the pair's depth,
      // and the left eye's pose alone and the joint fit are camera methods of their own.
      frame.depth_mm =
          vision::DepthFromRectifiedPair(frame.color_rgb8, right, RectifiedStereoOf(dataset));
      vision::CameraEstimate dense;
      poses.calibration = {
          std::move(stereo.pair),
          dataset.board.pattern == BoardPattern::kCharuco
              ? RefusedOnPatch(kCameraMethodStereoDense, capture)
              : MeasureCapture(frame, dataset, capture, kCameraMethodStereoDense, &dense),
          std::move(stereo.left), std::move(stereo.joint)};
      continue;
    }
    const vision::RgbdImages frame =
        capture.depth_file.empty()
            ? vision::RgbdImages{vision::ReadColorPng(dataset.folder / capture.color_file,
                                                      *dataset.camera),
                                 {},
                                 {}}
            : vision::ReadRgbdImages(dataset.folder / capture.color_file,
                                     dataset.folder / capture.depth_file, *dataset.camera);
    if (capture.depth_file.empty()) {
      const vision::MarkerPoseEstimate colour = vision::EstimateMarkerPose(
          frame, *dataset.camera, dataset.board, vision::MarkerPoseSource::kColourOnly);
      poses.X_CM_per_capture[j] = colour.usable ? std::optional(colour.X_CM) : std::nullopt;
      continue;
    }
    any_depth = true;
    // One pass gives both: the depth-aligned pose, and in its detection the colour-only pose that
    // the AX = XB baselines use (detection runs before, and regardless of, the depth alignment).
    vision::CameraEstimate paper;
    const CameraMeasurement measurement =
        MeasureCapture(frame, dataset, capture, kCameraMethodDepthPlane, &paper);
    poses.X_CM_depth_per_capture[j] = measurement.X_CM;
    const vision::MarkerDetection& detection = paper.marker.detection;
    poses.X_CM_per_capture[j] = detection.usable ? std::optional(detection.X_CM) : std::nullopt;
    if (j != 0) continue;
    // Capture 0 is the calibration pose: both camera methods measure it for Step 2.
    vision::CameraEstimate colour_range;
    poses.calibration = {measurement, MeasureCapture(frame, dataset, capture,
                                                     kCameraMethodColourRange, &colour_range)};
    if (!report_image.empty()) {
      vision::SaveReportImage(
          report_image,
          vision::DrawCalibrationReport(frame.color_rgb8, *dataset.camera, dataset.board, paper));
    }
  }
  if (!any_depth) poses.X_CM_depth_per_capture.clear();
  return poses;
}

namespace {

// The practitioner's AX = XB baseline on the ChArUco session: tsai_charuco and
// opencv_park_charuco on every capture with a target pose; refined_charuco after outlier rejection
// on Tsai-Lenz's AX = XB residuals, over the kept captures' corners, started from Tsai-Lenz on them.
void AddCharucoHandEye(const dataset::Dataset& dataset, const MarkerPoses& poses,
                       const PlausibilityBounds& bounds, dataset::CalibrationFile* file) {
  HandEyeMotions motions;
  std::vector<CornerCapture> corners;  // one per motion, in the same order
  std::vector<int> ids;                // each motion's capture id
  int unusable = 0;
  std::string first_unusable;
  const Eigen::Matrix3Xd p_TQ = dataset.charuco_target->CornersInTarget();
  for (size_t j = 0; j < dataset.charuco_captures.size(); ++j) {
    const dataset::CharucoCapture& capture = dataset.charuco_captures[j];
    const CharucoObservation* observation = j < poses.charuco.size() ? &poses.charuco[j] : nullptr;
    if (!observation || !observation->X_CT) {
      ++unusable;
      if (first_unusable.empty()) {
        first_unusable = observation
                             ? observation->reason
                             : "ChArUco capture " + std::to_string(capture.id) + " not measured";
      }
      continue;
    }
    motions.X_BkK.push_back(capture.X_BkK);
    motions.X_CM.push_back(*observation->X_CT);
    CornerCapture corner;
    corner.X_BkK = capture.X_BkK;
    corner.p_TQ.resize(3, static_cast<Eigen::Index>(observation->ids.size()));
    for (size_t k = 0; k < observation->ids.size(); ++k) {
      corner.p_TQ.col(static_cast<Eigen::Index>(k)) = p_TQ.col(observation->ids[k]);
    }
    corner.uv = observation->corners_px;
    corners.push_back(corner);
    ids.push_back(capture.id);
  }
  const auto with_session = [&](Estimate estimate) {
    estimate.diagnostics.emplace_back(
        "setup", "ChArUco: " + std::to_string(dataset.charuco_captures.size()) +
                     " captures of the " + std::to_string(dataset.charuco_target->squares_x) +
                     " x " + std::to_string(dataset.charuco_target->squares_y) + " target");
    estimate.diagnostics.emplace_back("captures_unusable", unusable);
    if (!first_unusable.empty())
      estimate.diagnostics.emplace_back("first_unusable", first_unusable);
    return estimate;
  };
  std::string why;
  if (motions.X_BkK.size() < 3) {
    why = "not run: " + std::to_string(motions.X_BkK.size()) + " of " +
          std::to_string(dataset.charuco_captures.size()) +
          " ChArUco captures have a target pose (AX = XB needs 3)" +
          (first_unusable.empty() ? "" : "; " + first_unusable);
  } else {
    why = WhyMotionsDegenerate(motions);
  }
  if (!why.empty()) {
    for (const char* key : {kTsaiCharuco, kOpenCvParkCharuco, kRefinedCharuco}) {
      file->hand_eye.emplace_back(key, with_session(NotRun(why)));
    }
    return;
  }
  const HandEyeEstimate tsai = SolveHandEyeTsaiLenz(motions);
  file->hand_eye.emplace_back(kTsaiCharuco, with_session(GatedAxXb(tsai, bounds)));
  file->hand_eye.emplace_back(
      kOpenCvParkCharuco,
      with_session(GatedAxXb(SolveHandEyeOpenCv(motions, OpenCvHandEyeMethod::kPark), bounds)));

  const auto refined = [&]() -> Estimate {
    if (!tsai.summary.usable)
      return NotRun("its start, Tsai-Lenz, is unusable: " + tsai.summary.reason);
    const OutlierRejection rejection = RejectHandEyeOutliers(motions, tsai.X_KC);
    HandEyeMotions kept;
    std::vector<CornerCapture> kept_corners;
    for (int k : rejection.inliers) {
      const auto u = static_cast<size_t>(k);
      kept.X_BkK.push_back(motions.X_BkK[u]);
      kept.X_CM.push_back(motions.X_CM[u]);
      kept_corners.push_back(corners[u]);
      if (corners[u].uv.cols() == 0) {
        return NotRun("needs the corners: ChArUco capture " + std::to_string(ids[u]) +
                      " has a target pose but no image");
      }
    }
    std::string rejected;
    for (int k : rejection.rejected)
      rejected += (rejected.empty() ? "" : ", ") + std::to_string(ids[static_cast<size_t>(k)]);
    if (const std::string degenerate = WhyMotionsDegenerate(kept); !degenerate.empty()) {
      return NotRun("after rejecting captures [" + rejected + "]: " + degenerate);
    }
    const HandEyeEstimate start = SolveHandEyeTsaiLenz(kept);
    if (!start.summary.usable)
      return NotRun("Tsai-Lenz on the kept captures: " + start.summary.reason);
    const RefinedHandEye result =
        RefineHandEyeOnCorners(*dataset.camera, kept_corners, start.X_KC,
                               MeanTargetInBase(kept.X_BkK, kept.X_CM, start.X_KC));
    Estimate estimate;
    estimate.usable = result.summary.usable;
    estimate.reason = result.summary.reason;
    if (estimate.usable) estimate.X = result.X_KC;
    HandEyeSummary residuals;
    ComputeHandEyeResiduals(kept, result.X_KC, &residuals);
    const RefinementSummary& r = result.summary;
    estimate.diagnostics = {
        {"captures_used", r.captures_used},
        {"captures_rejected", static_cast<int>(rejection.rejected.size())},
        {"rejected_captures", "[" + rejected + "]"},
        {"corners_used", r.corners_used},
        {"iterations", r.iterations},
        {"reprojection_rms_start_px", r.initial_rms_px},
        {"reprojection_rms_px", r.final_rms_px},
        {"predicted_rotation_sd_deg", r.predicted_rotation_sd_rad * kDegPerRad},
        {"predicted_translation_sd_mm", r.predicted_translation_sd_m * kMmPerM},
        {"rotation_residual_deg", residuals.rotation_residual_rad * kDegPerRad},
        {"translation_residual_mm", residuals.translation_residual_m * kMmPerM}};
    GateHandEye(bounds, &residuals, &estimate);
    return estimate;
  };
  file->hand_eye.emplace_back(kRefinedCharuco, with_session(refined()));
}

}  // namespace

CalibrationOutcome Calibrate(const dataset::Dataset& dataset, const MarkerPoses& marker_poses,
                             const CalibrateOptions& options) {
  if (options.arm_method != kArmMethodDotOne && options.arm_method != kArmMethodProcrustes) {
    throw std::invalid_argument("unknown arm method '" + options.arm_method +
                                "' (rigidcal or rigidcal_procrustes)");
  }
  CalibrationOutcome outcome;
  dataset::CalibrationFile& file = outcome.file;
  file.meta = {{"generator", "rigidcal calibrate"},   {"version", Version()},
               {"source_revision", SourceRevision()}, {"dataset", dataset.folder.string()},
               {"arm_method", options.arm_method},    {"camera_method", options.camera_method}};
  for (const auto& [key, value] : dataset.provenance)
    file.meta.emplace_back("dataset_provenance." + key, value);
  const PlausibilityBounds& bounds = options.plausibility;
  for (auto& entry : PlausibilityMeta(bounds)) file.meta.push_back(std::move(entry));

  // Every reading within its arm's reach (docs/plausibility.md): each one out of it is a failure;
  // the first of an arm's touches, or of the captures, is the reason of what is built on them.
  std::map<std::string, std::string> touches_out_of_reach;
  for (const dataset::Touch& touch : dataset.touches) {
    const std::string where =
        Row("touches.csv", touch.line) + " (" + touch.arm + ", " +
        (touch.dot == 0 ? std::string("above") : "dot " + std::to_string(touch.dot)) + ")";
    const std::string why = WhyOutOfReach(touch.arm, touch.X_BTip, where, bounds);
    if (why.empty()) continue;
    outcome.failures.push_back(why);
    touches_out_of_reach.emplace(touch.arm, why);
  }
  std::string captures_out_of_reach, capture_0_out_of_reach;
  for (size_t j = 0; j < dataset.captures.size(); ++j) {
    const dataset::Capture& capture = dataset.captures[j];
    const std::string why = WhyOutOfReach(
        std::string(kEcm), capture.X_BkK,
        Row("captures.csv", capture.line) + " (capture " + std::to_string(capture.id) + ")",
        bounds);
    if (why.empty()) continue;
    outcome.failures.push_back(why);
    if (captures_out_of_reach.empty()) captures_out_of_reach = why;
    if (j == 0) capture_0_out_of_reach = why;
  }
  const std::optional<StatedNoiseModel> stated_noise = StatedNoiseModelOf(dataset.provenance);
  const double layout_fle_m = LayoutTouchError_m(
      stated_noise ? std::optional<double>(stated_noise->touch_fle_m) : std::nullopt, bounds);

  // Step 1 for every arm, both methods. X_BW from the touches; the file keeps X_WB.
  std::map<std::string, std::map<std::string, BoardFrameEstimate>> arm_estimates;
  for (const std::string& arm : dataset.arms) {
    const BoardPoints points = ArmPoints(dataset, arm);
    auto& estimates = arm_estimates[arm];
    estimates[kArmMethodDotOne] = EstimateBoardFrameByDotOne(points, dataset.board);
    estimates[kArmMethodProcrustes] = EstimateBoardFrameByProcrustes(points, dataset.board);
    // The gates on the arm's data: its readings' reach, the ECM's adapter offset (failures of their
    // own), then the touches' fit to the board's layout (the all-dots residual: the touches' property).
    std::string gate_failure;  // a gate's reason already listed in the failures
    if (const auto out = touches_out_of_reach.find(arm); out != touches_out_of_reach.end()) {
      gate_failure = "a reading is out of the arm's reach: " + out->second;
    } else if (arm == kEcm) {
      const std::string why = WhyAdapterImplausible(dataset.X_KA, bounds);
      if (!why.empty()) {
        gate_failure = "dataset.yaml ecm_adapter.X_KA: " + why;
        outcome.failures.push_back(gate_failure);
      }
    }
    if (!gate_failure.empty()) {
      for (auto& [method, estimate] : estimates) MakeUnusable(gate_failure, &estimate);
    } else if (const BoardFrameSummary& all_dots = estimates[kArmMethodProcrustes].summary;
               all_dots.usable) {
      const std::string why = WhyLayoutImplausible(all_dots.layout_rms_m, all_dots.layout_max_m,
                                                   dataset.board.dot_count(), layout_fle_m, bounds);
      if (!why.empty()) {
        for (auto& [method, estimate] : estimates) {
          if (estimate.summary.usable) MakeUnusable(why, &estimate);
        }
      }
    }
    dataset::EstimatesByMethod result;
    result.method = options.arm_method;
    for (const char* method : {kArmMethodDotOne, kArmMethodProcrustes}) {
      Estimate estimate = ToEstimate(estimates[method]);
      AddPredictedErrors(
          dataset.board, estimates[kArmMethodProcrustes].summary,
          std::string_view(method) == kArmMethodDotOne ? TreOf::kDotOne : TreOf::kProcrustes,
          &estimate);
      result.by_method.emplace_back(method, std::move(estimate));
    }
    const BoardFrameSummary& selected = estimates[options.arm_method].summary;
    if (!selected.usable && gate_failure.empty())
      outcome.failures.push_back(arm + " (" + options.arm_method + "): " + selected.reason);
    file.arms.emplace_back(arm, std::move(result));
  }

  // Step 2: the board in the camera at capture 0, by each camera method measured.
  std::map<std::string, BoardFrameEstimate> cameras;
  if (!dataset.captures.empty()) {
    dataset::EstimatesByMethod result;
    result.method = options.camera_method;
    for (const CameraMeasurement& measurement : marker_poses.calibration) {
      Estimate estimate;
      if (measurement.X_CM) {
        cameras[measurement.method] = EstimateBoardFrameInCamera(*measurement.X_CM, dataset.board);
        estimate = ToEstimate(cameras[measurement.method]);
      } else {
        estimate = NotRun(measurement.reason);
      }
      estimate.diagnostics.emplace_back("marker_pose_source", measurement.source);
      for (const auto& entry : measurement.diagnostics) estimate.diagnostics.push_back(entry);
      result.by_method.emplace_back(measurement.method, std::move(estimate));
    }
    const Estimate* selected = result.Selected();
    if (selected == nullptr) {
      const bool on_patch = dataset.board.pattern == BoardPattern::kCharuco;
      if (dataset.camera_right && options.camera_method == kCameraMethodStereoCharuco) {
        throw std::invalid_argument("camera method '" + options.camera_method +
                                    "' needs a board with a ChArUco patch (board.pattern: "
                                    "charuco); this board carries the single ArUco marker");
      }
      if (dataset.camera_right) {
        throw std::invalid_argument(
            "camera method '" + options.camera_method +
            "' needs depth images: this is a stereo dataset, whose camera methods are " +
            (on_patch ? kCameraMethodStereoCharuco : kCameraMethodStereo) + ", " +
            kCameraMethodStereoDense + ", " + kCameraMethodStereoLeft + " and " +
            kCameraMethodStereoJoint);
      }
      if (options.camera_method == kCameraMethodStereo ||
          options.camera_method == kCameraMethodStereoDense ||
          options.camera_method == kCameraMethodStereoLeft ||
          options.camera_method == kCameraMethodStereoJoint ||
          options.camera_method == kCameraMethodStereoCharuco) {
        throw std::invalid_argument("camera method '" + options.camera_method +
                                    "' needs a stereo dataset (camera_right.yaml and each "
                                    "capture's right image)");
      }
      throw std::invalid_argument("camera method '" + options.camera_method +
                                  "' needs images in the captures");
    }
    if (!selected->usable)
      outcome.failures.push_back("camera (" + options.camera_method + "): " + selected->reason);
    file.camera = std::move(result);
  }

  // Step 3: the paper's hand-eye, through each arm method's ECM registration and the paper's
  // camera registration; then through the colour-range camera registration, when measured.
  const bool has_ecm = arm_estimates.count(std::string(kEcm)) > 0;
  std::set<std::string>
      refused_chains;  // "arm method/camera method" of the chains the gate refused
  auto paper_hand_eye = [&](const std::string& arm_method, const std::string& camera_method) {
    const auto camera = cameras.find(camera_method);
    if (!has_ecm) return NotRun("the dataset has no ECM touches");
    if (camera == cameras.end() || !camera->second.summary.usable) {
      return NotRun("camera registration (" + camera_method + ") unusable");
    }
    const BoardFrameEstimate& ecm = arm_estimates[std::string(kEcm)][arm_method];
    if (!ecm.summary.usable) return NotRun("ECM registration unusable: " + ecm.summary.reason);
    if (!capture_0_out_of_reach.empty())
      return NotRun("the calibration capture's ECM reading: " + capture_0_out_of_reach);
    Estimate estimate;
    estimate.usable = true;
    estimate.X = HandEyeFromBoard(ecm.X_FW, dataset.captures[0].X_BkK, camera->second.X_FW);
    estimate.diagnostics = {
        {"captures_used", 1}, {"arm_method", arm_method}, {"camera_method", camera_method}};
    if (GateHandEye(bounds, nullptr, &estimate))
      refused_chains.insert(arm_method + "/" + camera_method);
    return estimate;
  };
  // The paper's camera registration: the depth-aligned one, or a stereo dataset's triangulated one
  // (the single marker's corners, or the ChArUco patch's).
  const std::string paper_camera =
      !marker_poses.calibration.empty() &&
              (marker_poses.calibration.front().method == kCameraMethodStereo ||
               marker_poses.calibration.front().method == kCameraMethodStereoCharuco)
          ? marker_poses.calibration.front().method
          : std::string(kCameraMethodDepthPlane);
  file.hand_eye.emplace_back(kArmMethodDotOne, paper_hand_eye(kArmMethodDotOne, paper_camera));
  file.hand_eye.emplace_back(kArmMethodProcrustes,
                             paper_hand_eye(kArmMethodProcrustes, paper_camera));

  // The AX = XB baselines, on every capture's colour-only marker pose.
  HandEyeMotions motions;
  std::string why_no_motions = CollectMotions(dataset, marker_poses.X_CM_per_capture, &motions);
  if (why_no_motions.empty() && !captures_out_of_reach.empty()) {
    why_no_motions = "not run: an ECM reading is out of reach: " + captures_out_of_reach;
  } else if (why_no_motions.empty()) {
    const std::string degenerate = WhyMotionsDegenerate(motions);
    if (!degenerate.empty()) {
      why_no_motions = degenerate;
      outcome.failures.push_back("AX = XB (captures.csv rows 0.." +
                                 std::to_string(dataset.captures.size() - 1) + "): " + degenerate);
    }
  }
  if (!why_no_motions.empty()) {
    for (size_t k = 2; k < HandEyeMethods().size(); ++k) {
      file.hand_eye.emplace_back(HandEyeMethods()[k], NotRun(why_no_motions));
    }
  } else {
    file.hand_eye.emplace_back("tsai", GatedAxXb(SolveHandEyeTsaiLenz(motions), bounds));
    for (OpenCvHandEyeMethod method : AllOpenCvHandEyeMethods()) {
      file.hand_eye.emplace_back(std::string(OpenCvHandEyeKey(method)),
                                 GatedAxXb(SolveHandEyeOpenCv(motions, method), bounds));
    }
  }
  // The chains through the other camera methods measured (rigidcal_colour_range, stereo_sgbm,
  // stereo_left, stereo_joint), each named by its camera method.
  for (size_t k = 1; k < marker_poses.calibration.size(); ++k) {
    const std::string& camera_method = marker_poses.calibration[k].method;
    file.hand_eye.emplace_back(camera_method, paper_hand_eye(kArmMethodDotOne, camera_method));
  }
  // The extra row: Tsai-Lenz on the depth-aligned marker poses (method.md, Step 2.2 applied to the
  // baseline's input), when the captures have depth.
  if (!marker_poses.X_CM_depth_per_capture.empty()) {
    HandEyeMotions depth_motions;
    std::string why = CollectMotions(dataset, marker_poses.X_CM_depth_per_capture, &depth_motions);
    if (why.empty() && !captures_out_of_reach.empty())
      why = "not run: an ECM reading is out of reach: " + captures_out_of_reach;
    file.hand_eye.emplace_back(
        kTsaiDepth,
        why.empty() ? GatedAxXb(SolveHandEyeTsaiLenz(depth_motions), bounds) : NotRun(why));
  }
  // The practitioner's AX = XB baseline, on the ChArUco session when the dataset has one.
  if (dataset.charuco_target) AddCharucoHandEye(dataset, marker_poses, bounds, &file);
  // The selected hand-eye (the paper's chain through the selected arm and camera methods) refused
  // by its gate is a failure; its other causes (the ECM, the camera, capture 0) are listed already.
  const std::string selected_hand_eye =
      SelectedHandEyeName(options.arm_method, options.camera_method);
  // (The other camera methods' chains go through the paper's ECM registration whatever the arm
  // method.)
  const std::string selected_chain =
      IsOtherCameraMethod(options.camera_method)
          ? std::string(kArmMethodDotOne) + "/" + options.camera_method
          : options.arm_method + "/" + paper_camera;
  if (refused_chains.count(selected_chain) > 0) {
    outcome.failures.push_back("hand-eye (" + selected_hand_eye +
                               "): " + dataset::Find(file.hand_eye, selected_hand_eye)->reason);
  }
  return outcome;
}

}  // namespace rigidcal::scenarios
