// LightFitter: the reduction (thesis §4.2) and the fit (§3.1-3.4) on the GPU.
#include <shadowfit/light_fitter.hpp>

#include "gl/embedded_shaders.hpp"
#include "gl/gl_handles.hpp"
#include "gl/shader_library.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <vector>

namespace shadowfit {
namespace {

// Mirrors the ShadowfitLight block of shaders/shadowfit/light_space.glsl (std430).
struct FittedLightGpu {
  glm::mat4 lightViewFromWorld;
  glm::mat4 lightClipFromView;
  glm::vec4 baseParams;
  glm::vec4 baseTexel;
  glm::vec4 cropScale;
  glm::vec4 cropBias;
  glm::vec4 boundsMin;
  glm::vec4 boundsMax;
};

// Mirrors ShadowfitBounds in shaders/shadowfit/reduce.comp.
struct BoundsGpu {
  std::uint32_t minBits[3];
  std::uint32_t maxBits[3];
  std::uint32_t count;
};

constexpr BoundsGpu kEmptyBounds = {{0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu}, {0u, 0u, 0u}, 0u};
constexpr GLint kWorldFromCameraClipLocation = 0;  // reduce.comp
constexpr GLint kTilePixelsLocation = 1;           // reduce.comp
constexpr GLint kLightClipFromWorldLocation = 2;   // reduce.comp
constexpr GLint kLightViewZRowLocation = 3;        // reduce.comp
constexpr GLint kCropSettingsLocation = 0;         // fit.comp
constexpr GLint kCoarseTexelScaleLocation = 20;    // keep_pixel.glsl
constexpr GLuint kControlImageUnit = 0;            // reduce.comp with SHADOWFIT_WRITE_CONTROL
// Pixels per invocation per axis (multi-group): 16 x 16 invocations x 8 x 8 pixels = SDSM's 128 x 128
// pixel tiles; on llvmpipe 8 beat 4 (13.4 against 17.3 ms at 720p) and 2 (29.4 ms).
constexpr int kTile = 8;

gl::Buffer makeBuffer(GLsizeiptr size) {
  gl::Buffer buffer = gl::createBuffer();
  glNamedBufferStorage(buffer.id(), size, nullptr, GL_DYNAMIC_STORAGE_BIT);
  return buffer;
}

// Min/max over the kept pixels of a control image, exactly as the GPU does it (ordered bits).
BoundsGpu reduceOnCpu(const std::vector<glm::vec4>& control) {
  BoundsGpu b = kEmptyBounds;
  for (const glm::vec4& c : control) {
    if (!(c.w > 0.5f)) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t bits = orderedBitsFromFloat(c[k]);
      b.minBits[k] = std::min(b.minBits[k], bits);
      b.maxBits[k] = std::max(b.maxBits[k], bits);
    }
    ++b.count;
  }
  return b;
}

}  // namespace

const char* toString(FitTechnique technique) {
  switch (technique) {
    case FitTechnique::SceneBounds: return "basic";
    case FitTechnique::VisiblePixels: return "fit-visible";
    case FitTechnique::ShadowedPixels: return "fit-shadowed";
  }
  return "?";
}

struct LightFitter::Impl {
  gl::Buffer light, coarseLight, bounds;
  gl::Texture coarseMap, controlCopy;
  gl::Framebuffer coarseFramebuffer;
  gl::Sampler rawNearest;
  gl::Program reduce, reduceWriting, fit;
  int controlWidth = 0, controlHeight = 0;
  bool keepControl = false;
  // Camera clip -> world -> scene-fit light (see shadowfitBaseLightFromCameraClip).
  glm::mat4 worldFromCameraClip{1.0f}, lightClipFromWorld{1.0f};
  glm::vec4 lightViewZRow{0.0f};
  // recentCrop(): copies of the light buffer, each with the fence of the frame that wrote it.
  struct CropCopy {
    gl::Buffer buffer;
    GLsync fence = nullptr;
  };
  std::array<CropCopy, 3> cropCopies;
  std::size_t nextCropCopy = 0;
  std::optional<LightCrop> latestCrop;

