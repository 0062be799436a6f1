// Scene, lights and camera over numpy arrays. Every call validates all of
// its input before it changes anything.
#include "core/scene.h"
#include "python/arrays.h"

#include <pybind11/stl.h>

#include <map>

namespace assm::python {
namespace {

Mesh mesh_from_numpy(const py::handle& positions, const py::handle& triangles,
                     const py::handle& normals, const py::handle& material_indices) {
  auto p = checked<float>(positions, "positions", {-1, 3});
  auto t = checked<uint32_t>(triangles, "triangles", {-1, 3});
  py::array_t<float, py::array::c_style> n;
  py::array_t<uint32_t, py::array::c_style> mi;
  const size_t m = size_t(t.shape(0));
  if (!normals.is_none()) n = checked<float>(normals, "normals", {py::ssize_t(m), 3, 3});
  if (!material_indices.is_none())
    mi = checked<uint32_t>(material_indices, "material_indices", {py::ssize_t(m)});
  return make_mesh({p.data(), size_t(p.size())}, {t.data(), size_t(t.size())},
                   normals.is_none() ? std::span<const float>() : std::span<const float>(n.data(), size_t(n.size())),
                   material_indices.is_none() ? std::span<const uint32_t>()
                                              : std::span<const uint32_t>(mi.data(), size_t(mi.size())));
}

LightType light_type(const std::string& s) {
  static const std::map<std::string, LightType> table = {
      {"POINT", LightType::Point}, {"SPOT", LightType::Spot}, {"SUN", LightType::Sun}, {"AREA", LightType::Area}};
  auto it = table.find(s);
  if (it == table.end()) throw py::value_error("unknown light type '" + s + "' (POINT, SPOT, SUN or AREA)");
  return it->second;
}

AreaShape area_shape(const std::string& s) {
  static const std::map<std::string, AreaShape> table = {{"SQUARE", AreaShape::Square},
                                                         {"RECTANGLE", AreaShape::Rectangle},
                                                         {"DISK", AreaShape::Disk},
                                                         {"ELLIPSE", AreaShape::Ellipse}};
  auto it = table.find(s);
  if (it == table.end())
    throw py::value_error("unknown area shape '" + s + "' (SQUARE, RECTANGLE, DISK or ELLIPSE)");
  return it->second;
}

glm::vec3 to_vec3(const py::handle& obj, const char* name) {
  auto seq = py::reinterpret_borrow<py::sequence>(obj);
  if (py::len(seq) != 3) throw py::value_error(std::string(name) + " must have 3 components");
  return {seq[0].cast<float>(), seq[1].cast<float>(), seq[2].cast<float>()};
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<Camera>(m, "Camera", "View, projection (OpenGL conventions, row-major 4x4) and resolution.")
      .def(py::init([](const py::handle& view, const py::handle& projection, int width, int height) {
             if (width <= 0 || height <= 0)
               throw py::value_error("camera resolution must be at least 1x1, got " +
                                     std::to_string(width) + "x" + std::to_string(height));
             Camera c;
             c.view = to_mat4(view, "view");
             c.projection = to_mat4(projection, "projection");
             c.width = uint32_t(width);
             c.height = uint32_t(height);
             validate(c);
             return c;
           }),
           py::arg("view"), py::arg("projection"), py::arg("width"), py::arg("height"))
      .def_readonly("width", &Camera::width)
      .def_readonly("height", &Camera::height);

  py::class_<Scene>(m, "Scene", "Meshes, instances, materials and lights to render.")
      .def(py::init<>())
      .def(
          "add_mesh",
          [](Scene& s, const py::handle& positions, const py::handle& triangles,
             const py::handle& normals, const py::handle& material_indices) {
            return s.add_mesh(mesh_from_numpy(positions, triangles, normals, material_indices));
          },
          py::arg("positions"), py::arg("triangles"), py::arg("normals") = py::none(),
          py::arg("material_indices") = py::none(),
          "positions float32 (N, 3); triangles uint32 (M, 3); normals float32 (M, 3, 3) per "
          "corner or None (flat); material_indices uint32 (M,) or None. Returns the mesh id.")
      .def(
          "update_mesh",
          [](Scene& s, uint32_t id, const py::handle& positions, const py::handle& triangles,
             const py::handle& normals, const py::handle& material_indices) {
            s.update_mesh(id, mesh_from_numpy(positions, triangles, normals, material_indices));
          },
          py::arg("mesh"), py::arg("positions"), py::arg("triangles"), py::arg("normals") = py::none(),
          py::arg("material_indices") = py::none())
      .def("remove_mesh", &Scene::remove_mesh, py::arg("mesh"))
      .def(
          "add_instance",
          [](Scene& s, uint32_t mesh, const py::handle& matrix, bool cast_shadow, bool camera_visible) {
            Instance i;
            i.mesh = mesh;
            i.world = to_mat4(matrix, "matrix");
            i.cast_shadow = cast_shadow;
            i.camera_visible = camera_visible;
            return s.add_instance(i);
          },
          py::arg("mesh"), py::arg("matrix"), py::arg("cast_shadow") = true,
          py::arg("camera_visible") = true, "Places a mesh with a 4x4 world matrix; returns the instance id.")
      .def(
          "set_instance_matrix",
          [](Scene& s, uint32_t id, const py::handle& matrix) { s.set_instance_matrix(id, to_mat4(matrix, "matrix")); },
          py::arg("instance"), py::arg("matrix"))
      .def("clear_instances", &Scene::clear_instances)
      .def(
          "set_materials",
          [](Scene& s, const py::handle& albedo) {
            auto a = checked<float>(albedo, "albedo", {-1, 3});
            std::vector<Material> mats(size_t(a.shape(0)));
            for (size_t i = 0; i < mats.size(); ++i)
              mats[i].albedo = glm::vec3(a.at(i, 0), a.at(i, 1), a.at(i, 2));
            s.set_materials(std::move(mats));
          },
          py::arg("albedo"), "Diffuse albedo per material, float32 (K, 3).")
      .def(
          "add_light",
          [](Scene& s, const std::string& type, const py::handle& matrix, const py::handle& color,
             float power, const std::string& shape, float size, float size_y, float radius,
             float spot_size, float spot_blend, float angle, bool cast_shadow, const std::string& name) {
            Light l;
            l.name = name;
            l.type = light_type(type);
            l.world = to_mat4(matrix, "matrix");
            l.color = to_vec3(color, "color");
            l.power = power;
            l.shape = area_shape(shape);
            l.size = size;
            l.size_y = size_y;
            l.radius = radius;
            l.spot_size = spot_size;
            l.spot_blend = spot_blend;
            l.angle = angle;
            l.cast_shadow = cast_shadow;
            return s.add_light(l);
          },
          py::arg("type"), py::arg("matrix"), py::arg("color") = py::make_tuple(1.0f, 1.0f, 1.0f),
          py::arg("power") = 10.0f, py::arg("shape") = "SQUARE", py::arg("size") = 1.0f,
          py::arg("size_y") = 1.0f, py::arg("radius") = 0.0f, py::arg("spot_size") = 0.785398f,
          py::arg("spot_blend") = 0.15f, py::arg("angle") = 0.00918043f, py::arg("cast_shadow") = true,
          py::arg("name") = "",
          "Blender's light parameters and units: power in W (sun: strength in W/m^2), sizes "
          "in metres, angles in radians; the light shines along its matrix's -Z.")
      .def("clear_lights", &Scene::clear_lights)
      .def_property_readonly("mesh_count", [](const Scene& s) { return s.meshes().size(); })
      .def_property_readonly("instance_count", [](const Scene& s) { return s.instances().size(); })
      .def_property_readonly("light_count", [](const Scene& s) { return s.lights().size(); })
      .def_property_readonly("material_count", [](const Scene& s) { return s.materials().size(); })
      .def_property_readonly("triangle_count", [](const Scene& s) {
        size_t n = 0;
        for (const auto& [id, mesh] : s.meshes()) n += mesh->triangles.size();
        return n;
      });
}

}  // namespace assm::python
