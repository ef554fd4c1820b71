// S' and the keep test's one-fetch map (thesis §3.2).
#include "shadow/keep_test.hpp"

#include "gl/depth_framebuffer.hpp"
#include "gl/shader_library.hpp"
#include "shadow/shadow_map_set.hpp"
#include "shadow/glsl_defines.hpp"

#include <algorithm>
#include <cmath>

namespace shadowfit {

int coarseSide(const LightFitSettings& s) {
  // The same share of the set's texels for every light: a point light's per face of its partitions.
  const int divisor = s.research.coarseDivisor;
  if (s.light == LightType::Point && s.partitions == 1) return std::max(16, s.shadowResolution / divisor);
  const double side = static_cast<double>(s.shadowResolution) * std::sqrt(static_cast<double>(s.partitions));
  return std::max(16, static_cast<int>(std::lround(side / divisor)));
}

glm::ivec2 coarseSize(const LightFitSettings& s) {
  return s.light == LightType::Point ? glm::ivec2(3, 2) * coarseSide(s) : glm::ivec2(coarseSide(s));
}

float coarseTexelScale(const LightFitSettings& s) {
  return static_cast<float>(s.shadowResolution) / static_cast<float>(coarseSide(s));
}

void runMinPass(GLuint program, GLuint output, glm::ivec2 size, const GpuBindings& b, GLenum format) {
  glBindImageTexture(b.controlImageUnit, output, 0, GL_FALSE, 0, GL_WRITE_ONLY, format);
  glUseProgram(program);
  glDispatchCompute(static_cast<GLuint>((size.x + 7) / 8), static_cast<GLuint>((size.y + 7) / 8), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

CoarseKeepTest::CoarseKeepTest(const LightFitSettings& settings, GLuint rawNearest)
    : settings_(settings), rawNearest_(rawNearest) {
  if (!needsCoarsePass(settings)) return;  // no S': nothing to hold
  coarseLight_ = gl::createStorageBuffer(sizeof(FittedLightGpu), GL_DYNAMIC_STORAGE_BIT);
  const glm::ivec2 size = coarseSize(settings);
  coarseMap_ = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(coarseMap_.id(), 1, GL_DEPTH_COMPONENT32F, size.x, size.y);
  framebuffer_ = gl::createDepthFramebuffer(coarseMap_.id(), -1, "LightFitter: S'");
  // A point light's S' is an atlas of its six faces: each drawn into its tile (the clip volume
  // keeps it there), face k at column k % 3, row k / 3.
  const int side = coarseSide(settings);
  const int faces = settings.light == LightType::Point ? 6 : 1;
  for (int k = 0; k < faces; ++k) {
    CasterPass p;
    p.framebuffer = framebuffer_.id();
    p.viewport = glm::ivec4(side * (k % 3), side * (k / 3), side, side);
    p.layer = k;
    p.lightBuffer = coarseLight_.id();
    p.lightBinding = settings.bindings.lightBlock;
    p.depthClamp = warpsFit(settings);  // the warped S' holds the focus body's depths: casters toward the light clamp to 0
    passes_.push_back(p);
  }
  // pcss's penumbra test reads S' raw beside its 7 x 7 minimum (one texture, two channels): the
  // minimum rejects, in one fetch, the pixels with nothing in front of them within its reach.
  const bool penumbra = keepsPenumbra(settings);
  if (!usesKeepMinMap(settings) && !penumbra) return;  // S' raw: the nine fetches
  coarseMin_ = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(coarseMin_.id(), 1, penumbra ? GL_RG32F : GL_R32F, size.x, size.y);
  minPass_ = gl::ShaderLibrary().build(
      {{GL_COMPUTE_SHADER, "shadowfit/coarse_min.comp"}},
      bindingDefines(settings.bindings) + (penumbra ? "#define SHADOWFIT_MIN_WITH_RAW 1\n#define SHADOWFIT_MIN_RADIUS 3\n" : ""));
}

void CoarseKeepTest::beginFrame(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld) {
  if (!coarseLight_) return;  // no S' to draw
  const int faces = settings_.light == LightType::Point ? 6 : 1;
  FittedLightGpu coarse = sceneFitLight(sceneFit, cameraClipFromWorld, faces, coarseSide(settings_), settings_,
                                        coarseTexelScale(settings_));
  coarse.texelSizeAt0 *= coarseTexelScale(settings_);
  coarse.texelSizePerDistance *= coarseTexelScale(settings_);
  if (warpsFit(settings_)) coarse.flags |= SHADOWFIT_FLAG_WARPED;
  glNamedBufferSubData(coarseLight_.id(), 0, sizeof(coarse), &coarse);
  minReady_ = false;  // S' is about to be redrawn
}

std::span<const CasterPass> CoarseKeepTest::coarsePasses() {
  if (passes_.empty()) return {};
  const GLuint framebuffer = framebuffer_.id();
  clearCasterDepth({&framebuffer, 1});
  return passes_;
}

void CoarseKeepTest::prepare() {
  if (!coarseMin_ || minReady_) return;
  glBindTextureUnit(settings_.bindings.coarseDepthUnit, coarseMap_.id());
  glBindSampler(settings_.bindings.coarseDepthUnit, rawNearest_);
  runMinPass(minPass_.id(), coarseMin_.id(), coarseSize(settings_), settings_.bindings,
             keepsPenumbra(settings_) ? GL_RG32F : GL_R32F);
  minReady_ = true;
}

void CoarseKeepTest::bind(GLuint lightBuffer) const {
  const GpuBindings& b = settings_.bindings;
  glBindBufferBase(GL_UNIFORM_BUFFER, b.lightBlock, lightBuffer);
  if (!needsCoarsePass(settings_)) return;
  glBindTextureUnit(b.coarseDepthUnit, coarseMin_ ? coarseMin_.id() : coarseMap_.id());
  glBindSampler(b.coarseDepthUnit, rawNearest_);
}

}  // namespace shadowfit
