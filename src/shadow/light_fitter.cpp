// LightFitter: the reduction (thesis §4.2) and the fit (§3.1-3.4) on the GPU, for one map or a
// set of K layers (depth partitions; cascades are set from the CPU).
#include <shadowfit/light_fitter.hpp>

#include "gl/embedded_shaders.hpp"
#include "shadow/gl_binding_guard.hpp"
#include "gl/gl_handles.hpp"
#include "gl/shader_library.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <vector>

namespace shadowfit {
namespace {

// Mirrors the ShadowfitLight block of shaders/shadowfit/light_space.glsl: std140 for its readers,
// std430 for the fit pass, the same offsets since it holds only mat4, vec4 and vec4 arrays.
struct FittedLightGpu {
  glm::mat4 lightViewFromWorld;
  glm::mat4 lightClipFromView;
  glm::vec4 baseParams;
  glm::vec4 baseTexel;
  glm::vec4 cameraDepthRow;
  glm::vec4 layerParams;
  glm::vec4 layoutParams;
  glm::vec4 lookupBias;
  glm::vec4 lookupParams;
  glm::vec4 cropScale[kMaxLayers];
  glm::vec4 cropBias[kMaxLayers];
  glm::vec4 boundsMin[kMaxLayers];
  glm::vec4 boundsMax[kMaxLayers];
  glm::vec4 stableSteps[kMaxLayers];  // written by the fit pass only; last, so beginFrame() leaves it
};
// The std140 offsets of the GLSL block, member by member.
static_assert(sizeof(glm::vec4) == 16 && sizeof(glm::mat4) == 64 && alignof(glm::vec4) <= 16);
static_assert(offsetof(FittedLightGpu, lightClipFromView) == 64 && offsetof(FittedLightGpu, baseParams) == 128);
static_assert(offsetof(FittedLightGpu, baseTexel) == 144 && offsetof(FittedLightGpu, cameraDepthRow) == 160);
static_assert(offsetof(FittedLightGpu, layerParams) == 176 && offsetof(FittedLightGpu, layoutParams) == 192);
static_assert(offsetof(FittedLightGpu, lookupBias) == 208 && offsetof(FittedLightGpu, lookupParams) == 224);
static_assert(offsetof(FittedLightGpu, cropScale) == 240 && offsetof(FittedLightGpu, cropBias) == 240 + 16 * kMaxLayers);
static_assert(offsetof(FittedLightGpu, boundsMin) == 240 + 32 * kMaxLayers &&
              offsetof(FittedLightGpu, boundsMax) == 240 + 48 * kMaxLayers);
static_assert(offsetof(FittedLightGpu, stableSteps) == 240 + 64 * kMaxLayers);
static_assert(sizeof(FittedLightGpu) == 240 + 80 * kMaxLayers);
// What the CPU writes each frame: everything before the fit pass's own state.
constexpr std::size_t kCpuWrittenLightBytes = offsetof(FittedLightGpu, stableSteps);

// Mirrors ShadowfitBox and ShadowfitBounds in shaders/shadowfit/bounds_buffer.glsl: light x, y,
// z and view depth.
struct BoxGpu {
  std::uint32_t minBits[4] = {0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu};
  std::uint32_t maxBits[4] = {0u, 0u, 0u, 0u};
  std::uint32_t count = 0;
  std::uint32_t unused[3] = {0u, 0u, 0u};
};
struct BoundsGpu {
  BoxGpu kept;
  BoxGpu layers[kMaxLayers];
  BoxGpu tiles[kMaxLayers];
};
// std430: uint arrays are tightly packed, so each box is 12 uints; a box array has no padding.
static_assert(offsetof(BoxGpu, maxBits) == 16 && offsetof(BoxGpu, count) == 32 && sizeof(BoxGpu) == 48);
static_assert(offsetof(BoundsGpu, layers) == 48 && offsetof(BoundsGpu, tiles) == 48 * (1 + kMaxLayers) &&
              sizeof(BoundsGpu) == 48 * (1 + 2 * kMaxLayers));

BoundsGpu emptyBounds() { return BoundsGpu{}; }

// Every binding as the #defines shadowfit/bindings.glsl reads (the defaults included, so that
// what a program was built with is visible in its source).
std::string bindingDefines(const GpuBindings& b) {
  std::string out;
  auto add = [&](const char* name, unsigned value) { out += std::string("#define ") + name + " " + std::to_string(value) + "\n"; };
  add("SHADOWFIT_LIGHT_BINDING", b.lightBlock);
  add("SHADOWFIT_BOUNDS_BINDING", b.boundsBlock);
  add("SHADOWFIT_INPUT_UNIT", b.inputUnit);
  add("SHADOWFIT_COARSE_DEPTH_UNIT", b.coarseDepthUnit);
  add("SHADOWFIT_CONTROL_IMAGE_UNIT", b.controlImageUnit);
  add("SHADOWFIT_SHADOW_MAP_UNIT", b.shadowMapUnit);
  add("SHADOWFIT_SHADOW_DEPTH_UNIT", b.shadowDepthUnit);
  add("SHADOWFIT_SHADOW_LINEAR_UNIT", b.shadowLinearUnit);
  add("SHADOWFIT_COARSE_MAP_UNIT", b.coarseMapUnit);
  return out;
}
constexpr GLint kWorldFromCameraClipLocation = 0;  // reduce.comp
constexpr GLint kTilePixelsLocation = 1;           // reduce.comp
constexpr GLint kLightClipFromWorldLocation = 2;   // reduce.comp
constexpr GLint kLightViewZRowLocation = 3;        // reduce.comp
constexpr GLint kCropSettingsLocation = 0;         // fit.comp
constexpr GLint kPartitionLayoutLocation = 1;      // fit.comp
constexpr GLint kStabilizeLocation = 2;            // fit.comp
// fit-counted spreads its pair cells over blocks of this many grid cells per side (coarse_min.comp).
constexpr int kSpreadBlock = 4;
// Pixels per invocation per axis (multi-group): 16 x 16 invocations x 8 x 8 pixels = SDSM's 128 x 128
// pixel tiles; on llvmpipe 8 beat 4 (13.4 against 17.3 ms at 720p) and 2 (29.4 ms).
constexpr int kTile = 8;

// Min/max over the kept pixels of a control image, exactly as the GPU does it (ordered bits);
// one layer (the CPU path serves K = 1 only).
BoundsGpu reduceOnCpu(const std::vector<glm::vec4>& control) {
  BoundsGpu out = emptyBounds();
  BoxGpu& b = out.layers[0];
  for (const glm::vec4& c : control) {
    if (!(c.w > 0.0f)) continue;
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t bits = orderedBitsFromFloat(c[k]);
      b.minBits[k] = std::min(b.minBits[k], bits);
      b.maxBits[k] = std::max(b.maxBits[k], bits);
    }
    ++b.count;
  }
  return out;
}

}  // namespace

