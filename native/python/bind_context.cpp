// Context: the render thread with its EGL context, and the render call.
#include "gl/egl_context.h"
#include "python/arrays.h"
#include "python/settings.h"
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
  Context(const std::string& platform, bool debug, int threads) {
    if (threads < 0)
      throw py::value_error("Context(): threads must be 0 (every core) or more, not " + std::to_string(threads));
    gl::ContextOptions o;
    o.platform = gl::platform_from_string(platform);
    o.debug = debug;
    o.software_threads = threads;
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

  // One keyword's value into its RenderSettings field, by the field's type.
  static void assign(bool& field, const py::handle& value, const render::SettingInfo&) {
    field = py::cast<bool>(value);
  }
  static void assign(float& field, const py::handle& value, const render::SettingInfo&) {
    field = py::cast<float>(value);
  }
  // A Python int too large for C++'s int is out of range (ValueError), not
  // of the wrong type.
  static void assign(int& field, const py::handle& value, const render::SettingInfo& info) {
    if (!py::isinstance<py::int_>(value)) throw py::cast_error("not an int");
    const py::int_ v = py::reinterpret_borrow<py::int_>(value);
    if (v > py::int_(std::numeric_limits<int>::max()) || v < py::int_(std::numeric_limits<int>::min()))
      throw py::value_error("render(): setting '" + std::string(info.name) + "' is out of range (" +
                            std::string(py::str(py::handle(v))) + ")");
    field = v.cast<int>();
  }
  template <class E>
    requires std::is_enum_v<E>
  static void assign(E& field, const py::handle& value, const render::SettingInfo& info) {
    const std::string name = py::cast<std::string>(value);
    try {
      field = E(render::item_value(info, name));
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
  }

  // render()'s keywords: each one a setting of render/settings.def.
  static render::RenderSettings parse_settings(const py::kwargs& kw) {
    render::RenderSettings s;
    for (const auto& [key_obj, value] : kw) {
      const std::string key = py::cast<std::string>(key_obj);
      bool known = false;
      try {
        render::for_each_setting(s, [&](auto& field, const render::SettingInfo& info) {
          if (known || info.name != key) return;
          known = true;
          assign(field, value, info);
        });
      } catch (const py::cast_error&) {
        throw py::type_error("render(): setting '" + key + "' has the wrong type (" +
                             py::cast<std::string>(py::str(value.get_type().attr("__name__"))) + ")");
      }
      if (!known) throw py::type_error("render() got an unknown setting '" + key + "'");
    }
    return s;
  }

  py::dict render(const Scene& scene, const Camera& camera, const py::kwargs& kw) {
    Job job;
    job.settings = parse_settings(kw);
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
    job.settings = parse_settings(kw);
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
    stats["raster_backend"] = render::to_string(r.raster_backend);
    stats["cpu_level"] = ASSM_CPU_LEVEL_NAME;  // the module's build (x86-64, x86-64-v3 or x86-64-v4)
    stats["software_gl_threads"] = gl::software_rasterizer_threads();
    py::dict settings = settings_dict(s);
    settings["width"] = r.width;
    settings["height"] = r.height;
    stats["settings"] = settings;
    out["stats"] = stats;
    return out;
  }

  std::future<render::RenderResult> pending_;
  Job pending_job_;
  std::unique_ptr<render::Device> device_;
};

}  // namespace

namespace {
const std::string& render_doc() {
  static const std::string doc =
      "render(scene, camera, **settings). Settings (keywords; settings_schema() lists them):\n" + settings_doc() +
      "Returns a dict of numpy arrays (row 0 at the top; at the bottom with bottom_up=True): "
      "'combined' (H, W, 4) float32, 'visibility' (H, W), "
      "on request 'depth' (H, W), 'normal' (H, W, 3), 'position' (H, W, 3, world) and 'debug' (H, W, 4: class, "
      "lambda, kernel width, computed); 'light_visibility', one (H, W) array per light in 'light_names' order; "
      "and 'stats': 'backend' (GPU or CPU, the one that ran), 'raster_backend' (where the G-buffer and the "
      "shadow maps were rasterised), per-stage milliseconds from GPU timer queries "
      "('gpu_ms') and, with stage_times=True, as wall time up to glFinish ('stage_ms', which serialises GL; "
      "the one to read on llvmpipe), counters, warnings and settings.";
  return doc;
}
}  // namespace

void bind_context(py::module_& m) {
  // A cancelled frame raises this (a RuntimeError), and writes nothing.
  py::register_exception<Cancelled>(m, "Cancelled", PyExc_RuntimeError);
  py::class_<Context>(m, "Context",
                      "An OpenGL 4.5 context on its own native render thread. platform: 'auto' "
                      "(a hardware EGL device, else Mesa surfaceless; ASSM_EGL_PLATFORM overrides), "
                      "'device' or 'surfaceless'. debug: KHR_debug output, see debug_messages(). threads: a "
                      "software GL's rasterizer threads (Mesa llvmpipe's LP_NUM_THREADS), 0 its default (every "
                      "core); Mesa reads it once per process, so the process's first Context sets it, unless "
                      "LP_NUM_THREADS is set already (see software_gl_threads).")
      .def(py::init<const std::string&, bool, int>(), py::arg("platform") = "auto", py::arg("debug") = false,
           py::arg("threads") = 0)
      .def("render", &Context::render, py::arg("scene"), py::arg("camera"), render_doc().c_str())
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
      .def_property_readonly_static(
          "software_gl_threads", [](const py::object&) { return gl::software_rasterizer_threads(); },
          "The software GL rasterizer threads of this process (LP_NUM_THREADS as the first Context found or "
          "set it; 0 the driver's default, every core; -1 before any Context).")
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