  ~Impl() {
    for (CropCopy& c : cropCopies)
      if (c.fence) glDeleteSync(c.fence);
  }
};

namespace {

LightCrop cropOf(const FittedLightGpu& g) {
  LightCrop crop;
  crop.scale = glm::vec3(g.cropScale);
  crop.bias = glm::vec3(g.cropBias);
  crop.fitted = g.cropBias.w > 0.5f;
  return crop;
}

}  // namespace

LightFitter::LightFitter(const LightFitSettings& settings) : settings_(settings), impl_(std::make_unique<Impl>()) {
  if (settings.shadowResolution < 16 || settings.coarseDivisor < 1)
    throw std::invalid_argument("LightFitter: bad shadow resolution or coarse divisor");
  Impl& s = *impl_;
  s.light = makeBuffer(sizeof(FittedLightGpu));
  s.coarseLight = makeBuffer(sizeof(FittedLightGpu));
  s.bounds = makeBuffer(sizeof(BoundsGpu));
  s.rawNearest = gl::createSampler();
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
  if (needsCoarsePass()) {
    s.coarseMap = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(s.coarseMap.id(), 1, GL_DEPTH_COMPONENT32F, coarseResolution(), coarseResolution());
    s.coarseFramebuffer = gl::createFramebuffer();
    glNamedFramebufferTexture(s.coarseFramebuffer.id(), GL_DEPTH_ATTACHMENT, s.coarseMap.id(), 0);
    glNamedFramebufferDrawBuffer(s.coarseFramebuffer.id(), GL_NONE);
    glNamedFramebufferReadBuffer(s.coarseFramebuffer.id(), GL_NONE);
  }
  if (settings.technique == FitTechnique::SceneBounds) return;

  std::string defines;
  if (settings.source == ControlSource::CameraDepth) defines += "#define SHADOWFIT_SOURCE_DEPTH 1\n";
  if (settings.reduction == Reduction::GpuSingleGroup) defines += "#define SHADOWFIT_SINGLE_GROUP 1\n";
  if (needsCoarsePass()) defines += "#define SHADOWFIT_FIT_SHADOWED 1\n";
  const gl::ShaderLibrary shaders;
  s.reduce = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/reduce.comp"}}, defines);
  if (settings.source == ControlSource::CameraDepth)
    s.reduceWriting = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/reduce.comp"}}, defines + "#define SHADOWFIT_WRITE_CONTROL 1\n");
  s.fit = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/fit.comp"}});
  if (needsCoarsePass())
    for (const gl::Program* program : {&s.reduce, &s.reduceWriting})
      if (*program) glProgramUniform1f(program->id(), kCoarseTexelScaleLocation, coarseTexelScale());
}

LightFitter::~LightFitter() = default;

int LightFitter::coarseResolution() const { return std::max(16, settings_.shadowResolution / settings_.coarseDivisor); }
float LightFitter::coarseTexelScale() const {
  return static_cast<float>(settings_.shadowResolution) / static_cast<float>(coarseResolution());
}
unsigned LightFitter::lightBuffer() const { return impl_->light.id(); }
unsigned LightFitter::coarseLightBuffer() const { return impl_->coarseLight.id(); }
unsigned LightFitter::coarseFramebuffer() const { return impl_->coarseFramebuffer.id(); }
unsigned LightFitter::coarseMap() const { return impl_->coarseMap.id(); }
unsigned LightFitter::boundsBuffer() const { return impl_->bounds.id(); }
unsigned LightFitter::reconstructedControl() const { return impl_->controlCopy.id(); }
void LightFitter::setKeepReconstructedControl(bool keep) { impl_->keepControl = keep; }

CropSettings LightFitter::cropSettings() const {
  CropSettings c;
  c.resolution = settings_.shadowResolution;
  c.paddingTexels = settings_.paddingTexels;
  c.tightDepth = settings_.depthRange == DepthRange::Tight;
  return c;
}

