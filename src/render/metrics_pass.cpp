#include "render/metrics_pass.hpp"
#include "render/metrics_targets.hpp"
#include "render/testbed_shaders.hpp"

#include "gl/shader_library.hpp"

#include <algorithm>

namespace shadowfit {
namespace {

GLint textureLevelInt(GLuint texture, GLenum what) {
  GLint value = 0;
  glGetTextureLevelParameteriv(texture, 0, what, &value);
  return value;
}

// An empty texture shaped like `source` (a depth 2D texture or 2D array), for glCopyImageSubData.
gl::Texture sameShapeAs(GLuint source, GLenum target) {
  const GLint w = textureLevelInt(source, GL_TEXTURE_WIDTH), h = textureLevelInt(source, GL_TEXTURE_HEIGHT);
  gl::Texture texture = gl::createTexture(target);
  if (target == GL_TEXTURE_2D_ARRAY)
    glTextureStorage3D(texture.id(), 1, GL_DEPTH_COMPONENT32F, w, h, textureLevelInt(source, GL_TEXTURE_DEPTH));
  else
    glTextureStorage2D(texture.id(), 1, GL_DEPTH_COMPONENT32F, w, h);
  return texture;
}

void copyWhole(GLuint source, GLuint destination, GLenum target) {
  const GLint w = textureLevelInt(source, GL_TEXTURE_WIDTH), h = textureLevelInt(source, GL_TEXTURE_HEIGHT);
  const GLint d = target == GL_TEXTURE_2D_ARRAY ? textureLevelInt(source, GL_TEXTURE_DEPTH) : 1;
  glCopyImageSubData(source, target, 0, 0, 0, 0, destination, target, 0, 0, 0, 0, w, h, d);
}

}  // namespace

MetricsPass::MetricsPass(const Renderer& renderer) : renderer_(renderer) {
  const std::string previousPose = "#define PREVIOUS_POSE 1\n";
  current_ = renderer.buildMeshPrograms("metrics.frag", previousPose + "#define LIGHT_CLIP_VARYING 1\n");
  previous_ = renderer.buildMeshPrograms("metrics_previous.frag", previousPose);
  const int w = renderer.settings().width, h = renderer.settings().height;
  position_ = makeMetricsTarget(GL_RGBA32F, w, h);
  normal_ = makeMetricsTarget(GL_RGBA32F, w, h);
  shadow_ = makeMetricsTarget(GL_RGBA32F, w, h);
  previousPosition_ = makeMetricsTarget(GL_RGBA32F, w, h);
  previousShadow_ = makeMetricsTarget(GL_RGBA32F, w, h);
  depth_ = makeMetricsTarget(GL_DEPTH_COMPONENT32F, w, h);
  framebuffer_ = makeMetricsFramebuffer({position_.id(), normal_.id(), shadow_.id(), previousPosition_.id()}, depth_.id(), "metrics");
  // The second draw: the same depth, one target.
  previousFramebuffer_ = makeMetricsFramebuffer({previousShadow_.id()}, depth_.id(), "metrics (previous frame)");

  keptLight_ = gl::createStorageBuffer(static_cast<GLsizeiptr>(probe::lightBufferSize()));
  keptShadowMap_ = sameShapeAs(renderer.shadowMapTexture(), GL_TEXTURE_2D_ARRAY);
  if (needsCoarsePass(renderer.fitter().settings())) keptCoarseMap_ = sameShapeAs(probe::coarseMap(renderer.fitter()), GL_TEXTURE_2D);
}

PixelSamples MetricsPass::run(bool temporal) {
  if (!temporal) hasPrevious_ = false;
  const int w = renderer_.settings().width, h = renderer_.settings().height;
  const GLuint fb = framebuffer_.id();
  beginMetricsDraw(fb, w, h);
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (GLint i = 0; i < 4; ++i) glClearNamedFramebufferfv(fb, GL_COLOR, i, zero);
  renderer_.bindShadowLookup();
  renderer_.drawScene(current_, renderer_.camera().clipFromWorld);
  if (hasPrevious_) drawPreviousLookup();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  PixelSamples samples;
  samples.width = w;
  samples.height = h;
  samples.clipFromWorld = renderer_.camera().clipFromWorld;
  samples.position = readTopDown<float>(position_.id(), GL_RGBA, GL_FLOAT, w, h);
  samples.normal = readTopDown<float>(normal_.id(), GL_RGBA, GL_FLOAT, w, h);
  samples.shadow = readTopDown<float>(shadow_.id(), GL_RGBA, GL_FLOAT, w, h);
  if (temporal) samples.previousPosition = readTopDown<float>(previousPosition_.id(), GL_RGBA, GL_FLOAT, w, h);
  if (hasPrevious_) samples.previousShadow = readTopDown<float>(previousShadow_.id(), GL_RGBA, GL_FLOAT, w, h);
  if (temporal) keepThisFrame();
  return samples;
}

// The kept frame's light buffer and maps on the lookup's bindings, over this frame's depth.
void MetricsPass::drawPreviousLookup() {
  const GLuint fb = previousFramebuffer_.id();
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearNamedFramebufferfv(fb, GL_COLOR, 0, zero);
  glDepthFunc(GL_EQUAL);  // mesh.vert's gl_Position is invariant: the same depths as the first draw
  glDepthMask(GL_FALSE);
  const GpuBindings& b = renderer_.fitter().settings().bindings;
  glBindBufferBase(GL_UNIFORM_BUFFER, b.lightBlock, keptLight_.id());
  for (unsigned unit : {b.shadowMapUnit, b.shadowDepthUnit, b.shadowLinearUnit}) glBindTextureUnit(unit, keptShadowMap_.id());
  glBindTextureUnit(b.coarseMapUnit, keptCoarseMap_ ? keptCoarseMap_.id() : keptShadowMap_.id());
  renderer_.drawScene(previous_, renderer_.camera().clipFromWorld);
  renderer_.bindShadowLookup();  // this frame's again
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

void MetricsPass::keepThisFrame() {
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  glCopyNamedBufferSubData(renderer_.fitter().lightBuffer(), keptLight_.id(), 0, 0, probe::lightBufferSize());
  copyWhole(renderer_.shadowMapTexture(), keptShadowMap_.id(), GL_TEXTURE_2D_ARRAY);
  if (keptCoarseMap_) copyWhole(probe::coarseMap(renderer_.fitter()), keptCoarseMap_.id(), GL_TEXTURE_2D);
  hasPrevious_ = true;
}

}  // namespace shadowfit
