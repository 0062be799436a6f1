// Context: the render thread with its EGL context, and the render call.
#include "python/arrays.h"
#include "render/device.h"

#include <pybind11/stl.h>

#include <memory>

namespace assm::python {
namespace {

class Context {
 public:
  Context(const std::string& platform, bool debug) {
    gl::ContextOptions o;
    o.platform = gl::platform_from_string(platform);
    o.debug = debug;
    py::gil_scoped_release release;
    device_ = std::make_unique<render::Device>(o);
  }

  render::Device& device() {
    if (!device_) throw std::runtime_error("this Context was closed");
    return *device_;
  }

  void close() {
    py::gil_scoped_release release;
    device_.reset();
  }

  py::dict render(const Scene& scene, const Camera& camera, const std::string& method,
                  int shadow_map_size, float bias, bool depth, bool normal, float contour_t,
                  const std::string& integral, int light_samples, float kernel_threshold,
                  float blend_width, bool debug) {
    render::RenderSettings s;
    s.method = render::method_from_string(method);
    s.contour_t = contour_t;
    s.integral = render::integral_from_string(integral);
    s.light_samples = light_samples;
    s.kernel_threshold = kernel_threshold;
    s.blend_width = blend_width;
    s.want_debug = debug;
    s.shadow_map_size = shadow_map_size;
    s.bias_scale = bias;
    s.want_depth = depth;
    s.want_normal = normal;
    render::RenderResult r;
    {
      py::gil_scoped_release release;  // the render thread works; we wait
      r = device().render(scene, camera, s);
    }
    for (const std::string& w : r.warnings)
      if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) < 0) throw py::error_already_set();
    const py::ssize_t h = r.height, w = r.width;
    py::dict out;
    out["combined"] = to_numpy(std::move(r.combined), {h, w, 4});
    out["visibility"] = to_numpy(std::move(r.visibility), {h, w});
    if (depth) out["depth"] = to_numpy(std::move(r.depth), {h, w});
    if (normal) out["normal"] = to_numpy(std::move(r.normal), {h, w, 3});
    if (debug) out["debug"] = to_numpy(std::move(r.debug), {h, w, 4});
    py::dict stats;
    stats["gpu_ms"] = r.gpu_ms;
    stats["stage_ms"] = r.stage_ms;
    stats["counters"] = r.counters;
    stats["warnings"] = r.warnings;
    stats["settings"] = py::dict(py::arg("method") = method, py::arg("shadow_map_size") = shadow_map_size,
                                 py::arg("bias") = bias, py::arg("contour_t") = contour_t,
                                 py::arg("integral") = integral, py::arg("light_samples") = light_samples,
                                 py::arg("kernel_threshold") = kernel_threshold,
                                 py::arg("blend_width") = blend_width,
                                 py::arg("width") = r.width, py::arg("height") = r.height);
    out["stats"] = stats;
    return out;
  }

 private:
  std::unique_ptr<render::Device> device_;
};

}  // namespace

void bind_context(py::module_& m) {
  py::class_<Context>(m, "Context",
                      "An OpenGL 4.5 context on its own native render thread. platform: 'auto' "
                      "(a hardware EGL device, else Mesa surfaceless; ASSM_EGL_PLATFORM overrides), "
                      "'device' or 'surfaceless'. debug: KHR_debug output, see debug_messages().")
      .def(py::init<const std::string&, bool>(), py::arg("platform") = "auto", py::arg("debug") = false)
      .def("render", &Context::render, py::arg("scene"), py::arg("camera"), py::arg("method") = "HARD",
           py::arg("shadow_map_size") = 2048, py::arg("bias") = 1.0f, py::arg("depth") = false,
           py::arg("normal") = false, py::arg("contour_t") = 0.0f, py::arg("integral") = "WEIGHTED",
           py::arg("light_samples") = 1024, py::arg("kernel_threshold") = 32.0f,
           py::arg("blend_width") = 0.05f, py::arg("debug") = false,
           "Renders the scene. method: NONE, HARD, SSM (the paper's sections 3-4), GBP06, PCSS or "
           "REFERENCE (light_samples hard shadow maps) or ADAPTIVE (SSM with section 5.1's light-space "
           "multi-resolution: kernel_threshold tk, blend_width beta); integral: WEIGHTED (irradiance) or AREA; "
           "contour_t in [-1, 1] (section 4.1). Returns a dict of numpy arrays (row 0 at the top): 'combined' "
           "(H, W, 4) float32, 'visibility' (H, W), on request 'depth' (H, W) and 'normal' "
           "(H, W, 3); and 'stats': per-stage milliseconds from GPU timer queries ('gpu_ms') and as wall time up to glFinish ('stage_ms'; the one to read on llvmpipe), counters, warnings and settings.")
      .def("close", &Context::close, "Stops the render thread and frees every GL object.")
      .def("debug_messages", [](Context& c) { return c.device().take_debug_messages(); },
           "KHR_debug messages (all but notifications) since the last call.")
      .def_property_readonly("platform", [](Context& c) { return c.device().info().platform; })
      .def_property_readonly("gl_renderer", [](Context& c) { return c.device().info().renderer; })
      .def_property_readonly("gl_version", [](Context& c) { return c.device().info().version; })
      .def_property_readonly("debug", [](Context& c) { return c.device().info().debug; });
}

}  // namespace assm::python
