// What the core's tests share: a synthetic view (a camera over the ground plane y = 0 whose depth
// is analytic per pixel, the upper quarter sky; the sun from above at an angle, its scene fit over
// a box around the plane), a shader compile, and the test process's headless context (an engine
// brings its own).
#pragma once

#include "gl/gl_context.hpp"

#include <shadowfit/light_fit.hpp>

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <string>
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

// A compiled shader of `type`, or 0 with the driver's log in `log`.
GLuint compileShader(GLenum type, const std::string& text, std::string& log);

}  // namespace shadowfit::test
