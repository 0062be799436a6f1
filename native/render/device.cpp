#include "render/device.h"

#include "gl/program.h"
#include "render/driver_workarounds.h"

namespace assm::render {

Device::Device(const gl::ContextOptions& options) : thread_(options) {
  renderer_ = thread_.run([] {
    // The driver's workarounds go into every shader this context builds.
    const DriverWorkarounds w = driver_workarounds(reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
    gl::set_thread_defines(w.defines());
    auto r = std::make_unique<Renderer>();
    r->set_workarounds(w);
    return r;
  });
}

Device::~Device() {
  // GL objects die on the thread that owns the context.
  thread_.run([this] { renderer_.reset(); });
}

RenderResult Device::render(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  const FrameToken token(&control_);
  return thread_.run([&] { return renderer_->render(scene, camera, settings, token); });
}

std::future<RenderResult> Device::render_async(Scene scene, Camera camera, RenderSettings settings) {
  const FrameToken token(&control_);
  return thread_.submit([this, scene = std::move(scene), camera, settings, token] {
    return renderer_->render(scene, camera, settings, token);
  });
}

bool Device::software_gl() const { return renderer_->software_gl(); }

DeviceInfo Device::info() const {
  const gl::EglContext& c = thread_.context();
  return {c.platform_name(), c.renderer(), c.version(), c.debug(), renderer_->workarounds().names()};
}

std::vector<std::string> Device::take_debug_messages() { return thread_.debug_log().take(); }

}  // namespace assm::render
