#include "sim/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

namespace rigidcal::sim {
namespace {

std::string EglErrorText(EGLint code) {
  std::ostringstream text;
  text << "EGL error 0x" << std::hex << code;
  return text.str();
}

bool HasExtension(const char* extensions, const char* name) {
  if (extensions == nullptr) return false;
  const size_t length = std::strlen(name);
  for (const char* at = std::strstr(extensions, name); at != nullptr;
       at = std::strstr(at + 1, name)) {
    if ((at == extensions || at[-1] == ' ') && (at[length] == ' ' || at[length] == '\0')) {
      return true;
    }
  }
  return false;
}

struct Attempt {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::string failure;
};

// Initialises `display`, binds OpenGL and makes a surfaceless context current.
Attempt ContextOn(EGLDisplay display) {
  Attempt attempt;
  if (display == EGL_NO_DISPLAY) {
    attempt.failure = "no display (" + EglErrorText(eglGetError()) + ")";
    return attempt;
  }
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    attempt.failure = "eglInitialize failed (" + EglErrorText(eglGetError()) + ")";
    return attempt;
  }
  const EGLint config_attributes[] = {EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_ALPHA_SIZE,
                                      8,
                                      EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_DEPTH_SIZE,
                                      24,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display, config_attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
    // Any OpenGL config will do, since MuJoCo renders into its own framebuffer object. (The default
    // EGL_SURFACE_TYPE is EGL_WINDOW_BIT, which a surfaceless display does not offer: ask for
    // pbuffer configs.)
    const EGLint any_gl[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                             EGL_NONE};
    if (eglChooseConfig(display, any_gl, &config, 1, &count) != EGL_TRUE || count < 1) {
      attempt.failure = "no OpenGL config (" + EglErrorText(eglGetError()) + ")";
      eglTerminate(display);
      return attempt;
    }
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    attempt.failure = "eglBindAPI(EGL_OPENGL_API) failed (" + EglErrorText(eglGetError()) + ")";
    eglTerminate(display);
    return attempt;
  }
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) {
    attempt.failure = "eglCreateContext failed (" + EglErrorText(eglGetError()) + ")";
    eglTerminate(display);
    return attempt;
  }
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    attempt.failure =
        "eglMakeCurrent without a surface failed (" + EglErrorText(eglGetError()) + ")";
    eglDestroyContext(display, context);
    eglTerminate(display);
    return attempt;
  }
  attempt.display = display;
  attempt.context = context;
  return attempt;
}

Attempt TryDevice() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!HasExtension(client, "EGL_EXT_device_enumeration") ||
      !HasExtension(client, "EGL_EXT_platform_device")) {
    return {EGL_NO_DISPLAY, EGL_NO_CONTEXT, "EGL_EXT_device_enumeration/platform_device missing"};
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!query_devices || !query_device_string || !get_platform_display) {
    return {EGL_NO_DISPLAY, EGL_NO_CONTEXT, "device enumeration functions not found"};
  }
  EGLint count = 0;
  std::vector<EGLDeviceEXT> devices(16);
  if (query_devices(static_cast<EGLint>(devices.size()), devices.data(), &count) != EGL_TRUE) {
    return {EGL_NO_DISPLAY, EGL_NO_CONTEXT, "eglQueryDevicesEXT failed"};
  }
  std::string failures;
  for (EGLint i = 0; i < count; ++i) {
    const char* extensions = query_device_string(devices[static_cast<size_t>(i)], EGL_EXTENSIONS);
    if (HasExtension(extensions, "EGL_MESA_device_software")) continue;  // llvmpipe: not a GPU
    Attempt attempt = ContextOn(
        get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<size_t>(i)], nullptr));
    if (attempt.context != EGL_NO_CONTEXT) return attempt;
    failures += " device " + std::to_string(i) + ": " + attempt.failure + ";";
  }
  return {EGL_NO_DISPLAY, EGL_NO_CONTEXT,
          failures.empty() ? "no hardware EGL device among " + std::to_string(count) : failures};
}

Attempt TrySurfaceless() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!HasExtension(client, "EGL_MESA_platform_surfaceless")) {
    return {EGL_NO_DISPLAY, EGL_NO_CONTEXT, "EGL_MESA_platform_surfaceless missing"};
  }
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display)
    return {EGL_NO_DISPLAY, EGL_NO_CONTEXT, "eglGetPlatformDisplayEXT missing"};
  return ContextOn(
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
}

}  // namespace

std::unique_ptr<EglContext> EglContext::Create(EglPlatform platform) {
  if (platform == EglPlatform::kAuto) {
    if (const char* forced = std::getenv("RIGIDCAL_EGL_PLATFORM")) {
      if (std::strcmp(forced, "device") == 0)
        platform = EglPlatform::kDevice;
      else if (std::strcmp(forced, "surfaceless") == 0)
        platform = EglPlatform::kSurfacelessMesa;
      else
        throw EglError(std::string("RIGIDCAL_EGL_PLATFORM='") + forced +
                       "' is neither 'device' nor 'surfaceless'");
    }
  }
  std::string failures;
  auto finish = [&](Attempt attempt, EglPlatform chosen) -> std::unique_ptr<EglContext> {
    std::unique_ptr<EglContext> result(new EglContext());
    result->display_ = attempt.display;
    result->context_ = attempt.context;
    result->platform_ = chosen;
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    result->renderer_ = renderer ? renderer : "unknown renderer";
    return result;
  };
  if (platform == EglPlatform::kAuto || platform == EglPlatform::kDevice) {
    Attempt attempt = TryDevice();
    if (attempt.context != EGL_NO_CONTEXT) return finish(attempt, EglPlatform::kDevice);
    failures += "EGL device platform: " + attempt.failure + ". ";
  }
  if (platform == EglPlatform::kAuto || platform == EglPlatform::kSurfacelessMesa) {
    Attempt attempt = TrySurfaceless();
    if (attempt.context != EGL_NO_CONTEXT) return finish(attempt, EglPlatform::kSurfacelessMesa);
    failures += "Mesa surfaceless platform: " + attempt.failure + ". ";
  }
  throw EglError("no headless OpenGL context through EGL. " + failures +
                 "Install Mesa's EGL (libegl-mesa0, libgl1-mesa-dri) or a GPU driver with EGL.");
}

EglContext::~EglContext() {
  if (display_ != nullptr) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != nullptr) eglDestroyContext(display_, context_);
    // No eglTerminate: an EGL display is one per platform and process, and another context may
    // still live on it.
  }
}

void EglContext::MakeCurrent() const {
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
    throw EglError("eglMakeCurrent failed (" + EglErrorText(eglGetError()) + ")");
  }
}

std::string EglContext::description() const {
  return std::string(platform_ == EglPlatform::kDevice ? "device" : "surfaceless") + ", " +
         renderer_;
}

}  // namespace rigidcal::sim