void LightFitter::beginFrame(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld) {
  FittedLightGpu g{};
  g.lightViewFromWorld = sceneFit.lightFromWorld;
  g.lightClipFromView = sceneFit.clipFromLight;
  g.baseParams = glm::vec4(sceneFit.nearPlane, sceneFit.farPlane,
                           settings_.lightDepth == LightDepth::Linear ? 1.0f : 0.0f, sceneFit.perspective ? 1.0f : 0.0f);
  g.baseTexel = glm::vec4(sceneFit.texelSizeAt0, sceneFit.texelSizePerDistance, 0.0f, 0.0f);
  g.cropScale = glm::vec4(1.0f);
  g.cropBias = glm::vec4(0.0f);
  glNamedBufferSubData(impl_->light.id(), 0, sizeof(g), &g);
  // S' is the same scene fit at a coarser resolution: texels `coarseDivisor` times larger.
  g.baseTexel *= coarseTexelScale();
  glNamedBufferSubData(impl_->coarseLight.id(), 0, sizeof(g), &g);
  impl_->worldFromCameraClip = glm::mat4(glm::inverse(glm::dmat4(cameraClipFromWorld)));
  impl_->lightClipFromWorld = glm::mat4(glm::dmat4(sceneFit.clipFromLight) * glm::dmat4(sceneFit.lightFromWorld));
  const glm::mat4& view = sceneFit.lightFromWorld;
  impl_->lightViewZRow = glm::vec4(view[0][2], view[1][2], view[2][2], view[3][2]);
}

void LightFitter::bindKeepTest() const {
  glBindBufferBase(GL_UNIFORM_BUFFER, kLightBinding, impl_->light.id());
  if (!needsCoarsePass()) return;
  glBindTextureUnit(kCoarseDepthUnit, impl_->coarseMap.id());
  glBindSampler(kCoarseDepthUnit, impl_->rawNearest.id());
}

