#pragma once
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>


namespace assm::render {

template <class Filter>
void draw_instances(const Scene& scene, const GpuScene& gpu, GLuint program, Filter filter,
                    GLint model_uniform, GLint normal_uniform, GLint mirrored_uniform, GLint cast_shadow_uniform,
                    GLint albedo_uniform) {
  for (const Instance& inst : scene.instances()) {
    if (!filter(inst)) continue;
    const GpuMesh& m = gpu.mesh(inst.mesh);
    if (m.corner_count == 0) continue;
    glProgramUniformMatrix4fv(program, model_uniform, 1, GL_FALSE, glm::value_ptr(inst.world));
    if (normal_uniform >= 0) {
      const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(inst.world)));
      glProgramUniformMatrix3fv(program, normal_uniform, 1, GL_FALSE, glm::value_ptr(nm));
    }
    if (mirrored_uniform >= 0)
      glProgramUniform1i(program, mirrored_uniform, glm::determinant(glm::mat3(inst.world)) < 0.0f);
    if (cast_shadow_uniform >= 0) glProgramUniform1i(program, cast_shadow_uniform, inst.cast_shadow);
    glBindVertexArray(m.vao.id());
    if (albedo_uniform < 0) {
      glDrawArrays(GL_TRIANGLES, 0, m.corner_count);
      continue;
    }
    for (const MaterialRange& r : m.ranges) {
      glProgramUniform4fv(program, albedo_uniform, 1, glm::value_ptr(gpu.albedo(r.material)));
      glDrawArrays(GL_TRIANGLES, r.first, r.count);
    }
  }
  glBindVertexArray(0);
}

}  // namespace assm::render
