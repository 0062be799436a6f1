#pragma once
// The core's entry point: a render thread with its EGL context and the
// renderer that lives on it. Every call is handed to that thread and waits
// for it; the caller's thread never touches GL.
#include "gl/render_thread.h"
#include "render/renderer.h"

#include <future>
#include <memory>
#include <string>
#include <vector>

namespace assm::render {

struct DeviceInfo {
  std::string platform, renderer, version;
  bool debug = false;
  std::vector<std::string> workarounds;  // the driver workarounds in use
};

class Device {
 public:
  explicit Device(const gl::ContextOptions& options);  // throws if no EGL device works
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  RenderResult render(const Scene& scene, const Camera& camera, const RenderSettings& settings);
  // Renders a snapshot of the scene (Scene copies share their meshes) on the
  // render thread and returns at once: the caller keeps editing its scene.
  // Jobs run in order; the destructor finishes them first.
  std::future<RenderResult> render_async(Scene scene, Camera camera, RenderSettings settings);
  DeviceInfo info() const;
  // Cancels every frame started or queued before the call (from any
  // thread): render() and the futures of render_async() throw Cancelled.
  void cancel() { control_.cancel(); }
  // Fraction of the frame in flight done.
  double progress() const { return control_.progress(); }
  // Whether AUTO runs the CPU backend here (a software GL rasteriser).
  bool software_gl() const;
  // KHR_debug messages since the last call (debug contexts only).
  std::vector<std::string> take_debug_messages();

 private:
  gl::RenderThread thread_;
  std::unique_ptr<Renderer> renderer_;
  FrameControl control_;
};

}  // namespace assm::render
