#include "render/renderer.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shadowfit {
namespace {

constexpr GLuint kFrameUniformsBinding = 0;  // shaders/common/frame.glsl
constexpr GLuint kShadowMapUnit = 0;         // shaders/common/shadow_lookup.glsl
constexpr GLuint kShadowDepthUnit = 1;       // shaders/shadow_inset.frag
constexpr GLint kClipFromWorldLocation = 0;  // shaders/mesh.vert
constexpr GLint kInsetSizeLocation = 0;      // shaders/shadow_inset.frag
constexpr float kClearColor[4] = {0.50f, 0.62f, 0.80f, 1.0f};

// Mirrors the Frame block of shaders/common/frame.glsl (std140).
struct FrameUniforms {
  glm::mat4 cameraClipFromWorld;
  glm::mat4 lightClipFromWorld;
  glm::vec4 wsCameraPosition;
  glm::vec4 wsLightDirection;
  glm::vec4 wsLightPosition;
  glm::vec4 lightRadiance;
  glm::vec4 spotCosines;
  glm::vec4 shadowTexel;
  glm::vec4 ambient;
};

gl::Texture makeTexture2D(GLenum format, int width, int height) {
  gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.id(), 1, format, width, height);
  return texture;
}

void requireComplete(GLuint framebuffer, const char* what) {
  const GLenum status = glCheckNamedFramebufferStatus(framebuffer, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string(what) + " framebuffer incomplete (status 0x" + std::to_string(status) + ")");
}

}  // namespace

