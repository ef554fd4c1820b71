// A synthetic view for the core's tests: a camera over the ground plane y = 0 whose depth is
// analytic per pixel (the upper quarter sky), the sun from above at an angle, its scene fit over a
// box around the plane, and the test process's headless context (an engine brings its own).
#pragma once

#include "gl/gl_context.hpp"

#include <shadowfit/light_fit.hpp>

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <vector>

namespace shadowfit::test {

inline constexpr int kWidth = 64, kHeight = 48;

HeadlessContext& context();

struct View {
  glm::mat4 clipFromWorld;
  LightTransform sceneFit;
  Light sun;
  Aabb bounds;  // the scene's
  std::vector<float> depth;  // rows bottom to top, 1 = sky
};

// Sets the library's clip convention (glClipControl) as an engine would.
View syntheticView();
// The view's depth as a GL_TEXTURE_2D of DEPTH_COMPONENT32F.
GLuint depthTexture(const View& v);

}  // namespace shadowfit::test
