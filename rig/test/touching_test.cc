#include "rig/touching.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>

namespace rigidcal::rig {
namespace {

// A rig whose arms report, as measured_cp, a translation that encodes the last target placed on,
// and whose camera stamps each frame with the ECM's first joint: enough to check what is recorded
// when.
class FakeArm : public Arm {
 public:
  FakeArm(std::string name, int dof) : name_(std::move(name)), q_(Eigen::VectorXd::Zero(dof)) {}
  const std::string& name() const override { return name_; }
  int dof() const override { return static_cast<int>(q_.size()); }
  JointState measured_js() override { return {q_, 0.0}; }
  CartesianState measured_cp() override {
    CartesianState state;
    state.X_BTip.translation() = Eigen::Vector3d(placed_dot_, q_[0], 0);
    return state;
  }
  void move_jp(const Eigen::VectorXd& goal) override {
    if (goal[0] > 1.0) throw UnreachableError(name_, "joint goal", 0, 0, "joint 1 above 1");
    q_ = goal;
    first_joint_ = goal[0];
  }
  double first_joint() const { return first_joint_; }
  void move_cp(const CartesianGoal&) override {}
  int placed_dot_ = -1;

 private:
  std::string name_;
  Eigen::VectorXd q_;
  double first_joint_ = 0;
};

class FakeCamera : public Camera {
 public:
  explicit FakeCamera(FakeArm& ecm) : ecm_(ecm) {}
  CameraIntrinsics intrinsics() const override { return {}; }
  RgbdFrame capture() override {
    RgbdFrame frame;
    frame.timestamp_s = ecm_.first_joint();
    return frame;
  }

 private:
  FakeArm& ecm_;
};

class FakeRig : public Rig {
 public:
  FakeRig() {
    for (auto [name, dof] : {std::pair{"PSM1", 6}, {"PSM2", 6}, {"ECM", 4}}) {
      arms_[name] = std::make_unique<FakeArm>(name, dof);
    }
    camera_ = std::make_unique<FakeCamera>(*arms_["ECM"]);
  }
  std::vector<std::string> arm_names() const override { return {"PSM1", "PSM2", "ECM"}; }
  Arm& arm(std::string_view name) override {
    auto found = arms_.find(std::string(name));
    if (found == arms_.end()) throw std::invalid_argument("no arm");
    return *found->second;
  }
  Camera& camera() override { return *camera_; }

 private:
  std::map<std::string, std::unique_ptr<FakeArm>> arms_;
  std::unique_ptr<FakeCamera> camera_;
};

class RecordingOperator : public Operator {
 public:
  void PlaceTip(Arm& arm, const TouchTarget& target) override {
    dynamic_cast<FakeArm&>(arm).placed_dot_ = target.dot;
    placed.push_back(arm.name() + ":" + target.label());
  }
  std::vector<std::string> placed;
};

TouchingPlan SmallPlan() {
  TouchingPlan plan;
  plan.dot_count = 3;
  plan.ecm_calibration_jp = Eigen::Vector4d(0.1, 0, 0, 0);
  plan.ecm_further_jp = {Eigen::Vector4d(0.2, 0, 0, 0), Eigen::Vector4d(0.3, 0, 0, 0)};
  plan.park_jp["PSM1"] = Eigen::VectorXd::Constant(6, 0.5);
  return plan;
}

TEST(TouchingTest, TouchesEveryDotThenAboveForEachArmAndRecordsWhatTheArmReports) {
  FakeRig rig;
  RecordingOperator touch_operator;
  const TouchingRecord record = RunTouchingProcedure(rig, touch_operator, SmallPlan());
  ASSERT_EQ(record.touches.size(), 12u);  // 3 arms x (3 dots + above)
  EXPECT_EQ(touch_operator.placed.front(), "PSM1:dot 1");
  EXPECT_EQ(touch_operator.placed[3], "PSM1:above");
  EXPECT_EQ(touch_operator.placed.back(), "ECM:above");
  for (const RecordedTouch& touch : record.touches) {
    EXPECT_EQ(touch.measured_cp.X_BTip.translation().x(), touch.target.dot) << touch.arm;
  }
  // PSM1 was parked after its touches.
  EXPECT_EQ(rig.arm("PSM1").measured_js().position[0], 0.5);
}

TEST(TouchingTest, CapturesAtTheCalibrationPoseFirstThenTheFurtherPoses) {
  FakeRig rig;
  RecordingOperator touch_operator;
  const TouchingRecord record = RunTouchingProcedure(rig, touch_operator, SmallPlan());
  ASSERT_EQ(record.captures.size(), 3u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(record.captures[static_cast<size_t>(j)].id, j);
    EXPECT_DOUBLE_EQ(record.captures[static_cast<size_t>(j)].frame.timestamp_s, 0.1 * (j + 1));
    EXPECT_DOUBLE_EQ(
        record.captures[static_cast<size_t>(j)].ecm_measured_cp.X_BTip.translation().y(),
        0.1 * (j + 1));
  }
}

TEST(TouchingTest, InvalidPlansAreRefusedAndUnreachableGoalsPassThrough) {
  FakeRig rig;
  RecordingOperator touch_operator;
  TouchingPlan plan = SmallPlan();
  plan.ecm_calibration_jp = Eigen::Vector3d::Zero();
  EXPECT_NE(WhyPlanInvalid(rig, plan).find("3 joints"), std::string::npos);
  EXPECT_THROW(RunTouchingProcedure(rig, touch_operator, plan), std::invalid_argument);
  plan = SmallPlan();
  plan.arms.push_back("PSM3");
  EXPECT_NE(WhyPlanInvalid(rig, plan).find("PSM3"), std::string::npos);
  plan = SmallPlan();
  plan.ecm_further_jp.push_back(Eigen::Vector4d(2.0, 0, 0, 0));
  EXPECT_THROW(RunTouchingProcedure(rig, touch_operator, plan), UnreachableError);
}

}  // namespace
}  // namespace rigidcal::rig
