// The testbed's renderer, built on the library's LightFitter like an engine would use it. Per frame:
// animate (bone matrices); for the fitted techniques S' (fit-shadowed), a camera pre-pass (depth,
// and the control texture in that mode) and the reduction + fit on the GPU; the shadow pass into a
// DEPTH_COMPONENT32F map set (one layer per partition or cascade); the camera pass (Lambert +
// ambient, shadow lookup); optionally the layers as an inset. Renders offscreen; read the result
// with readColor().
#pragma once

#include "gl/gl_handles.hpp"
#include "gl/shader_library.hpp"
#include "render/lamp_casters.hpp"
#include "lamps/shadow_atlas_access.hpp"
#include "render/camera.hpp"
#include "render/caster_pass.hpp"
#include "render/caster_culling.hpp"
#include "render/pass_timers.hpp"
#include "render/scene_gpu.hpp"
#include "render/tessellation.hpp"
#include "scene/scene.hpp"
#include "util/image.hpp"

#include <shadowfit/light_fit.hpp>
#include <shadowfit/light_fitter.hpp>
#include <shadowfit/light_fitter_probe.hpp>  // the testbed reads its crops back for tools

#include <memory>
#include <utility>
#include <vector>

namespace shadowfit {


struct RenderSettings {
  int width = 1280;
  int height = 720;
  bool inset = false;  // draw the shadow map in the lower-left corner
  // The light that casts the shadow (fit.light: a point light's set is always its six cube faces),
  // the technique and everything the library owns: shadow resolution, filter, bias, layers.
  LightFitSettings fit;
  CasterDrawing casterPass = CasterDrawing::PerLayer;
  // Research: the light passes (S', the layers, the lamps' slots) draw cut-outs (Material::cutsOut)
  // opaque, as before alpha was honoured, while the camera passes and the truth cut them out: the
  // error that drawing them opaque makes.
  bool opaqueCasters = false;
  // Smooth characters: flat cage, or patches tessellated N times or to the pass's pixels.
  Tessellation tessellation;
  // The scene's lamps (Scene::lights' spot and point lights): shaded in the camera pass, each
  // shadowed where this rule gives it a slot (src/lamps/).
  LampShadowSettings lamps;
};

// One pass's programs for the three kinds of mesh: static and skinned (mesh.vert without and with
// SKINNED) and smooth characters' patches (smooth_patch.vert, .tesc, .tese; none when the scene has
// no patches to draw).
struct MeshPrograms {
  gl::Program statics, skinned, smooth;
};

class Renderer {
 public:
  // The scene must outlive the renderer. Needs a current OpenGL 4.5 context.
  Renderer(const Scene& scene, const RenderSettings& settings);

  void render(double time);
  Image readColor() const;

  // For passes that reuse the frame (the metrics pass): builds a pass's programs on `fragment`
  // with the library's defines and `defines`; draws every mesh with them into a target of the
  // camera's size; binds what shadowfit/lookup.glsl and common/frame.glsl read. Valid after
  // render(). Each draw binds its material (shaders/common/alpha_cutout.glsl).
  MeshPrograms buildMeshPrograms(const char* fragment, const std::string& defines) const;
  void drawScene(const MeshPrograms& programs, const glm::mat4& clipFromWorld) const;
  void bindShadowLookup() const;
  // Patches drawn per pass and copy (0 without smooth characters or in the flat-cage mode).
  int patchCount() const { return sceneGpu_.patchCount(); }

  // GPU time per pass, read a few frames late (never stalls).
  PassTimers& timers() { return timers_; }
  // Diagnostics (waits for the GPU): the samples of the last frame's shadow pass that passed the
  // depth test (GL_SAMPLES_PASSED: the depth fragments written, over every layer), counted from
  // the next render() once enabled. (GL_FRAGMENT_SHADER_INVOCATIONS counts 0 on llvmpipe for the
  // depth-only pass.)
  void setCountShadowSamples(bool count);
  std::uint64_t lastShadowSamples() const;
  // Diagnostics (waits for the GPU after each patch draw): the triangles the tessellator made of
  // the smooth characters' patches in each pass of the last frame (GL_PRIMITIVES_GENERATED;
  // Coarse, PrePass, Shadow and Shading; Shading counts the metrics pass's draws too when one
  // runs), counted from the next render() once enabled.
  void setCountPatchTriangles(bool count);
  const std::array<std::uint64_t, kPassCount>& patchTriangles() const { return patchTriangles_; }