Renderer::Renderer(const Scene& scene, const RenderSettings& settings)
    : scene_(scene), settings_(settings), sceneGpu_(scene) {
  GLint maxTexture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  if (settings.shadowResolution > maxTexture || settings.width > maxTexture || settings.height > maxTexture)
    throw std::runtime_error("this GPU's textures are at most " + std::to_string(maxTexture) + " texels per side");

  const gl::ShaderLibrary shaders;
  shadowStatic_ = shaders.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "depth_only.frag"}});
  shadowSkinned_ = shaders.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "depth_only.frag"}},
                                 "#define SKINNED 1\n");
  shadeStatic_ = shaders.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "shading.frag"}});
  shadeSkinned_ = shaders.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "shading.frag"}},
                                "#define SKINNED 1\n");
  inset_ = shaders.build({{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shadow_inset.frag"}});

  shadowMap_ = makeTexture2D(GL_DEPTH_COMPONENT32F, settings.shadowResolution, settings.shadowResolution);
  shadowFramebuffer_ = gl::createFramebuffer();
  glNamedFramebufferTexture(shadowFramebuffer_.id(), GL_DEPTH_ATTACHMENT, shadowMap_.id(), 0);
  glNamedFramebufferDrawBuffer(shadowFramebuffer_.id(), GL_NONE);
  glNamedFramebufferReadBuffer(shadowFramebuffer_.id(), GL_NONE);
  requireComplete(shadowFramebuffer_.id(), "shadow map");

  colorTarget_ = makeTexture2D(GL_SRGB8_ALPHA8, settings.width, settings.height);
  depthTarget_ = makeTexture2D(GL_DEPTH_COMPONENT32F, settings.width, settings.height);
  cameraFramebuffer_ = gl::createFramebuffer();
  glNamedFramebufferTexture(cameraFramebuffer_.id(), GL_COLOR_ATTACHMENT0, colorTarget_.id(), 0);
  glNamedFramebufferTexture(cameraFramebuffer_.id(), GL_DEPTH_ATTACHMENT, depthTarget_.id(), 0);
  requireComplete(cameraFramebuffer_.id(), "camera");

  // Point-sampled comparison (thesis Ch. 2); the inset reads raw depth through a second sampler.
  compareSampler_ = gl::createSampler();
  rawDepthSampler_ = gl::createSampler();
  for (GLuint sampler : {compareSampler_.id(), rawDepthSampler_.id()}) {
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  glSamplerParameteri(compareSampler_.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glSamplerParameteri(compareSampler_.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glSamplerParameteri(rawDepthSampler_.id(), GL_TEXTURE_COMPARE_MODE, GL_NONE);

  frameUniforms_ = gl::createBuffer();
  glNamedBufferStorage(frameUniforms_.id(), sizeof(FrameUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT);
  emptyVertexArray_ = gl::createVertexArray();
}

void Renderer::render(double time) {
  // Animate: the scene at t, bone matrices to the GPU.
  frame_ = scene_.evaluate(time);
  sceneGpu_.uploadSkinning(frame_);
  const Light& light = scene_.light(settings_.light);
  camera_ = cameraMatrices(frame_.camera, static_cast<float>(settings_.width) / static_cast<float>(settings_.height),
                           frame_.wsBounds);
  lightFit_ = fitToSceneBounds(light, frame_.wsBounds, settings_.shadowResolution);

  FrameUniforms u{};
  u.cameraClipFromWorld = camera_.clipFromWorld;
  u.lightClipFromWorld = lightFit_.clipFromWorld();
  u.wsCameraPosition = glm::vec4(camera_.wsEye, 1.0f);
  u.wsLightDirection = glm::vec4(glm::normalize(light.wsDirection), light.type == LightType::Sun ? 0.0f : 1.0f);
  u.wsLightPosition = glm::vec4(light.wsPosition, 1.0f);
  u.lightRadiance = glm::vec4(light.color * light.intensity, 0.0f);
  u.spotCosines = glm::vec4(std::cos(light.innerHalfAngle), std::cos(light.outerHalfAngle), 0.0f, 0.0f);
  u.shadowTexel = glm::vec4(lightFit_.texelSizeAt0, lightFit_.texelSizePerDistance, settings_.bias.constantTexels,
                            settings_.bias.slopeTexels);
  u.ambient = glm::vec4(0.16f, 0.18f, 0.22f, 0.0f);
  glNamedBufferSubData(frameUniforms_.id(), 0, sizeof(u), &u);

  // Clip space depth in [0, 1] for both the light and the camera (better float depth precision).
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glDisable(GL_CULL_FACE);  // thin geometry (railing bars, arch faces) must cast from both sides
  shadowPass();
  cameraPass();
  if (settings_.inset) insetPass();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::shadowPass() {
  glBindFramebuffer(GL_FRAMEBUFFER, shadowFramebuffer_.id());
  glViewport(0, 0, settings_.shadowResolution, settings_.shadowResolution);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  const float clearDepth = 1.0f;
  glClearNamedFramebufferfv(shadowFramebuffer_.id(), GL_DEPTH, 0, &clearDepth);
  drawScene(shadowStatic_.id(), shadowSkinned_.id(), lightFit_.clipFromWorld());
}

void Renderer::drawScene(GLuint staticProgram, GLuint skinnedProgram, const glm::mat4& clipFromWorld) const {
  glUseProgram(staticProgram);
  glProgramUniformMatrix4fv(staticProgram, kClipFromWorldLocation, 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  sceneGpu_.drawStatic();
  glUseProgram(skinnedProgram);
  glProgramUniformMatrix4fv(skinnedProgram, kClipFromWorldLocation, 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  sceneGpu_.drawSkinned();
}

void Renderer::bindShadowLookup() const {
  glBindBufferBase(GL_UNIFORM_BUFFER, kFrameUniformsBinding, frameUniforms_.id());
  glBindTextureUnit(kShadowMapUnit, shadowMap_.id());
  glBindSampler(kShadowMapUnit, compareSampler_.id());
}

void Renderer::cameraPass() {
  glBindFramebuffer(GL_FRAMEBUFFER, cameraFramebuffer_.id());
  glViewport(0, 0, settings_.width, settings_.height);
  glEnable(GL_FRAMEBUFFER_SRGB);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glClearNamedFramebufferfv(cameraFramebuffer_.id(), GL_COLOR, 0, kClearColor);
  const float clearDepth = 1.0f;
  glClearNamedFramebufferfv(cameraFramebuffer_.id(), GL_DEPTH, 0, &clearDepth);
  bindShadowLookup();
  drawScene(shadeStatic_.id(), shadeSkinned_.id(), camera_.clipFromWorld);
}

void Renderer::insetPass() {
  const int side = std::max(16, std::min(settings_.width, settings_.height) / 3);
  glViewport(0, 0, side, side);
  glDisable(GL_DEPTH_TEST);
  glBindTextureUnit(kShadowDepthUnit, shadowMap_.id());
  glBindSampler(kShadowDepthUnit, rawDepthSampler_.id());
  glUseProgram(inset_.id());
  glProgramUniform2f(inset_.id(), kInsetSizeLocation, static_cast<float>(side), static_cast<float>(side));
  glBindVertexArray(emptyVertexArray_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_DEPTH_TEST);
}

Image Renderer::readColor() const {
  Image image;
  image.width = settings_.width;
  image.height = settings_.height;
  const std::size_t rowBytes = static_cast<std::size_t>(image.width) * 4;
  std::vector<std::uint8_t> bottomUp(rowBytes * static_cast<std::size_t>(image.height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(colorTarget_.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(bottomUp.size()),
                    bottomUp.data());
  image.rgba.resize(bottomUp.size());
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&bottomUp[static_cast<std::size_t>(image.height - 1 - y) * rowBytes], rowBytes,
                &image.rgba[static_cast<std::size_t>(y) * rowBytes]);
  return image;
}

}  // namespace shadowfit
