#pragma once
// The scene the core renders: plain data, validated on the way in so that a
// bad input raises a clear error and leaves the scene as it was. Knows
// nothing of Blender; the addon translates Blender data into this.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace assm {

enum class LightType : uint32_t { Point = 0, Spot = 1, Sun = 2, Area = 3 };
enum class AreaShape : uint32_t { Square = 0, Rectangle = 1, Disk = 2, Ellipse = 3 };

struct Bounds {
  glm::vec3 lo{1e30f}, hi{-1e30f};
  bool empty() const { return lo.x > hi.x; }
  void extend(const glm::vec3& p);
  glm::vec3 centre() const { return 0.5f * (lo + hi); }
  float radius() const;
};

// Triangles expanded to corners at upload; degenerate ones are dropped there.
struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  std::vector<glm::vec3> corner_normals;   // 3 per triangle, or empty (flat)
  std::vector<uint32_t> material_indices;  // 1 per triangle, or empty (all 0)
  Bounds bounds;
  uint64_t version = 0;  // bumped on every update, for GPU caches
};

// Triangle t's face normal in the mesh's space, unit; false where it has
// no area to speak of (below 1e-7 of its longer edge squared), which every
// rasteriser skips: its normal is undefined.
bool face_normal(const Mesh& mesh, size_t t, glm::vec3& face);
// Its corner k's shading normal: the mesh's, or the face's where the mesh
// is flat or gives a zero normal.
inline glm::vec3 corner_normal(const Mesh& mesh, size_t t, int k, const glm::vec3& face) {
  if (mesh.corner_normals.empty()) return face;
  const glm::vec3 n = mesh.corner_normals[3 * t + size_t(k)];
  return n.x * n.x + n.y * n.y + n.z * n.z > 1e-24f ? n : face;
}

struct Instance {
  uint32_t mesh = 0;
  glm::mat4 world{1.0f};
  bool cast_shadow = true;
  bool camera_visible = true;
};

struct Material {
  glm::vec3 albedo{0.8f};
};

struct Light {
  std::string name;
  LightType type = LightType::Point;
  glm::mat4 world{1.0f};   // Blender's matrix_world; lights emit along -Z
  glm::vec3 color{1.0f};
  float power = 10.0f;     // W for point/spot/area, W/m^2 for sun
  AreaShape shape = AreaShape::Square;
  float size = 1.0f;       // area: size along X (and Y for square/disk)
  float size_y = 1.0f;     // area: size along Y for rectangle/ellipse
  float radius = 0.0f;     // point/spot: shadow_soft_size
  float spot_size = 0.785398f;  // full cone angle, radians
  float spot_blend = 0.15f;
  float angle = 0.0f;      // sun: angular diameter, radians
  bool cast_shadow = true;
};

struct Camera {
  glm::mat4 view{1.0f};        // world -> camera (OpenGL convention, looks down -Z)
  glm::mat4 projection{1.0f};  // camera -> clip (OpenGL convention)
  uint32_t width = 0, height = 0;
};

// Validating constructors: throw std::invalid_argument with a message that
// names the offending input.
Mesh make_mesh(std::span<const float> positions_xyz, std::span<const uint32_t> triangles,
               std::span<const float> corner_normals_xyz, std::span<const uint32_t> material_indices);
void validate(const Light& light);
void validate(const Camera& camera);
void validate_matrix(const glm::mat4& m, const char* what);

// World-space size of an area light along its local X and Y, including the
// object's scale, as Cycles computes it (axis length times size).
glm::vec2 area_light_extent(const Light& light);
// Emitting area of an area light (ellipse: pi/4 of its bounding rectangle).
double area_light_area(const Light& light);

class Scene {
 public:
  Scene();
  uint64_t uid() const { return uid_; }

  uint32_t add_mesh(Mesh mesh);
  void update_mesh(uint32_t id, Mesh mesh);
  void remove_mesh(uint32_t id);
  // Meshes are immutable once added (update_mesh replaces one), so a copy
  // of the Scene is a cheap snapshot that shares them (the viewport renders
  // one on the render thread while Blender edits the next).
  const std::map<uint32_t, std::shared_ptr<const Mesh>>& meshes() const { return meshes_; }
  // The mesh of this id (throws if there is none).
  const Mesh& mesh(uint32_t id) const;

  uint32_t add_instance(const Instance& instance);
  void set_instance_matrix(uint32_t id, const glm::mat4& world);
  void clear_instances() { instances_.clear(); }
  const std::vector<Instance>& instances() const { return instances_; }

  void set_materials(std::vector<Material> materials);
  const std::vector<Material>& materials() const { return materials_; }

  uint32_t add_light(const Light& light);
  void clear_lights() { lights_.clear(); }
  const std::vector<Light>& lights() const { return lights_; }

  // World bounds of every instance (casters and receivers).
  Bounds bounds() const;
  // Throws if an instance or triangle refers to something missing.
  void check_references() const;

 private:
  uint64_t uid_;
  uint32_t next_mesh_id_ = 0;
  uint64_t next_version_ = 1;
  std::map<uint32_t, std::shared_ptr<const Mesh>> meshes_;
  std::vector<Instance> instances_;
  std::vector<Material> materials_;
  std::vector<Light> lights_;
};

}  // namespace assm
