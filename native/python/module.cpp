// adaptive_ssm._native: the native core, drivable from plain Python + numpy.
// The build names the module (ASSM_MODULE_NAME: _native, or _native_v3 and
// _native_v4 for the newer x86-64 levels, CMakeLists.txt) and its level.
#include "python/arrays.h"

#include <cmath>

namespace assm::python {

void bind_scene(py::module_& m);
void bind_context(py::module_& m);
void bind_settings(py::module_& m);

glm::mat4 to_mat4(const py::handle& obj, const char* name) {
  py::array a = py::array::ensure(obj);
  if (!a) throw py::type_error(std::string(name) + " must be a 4x4 numpy array");
  if (a.dtype().is(py::dtype::of<double>())) a = a.attr("astype")(py::dtype::of<float>());
  auto f = checked<float>(a, name, {4, 4});
  glm::mat4 out;
  const auto v = f.unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[c][r] = v(r, c);
  return out;
}

py::array_t<float> to_numpy(std::vector<float>&& data, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<float>(std::move(data));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t stride = sizeof(float);
  for (size_t i = shape.size(); i-- > 0;) {
    strides[i] = stride;
    stride *= shape[i];
  }
  return py::array_t<float>(shape, strides, owned->data(), free_when_done);
}

}  // namespace assm::python

PYBIND11_MODULE(ASSM_MODULE_NAME, m) {
  m.doc() = "Native core of the Adaptive Soft Shadows engine (Guennebaud et al., EG 2007)";
  m.attr("cpu_level") = ASSM_CPU_LEVEL_NAME;  // the x86-64 level this build's code needs
  assm::python::bind_scene(m);
  assm::python::bind_context(m);
  assm::python::bind_settings(m);
}
