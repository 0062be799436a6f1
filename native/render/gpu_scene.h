#pragma once
// GPU copies of the scene's meshes and materials, kept in sync incrementally:
// a mesh is re-uploaded only when its version changed, so moving an instance
// or changing a light uploads no geometry (the viewport relies on this).
#include "core/scene.h"
#include "gl/handles.h"

#include <cstdint>
#include <map>

namespace assm::render {

struct GpuMesh {
  uint64_t version = 0;
  gl::Buffer vertices;            // per corner: position xyz, normal xyz
  gl::Buffer triangle_materials;  // per kept triangle: material index
  gl::VertexArray vao;
  int32_t corner_count = 0;
  uint32_t skipped_degenerate = 0;
};

struct SyncStats {
  uint32_t meshes_uploaded = 0;
  uint64_t triangles_uploaded = 0;
  uint32_t degenerate_skipped = 0;
};

class GpuScene {
 public:
  // Brings the GPU copy up to date with `scene`; binds nothing.
  SyncStats sync(const Scene& scene);
  const GpuMesh& mesh(uint32_t id) const { return meshes_.at(id); }
  const gl::Buffer& materials() const { return materials_; }
  uint32_t material_count() const { return material_count_; }
  uint64_t triangle_count() const;

 private:
  uint64_t scene_uid_ = 0;
  std::map<uint32_t, GpuMesh> meshes_;
  gl::Buffer materials_;
  uint32_t material_count_ = 0;
};

// Draws every instance that passes `filter`, with `model_uniform` (and, when
// valid, `normal_uniform` / `mirrored_uniform` / `cast_shadow_uniform`) set
// per instance.
template <class Filter>
void draw_instances(const Scene& scene, const GpuScene& gpu, GLuint program, Filter filter,
                    GLint model_uniform, GLint normal_uniform, GLint mirrored_uniform,
                    GLint cast_shadow_uniform = -1);

}  // namespace assm::render

#include "render/gpu_scene_draw.inl"