struct LightFitter::Impl {
  gl::Buffer light, coarseLight, bounds;
  gl::Texture coarseMap, coarseMin, casterGrid, controlCopy;
  gl::Texture spreadScratch[3];  // fit-counted: the pair cells, their block minima, spread along x
  gl::Framebuffer coarseFramebuffer;
  gl::Sampler rawNearest;
  gl::Program reduce, reduceWriting, reduceRange, fit, coarseMinPass, casterGridPass;
  gl::Program spreadBlocks, spreadRows, spreadColumns;  // fit-counted: coarseMinPass takes the pair cells
  bool coarseMinReady = false;  // KeepTest::MinMap: this frame's S' minimum is computed
  int controlWidth = 0, controlHeight = 0;
  bool keepControl = false;
  // Camera clip -> world -> scene-fit light (see shadowfitBaseLightFromCameraClip).
  glm::mat4 worldFromCameraClip{1.0f}, lightClipFromWorld{1.0f};
  glm::vec4 lightViewZRow{0.0f};
  // recentLayers(): copies of the light buffer, each with the fence of the frame that wrote it.
  struct CropCopy {
    gl::Buffer buffer;
    GLsync fence = nullptr;
  };
  std::array<CropCopy, 3> cropCopies;
  std::size_t nextCropCopy = 0;
  std::optional<std::vector<LightLayer>> latestLayers;

  ~Impl() {
    for (CropCopy& c : cropCopies)
      if (c.fence) glDeleteSync(c.fence);
  }
};

