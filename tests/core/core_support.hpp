// What the core's tests share (with gl_program.hpp's compile and link): a synthetic view (a camera over the ground plane y = 0 whose depth
// is analytic per pixel, the upper quarter sky; the sun from above at an angle, its scene fit over
// a box around the plane), a shader compile, and the test process's headless context (an engine
// brings its own).
#pragma once

#include "gl/gl_context.hpp"
#include "gl_program.hpp"

#include <shadowfit/light_fit.hpp>
#include <shadowfit/light_fitter.hpp>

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

// The engine's caster program through `fitter`'s preprocessor: quads of corners
// `corner` = (+-1, +-1) (a triangle strip of 4 vertices, instanced), each vertex at the world
// position `wsPosition` (GLSL of corner and gl_InstanceID), uniform location 0 the layer.
GLuint casterProgram(const LightFitter& fitter, const std::string& wsPosition);

}  // namespace shadowfit::test
