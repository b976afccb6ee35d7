#pragma once
// A test fixture for MuJoCo: builds small models from inline XML, and fails the test on any MuJoCo
// warning (the handlers of sim/mujoco_support.h turn warnings into exceptions; this also checks the
// warning counters MuJoCo keeps in mjData).

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "sim/egl_context.h"
#include "sim/mujoco_support.h"

namespace rigidcal::sim::testing {

class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override { InstallMujocoHandlers(); }
  void TearDown() override {
    if (data_) {
      EXPECT_NO_THROW(ThrowOnDataWarnings(*data_)) << "MuJoCo recorded a warning during the test";
    }
  }
  /// Compiles `xml` (and keeps it with its data for the test); mj_forward is run once.
  const mjModel& Load(const std::string& xml);
  mjData& data() { return *data_; }
  /// One EGL context shared by every test of the process.
  static std::shared_ptr<EglContext> Context();

 private:
  ModelPtr model_;
  DataPtr data_;
};

}  // namespace rigidcal::sim::testing