namespace {

LightLayer layerOf(const FittedLightGpu& g, int k) {
  const auto i = static_cast<std::size_t>(k);
  LightLayer layer;
  layer.crop.scale = glm::vec3(g.cropScale[i]);
  layer.crop.bias = glm::vec3(g.cropBias[i]);
  layer.crop.fitted = g.cropBias[i].w > 0.5f;
  layer.used = g.cropScale[i].w > 0.5f;
  layer.bounds.min = glm::vec3(g.boundsMin[i]);
  layer.bounds.max = glm::vec3(g.boundsMax[i]);
  layer.bounds.count = static_cast<std::uint32_t>(g.boundsMin[i].w);
  layer.farSplit = g.boundsMax[i].w;
  return layer;
}

std::vector<LightLayer> layersOf(const FittedLightGpu& g) {
  std::vector<LightLayer> layers;
  for (int k = 0; k < static_cast<int>(g.layerParams.x); ++k) layers.push_back(layerOf(g, k));
  return layers;
}

FittedLightGpu readLight(GLuint buffer) {
  FittedLightGpu g{};
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(buffer, 0, sizeof(g), &g);
  return g;
}

// The light buffer of the scene fit with `layers` layers: layer 0 the identity crop, in use;
// the others switched off until a fit or the cascades set them. The lookup's parameters from
// `settings`; `coarseTexelScale` S' texel over the fitted one.
FittedLightGpu sceneFitLight(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld, int layers,
                             int resolution, const LightFitSettings& settings, float coarseTexelScale) {
  const bool linearDepth = settings.lightDepth == LightDepth::Linear;
  FittedLightGpu g{};
  g.lookupBias = glm::vec4(settings.bias.constantTexels, settings.bias.slopeTexels, settings.bias.normalOffsetTexels,
                           settings.layerBlend);
  g.lookupParams = glm::vec4(0.0f, coarseTexelScale, 0.0f, 0.0f);
  g.lightViewFromWorld = sceneFit.lightFromWorld;
  g.lightClipFromView = sceneFit.clipFromLight;
  g.baseParams = glm::vec4(sceneFit.nearPlane, sceneFit.farPlane, linearDepth ? 1.0f : 0.0f, sceneFit.perspective ? 1.0f : 0.0f);
  g.baseTexel = glm::vec4(sceneFit.texelSizeAt0, sceneFit.texelSizePerDistance, 0.0f, 0.0f);
  const glm::mat4& c = cameraClipFromWorld;
  g.cameraDepthRow = glm::vec4(c[0][3], c[1][3], c[2][3], c[3][3]);
  g.layerParams = glm::vec4(static_cast<float>(layers), static_cast<float>(resolution), sceneFit.cubeFaces ? 1.0f : 0.0f, 0.0f);
  // A point light's faces are each a scene fit of their own: all in use.
  const std::size_t identities = sceneFit.cubeFaces ? static_cast<std::size_t>(layers) : 1;
  for (std::size_t k = 0; k < kMaxLayers; ++k) {
    g.cropScale[k] = k < identities ? glm::vec4(1.0f) : glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
    g.cropBias[k] = k < identities ? glm::vec4(0.0f) : glm::vec4(2.0f, 2.0f, 0.0f, 0.0f);
  }
  return g;
}

// Throws std::invalid_argument for bindings this context does not have, or that two of the
// library's own dispatches would share.
void checkBindings(const GpuBindings& b) {
  auto limit = [](GLenum what) {
    GLint value = 0;
    glGetIntegerv(what, &value);
    return static_cast<unsigned>(std::max(value, 0));
  };
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("LightFitter: " + what);
  };
  const unsigned blocks = std::min(limit(GL_MAX_UNIFORM_BUFFER_BINDINGS), limit(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS));
  const unsigned units = limit(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  require(b.lightBlock < blocks && b.boundsBlock < blocks, "buffer bindings must be below " + std::to_string(blocks));
  require(b.lightBlock != b.boundsBlock, "the light and bounds blocks need different bindings (the fit pass reads both)");
  for (unsigned unit : {b.inputUnit, b.coarseDepthUnit, b.shadowMapUnit, b.shadowDepthUnit, b.shadowLinearUnit, b.coarseMapUnit})
    require(unit < units, "texture units must be below " + std::to_string(units));
  require(b.inputUnit != b.coarseDepthUnit, "the reduction's input and S' need different texture units");
  require(b.controlImageUnit < limit(GL_MAX_IMAGE_UNITS), "the control image unit is beyond GL_MAX_IMAGE_UNITS");
}

}  // namespace

