// Benchmark (not a test): the CPU reference's time per penumbra pixel for the
// contour method (SSM) against GBP06 back-projection over the same kernels
// (the paper reports 4 to 10 times faster on the CPU), and the GL visibility
// pass of SSM, GBP06 and HARD, all measured in one run on synthetic scenes.
//   build/assm_bench_visibility
#include "core/primitives.h"
#include "core/soft_visibility.h"
#include "render/device.h"
#include "render/light_params.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

using namespace assm;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main() {
  render::Device device({});
  std::printf("device: %s\n", device.info().renderer.c_str());
  std::printf("%-28s %9s %12s %12s %7s | %10s %10s %10s %9s %9s\n", "scene", "penumbra", "SSM cpu us", "GBP06 cpu us",
              "ratio", "HARD ms", "GBP06 ms", "SSM ms", "GBP/SSM", "SSM/HARD");
  for (float light_size : {0.5f, 1.5f, 3.0f}) {
    Scene s;
    s.add_instance({.mesh = s.add_mesh(square_mesh(10.0f, 0.0f))});
    s.add_instance({.mesh = s.add_mesh(uv_sphere_mesh({-0.6f, 0.0f, 1.2f}, 0.45f, 32, 16))});
    s.add_instance({.mesh = s.add_mesh(square_mesh(0.7f, 0.8f, 0.7f, 0.4f))});
    Light l;
    l.type = LightType::Area;
    l.size = light_size;
    l.power = 200.0f;
    l.world = glm::translate(glm::mat4(1.0f), {0, 0, 3.0f});
    s.add_light(l);
    Camera cam;
    cam.view = glm::lookAt(glm::vec3(0, -4, 4), glm::vec3(0, 0, 0.5f), glm::vec3(0, 0, 1));
    cam.projection = glm::perspective(0.8f, 1.0f, 0.1f, 50.0f);
    cam.width = cam.height = 128;

    render::RenderSettings rs;
    rs.shadow_map_size = 512;
    double gl_ms[3] = {0, 0, 0};
    const render::Method methods[3] = {render::Method::Hard, render::Method::Gbp06, render::Method::Ssm};
    render::RenderResult captured;
    for (int m = 0; m < 3; ++m) {
      rs.method = methods[m];
      rs.stage_times = true;
      rs.want_position = rs.want_normal = methods[m] == render::Method::Ssm;
      rs.capture_light = methods[m] == render::Method::Ssm ? 0 : -1;
      device.render(s, cam, rs);  // warm-up: shader compilation
      render::RenderResult r = device.render(s, cam, rs);
      gl_ms[m] = r.stage_ms["visibility"] + r.stage_ms["hsm"];
      if (methods[m] == render::Method::Ssm) captured = std::move(r);
    }

    const ShadowMapData sm = captured.captured.shadow_map_data();
    const Hsm hsm = build_hsm(sm);
    const LightShape light = render::light_shape(captured.captured.params);
    std::vector<Receiver> penumbra;
    for (size_t i = 0; i < captured.visibility.size(); ++i) {
      const glm::vec3 p(captured.position[3 * i], captured.position[3 * i + 1], captured.position[3 * i + 2]);
      const glm::vec3 n(captured.normal[3 * i], captured.normal[3 * i + 1], captured.normal[3 * i + 2]);
      if (glm::length(n) < 0.5f) continue;
      const Receiver rc = captured.captured.receiver(p, n);
      if (!(-rc.p.z > 0.0)) continue;
      if (classify(sm, hsm, light, rc).cls == PixelClass::Penumbra) penumbra.push_back(rc);
    }
    double sink = 0.0;
    auto t0 = std::chrono::steady_clock::now();
    for (const Receiver& rc : penumbra) sink += ssm_visibility(sm, hsm, light, rc, 0.0f, Integral::Area).visibility;
    const double ssm_s = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    for (const Receiver& rc : penumbra) sink += gbp06_visibility(sm, hsm, light, rc, Integral::Area);
    const double gbp_s = seconds_since(t0);
    const double n = double(std::max<size_t>(penumbra.size(), 1));
    char name[64];
    std::snprintf(name, sizeof(name), "sphere+quad, light %.1f m", double(light_size));
    std::printf("%-28s %9zu %12.1f %12.1f %6.2fx | %10.2f %10.2f %10.2f %8.2fx %8.2fx%s\n", name, penumbra.size(),
                1e6 * ssm_s / n, 1e6 * gbp_s / n, gbp_s / std::max(ssm_s, 1e-12), gl_ms[0], gl_ms[1], gl_ms[2],
                gl_ms[1] / std::max(gl_ms[2], 1e-9), gl_ms[2] / std::max(gl_ms[0], 1e-9), sink < 0 ? "!" : "");
  }
  std::printf("ratio: GBP06 CPU time over SSM CPU time per penumbra pixel (plain area integral, same kernels);\n"
              "GL times: the visibility stage (with the HSM) of one frame at 128x128, 512^2 shadow map.\n");
  return 0;
}
