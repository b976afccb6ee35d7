#include "bench/simulated_cell.h"

#include <chrono>
#include <stdexcept>
#include <string>

namespace rigidcal::bench {

/// The simulator's rig with its camera's captures timed.
class SimulatedCell::TimedRig : public rig::Rig, rig::Camera {
 public:
  explicit TimedRig(rig::Rig& rig) : rig_(rig) {}
  std::vector<std::string> arm_names() const override { return rig_.arm_names(); }
  rig::Arm& arm(std::string_view name) override { return rig_.arm(name); }
  rig::Camera& camera() override { return *this; }
  CameraIntrinsics intrinsics() const override { return rig_.camera().intrinsics(); }
  rig::RgbdFrame capture() override {
    const auto start = std::chrono::steady_clock::now();
    rig::RgbdFrame frame = rig_.camera().capture();
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++count_;
    return frame;
  }
  double seconds_ = 0;
  int count_ = 0;

 private:
  rig::Rig& rig_;
};

SimulatedCell::SimulatedCell(sim::Simulator& simulator)
    : simulator_(simulator), rig_(std::make_unique<TimedRig>(simulator)) {}
SimulatedCell::~SimulatedCell() = default;
rig::Rig& SimulatedCell::rig() { return *rig_; }
double SimulatedCell::capture_seconds() const { return rig_->seconds_; }
int SimulatedCell::capture_count() const { return rig_->count_; }

int SimulatedCell::ring_location_count() const {
  return static_cast<int>(simulator_.config().cell.ring_locations.size());
}

void SimulatedCell::PlaceRing(int location) {
  simulator_.PlaceRing(location);
  location_ = location;
}

vision::RingGeometry SimulatedCell::ring() const {
  const sim::CellConfig& cell = simulator_.config().cell;
  return {cell.ring_outer_diameter_m, cell.ring_tube_diameter_m};
}

Eigen::Vector3d SimulatedCell::RingLocationInW(int location) const {
  const sim::CellConfig& cell = simulator_.config().cell;
  if (location < 1 || location > ring_location_count()) {
    throw std::invalid_argument("RingLocationInW: location " + std::to_string(location) +
                                " is not 1..." + std::to_string(ring_location_count()));
  }
  const Eigen::Vector2d& xy = cell.ring_locations[static_cast<size_t>(location - 1)];
  // The ring's centre (on the tube's centre-line plane) lies half a tube above the board.
  return Eigen::Vector3d(xy.x(), xy.y(), cell.ring_tube_diameter_m / 2);
}

Eigen::Vector3d SimulatedCell::TrueRingCentreInW() const {
  // Simulator::PlaceRing puts the ring's centre (the mocap body's origin) exactly at the location.
  if (location_ == 0) return Eigen::Vector3d(0, 0, -0.5);
  return RingLocationInW(location_);
}

Eigen::Vector3d SimulatedCell::TrueTipInW(const std::string& arm) const {
  return simulator_.true_X_WTip(arm).translation();
}

Eigen::Isometry3d SimulatedCell::TrueCameraInW() const { return simulator_.true_X_WC(); }

double SimulatedCell::tip_marker_radius_m() const {
  return simulator_.config().cell.psm1_marker_diameter_m / 2;
}

}  // namespace rigidcal::bench
