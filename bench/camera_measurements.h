#pragma once
// Where the benchmarks' and the calibration's camera measurements come from:
//   kRendered  the D435 rendered by MuJoCo, its noise applied to the pixels, and the vision
//              pipeline and the finders on the images (the validation harness proper);
//   kAnalytic  the fast mode: the analytic sensor model (sim/analytic_sensor.h), a stand-in for
//              rendering and the pipeline, draws the measurements from the true geometry plus the
//              configured noise. Nothing is rendered, no image is written, no OpenGL is needed.
// The arms, the touches and the ECM's readings are the same simulator's in both, so that the same
// config and seed give the same true cell and the same robot data; only the camera's measurements
// differ (docs/fast-mode.md compares their error statistics).

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include "bench/cell.h"
#include "calib/stereo_marker.h"
#include "dataset/dataset.h"
#include "rig/rig.h"
#include "scenarios/calibrate.h"
#include "scenarios/simulate.h"
#include "sim/analytic_sensor.h"
#include "sim/config.h"
#include "vision/object_finders.h"

namespace rigidcal::bench {

enum class SensorMode { kRendered, kAnalytic };

/// "rendered" or "analytic".
std::string SensorModeName(SensorMode mode);

/// PSM1's tip marker in one frame, by both finders.
struct TipMarkerMeasurement {
  vision::TipMarkerDetection sphere_fit;  ///< FindTipMarker: the benchmarks' finder.
  vision::TipMarkerDetection centroid;    ///< FindTipMarkerAtCentroid: the paper's observable.
};

/// The camera's measurements of a benchmark, one call per capture.
class CameraMeasurements {
 public:
  virtual ~CameraMeasurements();
  /// The ring where it lies now (vision/object_finders.h FindRing's result).
  virtual vision::RingDetection MeasureRing(BenchCell& cell) = 0;
  /// PSM1's tip sphere where it is now, by both finders on the same frame.
  virtual TipMarkerMeasurement MeasureTipMarker(BenchCell& cell) = 0;
  /// The frame of the last measurement when it came from an image (for the spiral's reprojection
  /// figure), moved out; an empty frame otherwise.
  virtual rig::RgbdFrame TakeLastFrame() { return {}; }
};

/// Today's measurements: a frame captured through cell.rig().camera(), and FindRing or
/// FindTipMarker and FindTipMarkerAtCentroid on it.
class ImageMeasurements : public CameraMeasurements {
 public:
  vision::RingDetection MeasureRing(BenchCell& cell) override;
  TipMarkerMeasurement MeasureTipMarker(BenchCell& cell) override;
  rig::RgbdFrame TakeLastFrame() override;

 private:
  rig::RgbdFrame last_;
};

/// The stereo endoscope's: a frame captured through cell.rig().camera() (the rectified pair, no
/// depth), and FindRingStereo or FindTipMarkerStereo on its two eyes (vision/
/// stereo_object_finders.h), through `stereo`, the pair as the dataset's calibration gives it. The
/// paper's centroid observable needs a depth image: its measurement is not found, with that reason.
class StereoImageMeasurements : public CameraMeasurements {
 public:
  explicit StereoImageMeasurements(RectifiedStereo stereo);
  vision::RingDetection MeasureRing(BenchCell& cell) override;
  TipMarkerMeasurement MeasureTipMarker(BenchCell& cell) override;
  rig::RgbdFrame TakeLastFrame() override;

 private:
  /// Captures a frame into last_; throws std::runtime_error when it lacks an eye.
  void Capture(BenchCell& cell);
  RectifiedStereo stereo_;
  rig::RgbdFrame last_;
};

/// The fast mode's: the cell's truth (TrueCameraInW, TrueRingCentreInW, TrueTipInW("PSM1")) through
/// the analytic sensor model, with its own generator. Captures nothing. It models the sphere fit
/// only: the centroid finder's measurement is not found, with that reason (its noise is one
/// pixel's depth reading and the sphere's image, which the model leaves out).
class AnalyticMeasurements : public CameraMeasurements {
 public:
  /// `drift_rng`: the depth drift's stream (sim::DrawDepthDrift, one draw per capture).
  AnalyticMeasurements(sim::AnalyticSensorModel model, std::mt19937_64 rng,
                       std::mt19937_64 drift_rng = std::mt19937_64());
  vision::RingDetection MeasureRing(BenchCell& cell) override;
  TipMarkerMeasurement MeasureTipMarker(BenchCell& cell) override;
  const sim::AnalyticSensorModel& model() const { return model_; }

 private:
  sim::AnalyticSensorModel model_;
  std::mt19937_64 rng_, drift_rng_;
};

/// The calibration's inputs, by either mode.
struct SimulatedMeasurements {
  /// Rendered: scenarios::SimulateDataset's (images in work_dir/images, dataset.folder = work_dir).
  /// Analytic: scenarios::SimulateDatasetAnalytic's (no files; provenance says "analytic sensor model
  /// (fast mode)"). The same touches, ECM readings, truth and predicted.* keys for the same seed.
  dataset::Dataset dataset;
  /// Rendered: scenarios::MarkerPosesFromImages. Analytic: the model's observations in the same
  /// layout: calibration = {rigidcal (depth plane), rigidcal_colour_range} at capture 0,
  /// X_CM_per_capture colour-only, X_CM_depth_per_capture depth-plane.
  scenarios::MarkerPoses marker_poses;
};

/// Simulates the cell of (config, seed) and measures the marker poses in `mode`. `work_dir` holds
/// the rendered mode's images (created; the caller removes it); the analytic mode does not touch
/// it. Throws what SimulateDataset throws.
SimulatedMeasurements SimulateMeasurements(const sim::SimulationConfig& config, std::uint64_t seed,
                                           SensorMode mode, const std::filesystem::path& work_dir);

/// The analytic observations of a fast-mode dataset as scenarios::MarkerPoses (the layout above),
/// with the pipeline's diagnostics where the model has them.
scenarios::MarkerPoses MarkerPosesFromAnalytic(const scenarios::AnalyticDataset& analytic);

}  // namespace rigidcal::bench