LightFitter::LightFitter(const LightFitSettings& settings) : settings_(settings), impl_(std::make_unique<Impl>()) {
  if (settings.shadowResolution < 16 || settings.coarseDivisor < 1)
    throw std::invalid_argument("LightFitter: bad shadow resolution or coarse divisor");
  if (settings.partitions < 1 || settings.partitions > kMaxLayers)
    throw std::invalid_argument("LightFitter: partitions must be 1.." + std::to_string(kMaxLayers));
  if (settings.cubeFaces) {
    if (settings.partitions != 6) throw std::invalid_argument("LightFitter: a point light's set has 6 layers, one per cube face");
    if (settings.technique == FitTechnique::Cascades || settings.technique == FitTechnique::CountedPixels)
      throw std::invalid_argument("LightFitter: a point light serves basic, fit-visible and fit-shadowed");
    if (settings.source != ControlSource::CameraDepth || settings.reduction == Reduction::Cpu)
      throw std::invalid_argument("LightFitter: a point light's faces reduce the camera depth on the GPU");
    if (settings.outside == OutsideFit::CoarseMap)
      throw std::invalid_argument("LightFitter: a point light's lookups outside the fit count as lit (OutsideFit::Lit)");
  } else if (settings.partitions > 1 && settings.technique == FitTechnique::SceneBounds) {
    throw std::invalid_argument("LightFitter: basic (the scene fit) has one layer; partitions need csm, fit-visible or fit-shadowed");
  }
  if (settings.technique == FitTechnique::CountedPixels && settings.source != ControlSource::CameraDepth)
    throw std::invalid_argument("LightFitter: fit-counted reduces the camera depth (ControlSource::CameraDepth)");
  if (settings.partitions > 1 && settings.reduction == Reduction::Cpu && analysesView())
    throw std::invalid_argument("LightFitter: the CPU reduction serves one layer; use the GPU reduction for partitions");
  checkBindings(settings.bindings);
  Impl& s = *impl_;
  s.light = gl::createStorageBuffer(sizeof(FittedLightGpu), GL_DYNAMIC_STORAGE_BIT);
  s.coarseLight = gl::createStorageBuffer(sizeof(FittedLightGpu), GL_DYNAMIC_STORAGE_BIT);
  s.bounds = gl::createStorageBuffer(sizeof(BoundsGpu), GL_DYNAMIC_STORAGE_BIT);
  // Valid before the first beginFrame (fitBounds may come first): an identity scene fit.
  const FittedLightGpu initial = sceneFitLight(LightTransform{}, glm::mat4(1.0f), settings.partitions,
                                               settings.shadowResolution, settings, coarseTexelScale());
  glNamedBufferSubData(s.light.id(), 0, sizeof(initial), &initial);
  s.rawNearest = gl::createSampler();
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(s.rawNearest.id(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
  if (needsCoarsePass()) {
    s.coarseMap = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(s.coarseMap.id(), 1, GL_DEPTH_COMPONENT32F, coarseSize().x, coarseSize().y);
    s.coarseFramebuffer = gl::createFramebuffer();
    glNamedFramebufferTexture(s.coarseFramebuffer.id(), GL_DEPTH_ATTACHMENT, s.coarseMap.id(), 0);
    glNamedFramebufferDrawBuffer(s.coarseFramebuffer.id(), GL_NONE);
    glNamedFramebufferReadBuffer(s.coarseFramebuffer.id(), GL_NONE);
  }
  createKeepMaps();
  if (!analysesView()) return;

  std::string defines = bindingDefines(settings.bindings) + "#define SHADOWFIT_LAYERS " + std::to_string(settings.partitions) + "\n";
  if (settings.cubeFaces) defines += "#define SHADOWFIT_CUBE_FACES 1\n";
  else if (settings.partitions > 1 && layout() != PartitionLayout::Depth) defines += "#define SHADOWFIT_LIGHT_TILES 1\n";
  if (settings.source == ControlSource::CameraDepth) defines += "#define SHADOWFIT_SOURCE_DEPTH 1\n";
  if (settings.reduction == Reduction::GpuSingleGroup) defines += "#define SHADOWFIT_SINGLE_GROUP 1\n";
  defines += keepTestDefines();
  const gl::ShaderLibrary shaders;
  s.reduce = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/reduce.comp"}}, defines);
  if (settings.source == ControlSource::CameraDepth)
    s.reduceWriting = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/reduce.comp"}}, defines + "#define SHADOWFIT_WRITE_CONTROL 1\n");
  if (settings.partitions > 1 && !settings.cubeFaces)  // the faces need no depth range to split
    s.reduceRange = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/reduce.comp"}}, defines + "#define SHADOWFIT_REDUCE_RANGE 1\n");
  s.fit = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/fit.comp"}}, bindingDefines(settings.bindings));
}

LightFitter::~LightFitter() = default;

// The keep test's one-fetch map: S''s 3 x 3 minimum (fit-shadowed with KeepTest::MinMap), or
// fit-counted's caster grid and the passes that spread its pair cells.
void LightFitter::createKeepMaps() {
  Impl& s = *impl_;
  const bool counted = settings_.technique == FitTechnique::CountedPixels;
  if (usesKeepMinMap()) {
    // fit-counted's map is one texel per spread block; the keep test reads either size.
    const glm::ivec2 mapSize = counted ? glm::ivec2(spreadBlocks()) : coarseSize();
    s.coarseMin = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(s.coarseMin.id(), 1, GL_R32F, mapSize.x, mapSize.y);
    const gl::ShaderLibrary shaders;
    const std::string bindings = bindingDefines(settings_.bindings);
    const gl::ShaderStage minPass{GL_COMPUTE_SHADER, "shadowfit/coarse_min.comp"};
    s.coarseMinPass = shaders.build({minPass}, bindings + (counted ? "#define SHADOWFIT_MIN_FROM_GRID 1\n"
                                                                     "#define SHADOWFIT_MIN_RADIUS 0\n" : ""));
    if (counted) {
      const std::string radius = "#define SHADOWFIT_MIN_RADIUS " + std::to_string(casterSpreadCells() / kSpreadBlock) + "\n";
      s.spreadBlocks = shaders.build({minPass}, bindings + "#define SHADOWFIT_MIN_BLOCK " + std::to_string(kSpreadBlock) + "\n");
      s.spreadRows = shaders.build({minPass}, bindings + radius + "#define SHADOWFIT_MIN_AXIS 1\n");
      s.spreadColumns = shaders.build({minPass}, bindings + radius + "#define SHADOWFIT_MIN_AXIS 2\n");
      for (std::size_t k = 0; k < std::size(s.spreadScratch); ++k) {
        const int side = k == 0 ? coarseResolution() : spreadBlocks();
        s.spreadScratch[k] = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(s.spreadScratch[k].id(), 1, GL_R32F, side, side);
      }
    }
  }
  if (counted) {
    s.casterGrid = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(s.casterGrid.id(), 1, GL_R32UI, 2 * coarseResolution(), coarseResolution());
    s.casterGridPass = gl::ShaderLibrary().build({{GL_COMPUTE_SHADER, "shadowfit/caster_grid.comp"}},
                                                 bindingDefines(settings_.bindings));
  }
}

// S' holds 1/divisor^2 of the whole set's texels, so a set of K layers of RES^2 gets the S' of one
// map of the same memory (sqrt(K) RES per side): S' decides which pixels a layer serves, and a
// coarser one leaves more shadowed pixels to no layer.
PartitionLayout LightFitter::layout() const {
  if (settings_.cubeFaces) return PartitionLayout::Depth;  // one layer per face, nothing to choose
  if (settings_.layout != PartitionLayout::Auto) return settings_.layout;
  return keepsShadowedOnly() ? PartitionLayout::Adaptive : PartitionLayout::Depth;
}

int LightFitter::coarseResolution() const {
  // A point light's S' is six faces, each the set's face over the divisor: the same share.
  if (settings_.cubeFaces) return std::max(16, settings_.shadowResolution / settings_.coarseDivisor);
  const double side = static_cast<double>(settings_.shadowResolution) * std::sqrt(static_cast<double>(settings_.partitions));
  return std::max(16, static_cast<int>(std::lround(side / settings_.coarseDivisor)));
}
glm::ivec2 LightFitter::coarseSize() const {
  return settings_.cubeFaces ? glm::ivec2(3, 2) * coarseResolution() : glm::ivec2(coarseResolution());
}
int LightFitter::casterSpreadCells() const { return std::max(kSpreadBlock, coarseResolution() / 32); }
int LightFitter::spreadBlocks() const { return (coarseResolution() + kSpreadBlock - 1) / kSpreadBlock; }

float LightFitter::coarseTexelScale() const {
  return static_cast<float>(settings_.shadowResolution) / static_cast<float>(coarseResolution());
}
unsigned LightFitter::lightBuffer() const { return impl_->light.id(); }
std::size_t LightFitter::lightBufferSize() { return sizeof(FittedLightGpu); }
unsigned LightFitter::coarseLightBuffer() const { return impl_->coarseLight.id(); }
unsigned LightFitter::coarseFramebuffer() const { return impl_->coarseFramebuffer.id(); }
unsigned LightFitter::coarseMap() const { return impl_->coarseMap.id(); }
unsigned LightFitter::boundsBuffer() const { return impl_->bounds.id(); }
unsigned LightFitter::reconstructedControl() const { return impl_->controlCopy.id(); }
unsigned LightFitter::casterGrid() const { return impl_->casterGrid.id(); }
void LightFitter::setKeepReconstructedControl(bool keep) { impl_->keepControl = keep; }

CropSettings LightFitter::cropSettings() const {
  CropSettings c;
  c.resolution = settings_.shadowResolution;
  c.paddingTexels = std::max(settings_.paddingTexels, settings_.filter.radiusTexels() + 1.0f);
  c.tightDepth = settings_.depthRange == DepthRange::Tight;
  return c;
}

void LightFitter::beginFrame(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld) {
  if (sceneFit.cubeFaces != settings_.cubeFaces)
    throw std::invalid_argument(sceneFit.cubeFaces ? "LightFitter: a point light's scene fit needs LightFitSettings::cubeFaces"
                                                   : "LightFitter: cubeFaces needs a point light's scene fit");
  FittedLightGpu g = sceneFitLight(sceneFit, cameraClipFromWorld, settings_.partitions, settings_.shadowResolution,
                                   settings_, coarseTexelScale());
  if (settings_.technique == FitTechnique::Cascades) {
    CascadeSettings cascade;
    cascade.count = settings_.partitions;
    cascade.resolution = settings_.shadowResolution;
    cascade.lambda = settings_.splitLambda;
    const std::vector<Cascade> cascades = cascadeCrops(sceneFit, cameraClipFromWorld, cascade);
    for (std::size_t k = 0; k < cascades.size(); ++k) {
      g.cropScale[k] = glm::vec4(cascades[k].crop.scale, 1.0f);
      g.cropBias[k] = glm::vec4(cascades[k].crop.bias, 1.0f);
      g.boundsMax[k].w = cascades[k].farDepth;
    }
  }
  glNamedBufferSubData(impl_->light.id(), 0, kCpuWrittenLightBytes, &g);
  // S' is the same scene fit, one layer, at a coarser resolution: texels `coarseDivisor` times larger.
  FittedLightGpu coarse = sceneFitLight(sceneFit, cameraClipFromWorld, settings_.cubeFaces ? 6 : 1, coarseResolution(),
                                        settings_, coarseTexelScale());
  coarse.baseTexel *= coarseTexelScale();
  glNamedBufferSubData(impl_->coarseLight.id(), 0, sizeof(coarse), &coarse);
  impl_->coarseMinReady = false;  // S' is about to be redrawn
  impl_->worldFromCameraClip = glm::mat4(glm::inverse(glm::dmat4(cameraClipFromWorld)));
  impl_->lightClipFromWorld = glm::mat4(glm::dmat4(sceneFit.clipFromLight) * glm::dmat4(sceneFit.lightFromWorld));
  const glm::mat4& view = sceneFit.lightFromWorld;
  impl_->lightViewZRow = glm::vec4(view[0][2], view[1][2], view[2][2], view[3][2]);
}

void LightFitter::bindKeepTest() const {
  const GpuBindings& b = settings_.bindings;
  Impl& s = *impl_;
  glBindBufferBase(GL_UNIFORM_BUFFER, b.lightBlock, s.light.id());
  if (!keepsShadowedOnly()) return;
  // S' raw, or (fit-counted) the caster grid fit() scattered.
  glBindTextureUnit(b.coarseDepthUnit, s.casterGrid ? s.casterGrid.id() : s.coarseMap.id());
  glBindSampler(b.coarseDepthUnit, s.rawNearest.id());
  if (!s.coarseMin) return;
  if (!s.coarseMinReady) {  // S' (or the grid) is complete by now: the map, once per frame
    auto pass = [&](GLuint program, GLuint output, glm::ivec2 size) {
      glBindImageTexture(b.controlImageUnit, output, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
      glUseProgram(program);
      glDispatchCompute(static_cast<GLuint>((size.x + 7) / 8), static_cast<GLuint>((size.y + 7) / 8), 1);
      glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    };
    if (s.casterGrid) {  // fit-counted: pair cells, block minima, spread along x, then along y
      pass(s.coarseMinPass.id(), s.spreadScratch[0].id(), glm::ivec2(coarseResolution()));
      glBindTextureUnit(b.coarseDepthUnit, s.spreadScratch[0].id());
      pass(s.spreadBlocks.id(), s.spreadScratch[1].id(), glm::ivec2(spreadBlocks()));
      glBindTextureUnit(b.coarseDepthUnit, s.spreadScratch[1].id());
      pass(s.spreadRows.id(), s.spreadScratch[2].id(), glm::ivec2(spreadBlocks()));
      glBindTextureUnit(b.coarseDepthUnit, s.spreadScratch[2].id());
      pass(s.spreadColumns.id(), s.coarseMin.id(), glm::ivec2(spreadBlocks()));
    } else {
      pass(s.coarseMinPass.id(), s.coarseMin.id(), coarseSize());
    }
    s.coarseMinReady = true;
  }
  glBindTextureUnit(b.coarseDepthUnit, s.coarseMin.id());
}

void LightFitter::fit(unsigned input, int width, int height) {
  if (!analysesView()) return;
  Impl& s = *impl_;
  const GpuBindings& bindings = settings_.bindings;
  const GlBindingGuard restore(bindings);
  const BoundsGpu empty = emptyBounds();
  glNamedBufferSubData(s.bounds.id(), 0, sizeof(BoundsGpu), &empty);
  if (s.casterGrid) scatterCasterGrid(input, width, height);
  bindKeepTest();
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, bindings.boundsBlock, s.bounds.id());
  glBindTextureUnit(bindings.inputUnit, input);
  glBindSampler(bindings.inputUnit, s.rawNearest.id());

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
  const bool gpuReduce = settings_.reduction != Reduction::Cpu;
  if (gpuReduce || fromDepth) {
    const GLuint groupsX = single ? 1u : static_cast<GLuint>((width + groupSide * kTile - 1) / (groupSide * kTile));
    const GLuint groupsY = single ? 1u : static_cast<GLuint>((height + groupSide * kTile - 1) / (groupSide * kTile));
    auto dispatch = [&](GLuint reduction) {
      glUseProgram(reduction);
      glProgramUniformMatrix4fv(reduction, kWorldFromCameraClipLocation, 1, GL_FALSE, glm::value_ptr(s.worldFromCameraClip));
      glProgramUniformMatrix4fv(reduction, kLightClipFromWorldLocation, 1, GL_FALSE, glm::value_ptr(s.lightClipFromWorld));
      glProgramUniform4fv(reduction, kLightViewZRowLocation, 1, glm::value_ptr(s.lightViewZRow));
      glProgramUniform2i(reduction, kTilePixelsLocation, tile.x, tile.y);
      glDispatchCompute(groupsX, groupsY, 1);
    };
    // Depth partitions: the view-depth range first, then the bounds pass splits it.
    if (s.reduceRange) {
      dispatch(s.reduceRange.id());
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    if (writeControl)
      glBindImageTexture(bindings.controlImageUnit, s.controlCopy.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    dispatch(writeControl ? s.reduceWriting.id() : s.reduce.id());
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

// fit-counted: every visible pixel's light depth into the caster grid (caster_grid.comp), nearest
// per cell; bindKeepTest() then takes its 3 x 3 minimum for the keep test.
void LightFitter::scatterCasterGrid(unsigned input, int width, int height) {
  Impl& s = *impl_;
  const GpuBindings& b = settings_.bindings;
  const GLuint nothing[2] = {0xFFFFFFFFu, 0u};  // empty: nearest above, farthest below every depth
  const int n = coarseResolution();
  glClearTexSubImage(s.casterGrid.id(), 0, 0, 0, 0, n, n, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &nothing[0]);
  glClearTexSubImage(s.casterGrid.id(), 0, n, 0, 0, n, n, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &nothing[1]);
  glBindBufferBase(GL_UNIFORM_BUFFER, b.lightBlock, s.light.id());  // the scene fit's depth mapping
  glBindTextureUnit(b.inputUnit, input);
  glBindSampler(b.inputUnit, s.rawNearest.id());
  glBindImageTexture(b.controlImageUnit, s.casterGrid.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  const GLuint program = s.casterGridPass.id();
  glUseProgram(program);
  glProgramUniformMatrix4fv(program, kWorldFromCameraClipLocation, 1, GL_FALSE, glm::value_ptr(s.worldFromCameraClip));
  glProgramUniformMatrix4fv(program, kLightClipFromWorldLocation, 1, GL_FALSE, glm::value_ptr(s.lightClipFromWorld));
  glProgramUniform4fv(program, kLightViewZRowLocation, 1, glm::value_ptr(s.lightViewZRow));
  glDispatchCompute(static_cast<GLuint>((width + 15) / 16), static_cast<GLuint>((height + 15) / 16), 1);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  s.coarseMinReady = false;  // the minimum is taken from this grid
}

void LightFitter::runFitPass() {
  Impl& s = *impl_;
  if (!s.fit) s.fit = gl::ShaderLibrary().build({{GL_COMPUTE_SHADER, "shadowfit/fit.comp"}}, bindingDefines(settings_.bindings));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, settings_.bindings.boundsBlock, s.bounds.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, settings_.bindings.lightBlock, s.light.id());  // fit.comp writes it
  glUseProgram(s.fit.id());
  const CropSettings c = cropSettings();
  glProgramUniform4f(s.fit.id(), kCropSettingsLocation, static_cast<float>(c.resolution), c.paddingTexels,
                     c.tightDepth ? 1.0f : 0.0f, c.minExtent);
  glProgramUniform1i(s.fit.id(), kPartitionLayoutLocation, static_cast<GLint>(layout()));
  glProgramUniform1i(s.fit.id(), kStabilizeLocation, settings_.stabilize == Stabilize::Snap ? 1 : 0);
  glDispatchCompute(1, 1, 1);  // one group of kMaxLayers invocations, one per layer
  // The shadow pass's vertex shader and the lookups read the crop from the storage buffer.
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

void LightFitter::fitBounds(const LightBounds& bounds) {
  BoundsGpu b = emptyBounds();
  for (int k = 0; k < 3; ++k) {
    b.layers[0].minBits[k] = orderedBitsFromFloat(bounds.min[k]);
    b.layers[0].maxBits[k] = orderedBitsFromFloat(bounds.max[k]);
  }
  b.layers[0].count = bounds.count;
  glNamedBufferSubData(impl_->bounds.id(), 0, sizeof(BoundsGpu), &b);
  const GlBindingGuard restore(settings_.bindings);
  runFitPass();
}

namespace {

BoundsGpu readBoundsBuffer(GLuint buffer) {
  BoundsGpu b{};
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(buffer, 0, sizeof(b), &b);
  return b;
}

// Components [first, first + n) of a box as a LightBounds' x, y, z.
LightBounds boundsOf(const BoxGpu& box, int first = 0, int n = 3) {
  LightBounds out;
  out.count = box.count;
  if (box.count == 0) return out;
  for (int k = 0; k < n; ++k) {
    out.min[k] = floatFromOrderedBits(box.minBits[first + k]);
    out.max[k] = floatFromOrderedBits(box.maxBits[first + k]);
  }
  return out;
}

}  // namespace

LightBounds LightFitter::readBounds(int layer) const {
  return boundsOf(readBoundsBuffer(impl_->bounds.id()).layers[static_cast<std::size_t>(std::clamp(layer, 0, kMaxLayers - 1))]);
}

LightBounds LightFitter::readTileBounds(int tile) const {
  return boundsOf(readBoundsBuffer(impl_->bounds.id()).tiles[static_cast<std::size_t>(std::clamp(tile, 0, kMaxLayers - 1))]);
}

LightBounds LightFitter::readKeptBounds() const { return boundsOf(readBoundsBuffer(impl_->bounds.id()).kept); }

LightBounds LightFitter::readDepthRange() const { return boundsOf(readBoundsBuffer(impl_->bounds.id()).kept, 3, 1); }

bool LightFitter::readUsesTiles() const { return readLight(impl_->light.id()).layoutParams.x > 0.5f; }

LightCrop LightFitter::readCrop(int layer) const {
  return layerOf(readLight(impl_->light.id()), std::clamp(layer, 0, kMaxLayers - 1)).crop;
}

std::vector<LightLayer> LightFitter::readLayers() const { return layersOf(readLight(impl_->light.id())); }

std::optional<std::vector<LightLayer>> LightFitter::recentLayers() {
  Impl& s = *impl_;
  // Oldest first: take every copy the GPU has finished, newest last.
  for (std::size_t k = 0; k < s.cropCopies.size(); ++k) {
    Impl::CropCopy& c = s.cropCopies[(s.nextCropCopy + k) % s.cropCopies.size()];
    if (!c.fence) continue;
    const GLenum state = glClientWaitSync(c.fence, 0, 0);
    if (state != GL_ALREADY_SIGNALED && state != GL_CONDITION_SATISFIED) continue;
    FittedLightGpu g{};
    glGetNamedBufferSubData(c.buffer.id(), 0, sizeof(g), &g);  // finished: no wait
    s.latestLayers = layersOf(g);
    glDeleteSync(c.fence);
    c.fence = nullptr;
  }
  Impl::CropCopy& c = s.cropCopies[s.nextCropCopy];
  if (!c.fence) {  // else this slot is still in flight: skip this frame's copy
    if (!c.buffer) c.buffer = gl::createStorageBuffer(sizeof(FittedLightGpu), GL_DYNAMIC_STORAGE_BIT);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glCopyNamedBufferSubData(s.light.id(), c.buffer.id(), 0, 0, sizeof(FittedLightGpu));
    c.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    s.nextCropCopy = (s.nextCropCopy + 1) % s.cropCopies.size();
  }
  return s.latestLayers;
}

bool LightFitter::usesKeepMinMap() const {
  return (needsCoarsePass() && settings_.keepTest == KeepTest::MinMap) || settings_.technique == FitTechnique::CountedPixels;
}

std::string LightFitter::keepTestDefines() const {
  std::string defines;
  if (keepsShadowedOnly()) defines += "#define SHADOWFIT_FIT_SHADOWED 1\n";
  if (usesKeepMinMap()) defines += "#define SHADOWFIT_KEEP_MIN_MAP 1\n";
  return defines;
}

std::string LightFitter::glslDefines() const {
  const LightFitSettings& s = settings_;
  std::string defines = s.filter.glslDefines();
  if (s.lightDepth == LightDepth::Linear) defines += "#define SHADOWFIT_LINEAR_DEPTH 1\n";
  defines += keepTestDefines();
  if (needsCoarsePass() && s.outside == OutsideFit::CoarseMap) defines += "#define SHADOWFIT_OUTSIDE_COARSE_MAP 1\n";
  return defines + bindingDefines(s.bindings);
}

std::string LightFitter::glslSource(const std::string& path) {
  for (const gl::EmbeddedShader& shader : gl::coreShaders())
    if (path == shader.path) return shader.source;
  throw std::invalid_argument("no shadowfit GLSL file named " + path);
}

std::vector<std::string> LightFitter::glslFiles() {
  std::vector<std::string> names;
  for (const gl::EmbeddedShader& shader : gl::coreShaders()) names.emplace_back(shader.path);
  return names;
}

}  // namespace shadowfit
