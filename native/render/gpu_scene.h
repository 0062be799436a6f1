#pragma once
// GPU copies of the scene's meshes and materials, kept in sync incrementally:
// a mesh is re-uploaded only when its version changed, so moving an instance
// or changing a light uploads no geometry (the viewport relies on this).
// Where nothing GL draws needs them (the cores rasterise: raster_device),
// a sync counts each changed mesh's triangles and uploads nothing; a later
// sync that needs them uploads what was only counted.
#include "core/scene.h"
#include "gl/handles.h"

#include <cstdint>
#include <map>
#include <vector>

namespace assm::render {

// A run of a mesh's corners whose triangles share a material: the G-buffer
// draws each run with its albedo as a uniform (a per-fragment lookup of the
// triangle's material took about 40% of llvmpipe's G-buffer pass).
struct MaterialRange {
  int32_t first = 0, count = 0;  // corners
  uint32_t material = 0;
};

struct GpuMesh {
  uint64_t version = 0;
  gl::Buffer vertices;  // per corner: position xyz, normal xyz, the triangles grouped by material
  std::vector<MaterialRange> ranges;  // in corner order, covering every corner
  gl::VertexArray vao;
  int32_t corner_count = 0;
  uint32_t skipped_degenerate = 0;
  bool uploaded = false;  // the buffers hold the corners (false: only counted)
};

struct SyncStats {
  uint32_t meshes_uploaded = 0;      // synced: uploaded, or counted only
  uint64_t triangles_uploaded = 0;
  uint32_t degenerate_skipped = 0;
};

class GpuScene {
 public:
  // Brings the GPU copy up to date with `scene` (with `upload_meshes` false: its
  // counts alone, see above); binds nothing.
  SyncStats sync(const Scene& scene, bool upload_meshes = true);
  const GpuMesh& mesh(uint32_t id) const { return meshes_.at(id); }
  // A material's albedo (the default grey for an index past the scene's).
  glm::vec4 albedo(uint32_t material) const {
    return material < albedo_.size() ? albedo_[material] : glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  }
  uint64_t triangle_count() const;

 private:
  uint64_t scene_uid_ = 0;
  std::map<uint32_t, GpuMesh> meshes_;
  std::vector<glm::vec4> albedo_;
};

// Draws every instance that passes `filter`, with `model_uniform` (and, when
// valid, `normal_uniform` / `mirrored_uniform` / `cast_shadow_uniform`) set
// per instance, and with a valid `albedo_uniform` one draw per material
// range, its albedo set.
template <class Filter>
void draw_instances(const Scene& scene, const GpuScene& gpu, GLuint program, Filter filter,
                    GLint model_uniform, GLint normal_uniform, GLint mirrored_uniform,
                    GLint cast_shadow_uniform = -1, GLint albedo_uniform = -1);

}  // namespace assm::render

#include "render/gpu_scene_draw.inl"
