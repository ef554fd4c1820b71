#include "render/lamp_metrics_pass.hpp"

#include "render/metrics_targets.hpp"

#include <stdexcept>

namespace shadowfit {

LampMetricsPass::LampMetricsPass(const Renderer& renderer) : renderer_(renderer) {
  if (!renderer.lampShadows()) throw std::invalid_argument("the lamp metrics pass needs a scene with lamps");
  programs_ = renderer.buildMeshPrograms("lamp_metrics.frag", "");
  const int w = renderer.settings().width, h = renderer.settings().height;
  position_ = makeMetricsTarget(GL_RGBA32F, w, h);
  normal_ = makeMetricsTarget(GL_RGBA32F, w, h);
  lamps_ = makeMetricsTarget(GL_RGBA32UI, w, h);
  depth_ = makeMetricsTarget(GL_DEPTH_COMPONENT32F, w, h);
  framebuffer_ = makeMetricsFramebuffer({position_.id(), normal_.id(), lamps_.id()}, depth_.id(), "lamp metrics");
}

LampSamples LampMetricsPass::run() {
  const int w = renderer_.settings().width, h = renderer_.settings().height;
  const GLuint fb = framebuffer_.id();
  beginMetricsDraw(fb, w, h);
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const GLuint none[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(fb, GL_COLOR, 0, zero);
  glClearNamedFramebufferfv(fb, GL_COLOR, 1, zero);
  glClearNamedFramebufferuiv(fb, GL_COLOR, 2, none);
  renderer_.bindShadowLookup();
  renderer_.drawScene(programs_, renderer_.camera().clipFromWorld);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  LampSamples s;
  s.width = w;
  s.height = h;
  s.clipFromWorld = renderer_.camera().clipFromWorld;
  s.position = readTopDown<float>(position_.id(), GL_RGBA, GL_FLOAT, w, h);
  s.normal = readTopDown<float>(normal_.id(), GL_RGBA, GL_FLOAT, w, h);
  const std::vector<glm::uvec4> bits = readTopDown<glm::uint>(lamps_.id(), GL_RGBA_INTEGER, GL_UNSIGNED_INT, w, h);
  s.receives.resize(bits.size());
  s.lit.resize(bits.size());
  for (std::size_t i = 0; i < bits.size(); ++i) {
    s.receives[i] = std::uint64_t{bits[i].x} | std::uint64_t{bits[i].y} << 32;
    s.lit[i] = std::uint64_t{bits[i].z} | std::uint64_t{bits[i].w} << 32;
  }
  return s;
}

}  // namespace shadowfit
