// The testbed's renderer: per frame, animate (bone matrices), a shadow pass into a
// DEPTH_COMPONENT32F map, a camera pass with Lambert + ambient shading and the shadow lookup, and
// optionally the shadow map as an inset. Renders offscreen; read the result with readColor().
#pragma once

#include "gl/gl_handles.hpp"
#include "gl/shader_library.hpp"
#include "render/camera.hpp"
#include "render/scene_gpu.hpp"
#include "report/image.hpp"
#include "scene/scene.hpp"

#include <shadowfit/light_fit.hpp>

namespace shadowfit {

// Bias in units of the fitted shadow-map texel's world size (see shaders/common/shadow_lookup.glsl).
struct ShadowBias {
  float constantTexels = 0.5f;
  float slopeTexels = 1.0f;
};

struct RenderSettings {
  int width = 1280;
  int height = 720;
  int shadowResolution = 2048;
  LightType light = LightType::Sun;
  bool inset = false;  // draw the shadow map in the lower-left corner
  ShadowBias bias;
};

class Renderer {
 public:
  // The scene must outlive the renderer. Needs a current OpenGL 4.5 context.
  Renderer(const Scene& scene, const RenderSettings& settings);

  void render(double time);
  Image readColor() const;

  // For passes that reuse the frame (the metrics pass): draws every mesh with the given programs
  // (built from mesh.vert without and with SKINNED), and binds what common/shadow_lookup.glsl and
  // common/frame.glsl read. Valid after render().
  void drawScene(GLuint staticProgram, GLuint skinnedProgram, const glm::mat4& clipFromWorld) const;
  void bindShadowLookup() const;

  const RenderSettings& settings() const { return settings_; }
  const SceneFrame& frame() const { return frame_; }
  const LightTransform& lightTransform() const { return lightFit_; }
  const CameraMatrices& camera() const { return camera_; }
  GLuint shadowMapTexture() const { return shadowMap_.id(); }

 private:
  void shadowPass();
  void cameraPass();
  void insetPass();

  const Scene& scene_;
  RenderSettings settings_;
  SceneGpu sceneGpu_;
  gl::Program shadowStatic_, shadowSkinned_, shadeStatic_, shadeSkinned_, inset_;
  gl::Texture shadowMap_, colorTarget_, depthTarget_;
  gl::Framebuffer shadowFramebuffer_, cameraFramebuffer_;
  gl::Sampler compareSampler_, rawDepthSampler_;
  gl::Buffer frameUniforms_;
  gl::VertexArray emptyVertexArray_;
  SceneFrame frame_;
  CameraMatrices camera_;
  LightTransform lightFit_;
};

}  // namespace shadowfit
