#include "render/gpu_scene.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstddef>
#include <map>
#include <vector>

namespace assm::render {
namespace {

struct Corner {
  glm::vec3 position;
  glm::vec3 normal;
};

// Expands indexed triangles to corners, dropping zero-area triangles (they
// cannot be rasterised meaningfully and their normal is undefined), and
// groups them by material (in their order within each).
GpuMesh upload(const Mesh& mesh) {
  GpuMesh g;
  g.version = mesh.version;
  std::map<uint32_t, std::vector<Corner>> by_material;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    glm::vec3 face;
    if (!face_normal(mesh, t, face)) {
      ++g.skipped_degenerate;
      continue;
    }
    const glm::uvec3 tri = mesh.triangles[t];
    std::vector<Corner>& corners = by_material[mesh.material_indices.empty() ? 0u : mesh.material_indices[t]];
    for (int k = 0; k < 3; ++k) corners.push_back({mesh.positions[tri[k]], corner_normal(mesh, t, k, face)});
  }
  std::vector<Corner> corners;
  corners.reserve(3 * (mesh.triangles.size() - g.skipped_degenerate));
  for (const auto& [material, run] : by_material) {
    g.ranges.push_back({int32_t(corners.size()), int32_t(run.size()), material});
    corners.insert(corners.end(), run.begin(), run.end());
  }
  g.corner_count = static_cast<int32_t>(corners.size());
  g.uploaded = true;
  g.vertices = gl::Buffer::create();
  glNamedBufferStorage(g.vertices.id(), std::max<GLsizeiptr>(GLsizeiptr(corners.size() * sizeof(Corner)), 16),
                       corners.empty() ? nullptr : corners.data(), 0);
  g.vao = gl::VertexArray::create();
  const GLuint vao = g.vao.id();
  glVertexArrayVertexBuffer(vao, 0, g.vertices.id(), 0, sizeof(Corner));
  glEnableVertexArrayAttrib(vao, 0);
  glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Corner, position));
  glVertexArrayAttribBinding(vao, 0, 0);
  glEnableVertexArrayAttrib(vao, 1);
  glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Corner, normal));
  glVertexArrayAttribBinding(vao, 1, 0);
  return g;
}

// The counts of upload() alone: its corners and the triangles it drops.
GpuMesh count(const Mesh& mesh) {
  GpuMesh g;
  g.version = mesh.version;
  glm::vec3 face;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) g.skipped_degenerate += !face_normal(mesh, t, face);
  g.corner_count = int32_t(3 * (mesh.triangles.size() - g.skipped_degenerate));
  return g;
}

}  // namespace

SyncStats GpuScene::sync(const Scene& scene, bool upload_meshes) {
  SyncStats stats;
  if (scene.uid() != scene_uid_) {  // another scene: nothing cached applies
    meshes_.clear();
    scene_uid_ = scene.uid();
  }
  for (auto it = meshes_.begin(); it != meshes_.end();)
    it = scene.meshes().count(it->first) ? std::next(it) : meshes_.erase(it);
  for (const auto& [id, mesh] : scene.meshes()) {
    auto it = meshes_.find(id);
    const bool current = it != meshes_.end() && it->second.version == mesh->version;
    if (current && (it->second.uploaded || !upload_meshes)) continue;
    GpuMesh g = upload_meshes ? upload(*mesh) : count(*mesh);
    ++stats.meshes_uploaded;
    stats.triangles_uploaded += mesh->triangles.size();
    meshes_[id] = std::move(g);
  }
  for (const auto& [id, g] : meshes_) stats.degenerate_skipped += g.skipped_degenerate;

  albedo_.clear();
  for (const Material& m : scene.materials()) albedo_.emplace_back(m.albedo, 1.0f);
  return stats;
}

uint64_t GpuScene::triangle_count() const {
  uint64_t n = 0;
  for (const auto& [id, g] : meshes_) n += uint64_t(g.corner_count / 3);
  return n;
}

}  // namespace assm::render
