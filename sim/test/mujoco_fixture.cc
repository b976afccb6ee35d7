#include "sim/test/mujoco_fixture.h"

namespace rigidcal::sim::testing {

const mjModel& MujocoTest::Load(const std::string& xml) {
  model_ = LoadModelFromXml(xml);
  data_ = MakeData(*model_);
  mj_forward(model_.get(), data_.get());
  return *model_;
}

std::shared_ptr<EglContext> MujocoTest::Context() {
  static std::shared_ptr<EglContext> context = EglContext::Create();
  return context;
}

}  // namespace rigidcal::sim::testing
