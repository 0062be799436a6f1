// Context: the render thread with its EGL context, and the render call.
#include "python/arrays.h"
#include "render/device.h"

#include <pybind11/stl.h>

#include <chrono>
#include <future>
#include <limits>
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
    if (pending_.valid()) pending_.wait();  // the frame in flight finishes first
    pending_ = {};
    device_.reset();
  }

  // An integer setting: a Python int too large for C++'s int is out of
  // range (ValueError), not of the wrong type.
  static int int_setting(const std::string& key, const py::handle& value) {
    if (!py::isinstance<py::int_>(value)) throw py::cast_error("not an int");
    const py::int_ v = py::reinterpret_borrow<py::int_>(value);
    if (v > py::int_(std::numeric_limits<int>::max()) || v < py::int_(std::numeric_limits<int>::min()))
      throw py::value_error("render(): setting '" + key + "' is out of range (" + std::string(py::str(py::handle(v))) + ")");
    return v.cast<int>();
  }

  // Keyword settings of render(): each one a RenderSettings field.
  static render::RenderSettings parse_settings(const py::kwargs& kw, std::string& method, std::string& integral,
                                               std::string& device) {
    render::RenderSettings s;
    method = "ADAPTIVE";
    integral = "WEIGHTED";
    device = "AUTO";
    for (const auto& [key_obj, value] : kw) {
      const std::string key = py::cast<std::string>(key_obj);
      try {
        if (key == "method") method = py::cast<std::string>(value);
        else if (key == "integral") integral = py::cast<std::string>(value);
        else if (key == "shadow_map_size") s.shadow_map_size = int_setting(key, value);
        else if (key == "bias") s.bias_scale = py::cast<float>(value);
        else if (key == "depth") s.want_depth = py::cast<bool>(value);
        else if (key == "normal") s.want_normal = py::cast<bool>(value);
        else if (key == "debug") s.want_debug = py::cast<bool>(value);
        else if (key == "position") s.want_position = py::cast<bool>(value);
        else if (key == "contour_t") s.contour_t = py::cast<float>(value);
        else if (key == "light_samples") s.light_samples = int_setting(key, value);
        else if (key == "kernel_threshold") s.kernel_threshold = py::cast<float>(value);
        else if (key == "blend_width") s.blend_width = py::cast<float>(value);
        else if (key == "light_adaptive") s.light_adaptive = py::cast<bool>(value);
        else if (key == "screen_adaptive") s.screen_adaptive = py::cast<bool>(value);
        else if (key == "s_min") s.s_min = py::cast<float>(value);
        else if (key == "pattern_size") s.pattern_size = int_setting(key, value);
        else if (key == "fit_to_view") s.fit_to_view = py::cast<bool>(value);
        else if (key == "light_split") s.light_split = int_setting(key, value);
        else if (key == "device") device = py::cast<std::string>(value);
        else if (key == "threads") s.threads = int_setting(key, value);
        else if (key == "stage_times") s.stage_times = py::cast<bool>(value);
        else throw py::type_error("render() got an unknown setting '" + key + "'");
      } catch (const py::cast_error&) {
        throw py::type_error("render(): setting '" + key + "' has the wrong type (" +
                             py::cast<std::string>(py::str(value.get_type().attr("__name__"))) + ")");
      }
    }
    s.method = render::method_from_string(method);
    s.integral = render::integral_from_string(integral);
    s.device = render::backend_from_string(device);
    return s;
  }

  py::dict render(const Scene& scene, const Camera& camera, const py::kwargs& kw) {
    Job job;
    job.settings = parse_settings(kw, job.method, job.integral, job.device);
    // A snapshot taken under the GIL (meshes are shared, immutable): another
    // Python thread may edit the scene while this frame renders.
    const Scene snapshot = scene;
    render::RenderResult r;
    {
      py::gil_scoped_release release;  // the render thread works; we wait
      r = device().render(snapshot, camera, job.settings);
    }
    return to_dict(std::move(r), job);
  }

  // The viewport's asynchronous frame: queues a snapshot of the scene and
  // returns; poll() hands back the finished frame (as render() does) or None.
  void submit(const Scene& scene, const Camera& camera, const py::kwargs& kw) {
    if (pending_.valid()) throw std::runtime_error("a frame is already being rendered: poll() it first");
    Job job;
    job.settings = parse_settings(kw, job.method, job.integral, job.device);
    validate(camera);
    py::gil_scoped_release release;
    pending_ = device().render_async(scene, camera, job.settings);
    pending_job_ = job;
  }

  bool busy() const { return pending_.valid(); }
  // Whether the submitted frame has finished (poll() would return it).
  bool ready() const {
    return pending_.valid() && pending_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  }

  // From any Python thread: the frame in flight (render() on another
  // thread, or the submitted one) stops and raises Cancelled.
  void cancel() {
    if (device_) device_->cancel();
  }
  double progress() const { return device_ ? device_->progress() : 0.0; }

  py::object poll(double timeout_s) {
    if (!pending_.valid()) return py::none();
    {
      py::gil_scoped_release release;
      if (pending_.wait_for(std::chrono::duration<double>(std::max(timeout_s, 0.0))) != std::future_status::ready)
        return py::none();
    }
    render::RenderResult r = [&] {
      auto f = std::move(pending_);
      return f.get();  // rethrows the render's error
    }();
    return to_dict(std::move(r), pending_job_);
  }

 private:
  struct Job {
    render::RenderSettings settings;
    std::string method, integral, device;
  };

  static py::dict to_dict(render::RenderResult&& r, const Job& job) {
    const render::RenderSettings& s = job.settings;
    for (const std::string& w : r.warnings)
      if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) < 0) throw py::error_already_set();
    const py::ssize_t h = r.height, w = r.width;
    py::dict out;
    out["combined"] = to_numpy(std::move(r.combined), {h, w, 4});
    out["visibility"] = to_numpy(std::move(r.visibility), {h, w});
    if (s.want_depth) out["depth"] = to_numpy(std::move(r.depth), {h, w});
    if (s.want_normal) out["normal"] = to_numpy(std::move(r.normal), {h, w, 3});
    if (s.want_debug) out["debug"] = to_numpy(std::move(r.debug), {h, w, 4});
    if (s.want_position) out["position"] = to_numpy(std::move(r.position), {h, w, 3});
    py::list lights;
    for (auto& v : r.light_visibility) lights.append(to_numpy(std::move(v), {h, w}));
    out["light_visibility"] = lights;
    out["light_names"] = r.light_names;
    py::dict stats;
    stats["gpu_ms"] = r.gpu_ms;
    stats["stage_ms"] = r.stage_ms;
    stats["counters"] = r.counters;
    stats["warnings"] = r.warnings;
    stats["backend"] = render::to_string(r.backend);
    stats["settings"] = py::dict(
        py::arg("method") = job.method, py::arg("shadow_map_size") = s.shadow_map_size,
        py::arg("bias") = s.bias_scale, py::arg("contour_t") = s.contour_t, py::arg("integral") = job.integral,
        py::arg("light_samples") = s.light_samples, py::arg("kernel_threshold") = s.kernel_threshold,
        py::arg("blend_width") = s.blend_width, py::arg("light_adaptive") = s.light_adaptive,
        py::arg("screen_adaptive") = s.screen_adaptive, py::arg("s_min") = s.s_min,
        py::arg("pattern_size") = s.pattern_size, py::arg("fit_to_view") = s.fit_to_view,
        py::arg("light_split") = s.light_split, py::arg("device") = job.device, py::arg("threads") = s.threads,
        py::arg("width") = r.width, py::arg("height") = r.height);
    out["stats"] = stats;
    return out;
  }

  std::future<render::RenderResult> pending_;
  Job pending_job_;
  std::unique_ptr<render::Device> device_;
};

}  // namespace

