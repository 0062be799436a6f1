#pragma once
// A headless OpenGL 4.5 core context through EGL. Platform choice: an EGL
// device with a hardware driver (EGL_PLATFORM_DEVICE_EXT) when there is one,
// else Mesa surfaceless (EGL_PLATFORM_SURFACELESS_MESA; llvmpipe without a
// GPU). EGL_DEFAULT_DISPLAY is never used: it falls back to X11 and fails
// without a display. ASSM_EGL_PLATFORM=device|surfaceless forces a choice.
//
// Created, made current and destroyed on the render thread only.
#include <epoxy/egl.h>

#include <mutex>
#include <string>
#include <vector>

namespace assm::gl {

enum class Platform { Auto, Device, Surfaceless };

Platform platform_from_string(const std::string& s);  // "auto", "device", "surfaceless"

struct ContextOptions {
  Platform platform = Platform::Auto;  // Auto reads ASSM_EGL_PLATFORM first
  bool debug = false;                  // KHR_debug output collected in DebugLog
  // A software rasteriser's threads (Mesa llvmpipe's LP_NUM_THREADS; 0: its
  // default, every core). Mesa reads it once, when EGL starts the process's
  // display: the process's first EglContext sets it, unless the environment
  // already does, and later contexts share that display's count.
  int software_threads = 0;
};

// The software rasteriser threads of this process's EGL display: the
// environment's LP_NUM_THREADS or what the first EglContext set, 0 for the
// driver's default, -1 before any EglContext.
int software_rasterizer_threads();

// Messages from the KHR_debug callback (every type but notifications).
class DebugLog {
 public:
  void push(std::string message);
  std::vector<std::string> take();

 private:
  std::mutex mutex_;
  std::vector<std::string> messages_;
};

class EglContext {
 public:
  // Throws std::runtime_error naming every platform and device tried.
  EglContext(const ContextOptions& options, DebugLog* log);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  const std::string& platform_name() const { return platform_name_; }
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }
  bool debug() const { return debug_; }

 private:
  bool try_display(EGLDisplay display, const std::string& name, bool debug, std::string& errors);
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string platform_name_, renderer_, version_;
  bool debug_ = false;
};

}  // namespace assm::gl
