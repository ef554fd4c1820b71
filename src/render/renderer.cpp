#include "render/renderer.hpp"

#include "render/frame_uniforms.hpp"
#include "render/testbed_shaders.hpp"

#include "gl/depth_framebuffer.hpp"

#include <shadowfit/light_fitter_probe.hpp>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shadowfit {
namespace {

// The testbed's own bindings; the library's (the light buffer, the lookup's textures) come from
// the fitter's settings (bindings) and reach the shaders through fitter().glslDefines().
constexpr GLuint kFrameUniformsBinding = 0;  // shaders/common/frame.glsl
constexpr GLuint kShadowDepthUnit = 1;       // shaders/shadow_inset.frag
constexpr GLint kClipFromWorldLocation = 0;  // shaders/mesh.vert
constexpr GLint kInsetSizeLocation = 0;      // shaders/shadow_inset.frag
constexpr GLint kInsetLayerLocation = 1;     // shaders/shadow_inset.frag
constexpr GLint kInsetNearOverFarLocation = 2;  // shaders/shadow_inset.frag
constexpr GLint kCasterLayerLocation = 21;   // shaders/mesh.vert (SHADOW_CASTER)
constexpr GLint kLampCasterSlotLocation = SHADOWFIT_DEFAULT_LAMP_CASTER_SLOT_LOCATION;    // shaders/shadowfit/lamp_caster.glsl (LAMP_CASTER)
constexpr GLint kLampCasterStaticLocation = SHADOWFIT_DEFAULT_LAMP_CASTER_STATIC_LOCATION;  // shaders/shadowfit/lamp_caster.glsl (LAMP_CASTER)
constexpr GLint kCasterLayerCountLocation = 22;  // shaders/mesh.vert (SHADOW_CASTER_LAYERED)
constexpr GLint kTessLevelLocation = 24;         // shaders/smooth_patch.tesc
constexpr GLint kTessToleranceLocation = 25;     // shaders/smooth_patch.tesc
constexpr GLint kTessPixelPerDepthLocation = 26;  // shaders/smooth_patch.tesc (camera passes)
constexpr float kClearColor[4] = {0.50f, 0.62f, 0.80f, 1.0f};

gl::Texture makeTexture2D(GLenum format, int width, int height) {
  gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.id(), 1, format, width, height);
  return texture;
}

