#include "core/scene.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace assm {
namespace {

std::invalid_argument bad(const std::string& what) { return std::invalid_argument(what); }

bool finite(float v) { return std::isfinite(v); }
bool finite(const glm::vec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }

std::atomic<uint64_t> g_next_scene_uid{1};

}  // namespace

bool face_normal(const Mesh& mesh, size_t t, glm::vec3& face) {
  const glm::uvec3 tri = mesh.triangles[t];
  const glm::vec3 a = mesh.positions[tri.x], b = mesh.positions[tri.y], c = mesh.positions[tri.z];
  const glm::vec3 cr = glm::cross(b - a, c - a);
  const float scale = std::max({glm::length(b - a), glm::length(c - a), 1e-30f});
  if (!(glm::length(cr) > 1e-7f * scale * scale)) return false;
  face = glm::normalize(cr);
  return true;
}

void Bounds::extend(const glm::vec3& p) {
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

float Bounds::radius() const { return empty() ? 0.0f : 0.5f * glm::length(hi - lo); }

Mesh make_mesh(std::span<const float> positions_xyz, std::span<const uint32_t> triangles,
               std::span<const float> corner_normals_xyz, std::span<const uint32_t> material_indices) {
  if (positions_xyz.size() % 3 != 0) throw bad("positions must have shape (N, 3)");
  if (triangles.size() % 3 != 0) throw bad("triangles must have shape (M, 3)");
  const size_t n = positions_xyz.size() / 3;
  const size_t m = triangles.size() / 3;
  if (n > std::numeric_limits<uint32_t>::max()) throw bad("too many vertices");
  if (!corner_normals_xyz.empty() && corner_normals_xyz.size() != m * 9)
    throw bad("normals must have shape (M, 3, 3): one normal per triangle corner, got " +
              std::to_string(corner_normals_xyz.size() / 3) + " normals for " +
              std::to_string(m) + " triangles");
  if (!material_indices.empty() && material_indices.size() != m)
    throw bad("material_indices must have shape (M,): one index per triangle");

  Mesh mesh;
  mesh.positions.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 p(positions_xyz[3 * i], positions_xyz[3 * i + 1], positions_xyz[3 * i + 2]);
    if (!finite(p)) throw bad("vertex " + std::to_string(i) + " is not finite (NaN or infinity)");
    mesh.positions[i] = p;
    mesh.bounds.extend(p);
  }
  mesh.triangles.resize(m);
  for (size_t t = 0; t < m; ++t) {
    const glm::uvec3 tri(triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]);
    if (tri.x >= n || tri.y >= n || tri.z >= n)
      throw bad("triangle " + std::to_string(t) + " refers to vertex " +
                std::to_string(std::max(tri.x, std::max(tri.y, tri.z))) + " but the mesh has " +
                std::to_string(n) + " vertices");
    mesh.triangles[t] = tri;
  }
  if (!corner_normals_xyz.empty()) {
    mesh.corner_normals.resize(3 * m);
    for (size_t c = 0; c < 3 * m; ++c) {
      const glm::vec3 v(corner_normals_xyz[3 * c], corner_normals_xyz[3 * c + 1],
                        corner_normals_xyz[3 * c + 2]);
      if (!finite(v)) throw bad("normal of corner " + std::to_string(c) + " is not finite");
      mesh.corner_normals[c] = v;
    }
  }
  mesh.material_indices.assign(material_indices.begin(), material_indices.end());
  return mesh;
}

void validate_matrix(const glm::mat4& m, const char* what) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) throw bad(std::string(what) + " has a non-finite entry");
}

glm::vec2 area_light_extent(const Light& light) {
  const float sx = glm::length(glm::vec3(light.world[0]));
  const float sy = glm::length(glm::vec3(light.world[1]));
  const bool square = light.shape == AreaShape::Square || light.shape == AreaShape::Disk;
  return {light.size * sx, (square ? light.size : light.size_y) * sy};
}

double area_light_area(const Light& light) {
  const glm::vec2 e = area_light_extent(light);
  const bool round = light.shape == AreaShape::Disk || light.shape == AreaShape::Ellipse;
  return double(e.x) * double(e.y) * (round ? std::numbers::pi / 4.0 : 1.0);
}

