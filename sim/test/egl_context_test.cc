#include "sim/egl_context.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace rigidcal::sim {
namespace {

TEST(EglContextTest, AutoFindsAHeadlessContext) {
  // CI has no GPU: Mesa's surfaceless platform (llvmpipe) must work there; with a GPU, the device.
  const std::unique_ptr<EglContext> context = EglContext::Create();
  EXPECT_NE(context->platform(), EglPlatform::kAuto);
  EXPECT_FALSE(context->description().empty());
  EXPECT_NO_THROW(context->MakeCurrent());
}

TEST(EglContextTest, AnUnknownForcedPlatformIsAClearError) {
  setenv("RIGIDCAL_EGL_PLATFORM", "wayland", 1);
  try {
    EglContext::Create();
    FAIL() << "an unknown platform was accepted";
  } catch (const EglError& e) {
    EXPECT_NE(std::string(e.what()).find("wayland"), std::string::npos) << e.what();
  }
  unsetenv("RIGIDCAL_EGL_PLATFORM");
}

}  // namespace
}  // namespace rigidcal::sim
