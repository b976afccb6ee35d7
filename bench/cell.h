#pragma once
// What a benchmark needs of the cell: the rig (arms and camera, through rig/rig.h, as on hardware),
// someone to place the ring, and ground truth to score against. On a real dVRK the truth would be
// an external tracker; in simulation it is the simulator's own accessors (SimulatedCell).
// Frames: calib/frames.h; metres.

#include <Eigen/Geometry>
#include <string>

#include "rig/rig.h"
#include "vision/object_finders.h"

namespace rigidcal::bench {

class BenchCell {
 public:
  virtual ~BenchCell() = default;
  virtual rig::Rig& rig() = 0;
  /// The number of ring locations (9 in the default cell).
  virtual int ring_location_count() const = 0;
  /// Places the ring at location 1..ring_location_count() (0 takes it away). A person's hands.
  virtual void PlaceRing(int location) = 0;
  virtual vision::RingGeometry ring() const = 0;
  /// Where ring location 1..ring_location_count() is on the board as designed (its centre, in W):
  /// what a lab knows without a tracker, having put the ring on a printed location. In simulation
  /// the ring is placed exactly there; on a real cell a person's placement error separates it
  /// from the truth.
  virtual Eigen::Vector3d RingLocationInW(int location) const = 0;
  /// Truth: the centre of the ring where it lies now, in W.
  virtual Eigen::Vector3d TrueRingCentreInW() const = 0;
  /// Truth: where an arm's tip (E1, E2; K for the ECM) really is, in W. For PSM1 this is also the
  /// centre of its coloured marker sphere.
  virtual Eigen::Vector3d TrueTipInW(const std::string& arm) const = 0;
  /// Truth: the camera's optical frame C in W, now.
  virtual Eigen::Isometry3d TrueCameraInW() const = 0;
  /// The radius of the coloured sphere on PSM1's tip (its design), metres.
  virtual double tip_marker_radius_m() const = 0;
};

}  // namespace rigidcal::bench

#include <functional>

namespace rigidcal::bench {

/// Progress of a long stage: its name, how much is done of how much. Called from the benchmark's
/// thread; the command line decides whether and how to show it.
using ProgressFn = std::function<void(const std::string& stage, int done, int total)>;

}  // namespace rigidcal::bench
