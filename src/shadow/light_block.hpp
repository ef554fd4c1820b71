// The light buffer as C++ sees it: FittedLightGpu mirrors the ShadowfitLight block of
// shaders/shadowfit/light_space.glsl (std140 for its readers, std430 for the fit pass; the same
// offsets, pinned by static_asserts in light_block.cpp). The CPU writes the scene fit, the camera
// and the lookup's parameters each frame; the fit pass (or the CPU for cascades) writes the crops.
#pragma once

#include <shadowfit/light_fitter.hpp>

#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadowfit {

// ShadowfitLayer: one layer's crop T and what the fit left.
struct LayerGpu {
  glm::vec3 cropScale{0.0f, 0.0f, 1.0f};
  std::uint32_t flags = 0;  // SHADOWFIT_LAYER_USED, SHADOWFIT_LAYER_FITTED
  glm::vec3 cropBias{2.0f, 2.0f, 0.0f};  // off: throws every caster outside the map
  float farSplit = 0.0f;
  glm::vec3 boundsMin{0.0f};
  float keptPixels = 0.0f;
  glm::vec3 boundsMax{0.0f};
  float unused = 0.0f;
};
// ShadowfitSnap: the fit pass's stabilisation state, kept from frame to frame.
struct SnapGpu {
  glm::vec2 steps{0.0f};
  std::uint32_t isSet = 0, unused = 0;
};

struct FittedLightGpu {
  glm::mat4 lightViewFromWorld{1.0f};
  glm::mat4 lightClipFromView{1.0f};
  glm::vec4 cameraDepthRow{0.0f};
  float nearPlane = 0.0f, farPlane = 1.0f;
  float texelSizeAt0 = 0.0f, texelSizePerDistance = 0.0f;
  std::uint32_t flags = 0;  // SHADOWFIT_FLAG_*
  std::int32_t layerCount = 1;
  float layerResolution = 0.0f, coarseTexelScale = 1.0f;
  float biasConstant = 0.0f, biasSlope = 0.0f, biasNormalOffset = 0.0f, layerBlend = 0.0f;
  float depthCoverage = 0.0f;
  float lightSize = 0.0f;  // LightTransform::lightSize (the pcss filter's)
  float evsmBleed = 0.0f;  // LightFitSettings::evsmBleed
  float keepShare = -1.0f;  // the fit pass's: fit-shadowed's kept pixels over the visible ones (-1: none)
  glm::vec4 faceCrops[6];  // a point light's face crops (LightTransform::faceCrops); identity otherwise
  LayerGpu layers[kMaxLayers];
  SnapGpu snap[kMaxLayers];  // written by the fit pass only; last, so beginFrame() leaves it
};

// What the CPU writes each frame: everything before the fit pass's own state.
inline constexpr std::size_t kCpuWrittenLightBytes = offsetof(FittedLightGpu, snap);

// The light buffer of the scene fit with `layers` layers at `resolution`: layer 0 (the first of
// every face of a point light, whose `layers` are six faces' worth) the identity crop, in use; the others switched off until a fit or the cascades set
// them. The lookup's parameters from `settings`; `coarseTexelScale` S' texel over the fitted one.
FittedLightGpu sceneFitLight(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld, int layers,
                             int resolution, const LightFitSettings& settings, float coarseTexelScale);

// Layer k as the block holds it, and every layer of the block.
LightLayer layerOf(const FittedLightGpu& g, int k);
std::vector<LightLayer> layersOf(const FittedLightGpu& g);

// The block read back from `buffer` (waits for the GPU).
FittedLightGpu readLightBlock(GLuint buffer);

}  // namespace shadowfit