// The inset's view of the set: raw depth, nearest (the lookups use the fitter's own samplers).
gl::Sampler makeInsetSampler() {
  gl::Sampler sampler = gl::createSampler();
  glSamplerParameteri(sampler.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glSamplerParameteri(sampler.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glSamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(sampler.id(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
  return sampler;
}

}  // namespace

Renderer::Renderer(const Scene& scene, const RenderSettings& settings)
    : scene_(scene), settings_(settings), sceneGpu_(scene, settings.tessellation.patches()) {
  if (const std::string problem = casterDrawingProblem(settings.fit.light, settings_.casterPass); !problem.empty())
    throw std::invalid_argument("caster pass: " + problem);
  GLint maxTexture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  const int resolution = settings_.fit.shadowResolution;
  if (resolution > maxTexture || settings.width > maxTexture || settings.height > maxTexture)
    throw std::runtime_error("this GPU's textures are at most " + std::to_string(maxTexture) + " texels per side");
  fitter_ = std::make_unique<LightFitter>(settings_.fit);
  const LightFitSettings& fit = settings_.fit;
  // The clip space the library's passes need (the fitter checks it in every frame).
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  const bool fitted = analysesView(fit);
  // fit-atlas's reduction reads the camera depth before the lamps' pass: a depth pre-pass too.
  const bool prePassed = fitted || (settings.lamps.rule == LampShadowRule::FitAtlas && !shadedLamps(scene.lights).empty());

  // Every program starts with the library's defines (filter, linear depth, keep test, bindings),
  // as an engine's would.
  const gl::ShaderLibrary shaders = gl::testbedShaderLibrary();
  const std::string caster = "#define SHADOW_CASTER 1\n";
  const std::string layered = layeredCasters() ? "#define SHADOW_CASTER_LAYERED 1\n" : "";
  shadow_ = buildMeshPrograms("depth_only.frag", caster + layered);
  if (culledCasters()) {
    shadowCulled_ = shaders.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "depth_only.frag"}},
                                  fitter_->glslDefines() + caster + "#define CULLED_CASTERS 1\n");
    culling_ = std::make_unique<CasterCulling>(scene, *fitter_);
  }
  // S' is one map: its pass always draws one layer (the shadow pass's programs unless layered).
  if (needsCoarsePass(fit) && !layered.empty()) coarse_ = buildMeshPrograms("depth_only.frag", caster);
  setUpLamps(maxTexture);
  shade_ = buildMeshPrograms("shading.frag", lamps_ ? "#define LAMPS 1\n" : "");
  inset_ = shaders.build({{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shadow_inset.frag"}});
  if (prePassed) pre_ = buildMeshPrograms(fitted && fit.research.source == ControlSource::ControlTexture ? "control.frag" : "depth_only.frag", "");

  // The shadow-map set is the fitter's (a framebuffer per layer); layered casting draws all its
  // layers at once.
  if (layeredCasters()) layeredShadowFramebuffer_ = gl::createDepthFramebuffer(fitter_->shadowMap(), -1, "layered shadow map");

  colorTarget_ = makeTexture2D(GL_SRGB8_ALPHA8, settings.width, settings.height);
  depthTarget_ = makeTexture2D(GL_DEPTH_COMPONENT32F, settings.width, settings.height);
  cameraFramebuffer_ = gl::createFramebuffer();
  glNamedFramebufferTexture(cameraFramebuffer_.id(), GL_COLOR_ATTACHMENT0, colorTarget_.id(), 0);
  glNamedFramebufferTexture(cameraFramebuffer_.id(), GL_DEPTH_ATTACHMENT, depthTarget_.id(), 0);
  gl::requireCompleteFramebuffer(cameraFramebuffer_.id(), "camera");
  if (prePassed) {
    // The pre-pass fills the camera depth the camera pass then reuses (and the control texture).
    preFramebuffer_ = gl::createFramebuffer();
    glNamedFramebufferTexture(preFramebuffer_.id(), GL_DEPTH_ATTACHMENT, depthTarget_.id(), 0);
    if (fitted && fit.research.source == ControlSource::ControlTexture) {
      controlTarget_ = makeTexture2D(GL_RGBA32F, settings.width, settings.height);
      glNamedFramebufferTexture(preFramebuffer_.id(), GL_COLOR_ATTACHMENT0, controlTarget_.id(), 0);
    } else {
      glNamedFramebufferDrawBuffer(preFramebuffer_.id(), GL_NONE);
    }
    gl::requireCompleteFramebuffer(preFramebuffer_.id(), "pre-pass");
  }

  insetSampler_ = makeInsetSampler();
  frameUniforms_ = gl::createStorageBuffer(sizeof(FrameUniforms), GL_DYNAMIC_STORAGE_BIT);
  emptyVertexArray_ = gl::createVertexArray();
}

// The scene's lamps, when it has any: their shadow map, the static casters within each one's
// reach, the programs that draw into their slots.
void Renderer::setUpLamps(int maxTexture) {
  std::vector<Light> lamps = shadedLamps(scene_.lights);
  if (lamps.empty()) return;
  const LampShadowSettings& s = settings_.lamps;
  if (const std::optional<SettingsProblem> problem = findProblem(s)) throw std::invalid_argument(problem->message);
  if (s.resolution > maxTexture)
    throw std::runtime_error("this GPU's textures are at most " + std::to_string(maxTexture) + " texels per side");
  std::vector<float> reach;
  for (const Light& lamp : lamps) reach.push_back(lampReach(lamp, scene_.staticBounds().min, scene_.staticBounds().max));
  lampCasterLists_ = std::make_unique<LampCasterLists>(scene_, lamps, reach);
  lamps_ = std::make_unique<ShadowAtlas>(s);
  for (const Light& lamp : lamps) lamps_->addLamp(lamp);  // ids 0..n-1: lamp k is id k
  lampShadowsOf(*lamps_);  // made now, for what reads it before the first frame
  lampCasters_ = buildMeshPrograms("depth_only.frag", "#define CULLED_CASTERS 1\n#define LAMP_CASTER 1\n");
  if (!s.cullByReach) lampCastersAll_ = buildMeshPrograms("depth_only.frag", "#define LAMP_CASTER 1\n").statics;
  // The static programs draw only static casters (fit-atlas +cache skips the slots from the cache).
  for (const gl::Program* program : {&lampCasters_.statics, &lampCastersAll_})
    if (*program) glProgramUniform1i(program->id(), kLampCasterStaticLocation, 1);
}

void Renderer::render(double time) {
  timers_.beginFrame();
  patchTriangles_.fill(0);
  // Animate: the scene at t, bone matrices to the GPU.
  timers_.begin(Pass::Animate);
  frame_ = scene_.evaluate(time);
  sceneGpu_.uploadSkinning(frame_);
  timers_.end(Pass::Animate);
  const Light& light = scene_.light(settings_.fit.light);
  camera_ = cameraMatrices(frame_.camera, static_cast<float>(settings_.width) / static_cast<float>(settings_.height),
                           frame_.wsBounds);
  lightFit_ = fitToSceneBounds(light, frame_.wsBounds, settings_.fit.shadowResolution);
  fitter_->beginFrame(lightFit_, camera_.clipFromWorld);

  FrameUniforms u{};
  u.wsCameraPosition = glm::vec4(camera_.wsEye, 1.0f);
  const float lightKind = light.type == LightType::Sun ? 0.0f : light.type == LightType::Spot ? 1.0f : 2.0f;
  u.wsLightDirection = glm::vec4(glm::normalize(light.wsDirection), lightKind);
  u.wsLightPosition = glm::vec4(light.wsPosition, 1.0f);
  u.lightRadiance = glm::vec4(light.color * light.intensity, 0.0f);
  u.spotCosines = glm::vec4(std::cos(light.innerHalfAngle), std::cos(light.outerHalfAngle), 0.0f, 0.0f);
  // Dusk when lamps light the scene: a dimmer sky, so that they matter.
  u.ambient = glm::vec4(0.16f, 0.18f, 0.22f, 0.0f) * (lamps_ ? 0.5f : 1.0f);
  glNamedBufferSubData(frameUniforms_.id(), 0, sizeof(u), &u);

  glDisable(GL_CULL_FACE);  // thin geometry (railing bars, arch faces) must cast from both sides
  glDisable(GL_FRAMEBUFFER_SRGB);
  if (analysesView(settings_.fit)) {
    if (needsCoarsePass(settings_.fit)) {
      timers_.begin(Pass::Coarse);
      sceneGpu_.setCutouts(!settings_.opaqueCasters);
      sceneGpu_.setCullSingleSided(false);
      coarsePass();
      sceneGpu_.setCullSingleSided(true);
      sceneGpu_.setCutouts(true);
      timers_.end(Pass::Coarse);
    }
    timers_.begin(Pass::PrePass);
    prePass();
    timers_.end(Pass::PrePass);
    // The reduce and fit dispatches (and for --reduce cpu the readback stall) together.
    timers_.begin(Pass::Reduce);
    fitter_->fit(settings_.fit.research.source == ControlSource::ControlTexture ? controlTarget_.id() : depthTarget_.id(),
                 settings_.width, settings_.height);
    timers_.end(Pass::Reduce);
  } else if (preFramebuffer_) {
    timers_.begin(Pass::PrePass);
    prePass();
    timers_.end(Pass::PrePass);
  }
  sceneGpu_.setCutouts(!settings_.opaqueCasters);  // the light passes, to the camera pass
  sceneGpu_.setCullSingleSided(false);
  timers_.begin(Pass::Shadow);
  shadowPass();
  timers_.end(Pass::Shadow);
  if (lamps_) lampPasses();
  sceneGpu_.setCullSingleSided(true);
  sceneGpu_.setCutouts(true);
  timers_.begin(Pass::Shading);
  cameraPass();
  if (settings_.inset) insetPass();
  timers_.end(Pass::Shading);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  timers_.endFrame();
}

void Renderer::lampPasses() {
  // fit-atlas: S' (with +shadowed), the one reduction and the allocation, timed apart from the
  // slots' draws.
  // The library's calls, as an engine makes them (shadowfit/shadow_atlas.hpp).
  const ShadowAtlas::DrawCasters draw = lampCasterDraws();
  lamps_->beginFrame({camera_.clipFromWorld, camera_.wsEye, frame_.wsBounds});
  if (settings_.lamps.keepShadowed) {
    timers_.begin(Pass::LampCoarse);
    lamps_->drawCasters(CasterStage::Coarse, draw);
    timers_.end(Pass::LampCoarse);
  }
  if (settings_.lamps.rule == LampShadowRule::FitAtlas) {
    timers_.begin(Pass::LampReduce);
    lamps_->fit(depthTarget_.id(), settings_.width, settings_.height);
    timers_.end(Pass::LampReduce);
  }
  timers_.begin(Pass::Lamps);
  lamps_->drawCasters(CasterStage::Shadow, draw);
  timers_.end(Pass::Lamps);
}

void Renderer::coarsePass() {
  // S' (thesis §3.2): the scene fit, uncropped, coarser (a point light's six faces in an atlas).
  const MeshPrograms& programs = coarse_.statics ? coarse_ : shadow_;
  drawing_ = Pass::Coarse;
  for (const CasterPass& pass : fitter_->casterPasses(CasterStage::Coarse)) {
    pass.bind();
    for (const gl::Program* program : {&programs.statics, &programs.skinned, &programs.smooth})
      if (*program) glProgramUniform1i(program->id(), kCasterLayerLocation, pass.layer);
    drawScene(programs, glm::mat4(1.0f));
  }
}

void Renderer::prePass() {
  glBindFramebuffer(GL_FRAMEBUFFER, preFramebuffer_.id());
  glViewport(0, 0, settings_.width, settings_.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  const float clearDepth = 1.0f;
  glClearNamedFramebufferfv(preFramebuffer_.id(), GL_DEPTH, 0, &clearDepth);
  if (controlTarget_) {
    const float nothing[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearNamedFramebufferfv(preFramebuffer_.id(), GL_COLOR, 0, nothing);
    probe::bindKeepTest(*fitter_);  // the thesis' control texture: the keep test in the pre-pass
  }
  drawing_ = Pass::PrePass;
  drawScene(pre_, camera_.clipFromWorld);
}

void Renderer::setCountShadowSamples(bool count) {
  shadowSamples_ = count ? gl::createQuery(GL_SAMPLES_PASSED) : gl::Query{};
}

void Renderer::setCountPatchTriangles(bool count) {
  patchPrimitives_ = count ? gl::createQuery(GL_PRIMITIVES_GENERATED) : gl::Query{};
}

void Renderer::drawPatches(GLuint program, Pass pass, int copies) const {
  glUseProgram(program);
  if (patchPrimitives_) glBeginQuery(GL_PRIMITIVES_GENERATED, patchPrimitives_.id());
  sceneGpu_.drawSmooth(program, copies);
  if (!patchPrimitives_) return;
  glEndQuery(GL_PRIMITIVES_GENERATED);
  GLuint64 primitives = 0;
  glGetQueryObjectui64v(patchPrimitives_.id(), GL_QUERY_RESULT, &primitives);
  patchTriangles_[static_cast<std::size_t>(pass)] += primitives;
}

std::uint64_t Renderer::lastShadowSamples() const {
  GLuint64 samples = 0;
  if (shadowSamples_) glGetQueryObjectui64v(shadowSamples_.id(), GL_QUERY_RESULT, &samples);
  return samples;
}

void Renderer::shadowPass() {
  if (shadowSamples_) glBeginQuery(GL_SAMPLES_PASSED, shadowSamples_.id());
  // Every caster into every layer (CasterDrawing::Culled: the static ones the cull dispatch, timed
  // with this pass, kept for it): each layer's crop clips what cannot cast into it, and a layer
  // the fit switched off throws every vertex outside the map (the CPU never learns which layers
  // are in use: nothing is read back). The passes come cleared; their bind() sets the depth
  // state, and GL_DEPTH_CLAMP for tight depth (thesis §3.4).
  if (culling_) culling_->cull(fitter_->lightBuffer());
  const std::span<const CasterPass> passes = fitter_->casterPasses(CasterStage::Shadow);
  if (layeredCasters()) {
    passes.front().bind();  // every layer's state is the same: one layered draw
    glBindFramebuffer(GL_FRAMEBUFFER, layeredShadowFramebuffer_.id());
    drawCasters(0, fitter_->layerCount());
  } else {
    for (const CasterPass& pass : passes) {
      pass.bind();
      drawCasters(pass.layer, 1);
    }
  }
  glDisable(GL_DEPTH_CLAMP);
  if (shadowSamples_) glEndQuery(GL_SAMPLES_PASSED);
}

ShadowAtlas::DrawCasters Renderer::lampCasterDraws() {
  // Each slot (or coarse cell) with the static instances within its lamp's reach, then the moving
  // casters; the programs read the slot's view from its record.
  drawing_ = Pass::Lamps;
  auto setRecord = [this](int record) {
    for (const gl::Program* program : {&lampCasters_.statics, &lampCasters_.skinned, &lampCasters_.smooth, &lampCastersAll_})
      if (*program) glProgramUniform1i(program->id(), kLampCasterSlotLocation, record);
  };
  auto drawStatic = [this, setRecord](int lamp, int record) {
    setRecord(record);
    if (!settings_.lamps.cullByReach) {
      glUseProgram(lampCastersAll_.id());
      sceneGpu_.drawStatic();
      return;
    }
    glUseProgram(lampCasters_.statics.id());
    sceneGpu_.drawStaticListed(lampCasters_.statics.id(), lampCasterLists_->visible(), lampCasterLists_->ranges(lamp));
  };
  auto drawMoving = [this, setRecord](int, int record) {
    setRecord(record);
    glUseProgram(lampCasters_.skinned.id());
    sceneGpu_.drawSkinned();
    if (lampCasters_.smooth) {
      setTessellation(lampCasters_.smooth.id());
      drawPatches(lampCasters_.smooth.id(), Pass::Lamps, 1);
    }
  };
  // The static programs carry the static flag (set once), so the record is all a pass sets.
  return [drawStatic, drawMoving](const LampCasterPass& pass) {
    if (pass.casters == LampCasterPass::Casters::Static) drawStatic(static_cast<int>(pass.lamp), pass.record);
    else drawMoving(static_cast<int>(pass.lamp), pass.record);
  };
}

void Renderer::drawCasters(int layer, int copies) const {
  for (const gl::Program* program : {&shadow_.statics, &shadow_.skinned, &shadow_.smooth, &shadowCulled_}) {
    if (!*program) continue;
    glProgramUniform1i(program->id(), kCasterLayerLocation, layer);
    glProgramUniform1i(program->id(), kCasterLayerCountLocation, copies);
  }
  if (culling_) {
    glUseProgram(shadowCulled_.id());
    sceneGpu_.drawStaticCulled(*culling_, layer, shadowCulled_.id());
  } else {
    glUseProgram(shadow_.statics.id());
    sceneGpu_.drawStatic(copies);
  }
  glUseProgram(shadow_.skinned.id());
  sceneGpu_.drawSkinned(copies);
  if (shadow_.smooth) {
    // Tessellated to the fitted texels of the layer drawn (the crop T in the light buffer).
    setTessellation(shadow_.smooth.id());
    drawPatches(shadow_.smooth.id(), Pass::Shadow, copies);
  }
}

MeshPrograms Renderer::buildMeshPrograms(const char* fragment, const std::string& defines) const {
  const gl::ShaderLibrary shaders = gl::testbedShaderLibrary();
  const std::string all = fitter_->glslDefines() + defines;
  MeshPrograms p;
  p.statics = shaders.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, fragment}}, all);
  p.skinned = shaders.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, fragment}}, all + "#define SKINNED 1\n");
  if (sceneGpu_.hasPatches())
    p.smooth = shaders.build({{GL_VERTEX_SHADER, "smooth_patch.vert"},
                              {GL_TESS_CONTROL_SHADER, "smooth_patch.tesc"},
                              {GL_TESS_EVALUATION_SHADER, "smooth_patch.tese"},
                              {GL_FRAGMENT_SHADER, fragment}},
                             all);
  return p;
}

