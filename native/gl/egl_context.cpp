#include "gl/egl_context.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <utility>

namespace assm::gl {
namespace {

// GL and EGL codes as their headers spell them: 0x followed by hex digits.
std::string hex(unsigned v) {
  char s[16];
  std::snprintf(s, sizeof(s), "0x%04X", v);
  return s;
}

void GLAPIENTRY on_debug_message(GLenum source, GLenum type, GLuint id, GLenum severity,
                                 GLsizei length, const GLchar* message, const void* user) {
  (void)source;
  (void)length;
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
  auto* log = static_cast<DebugLog*>(const_cast<void*>(user));
  log->push("GL debug (type " + hex(unsigned(type)) + ", id " + std::to_string(id) +
            "): " + message);
}

std::string egl_error_name() {
  return "EGL error " + hex(unsigned(eglGetError()));
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// Mesa's llvmpipe sizes its rasterizer thread pools by LP_NUM_THREADS,
// read when EGL initialises a display (once per process: later contexts
// share it). Set for that moment only, so that the rest of the process
// (Blender's own GL included) keeps its environment; the user's own
// setting wins.
class SoftwareThreadsScope {
 public:
  explicit SoftwareThreadsScope(int threads) {
    if (const char* user = std::getenv("LP_NUM_THREADS")) {
      applied_ = std::max(0, std::atoi(user));
      return;
    }
    if (threads > 0) {
      setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
      set_ = true;
      applied_ = threads;
    }
  }
  ~SoftwareThreadsScope() {
    if (set_) unsetenv("LP_NUM_THREADS");
  }
  SoftwareThreadsScope(const SoftwareThreadsScope&) = delete;
  SoftwareThreadsScope& operator=(const SoftwareThreadsScope&) = delete;
  int applied() const { return applied_; }

 private:
  bool set_ = false;
  int applied_ = 0;
};

std::mutex g_display_mutex;     // the process's first display initialisation
int g_software_threads = -1;    // what it applied; -1 before it

}  // namespace

int software_rasterizer_threads() {
  std::lock_guard lock(g_display_mutex);
  return g_software_threads;
}

Platform platform_from_string(const std::string& s) {
  if (s.empty() || s == "auto") return Platform::Auto;
  if (s == "device") return Platform::Device;
  if (s == "surfaceless") return Platform::Surfaceless;
  throw std::invalid_argument("unknown EGL platform '" + s + "' (auto, device or surfaceless)");
}

void DebugLog::push(std::string message) {
  std::lock_guard lock(mutex_);
  messages_.push_back(std::move(message));
}

std::vector<std::string> DebugLog::take() {
  std::lock_guard lock(mutex_);
  return std::exchange(messages_, {});
}

bool EglContext::try_display(EGLDisplay display, const std::string& name, bool debug,
                             std::string& errors) {
  if (display == EGL_NO_DISPLAY) {
    errors += "  " + name + ": no display (" + egl_error_name() + ")\n";
    return false;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    errors += "  " + name + ": eglInitialize failed (" + egl_error_name() + ")\n";
    return false;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    errors += "  " + name + ": no desktop OpenGL API\n";
    return false;
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
  const char* exts = eglQueryString(display, EGL_EXTENSIONS);
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(exts, "EGL_KHR_no_config_context")) {
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count == 0) {
      errors += "  " + name + ": no OpenGL config\n";
        return false;
    }
  }
  EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
  if (ctx == EGL_NO_CONTEXT) {
    errors += "  " + name + ": no OpenGL 4.5 core context (" + egl_error_name() + ")\n";
    return false;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    errors += "  " + name + ": cannot make the context current without a surface (" +
              egl_error_name() + ")\n";
    eglDestroyContext(display, ctx);
    return false;
  }
  display_ = display;
  context_ = ctx;
  platform_name_ = name;
  return true;
}

EglContext::EglContext(const ContextOptions& options, DebugLog* log) {
  Platform platform = options.platform;
  if (platform == Platform::Auto) {
    const char* env = std::getenv("ASSM_EGL_PLATFORM");
    platform = platform_from_string(env ? env : "auto");
  }
  std::lock_guard display_lock(g_display_mutex);
  std::optional<SoftwareThreadsScope> threads;
  if (g_software_threads < 0) threads.emplace(options.software_threads);
  std::string errors;
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_platform_base"))
    throw std::runtime_error("EGL has no EGL_EXT_platform_base: cannot pick a headless platform");

  bool ok = false;
  if (platform != Platform::Surfaceless) {
    if (has_extension(client, "EGL_EXT_device_enumeration") &&
        has_extension(client, "EGL_EXT_platform_device")) {
      EGLDeviceEXT devices[16];
      EGLint count = 0;
      eglQueryDevicesEXT(16, devices, &count);
      for (EGLint i = 0; i < count && !ok; ++i) {
        const char* dev_exts = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
        const bool hardware = !has_extension(dev_exts, "EGL_MESA_device_software") &&
                              (has_extension(dev_exts, "EGL_EXT_device_drm") ||
                               has_extension(dev_exts, "EGL_NV_device_cuda"));
        const std::string name = "EGL device " + std::to_string(i);
        if (!hardware) {
          errors += "  " + name + ": software device, skipped\n";
          continue;
        }
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        ok = try_display(d, name, options.debug, errors);
      }
      if (count == 0) errors += "  EGL_PLATFORM_DEVICE_EXT: no devices\n";
    } else {
      errors += "  EGL_PLATFORM_DEVICE_EXT: not supported by this EGL\n";
    }
  }
  if (!ok && platform != Platform::Device) {
    if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
      EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                              nullptr);
      ok = try_display(d, "EGL_PLATFORM_SURFACELESS_MESA", options.debug, errors);
    } else {
      errors += "  EGL_PLATFORM_SURFACELESS_MESA: not supported by this EGL\n";
    }
  }
  if (!ok) throw std::runtime_error("no usable EGL device for an OpenGL 4.5 core context; tried:\n" + errors);
  if (threads) g_software_threads = threads->applied();

  renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (options.debug && log) {
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    debug_ = (flags & GL_CONTEXT_FLAG_DEBUG_BIT) != 0;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_debug_message, log);
  }
}

EglContext::~EglContext() {
  if (display_ != EGL_NO_DISPLAY) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    // No eglTerminate: an EGL display is one per platform in the process and
    // terminating it would destroy every other Context's GL context too.
    eglReleaseThread();
  }
}

}  // namespace assm::gl
