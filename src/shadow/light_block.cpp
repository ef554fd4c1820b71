// The light buffer's C++ mirror: offsets pinned against the GLSL block, the scene fit written into
// it, and layers read out of it.
#include "shadow/light_block.hpp"

#include <algorithm>

namespace shadowfit {

// The std140 (and std430) offsets of the GLSL block, member by member.
static_assert(sizeof(glm::vec4) == 16 && sizeof(glm::mat4) == 64 && sizeof(glm::vec3) == 12 && sizeof(glm::vec2) == 8);
static_assert(offsetof(LayerGpu, flags) == 12 && offsetof(LayerGpu, cropBias) == 16 && offsetof(LayerGpu, farSplit) == 28 &&
              offsetof(LayerGpu, boundsMin) == 32 && offsetof(LayerGpu, keptPixels) == 44 &&
              offsetof(LayerGpu, boundsMax) == 48 && sizeof(LayerGpu) == 64);
static_assert(offsetof(SnapGpu, isSet) == 8 && sizeof(SnapGpu) == 16);
static_assert(offsetof(FittedLightGpu, lightClipFromView) == 64 && offsetof(FittedLightGpu, cameraDepthRow) == 128);
static_assert(offsetof(FittedLightGpu, nearPlane) == 144 && offsetof(FittedLightGpu, texelSizePerDistance) == 156);
static_assert(offsetof(FittedLightGpu, flags) == 160 && offsetof(FittedLightGpu, layerCount) == 164 &&
              offsetof(FittedLightGpu, layerResolution) == 168 && offsetof(FittedLightGpu, coarseTexelScale) == 172);
static_assert(offsetof(FittedLightGpu, biasConstant) == 176 && offsetof(FittedLightGpu, layerBlend) == 188 &&
              offsetof(FittedLightGpu, depthCoverage) == 192 && offsetof(FittedLightGpu, lightSize) == 196 &&
              offsetof(FittedLightGpu, evsmBleed) == 200);
static_assert(offsetof(FittedLightGpu, faceCrops) == 208 && offsetof(FittedLightGpu, layers) == 304 &&
              offsetof(FittedLightGpu, snap) == 304 + 64 * kMaxLayers && sizeof(FittedLightGpu) == 304 + 80 * kMaxLayers);

FittedLightGpu sceneFitLight(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld, int layers,
                             int resolution, const LightFitSettings& settings, float coarseTexelScale) {
  FittedLightGpu g{};
  g.lightViewFromWorld = sceneFit.lightFromWorld;
  g.lightClipFromView = sceneFit.clipFromLight;
  const glm::mat4& c = cameraClipFromWorld;
  g.cameraDepthRow = glm::vec4(c[0][3], c[1][3], c[2][3], c[3][3]);
  g.nearPlane = sceneFit.nearPlane;
  g.farPlane = sceneFit.farPlane;
  g.texelSizeAt0 = sceneFit.texelSizeAt0;
  g.texelSizePerDistance = sceneFit.texelSizePerDistance;
  g.flags = (settings.lightDepth == LightDepth::Linear ? SHADOWFIT_FLAG_LINEAR_DEPTH : 0u) |
            (sceneFit.perspective ? SHADOWFIT_FLAG_PERSPECTIVE : 0u) | (sceneFit.cubeFaces ? SHADOWFIT_FLAG_CUBE_FACES : 0u) |
            (settings.bias.receiverPlane ? SHADOWFIT_FLAG_RECEIVER_PLANE : 0u);
  g.layerCount = layers;
  g.layerResolution = static_cast<float>(resolution);
  g.coarseTexelScale = coarseTexelScale;
  g.biasConstant = settings.bias.constantTexels;
  g.biasSlope = settings.bias.slopeTexels;
  g.biasNormalOffset = settings.bias.normalOffsetTexels;
  g.layerBlend = settings.layerBlend;
  g.lightSize = sceneFit.lightSize;
  g.evsmBleed = settings.evsmBleed;
  std::copy(sceneFit.faceCrops.begin(), sceneFit.faceCrops.end(), g.faceCrops);  // identity but for a point light
  // Layer 0 (the first layer of each of a point light's faces, a scene fit of its own) the
  // identity crop, in use; the others off (LayerGpu's defaults) until the fit or the cascades set them.
  const int perFace = sceneFit.cubeFaces ? std::max(layers / 6, 1) : layers;
  for (std::size_t k = 0; k < static_cast<std::size_t>(layers); k += static_cast<std::size_t>(perFace)) {
    g.layers[k].cropScale = glm::vec3(1.0f);
    g.layers[k].cropBias = glm::vec3(0.0f);
    g.layers[k].flags = SHADOWFIT_LAYER_USED;
  }
  return g;
}

LightLayer layerOf(const FittedLightGpu& g, int k) {
  const LayerGpu& gpu = g.layers[static_cast<std::size_t>(k)];
  LightLayer layer;
  layer.crop.scale = gpu.cropScale;
  layer.crop.bias = gpu.cropBias;
  layer.crop.fitted = (gpu.flags & SHADOWFIT_LAYER_FITTED) != 0u;
  layer.used = (gpu.flags & SHADOWFIT_LAYER_USED) != 0u;
  layer.bounds.min = gpu.boundsMin;
  layer.bounds.max = gpu.boundsMax;
  layer.bounds.count = static_cast<std::uint32_t>(gpu.keptPixels);
  layer.farSplit = gpu.farSplit;
  return layer;
}

std::vector<LightLayer> layersOf(const FittedLightGpu& g) {
  std::vector<LightLayer> layers;
  for (int k = 0; k < g.layerCount; ++k) layers.push_back(layerOf(g, k));
  return layers;
}

FittedLightGpu readLightBlock(GLuint buffer) {
  FittedLightGpu g{};
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(buffer, 0, sizeof(g), &g);
  return g;
}

}  // namespace shadowfit
