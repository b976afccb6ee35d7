#pragma once
// A constructed cell for the benchmarks' unit tests: ideal arms (a move_cp puts the tip exactly at
// the goal in the arm's base frame, measured_cp reports it exactly), each base at a known true
// X_WB, so that the true tip is X_WB_true * X_BTip_goal and every benchmark error has a closed
// form. No camera images (the tests give the camera's measurement directly).

#include <map>
#include <memory>
#include <stdexcept>

#include "bench/cell.h"
#include "bench/methods.h"

namespace rigidcal::bench::testing {

class IdealArm : public rig::Arm {
 public:
  explicit IdealArm(std::string name, int dof)
      : name_(std::move(name)), q_(Eigen::VectorXd::Zero(dof)) {}
  const std::string& name() const override { return name_; }
  int dof() const override { return static_cast<int>(q_.size()); }
  rig::JointState measured_js() override { return {q_, 0}; }
  rig::CartesianState measured_cp() override { return {X_BTip_, 0}; }
  void move_jp(const Eigen::VectorXd& goal) override { q_ = goal; }
  void move_cp(const rig::CartesianGoal& goal) override {
    if (goal.X_BTip.translation().norm() > reach_m) {
      throw rig::UnreachableError(name_, "goal", goal.X_BTip.translation().norm() - reach_m, 0,
                                  "beyond the reach");
    }
    X_BTip_ = goal.X_BTip;
  }
  double reach_m = 1.0;

 private:
  std::string name_;
  Eigen::VectorXd q_;
  Eigen::Isometry3d X_BTip_ = Eigen::Isometry3d::Identity();
};

class FakeCamera : public rig::Camera {
 public:
  CameraIntrinsics intrinsics() const override { return {}; }
  rig::RgbdFrame capture() override { return {}; }
};

class FakeRig : public rig::Rig {
 public:
  FakeRig() {
    for (const char* name : {"PSM1", "PSM2"}) arms_[name] = std::make_unique<IdealArm>(name, 6);
    arms_["ECM"] = std::make_unique<IdealArm>("ECM", 4);
  }
  std::vector<std::string> arm_names() const override { return {"PSM1", "PSM2", "ECM"}; }
  rig::Arm& arm(std::string_view name) override { return *arms_.at(std::string(name)); }
  IdealArm& ideal(const std::string& name) { return *arms_.at(name); }
  rig::Camera& camera() override { return camera_; }

 private:
  std::map<std::string, std::unique_ptr<IdealArm>> arms_;
  FakeCamera camera_;
};

class FakeCell : public BenchCell {
 public:
  rig::Rig& rig() override { return rig_; }
  FakeRig& fake_rig() { return rig_; }
  int ring_location_count() const override { return 1; }
  void PlaceRing(int) override {}
  vision::RingGeometry ring() const override { return {}; }
  Eigen::Vector3d RingLocationInW(int) const override { return ring_centre_W; }
  Eigen::Vector3d TrueRingCentreInW() const override { return ring_centre_W; }
  Eigen::Vector3d TrueTipInW(const std::string& arm) const override {
    return X_WB_true.at(arm) *
           const_cast<FakeRig&>(rig_).arm(arm).measured_cp().X_BTip.translation();
  }
  Eigen::Isometry3d TrueCameraInW() const override { return X_WC_true; }
  double tip_marker_radius_m() const override { return 0.003; }

  std::map<std::string, Eigen::Isometry3d> X_WB_true;
  Eigen::Vector3d ring_centre_W = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_WC_true = Eigen::Isometry3d::Identity();

 private:
  FakeRig rig_;
};

/// Bases like the default cell's: PSM1 at (0, -0.11, 0.1), PSM2 at (0, 0.11, 0.1), the ECM at
/// (0, 0, 0.25), with some rotation.
inline std::map<std::string, Eigen::Isometry3d> ExampleBases() {
  std::map<std::string, Eigen::Isometry3d> bases;
  const std::map<std::string, Eigen::Vector3d> origins = {
      {"PSM1", {0, -0.11, 0.1}}, {"PSM2", {0, 0.11, 0.1}}, {"ECM", {0, 0, 0.25}}};
  double angle = 0.3;
  for (const auto& [arm, p] : origins) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    X.translation() = p;
    bases[arm] = X;
    angle += 0.5;
  }
  return bases;
}

/// A usable method whose X_WB are `bases` and X_KC is `X_KC`.
inline Method MethodWith(const std::string& name,
                         const std::map<std::string, Eigen::Isometry3d>& bases,
                         const Eigen::Isometry3d& X_KC = Eigen::Isometry3d::Identity()) {
  Method method;
  method.name = name;
  method.arm_method = "rigidcal";
  method.hand_eye_method = name;
  method.usable = true;
  method.X_WB = bases;
  method.X_KC = X_KC;
  return method;
}

}  // namespace rigidcal::bench::testing