void validate(const Light& light) {
  const std::string who = "light '" + light.name + "'";
  validate_matrix(light.world, (who + " matrix").c_str());
  if (!finite(light.color) || light.color.x < 0 || light.color.y < 0 || light.color.z < 0)
    throw bad(who + ": colour must be finite and non-negative");
  if (!finite(light.power) || light.power < 0) throw bad(who + ": power must be finite and >= 0");
  switch (light.type) {
    case LightType::Area: {
      if (!finite(light.size) || !finite(light.size_y)) throw bad(who + ": size is not finite");
      const glm::vec2 e = area_light_extent(light);
      if (!(e.x > 0.0f) || !(e.y > 0.0f)) throw bad(who + ": zero-size area light");
      const glm::vec3 n = glm::cross(glm::vec3(light.world[0]), glm::vec3(light.world[1]));
      if (!(glm::length(n) > 0.0f)) throw bad(who + ": degenerate matrix (zero-area light)");
      break;
    }
    case LightType::Spot:
      if (!(light.spot_size > 0.0f && light.spot_size <= float(std::numbers::pi) + 1e-6f))
        throw bad(who + ": spot_size must be in (0, pi]");
      if (!(light.spot_blend >= 0.0f && light.spot_blend <= 1.0f))
        throw bad(who + ": spot_blend must be in [0, 1]");
      [[fallthrough]];
    case LightType::Point:
      if (!finite(light.radius) || light.radius < 0) throw bad(who + ": radius must be >= 0");
      break;
    case LightType::Sun:
      if (!(light.angle >= 0.0f && light.angle <= float(std::numbers::pi)))
        throw bad(who + ": angle must be in [0, pi]");
      if (!(glm::length(glm::vec3(light.world[2])) > 0.0f)) throw bad(who + ": degenerate matrix");
      break;
    default:
      throw bad(who + ": unknown light type");
  }
}

void validate(const Camera& camera) {
  if (camera.width == 0 || camera.height == 0)
    throw bad("camera resolution must be at least 1x1, got " + std::to_string(camera.width) +
              "x" + std::to_string(camera.height));
  validate_matrix(camera.view, "camera view matrix");
  validate_matrix(camera.projection, "camera projection matrix");
  if (!(std::abs(glm::determinant(camera.view)) > 1e-12f)) throw bad("camera view matrix is singular");
  if (!(std::abs(glm::determinant(camera.projection)) > 0.0f))
    throw bad("camera projection matrix is singular");
}

Scene::Scene() : uid_(g_next_scene_uid++) {}

uint32_t Scene::add_mesh(Mesh mesh) {
  mesh.version = next_version_++;
  const uint32_t id = next_mesh_id_++;
  meshes_.emplace(id, std::make_shared<const Mesh>(std::move(mesh)));
  return id;
}

void Scene::update_mesh(uint32_t id, Mesh mesh) {
  auto it = meshes_.find(id);
  if (it == meshes_.end()) throw bad("no mesh with id " + std::to_string(id));
  mesh.version = next_version_++;
  it->second = std::make_shared<const Mesh>(std::move(mesh));
}

void Scene::remove_mesh(uint32_t id) {
  for (const Instance& inst : instances_)
    if (inst.mesh == id) throw bad("mesh " + std::to_string(id) + " is still used by an instance");
  if (meshes_.erase(id) == 0) throw bad("no mesh with id " + std::to_string(id));
}

const Mesh& Scene::mesh(uint32_t id) const {
  auto it = meshes_.find(id);
  if (it == meshes_.end()) throw bad("no mesh with id " + std::to_string(id));
  return *it->second;
}

uint32_t Scene::add_instance(const Instance& instance) {
  mesh(instance.mesh);
  validate_matrix(instance.world, "instance matrix");
  instances_.push_back(instance);
  return static_cast<uint32_t>(instances_.size() - 1);
}

void Scene::set_instance_matrix(uint32_t id, const glm::mat4& world) {
  if (id >= instances_.size()) throw bad("no instance with id " + std::to_string(id));
  validate_matrix(world, "instance matrix");
  instances_[id].world = world;
}

void Scene::set_materials(std::vector<Material> materials) {
  for (size_t i = 0; i < materials.size(); ++i) {
    const glm::vec3 a = materials[i].albedo;
    if (!finite(a) || a.x < 0 || a.y < 0 || a.z < 0)
      throw bad("material " + std::to_string(i) + ": albedo must be finite and non-negative");
  }
  materials_ = std::move(materials);
}

uint32_t Scene::add_light(const Light& light) {
  validate(light);
  lights_.push_back(light);
  return static_cast<uint32_t>(lights_.size() - 1);
}

Bounds Scene::bounds() const {
  Bounds b;
  for (const Instance& inst : instances_) {
    const Bounds& mb = mesh(inst.mesh).bounds;
    if (mb.empty()) continue;
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner((c & 1) ? mb.hi.x : mb.lo.x, (c & 2) ? mb.hi.y : mb.lo.y,
                             (c & 4) ? mb.hi.z : mb.lo.z);
      b.extend(glm::vec3(inst.world * glm::vec4(corner, 1.0f)));
    }
  }
  return b;
}

void Scene::check_references() const {
  const size_t material_count = std::max<size_t>(materials_.size(), 1);
  for (const auto& [id, m] : meshes_)
    for (uint32_t index : m->material_indices)
      if (index >= material_count)
        throw bad("mesh " + std::to_string(id) + " uses material " + std::to_string(index) +
                  " but the scene has " + std::to_string(materials_.size()) + " materials");
  for (const Instance& inst : instances_) mesh(inst.mesh);
}

}  // namespace assm