void Renderer::setTessellation(GLuint smoothProgram) const {
  const Tessellation& t = settings_.tessellation;
  glProgramUniform1i(smoothProgram, kTessLevelLocation, t.mode == Tessellation::Mode::Fixed ? t.level : 0);
  glProgramUniform1f(smoothProgram, kTessToleranceLocation, t.tolerance);
  // Camera passes: a pixel spans 2 tan(fov / 2) / height of the view at depth 1.
  const float pixelPerDepth = 2.0f / (camera_.clipFromView[1][1] * static_cast<float>(settings_.height));
  glProgramUniform1f(smoothProgram, kTessPixelPerDepthLocation, pixelPerDepth);
}

void Renderer::drawScene(const MeshPrograms& programs, const glm::mat4& clipFromWorld) const {
  // Programs built with SHADOW_CASTER have no clipFromWorld; setting a missing location is a no-op.
  for (const gl::Program* program : {&programs.statics, &programs.skinned, &programs.smooth})
    if (*program) glProgramUniformMatrix4fv(program->id(), kClipFromWorldLocation, 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  glUseProgram(programs.statics.id());
  sceneGpu_.drawStatic();
  glUseProgram(programs.skinned.id());
  sceneGpu_.drawSkinned();
  if (programs.smooth) {
    setTessellation(programs.smooth.id());
    drawPatches(programs.smooth.id(), drawing_, 1);
  }
}

void Renderer::bindShadowLookup() const {
  glBindBufferBase(GL_UNIFORM_BUFFER, kFrameUniformsBinding, frameUniforms_.id());
  fitter_->bindLookup();
  if (lamps_) lamps_->bindLookup();
}

void Renderer::cameraPass() {
  glBindFramebuffer(GL_FRAMEBUFFER, cameraFramebuffer_.id());
  glViewport(0, 0, settings_.width, settings_.height);
  glEnable(GL_FRAMEBUFFER_SRGB);
  glEnable(GL_DEPTH_TEST);
  const float duskSky[4] = {kClearColor[0] * 0.35f, kClearColor[1] * 0.35f, kClearColor[2] * 0.45f, 1.0f};
  glClearNamedFramebufferfv(cameraFramebuffer_.id(), GL_COLOR, 0, lamps_ ? duskSky : kClearColor);
  if (preFramebuffer_) {
    glDepthFunc(GL_LEQUAL);  // the pre-pass laid down depth: shade only the visible surface
    glDepthMask(GL_FALSE);
  } else {
    glDepthFunc(GL_LESS);
    const float clearDepth = 1.0f;
    glClearNamedFramebufferfv(cameraFramebuffer_.id(), GL_DEPTH, 0, &clearDepth);
  }
  bindShadowLookup();
  drawing_ = Pass::Shading;
  drawScene(shade_, camera_.clipFromWorld);
  glDepthMask(GL_TRUE);
  glDisable(GL_FRAMEBUFFER_SRGB);
}

void Renderer::insetPass() {
  glBindFramebuffer(GL_FRAMEBUFFER, cameraFramebuffer_.id());
  glEnable(GL_FRAMEBUFFER_SRGB);
  // The layers side by side along the bottom edge, each a third of the image's short side (or
  // less, so that all fit across).
  const int layers = fitter_->layerCount();
  const int side = std::max(16, std::min(std::min(settings_.width, settings_.height) / 3, settings_.width / layers));
  glDisable(GL_DEPTH_TEST);
  glBindTextureUnit(kShadowDepthUnit, fitter_->shadowMap());
  glBindSampler(kShadowDepthUnit, insetSampler_.id());
  glUseProgram(inset_.id());
  glProgramUniform2f(inset_.id(), kInsetSizeLocation, static_cast<float>(side), static_cast<float>(side));
  glBindVertexArray(emptyVertexArray_.id());
  for (int k = 0; k < layers; ++k) {
    glViewport(k * side, 0, side, side);
    glProgramUniform1i(inset_.id(), kInsetLayerLocation, k);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  if (lamps_) insetLamps(side);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_FRAMEBUFFER_SRGB);
}

// The lamps' map above the sun's layers at the right edge: the atlas as one square, or per-light
// maps side by side (as many as fit), depth linearised.
void Renderer::insetLamps(int bottom) {
  const LampShadows& lamps = *lampShadows();
  const int layers = lamps.settings().rule == LampShadowRule::PerLight ? lamps.layers() : 1;
  const int room = std::max(16, std::min(settings_.width, settings_.height - bottom) / 2);
  const int side = layers == 1 ? room : std::max(16, std::min(room / 2, settings_.width / std::max(layers, 1)));
  const int shown = std::min(layers, std::max(1, settings_.width / side));
  glBindTextureUnit(kShadowDepthUnit, lamps.depthTexture());
  glProgramUniform2f(inset_.id(), kInsetSizeLocation, static_cast<float>(side), static_cast<float>(side));
  glProgramUniform1f(inset_.id(), kInsetNearOverFarLocation, kLampNearOverReach);
  for (int k = 0; k < shown; ++k) {
    glViewport(settings_.width - (k + 1) * side, bottom, side, side);
    glProgramUniform1i(inset_.id(), kInsetLayerLocation, k);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glProgramUniform1f(inset_.id(), kInsetNearOverFarLocation, 0.0f);
}

Image Renderer::readColor() const {
  std::vector<std::uint8_t> bottomUp(static_cast<std::size_t>(settings_.width) * static_cast<std::size_t>(settings_.height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(colorTarget_.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(bottomUp.size()),
                    bottomUp.data());
  return imageFromBottomUpRows(settings_.width, settings_.height, bottomUp);
}

}  // namespace shadowfit
