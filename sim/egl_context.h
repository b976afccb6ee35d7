#pragma once
// A headless OpenGL context through EGL (../shared/facts.md, "MuJoCo 2.2.2"): the EGL device
// platform where a GPU exists, Mesa's surfaceless platform (llvmpipe) on machines without one, and
// a clear error where neither works. The context has no surface: MuJoCo renders into its own
// offscreen framebuffer.

#include <memory>
#include <stdexcept>
#include <string>

namespace rigidcal::sim {

/// No EGL platform gave an OpenGL context; what() says what each attempt reported.
class EglError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class EglPlatform {
  kAuto,    ///< A GPU through the device platform if there is one, else Mesa surfaceless.
  kDevice,  ///< EGL_EXT_platform_device on a hardware device (EGL_MESA_device_software skipped).
  kSurfacelessMesa,  ///< EGL_MESA_platform_surfaceless (llvmpipe without a GPU).
};

class EglContext {
 public:
  /// Creates an OpenGL context and makes it current on this thread. With kAuto, the environment
  /// variable RIGIDCAL_EGL_PLATFORM ("device" or "surfaceless") overrides the choice. Throws
  /// EglError.
  static std::unique_ptr<EglContext> Create(EglPlatform platform = EglPlatform::kAuto);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes the context current on the calling thread again. Throws EglError.
  void MakeCurrent() const;
  EglPlatform platform() const { return platform_; }
  /// "device" or "surfaceless", and GL_RENDERER's text (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string description() const;

 private:
  EglContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  EglPlatform platform_ = EglPlatform::kAuto;
  std::string renderer_;
};

}  // namespace rigidcal::sim
