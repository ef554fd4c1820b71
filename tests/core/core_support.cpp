#include "core_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace shadowfit::test {

HeadlessContext& context() {
  static HeadlessContext c;
  return c;
}

View syntheticView() {
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  View v;
  const glm::mat4 projection = glm::perspectiveRH_ZO(glm::radians(60.0f), float(kWidth) / kHeight, 0.5f, 100.0f);
  v.clipFromWorld = projection * glm::lookAtRH(glm::vec3(0, 4, 12), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  const glm::mat4 worldFromClip = glm::inverse(v.clipFromWorld);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const glm::vec2 ndc = (glm::vec2(x, y) + 0.5f) / glm::vec2(kWidth, kHeight) * 2.0f - 1.0f;
      glm::vec4 nearPoint = worldFromClip * glm::vec4(ndc, 0.0f, 1.0f), farPoint = worldFromClip * glm::vec4(ndc, 1.0f, 1.0f);
      const glm::vec3 a = glm::vec3(nearPoint) / nearPoint.w, b = glm::vec3(farPoint) / farPoint.w;
      float depth = 1.0f;
      if (y < kHeight * 3 / 4 && a.y > 0.0f && b.y < 0.0f) {
        const glm::vec3 ground = a + (b - a) * (a.y / (a.y - b.y));
        const glm::vec4 clip = v.clipFromWorld * glm::vec4(ground, 1.0f);
        depth = std::min(clip.z / clip.w, 0.999999f);
      }
      v.depth.push_back(depth);
    }
  v.sun.wsDirection = glm::normalize(glm::vec3(0.4f, -1.0f, 0.3f));
  v.bounds.extend(glm::vec3(-150, -1, -150));
  v.bounds.extend(glm::vec3(150, 3, 150));
  v.sceneFit = fitToSceneBounds(v.sun, v.bounds, 1024);
  return v;
}

GLuint depthTexture(const View& v) {
  GLuint t = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &t);
  glTextureStorage2D(t, 1, GL_DEPTH_COMPONENT32F, kWidth, kHeight);
  glTextureSubImage2D(t, 0, 0, 0, kWidth, kHeight, GL_DEPTH_COMPONENT, GL_FLOAT, v.depth.data());
  return t;
}

GLuint casterProgram(const LightFitter& fitter, const std::string& wsPosition) {
  const std::string vertex = fitter.preprocess(R"(#version 450 core
#include "shadowfit/light_space.glsl"
layout(location = 0) uniform int layer;
out float fittedDepth;
void main() {
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1) * 2.0 - 1.0;
  gl_Position = shadowfitCasterClip()" + wsPosition + R"(, layer, fittedDepth);
}
)");
  const std::string fragment = fitter.preprocess(R"(#version 450 core
#include "shadowfit/caster_depth.glsl"
in float fittedDepth;
void main() { shadowfitWriteCasterDepth(fittedDepth); }
)");
  return linkProgram({{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}});
}

}  // namespace shadowfit::test