void LightFitter::fit(unsigned input, int width, int height) {
  if (settings_.technique == FitTechnique::SceneBounds) return;
  Impl& s = *impl_;
  glNamedBufferSubData(s.bounds.id(), 0, sizeof(BoundsGpu), &kEmptyBounds);
  bindKeepTest();
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBoundsBinding, s.bounds.id());
  glBindTextureUnit(kInputUnit, input);
  glBindSampler(kInputUnit, s.rawNearest.id());

  const bool fromDepth = settings_.source == ControlSource::CameraDepth;
  const bool writeControl = fromDepth && (s.keepControl || settings_.reduction == Reduction::Cpu);
  if (writeControl && (s.controlWidth != width || s.controlHeight != height)) {
    s.controlCopy = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(s.controlCopy.id(), 1, GL_RGBA32F, width, height);
    s.controlWidth = width;
    s.controlHeight = height;
  }
  const bool single = settings_.reduction == Reduction::GpuSingleGroup;
  const int groupSide = single ? 32 : 16;
  const glm::ivec2 tile = single ? glm::ivec2((width + 31) / 32, (height + 31) / 32) : glm::ivec2(kTile);
  const GLuint program = writeControl ? s.reduceWriting.id() : s.reduce.id();
  const bool gpuReduce = settings_.reduction != Reduction::Cpu;
  if (gpuReduce || fromDepth) {
    glUseProgram(program);
    glProgramUniformMatrix4fv(program, kWorldFromCameraClipLocation, 1, GL_FALSE, glm::value_ptr(s.worldFromCameraClip));
    glProgramUniformMatrix4fv(program, kLightClipFromWorldLocation, 1, GL_FALSE, glm::value_ptr(s.lightClipFromWorld));
    glProgramUniform4fv(program, kLightViewZRowLocation, 1, glm::value_ptr(s.lightViewZRow));
    glProgramUniform2i(program, kTilePixelsLocation, tile.x, tile.y);
    if (writeControl) glBindImageTexture(kControlImageUnit, s.controlCopy.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    const GLuint groupsX = single ? 1u : static_cast<GLuint>((width + groupSide * kTile - 1) / (groupSide * kTile));
    const GLuint groupsY = single ? 1u : static_cast<GLuint>((height + groupSide * kTile - 1) / (groupSide * kTile));
    glDispatchCompute(groupsX, groupsY, 1);
  }
  if (!gpuReduce) {
    // Table 4-1's CPU column: the frame waits here for the GPU, then uploads the result.
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    std::vector<glm::vec4> control(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    glGetTextureImage(fromDepth ? s.controlCopy.id() : input, 0, GL_RGBA, GL_FLOAT,
                      static_cast<GLsizei>(control.size() * sizeof(glm::vec4)), control.data());
    const BoundsGpu b = reduceOnCpu(control);
    glNamedBufferSubData(s.bounds.id(), 0, sizeof(BoundsGpu), &b);
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  runFitPass();
}

void LightFitter::runFitPass() {
  Impl& s = *impl_;
  if (!s.fit) s.fit = gl::ShaderLibrary().build({{GL_COMPUTE_SHADER, "shadowfit/fit.comp"}});
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBoundsBinding, s.bounds.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kLightBinding, s.light.id());  // fit.comp writes it
  glUseProgram(s.fit.id());
  const CropSettings c = cropSettings();
  glProgramUniform4f(s.fit.id(), kCropSettingsLocation, static_cast<float>(c.resolution), c.paddingTexels,
                     c.tightDepth ? 1.0f : 0.0f, c.minExtent);
  glDispatchCompute(1, 1, 1);
  // The shadow pass's vertex shader and the lookups read the crop from the storage buffer.
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

void LightFitter::fitBounds(const LightBounds& bounds) {
  BoundsGpu b = kEmptyBounds;
  for (int k = 0; k < 3; ++k) {
    b.minBits[k] = orderedBitsFromFloat(bounds.min[k]);
    b.maxBits[k] = orderedBitsFromFloat(bounds.max[k]);
  }
  b.count = bounds.count;
  glNamedBufferSubData(impl_->bounds.id(), 0, sizeof(BoundsGpu), &b);
  runFitPass();
}

LightBounds LightFitter::readBounds() const {
  BoundsGpu b{};
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(impl_->bounds.id(), 0, sizeof(b), &b);
  LightBounds out;
  out.count = b.count;
  if (b.count == 0) return out;
  for (int k = 0; k < 3; ++k) {
    out.min[k] = floatFromOrderedBits(b.minBits[k]);
    out.max[k] = floatFromOrderedBits(b.maxBits[k]);
  }
  return out;
}

LightCrop LightFitter::readCrop() const {
  FittedLightGpu g{};
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(impl_->light.id(), 0, sizeof(g), &g);
  return cropOf(g);
}

std::optional<LightCrop> LightFitter::recentCrop() {
  Impl& s = *impl_;
  // Oldest first: take every copy the GPU has finished, newest last.
  for (std::size_t k = 0; k < s.cropCopies.size(); ++k) {
    Impl::CropCopy& c = s.cropCopies[(s.nextCropCopy + k) % s.cropCopies.size()];
    if (!c.fence) continue;
    const GLenum state = glClientWaitSync(c.fence, 0, 0);
    if (state != GL_ALREADY_SIGNALED && state != GL_CONDITION_SATISFIED) continue;
    FittedLightGpu g{};
    glGetNamedBufferSubData(c.buffer.id(), 0, sizeof(g), &g);  // finished: no wait
    s.latestCrop = cropOf(g);
    glDeleteSync(c.fence);
    c.fence = nullptr;
  }
  Impl::CropCopy& c = s.cropCopies[s.nextCropCopy];
  if (!c.fence) {  // else this slot is still in flight: skip this frame's copy
    if (!c.buffer) c.buffer = makeBuffer(sizeof(FittedLightGpu));
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glCopyNamedBufferSubData(s.light.id(), c.buffer.id(), 0, 0, sizeof(FittedLightGpu));
    c.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    s.nextCropCopy = (s.nextCropCopy + 1) % s.cropCopies.size();
  }
  return s.latestCrop;
}

std::string LightFitter::glslSource(const std::string& path) {
  for (const gl::EmbeddedShader& shader : gl::embeddedShaders())
    if (path == shader.path) return shader.source;
  throw std::invalid_argument("no shadowfit GLSL file named " + path);
}

}  // namespace shadowfit