  const RenderSettings& settings() const { return settings_; }
  bool layeredCasters() const { return settings_.casterPass == CasterDrawing::Layered && settings_.fit.layerCount() > 1; }
  bool culledCasters() const { return settings_.casterPass == CasterDrawing::Culled; }
  const SceneFrame& frame() const { return frame_; }
  // The scene fit of this frame (the crops T are on the GPU: probe::readLayers(fitter()) to see them).
  const LightTransform& lightTransform() const { return lightFit_; }
  const LightFitter& fitter() const { return *fitter_; }
  LightFitter& fitter() { return *fitter_; }
  GLuint cameraDepthTexture() const { return depthTarget_.id(); }
  GLuint controlTexture() const { return controlTarget_.id(); }
  const CameraMatrices& camera() const { return camera_; }
  // The shadow-map set: a GL_TEXTURE_2D_ARRAY of fitter().layerCount() layers.
  GLuint shadowMapTexture() const { return fitter_->shadowMap(); }
  // The lamps' shadows (null when the scene has no lamps): the library's ShadowAtlas, which the
  // frame drives through its public calls, and for the metrics its LampShadows.
  const ShadowAtlas* lampAtlas() const { return lamps_.get(); }
  const LampShadows* lampShadows() const { return lamps_ ? lampShadowsOf(std::as_const(*lamps_)) : nullptr; }
  LampShadows* lampShadows() { return lamps_ ? &lampShadowsOf(*lamps_) : nullptr; }
  const LampCasterLists* lampCasterLists() const { return lampCasterLists_.get(); }
  // The finished frame (sRGB colour): blit it to show it (the viewer does).
  GLuint colorFramebuffer() const { return cameraFramebuffer_.id(); }

 private:
  void coarsePass();
  void prePass();
  void shadowPass();
  // The lamps' shadows: their S' (fit-atlas +shadowed), the one reduction and allocation, the slots.
  void lampPasses();
  void setUpLamps(int maxTexture);
  // The lamps' caster draws for the atlas's passes: a static pass draws the static instances within
  // its lamp's reach, a moving one the characters.
  ShadowAtlas::DrawCasters lampCasterDraws();
  void drawCasters(int layer, int copies) const;
  void setTessellation(GLuint smoothProgram) const;
  void drawPatches(GLuint program, Pass pass, int copies) const;
  void cameraPass();
  void insetPass();
  void insetLamps(int bottom);

  const Scene& scene_;
  RenderSettings settings_;
  SceneGpu sceneGpu_;
  std::unique_ptr<LightFitter> fitter_;
  MeshPrograms shadow_, coarse_, pre_, shade_;
  gl::Program inset_;
  std::unique_ptr<ShadowAtlas> lamps_;
  std::unique_ptr<LampCasterLists> lampCasterLists_;  // the static instances within each lamp's reach
  MeshPrograms lampCasters_;  // mesh.vert with the slot's clipFromWorld (statics: CULLED_CASTERS), depth only
  gl::Program lampCastersAll_;  // +nocull: the statics without the lists
  gl::Texture colorTarget_, depthTarget_, controlTarget_;
  gl::Framebuffer layeredShadowFramebuffer_;           // all the fitter's layers (CasterDrawing::Layered)
  std::unique_ptr<CasterCulling> culling_;            // CasterDrawing::Culled
  gl::Program shadowCulled_;                          // static casters drawn from the cull lists
  gl::Framebuffer cameraFramebuffer_, preFramebuffer_;
  gl::Sampler insetSampler_;
  gl::Buffer frameUniforms_;
  gl::VertexArray emptyVertexArray_;
  gl::Query shadowSamples_;  // setCountShadowSamples
  gl::Query patchPrimitives_;  // setCountPatchTriangles
  mutable std::array<std::uint64_t, kPassCount> patchTriangles_{};
  Pass drawing_ = Pass::Shading;  // the pass drawScene() draws for
  PassTimers timers_;
  SceneFrame frame_;
  CameraMatrices camera_;
  LightTransform lightFit_;
};

}  // namespace shadowfit
