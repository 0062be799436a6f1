#pragma once
// numpy <-> C++ helpers shared by the binding files: strict dtype and shape
// checks with messages that name the argument, and arrays that own memory.
#include <glm/mat4x4.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace assm::python {

namespace py = pybind11;

// Checks dtype T and shape; -1 in `shape` matches any size. Returns a
// C-contiguous view (a copy only if the input was not contiguous).
template <class T>
py::array_t<T, py::array::c_style> checked(const py::handle& obj, const char* name,
                                           std::initializer_list<py::ssize_t> shape) {
  if (!py::isinstance<py::array>(obj))
    throw py::type_error(std::string(name) + " must be a numpy array");
  auto a = py::reinterpret_borrow<py::array>(obj);
  if (!a.dtype().is(py::dtype::of<T>()))
    throw py::type_error(std::string(name) + " must have dtype " +
                         std::string(py::str(py::dtype::of<T>())) + ", got " +
                         std::string(py::str(a.dtype())));
  std::string want = "(";
  bool ok = a.ndim() == py::ssize_t(shape.size());
  size_t i = 0;
  for (py::ssize_t s : shape) {
    want += (s < 0 ? std::string(i == 0 ? "N" : "K") : std::to_string(s)) + (i + 1 < shape.size() ? ", " : "");
    if (ok && s >= 0 && a.shape(py::ssize_t(i)) != s) ok = false;
    ++i;
  }
  want += ")";
  if (!ok) {
    std::string got = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) got += std::to_string(a.shape(d)) + (d + 1 < a.ndim() ? ", " : "");
    throw py::value_error(std::string(name) + " must have shape " + want + ", got " + got + ")");
  }
  return py::array_t<T, py::array::c_style>::ensure(a);
}

// A 4x4 float32 or float64 row-major matrix (numpy / Blender convention).
glm::mat4 to_mat4(const py::handle& obj, const char* name);

// Moves `data` into a numpy array of the given shape without copying.
py::array_t<float> to_numpy(std::vector<float>&& data, std::vector<py::ssize_t> shape);

}  // namespace assm::python
