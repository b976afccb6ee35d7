#include "rig/replay/replay_rig.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace rigidcal::rig {

class ReplayRig::ReplayArm : public Arm {
 public:
  ReplayArm(ReplayRig& rig, std::string name, int dof)
      : rig_(rig), name_(std::move(name)), dof_(dof) {}
  const std::string& name() const override { return name_; }
  int dof() const override { return dof_; }
  JointState measured_js() override { return {Eigen::VectorXd(), 0.0}; }
  CartesianState measured_cp() override {
    if (name_ == "ECM" && rig_.capture_ >= 0) {
      return {rig_.recording_.captures[static_cast<size_t>(rig_.capture_)].X_BkK, 0.0};
    }
    if (!touch_) throw std::logic_error("replay: " + name_ + " reports before any placement");
    return {touch_->X_BTip, 0.0};
  }
  void move_jp(const Eigen::VectorXd&) override {
    if (name_ != "ECM") return;  // parking: nothing recorded
    if (rig_.capture_ + 1 >= static_cast<int>(rig_.recording_.captures.size())) {
      throw UnreachableError(name_, "capture " + std::to_string(rig_.capture_ + 1), 0, 0,
                             "the recording has no further capture");
    }
    ++rig_.capture_;
  }
  void move_cp(const CartesianGoal&) override {
    throw std::logic_error("replay: a recording cannot follow new Cartesian goals");
  }
  const dataset::Touch* touch_ = nullptr;

 private:
  ReplayRig& rig_;
  std::string name_;
  int dof_;
};

class ReplayRig::ReplayCamera : public Camera {
 public:
  explicit ReplayCamera(ReplayRig& rig) : rig_(rig) {}
  CameraIntrinsics intrinsics() const override {
    return rig_.recording_.camera ? *rig_.recording_.camera : CameraIntrinsics{};
  }
  RgbdFrame capture() override {
    if (rig_.capture_ < 0) throw std::logic_error("replay: capture before the ECM moved");
    const dataset::Capture& capture = rig_.recording_.captures[static_cast<size_t>(rig_.capture_)];
    RgbdFrame frame;
    frame.camera = intrinsics();
    const std::filesystem::path folder = rig_.recording_.folder;
    if (!capture.color_file.empty()) {
      cv::Mat bgr = cv::imread((folder / capture.color_file).string(), cv::IMREAD_COLOR), rgb;
      if (bgr.empty()) throw std::runtime_error("replay: cannot read " + capture.color_file);
      cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
      frame.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
    }
    if (!capture.depth_file.empty()) {
      cv::Mat depth = cv::imread((folder / capture.depth_file).string(), cv::IMREAD_UNCHANGED);
      if (depth.empty() || depth.type() != CV_16UC1) {
        throw std::runtime_error("replay: " + capture.depth_file + " is not a 16-bit depth image");
      }
      frame.depth_mm.assign(depth.ptr<std::uint16_t>(), depth.ptr<std::uint16_t>() + depth.total());
    }
    frame.timestamp_s = capture.id;
    return frame;
  }

 private:
  ReplayRig& rig_;
};

ReplayRig::ReplayRig(dataset::Dataset recording) : recording_(std::move(recording)) {
  for (const std::string& name : recording_.arms) {
    arms_[name] = std::make_unique<ReplayArm>(*this, name, name == "ECM" ? 4 : 6);
  }
  if (!arms_.count("ECM") && !recording_.captures.empty()) {
    arms_["ECM"] = std::make_unique<ReplayArm>(*this, "ECM", 4);
  }
  camera_ = std::make_unique<ReplayCamera>(*this);
}

ReplayRig::~ReplayRig() = default;

std::vector<std::string> ReplayRig::arm_names() const {
  std::vector<std::string> names;
  for (const auto& [name, arm] : arms_) names.push_back(name);
  return names;
}

Arm& ReplayRig::arm(std::string_view name) {
  const auto found = arms_.find(std::string(name));
  if (found == arms_.end()) {
    throw std::invalid_argument("the recording has no arm '" + std::string(name) + "'");
  }
  return *found->second;
}

Camera& ReplayRig::camera() { return *camera_; }

void ReplayOperator::PlaceTip(Arm& arm, const TouchTarget& target) {
  auto& replay_arm = dynamic_cast<ReplayRig::ReplayArm&>(rig_.arm(arm.name()));
  for (const dataset::Touch& touch : rig_.recording_.touches) {
    if (touch.arm == arm.name() && touch.dot == target.dot) {
      replay_arm.touch_ = &touch;
      return;
    }
  }
  throw std::out_of_range("replay: the recording has no touch of " + arm.name() + " on " +
                          target.label());
}

}  // namespace rigidcal::rig
