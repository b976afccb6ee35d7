#pragma once
// A recorded dataset replayed through the rig interface (rig/rig.h), so that whatever runs on the
// simulator or a real dVRK runs on a recording unchanged. The arms report the recorded touches: the
// replay operator "places" a tip by selecting the touch recorded for that arm and target, and
// measured_cp then returns it. The ECM's joint goals select the captures in order: after the k-th
// move_jp of the ECM, its measured_cp is capture k's X_BkK and the camera returns capture k's
// images. Recordings hold no joint positions: measured_js reports an empty vector.

#include <map>
#include <memory>
#include <string>

#include "dataset/dataset.h"
#include "rig/rig.h"

namespace rigidcal::rig {

class ReplayRig : public Rig {
 public:
  /// Throws std::invalid_argument when the dataset has no camera intrinsics but has images.
  explicit ReplayRig(dataset::Dataset recording);
  ~ReplayRig() override;
  std::vector<std::string> arm_names() const override;
  Arm& arm(std::string_view name) override;
  Camera& camera() override;

 private:
  class ReplayArm;
  class ReplayCamera;
  friend class ReplayOperator;
  dataset::Dataset recording_;
  std::map<std::string, std::unique_ptr<ReplayArm>> arms_;
  std::unique_ptr<ReplayCamera> camera_;
  int capture_ = -1;  ///< The capture the ECM is at (-1 before its first move).
};

/// Selects the recorded touch of an arm and target. Throws std::out_of_range when the recording has
/// none.
class ReplayOperator : public Operator {
 public:
  explicit ReplayOperator(ReplayRig& rig) : rig_(rig) {}
  void PlaceTip(Arm& arm, const TouchTarget& target) override;

 private:
  ReplayRig& rig_;
};

}  // namespace rigidcal::rig
