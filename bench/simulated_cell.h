#pragma once
// The simulated cell (sim::Simulator) as a BenchCell: the rig is the simulator's, the truth its
// own accessors (true_X_WTip, true_X_WC, the configured ring locations).

#include <memory>

#include "bench/cell.h"
#include "sim/simulator.h"

namespace rigidcal::bench {

class SimulatedCell : public BenchCell {
 public:
  explicit SimulatedCell(sim::Simulator& simulator);
  ~SimulatedCell() override;
  /// The simulator as a rig, its camera timed (capture_seconds).
  rig::Rig& rig() override;
  int ring_location_count() const override;
  void PlaceRing(int location) override;
  vision::RingGeometry ring() const override;
  Eigen::Vector3d RingLocationInW(int location) const override;
  Eigen::Vector3d TrueRingCentreInW() const override;
  Eigen::Vector3d TrueTipInW(const std::string& arm) const override;
  Eigen::Isometry3d TrueCameraInW() const override;
  double tip_marker_radius_m() const override;
  sim::Simulator& simulator() { return simulator_; }
  /// Wall-clock seconds spent in the camera's capture() (rendering and noise) so far, and the
  /// number of captures.
  double capture_seconds() const;
  int capture_count() const;

 private:
  class TimedRig;
  sim::Simulator& simulator_;
  std::unique_ptr<TimedRig> rig_;
  int location_ = 0;
};

}  // namespace rigidcal::bench
