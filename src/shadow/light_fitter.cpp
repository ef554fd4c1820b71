// LightFitter orchestrates one light's passes: the scene fit and the camera into the light buffer
// (beginFrame), S' (keep_test.cpp), the reduction (view_reduction.cpp) or fit-counted's grid
// (caster_grid.cpp), the fit pass (fit_pass.cpp), the set's caster passes and the lookup's
// bindings (shadow_map_set.cpp).
#include <shadowfit/light_fitter.hpp>

#include "gl/embedded_shaders.hpp"
#include "shadow/binding_checks.hpp"
#include "shadow/engine_source.hpp"
#include "gl/shader_library.hpp"
#include "shadow/gl_binding_guard.hpp"
#include "shadow/glsl_defines.hpp"
#include "shadow/light_block.hpp"
#include "shadow/light_fitter_impl.hpp"

#include <shadowfit/lispsm.hpp>

#include <algorithm>
#include <stdexcept>

namespace shadowfit {
namespace {

// The library's clip space: x, y as GL's, depth 0..1 (better float depth precision). Another
// convention silently removes every shadow and garbles the crops, so it is refused by name.
void requireClipConvention() {
  GLint origin = 0, depth = 0;
  glGetIntegerv(GL_CLIP_ORIGIN, &origin);
  glGetIntegerv(GL_CLIP_DEPTH_MODE, &depth);
  if (origin != GL_LOWER_LEFT || depth != GL_ZERO_TO_ONE)
    throw std::logic_error("shadowfit: call glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) before the fitter's passes; "
                           "the context's clip space is another");
}

gl::Buffer initialLight(const LightFitSettings& settings) {
  gl::Buffer light = gl::createStorageBuffer(sizeof(FittedLightGpu), GL_DYNAMIC_STORAGE_BIT);
  // Valid before the first beginFrame (probe::fitBounds may come first): an identity scene fit.
  LightTransform identity;
  identity.cubeFaces = settings.light == LightType::Point;
  const FittedLightGpu g = sceneFitLight(identity, glm::mat4(1.0f), settings.layerCount(), settings.shadowResolution,
                                         settings, coarseTexelScale(settings));
  glNamedBufferSubData(light.id(), 0, sizeof(g), &g);
  return light;
}

}  // namespace

LightFitter::Impl::Impl(const LightFitSettings& settings)
    : rawNearest(makeDepthSampler(DepthSampling::RawNearest)),
      light(initialLight(settings)),
      keepTest(settings, rawNearest.id()),
      grid(settings.technique == FitTechnique::CountedPixels ? std::make_unique<CasterGrid>(settings, rawNearest.id()) : nullptr),
      reduction(settings, keepTestDefines(settings), rawNearest.id()),
      fitPass(settings),
      set(settings, light.id()),
      coarseSkip(settings) {}

LightFitter::LightFitter(const LightFitSettings& settings) : settings_(settings) {
  validate(settings_);
  checkFitBindings(settings_.bindings);
  impl_ = std::make_unique<Impl>(settings_);
}

LightFitter::~LightFitter() = default;

void LightFitter::beginFrame(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld) {
  requireClipConvention();
  const bool cube = settings_.light == LightType::Point;
  if (sceneFit.cubeFaces != cube)
    throw std::invalid_argument(cube ? "LightFitter: a point light needs a point light's scene fit (fitToSceneBounds)"
                                     : "LightFitter: a point light's scene fit needs LightFitSettings::light = Point");
  Impl& s = *impl_;
  // lispsm, and the fit inside the warp: the warped map replaces the scene fit's projection for
  // the reduction, S' and the set alike.
  const bool warped = warpsMap(settings_);
  LightTransform frameFit = sceneFit;
  if (warped) frameFit.clipFromLight = lispsmWarp(sceneFit, cameraClipFromWorld).clipFromLight;
  FittedLightGpu g = sceneFitLight(frameFit, cameraClipFromWorld, layerCount(), settings_.shadowResolution, settings_,
                                   coarseTexelScale(settings_));
  if (warped) g.flags |= SHADOWFIT_FLAG_WARPED;  // its texel sizes come from the matrix
  if (settings_.technique == FitTechnique::Cascades) {
    CascadeSettings cascade;
    cascade.count = settings_.partitions;
    cascade.resolution = settings_.shadowResolution;
    cascade.lambda = settings_.splitLambda;
    const std::vector<Cascade> cascades = cascadeCrops(sceneFit, cameraClipFromWorld, cascade);
    for (std::size_t k = 0; k < cascades.size(); ++k) {
      g.layers[k].cropScale = cascades[k].crop.scale;
      g.layers[k].cropBias = cascades[k].crop.bias;
      g.layers[k].flags = SHADOWFIT_LAYER_USED | SHADOWFIT_LAYER_FITTED;
      g.layers[k].farSplit = cascades[k].farDepth;
    }
  }
  glNamedBufferSubData(s.light.id(), 0, kCpuWrittenLightBytes, &g);
  s.keepTest.beginFrame(frameFit, cameraClipFromWorld);
  s.view = viewTransforms(frameFit, cameraClipFromWorld);
  s.reduction.setKeepAll(s.coarseSkip.beginFrame());
}

std::span<const CasterPass> LightFitter::casterPasses(CasterStage stage) {
  requireClipConvention();
  if (stage == CasterStage::Coarse && impl_->coarseSkip.skipping()) return {};  // S' left out this frame
  return stage == CasterStage::Coarse ? impl_->keepTest.coarsePasses() : impl_->set.passes();
}

void LightFitter::fit(unsigned cameraDepth, int width, int height) {
  if (!analysesView(settings_)) return;
  Impl& s = *impl_;
  const GlBindingGuard restore(settings_.bindings);
  // The keep test's map: fit-counted's spread grid (bound by build()), or S''s minimum.
  if (s.grid) s.grid->build(cameraDepth, width, height, s.view, s.light.id());
  else if (!s.coarseSkip.skipping()) s.keepTest.prepare();
  s.keepTest.bind(s.light.id());  // the light block, and for fit-shadowed S' or its minimum
  s.reduction.run(cameraDepth, width, height, s.view);
  s.fitPass.run(s.reduction.boundsBuffer(), s.light.id());
  s.coarseSkip.record(s.light.id());
}

void LightFitter::bindLookup() const { impl_->set.bindLookup(impl_->light.id(), impl_->keepTest.coarseMap()); }

unsigned LightFitter::shadowMap() const { return impl_->set.texture(); }
unsigned LightFitter::lightBuffer() const { return impl_->light.id(); }

std::optional<std::vector<LightLayer>> LightFitter::recentLayers() { return impl_->readback.next(impl_->light.id()); }

std::string LightFitter::glslDefines() const { return lookupDefines(settings_); }

std::string LightFitter::preprocess(std::string_view source, const IncludeResolver& engineIncludes) const {
  return preprocessEngineSource(source, glslDefines(), engineIncludes, "LightFitter::preprocess");
}

std::string glslSource(std::string_view path) {
  for (const gl::EmbeddedShader& shader : gl::coreShaders())
    if (path == shader.path) return shader.source;
  throw std::invalid_argument("no shadowfit GLSL file named " + std::string(path));
}

std::vector<std::string> glslFiles() {
  std::vector<std::string> names;
  for (const gl::EmbeddedShader& shader : gl::coreShaders()) names.emplace_back(shader.path);
  return names;
}

}  // namespace shadowfit