void bind_context(py::module_& m) {
  // A cancelled frame raises this (a RuntimeError), and writes nothing.
  py::register_exception<Cancelled>(m, "Cancelled", PyExc_RuntimeError);
  py::class_<Context>(m, "Context",
                      "An OpenGL 4.5 context on its own native render thread. platform: 'auto' "
                      "(a hardware EGL device, else Mesa surfaceless; ASSM_EGL_PLATFORM overrides), "
                      "'device' or 'surfaceless'. debug: KHR_debug output, see debug_messages().")
      .def(py::init<const std::string&, bool>(), py::arg("platform") = "auto", py::arg("debug") = false)
      .def("render", &Context::render, py::arg("scene"), py::arg("camera"),
           "render(scene, camera, **settings). Settings (keywords): method NONE, HARD, SSM (the paper's "
           "sections 3-4), GBP06, PCSS, REFERENCE (light_samples hard shadow maps) or ADAPTIVE (the default: "
           "SSM with section 5's multi-resolution); shadow_map_size (2048), bias (1.0 texel), integral WEIGHTED "
           "(irradiance) or AREA, contour_t in [-1, 1] (section 4.1), light_samples (1024), fit_to_view (True: "
           "each area, spot and sun map fitted to the receivers the camera sees), light_split (SSM and ADAPTIVE: "
           "square and rectangular area lights in n x n parts with a map each, 1 off, 0 automatic); ADAPTIVE: "
           "device AUTO (CPU where GL is a software rasteriser, else GPU), GPU or CPU: where the per-pixel stages run; "
           "threads (0: every core) for the CPU backend; light_adaptive (True, section 5.1) with kernel_threshold tk (32 texels) and blend_width beta (0.05), "
           "screen_adaptive (True, section 5.2) with s_min (16 pixels) and pattern_size (4: 2, 4, 8 or 16); "
           "depth, normal, position, debug (False): extra outputs. Returns a dict of numpy arrays (row 0 at the top): "
           "'combined' (H, W, 4) float32, 'visibility' (H, W), on request 'depth' (H, W), 'normal' (H, W, 3) "
           "'position' (H, W, 3, world) and 'debug' (H, W, 4: class, lambda, kernel width, computed); "
           "'light_visibility', one (H, W) array per light in 'light_names' order; and 'stats': 'backend' (GPU or CPU, "
           "the one that ran), per-stage milliseconds from GPU timer queries ('gpu_ms') and, with "
           "stage_times=True, as wall time up to glFinish ('stage_ms', which serialises GL; the one to read on "
           "llvmpipe), counters, warnings and settings.")
      .def("submit", &Context::submit, py::arg("scene"), py::arg("camera"),
           "submit(scene, camera, **settings): renders a snapshot of the scene on the render thread "
           "and returns at once (later edits to the scene do not affect it); one frame at a time.")
      .def("poll", &Context::poll, py::arg("timeout") = 0.0,
           "The submitted frame as render() returns it once finished (waiting up to timeout seconds), "
           "else None; rethrows its error.")
      .def_property_readonly("busy", &Context::busy, "Whether a submitted frame has not been polled yet.")
      .def_property_readonly("ready", &Context::ready,
                             "Whether the submitted frame has finished, so that poll() returns it at once.")
      .def("cancel", &Context::cancel,
           "Stops the frame in flight (render() from another thread, or the submitted frame) between tiles "
           "or dispatches: it raises Cancelled. Frames started later are not affected.")
      .def_property_readonly("progress", &Context::progress, "Fraction of the frame in flight done, 0 to 1.")
      .def_property_readonly("software_gl", [](Context& c) { return c.device().software_gl(); },
                             "Whether GL is a software rasteriser (llvmpipe, softpipe, swrast): device AUTO "
                             "then runs the per-pixel stages on the CPU.")
      .def("close", &Context::close, "Stops the render thread and frees every GL object.")
      .def("debug_messages", [](Context& c) { return c.device().take_debug_messages(); },
           "KHR_debug messages (all but notifications) since the last call.")
      .def_property_readonly("platform", [](Context& c) { return c.device().info().platform; })
      .def_property_readonly("gl_renderer", [](Context& c) { return c.device().info().renderer; })
      .def_property_readonly("gl_version", [](Context& c) { return c.device().info().version; })
      .def_property_readonly("workarounds", [](Context& c) { return c.device().info().workarounds; },
                             "The driver workarounds the GPU passes use here (ASSM_DISABLE_WORKAROUNDS=name,... "
                             "turns them off).")
      .def_property_readonly("debug", [](Context& c) { return c.device().info().debug; });
}

}  // namespace assm::python
