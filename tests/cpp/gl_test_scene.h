#pragma once
// Small scenes with answers known in closed form, for the *GLTest suites.
#include "core/primitives.h"
#include "core/scene.h"
#include "render/device.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <ostream>
#include <vector>

namespace assm::render {
// GoogleTest prints parameters with these (ADL), not as raw bytes.
inline void PrintTo(Backend b, std::ostream* os) { *os << to_string(b); }
inline void PrintTo(Method m, std::ostream* os) { *os << to_string(m); }
}  // namespace assm::render

namespace assm::test {

// A square of side `side` in the plane z = height, centred at (cx, cy).
inline Mesh square(float side, float height, float cx = 0, float cy = 0) {
  return square_mesh(side, height, cx, cy);
}

inline Light area_light(float side, float height, float power) {
  Light l;
  l.name = "Area";
  l.type = LightType::Area;
  l.size = side;
  l.power = power;
  l.world = glm::translate(glm::mat4(1.0f), {0, 0, height});
  return l;
}

// Orthographic camera 1 m above the origin looking straight down, covering a
// square of `extent` metres.
inline Camera top_camera(float extent, uint32_t pixels) {
  Camera c;
  c.view = glm::lookAt(glm::vec3(0, 0, 1), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  const float e = 0.5f * extent;
  c.projection = glm::ortho(-e, e, -e, e, 0.01f, 10.0f);
  c.width = c.height = pixels;
  return c;
}

// A render device with KHR_debug output on: any GL debug message a test
// provokes fails it.
class DeviceTest : public ::testing::Test {
 protected:
  render::Device device{{.platform = gl::Platform::Auto, .debug = true}};
  void TearDown() override {
    const auto messages = device.take_debug_messages();
    EXPECT_TRUE(messages.empty()) << messages.front();
  }
};

}  // namespace assm::test
