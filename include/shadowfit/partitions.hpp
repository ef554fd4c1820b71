/// @file
/// Shadow-map sets: K layers of one light, each with its own crop T of the scene fit. Ways to
/// split a view among the layers:
///  - depth partitions (SDSM, Lauritzen et al. 2010): the view-depth range of the kept samples,
///    reduced on the GPU, split logarithmically; each layer's crop is fitted to the samples in its
///    partition (fit-visible) or to those S' may shadow (fit-shadowed, thesis §3.2). The GPU does
///    this in LightFitter; logPartitionSplit() is its CPU mirror.
///  - light-space tiles: a grid over the kept samples' box in the light's view, each cell's crop
///    fitted to its samples (never coarser than one map of the same memory over the whole box);
///    LightFitter's adaptive layout takes the tiles in the frames where the depth partitions'
///    rectangles overlap (PartitionLayout, shaders/shadowfit/fit.comp).
///  - cascades (CSM): the practical split scheme over the camera's near/far (Zhang et al. 2006),
///    one bounding sphere per slice of the camera frustum, its size quantised and its origin
///    snapped to whole texels so that a moving camera does not make shadow edges crawl (the
///    "stable" cascades of MJP's Shadows and Filament). No scene analysis: computed on the CPU.
#pragma once

#include <shadowfit/gpu_contract.h>
#include <shadowfit/light_crop.hpp>
#include <shadowfit/light_fit.hpp>

#include <glm/glm.hpp>

#include <vector>

namespace shadowfit {

/// Layers of a set at most (the light buffer's arrays; shadowfit/gpu_contract.h).
inline constexpr int kMaxLayers = SHADOWFIT_MAX_LAYERS;
/// A sun's or a spot's partitions (LightFitSettings::partitions) at most.
inline constexpr int kMaxPartitions = SHADOWFIT_MAX_PARTITIONS;
/// A point light's layers per cube face (its LightFitSettings::partitions) at most.
inline constexpr int kMaxLayersPerFace = SHADOWFIT_MAX_LAYERS_PER_FACE;
static_assert(6 * kMaxLayersPerFace <= kMaxLayers && kMaxPartitions <= kMaxLayers);

/// The far end, in view depth, of partition k of `count` splitting [lo, hi] logarithmically.
/// Mirrors shadowfitPartitionSplit() in shaders/shadowfit/light_crop.glsl.
float logPartitionSplit(float lo, float hi, int k, int count);

/// The far ends of `count` cascades over [nearPlane, farPlane]: the practical split scheme, a
/// blend of the logarithmic (lambda 1) and the uniform (lambda 0) split. Increasing, the last is
/// farPlane.
std::vector<float> practicalSplits(float nearPlane, float farPlane, int count, float lambda);

/// What cascadeCrops() splits and how.
struct CascadeSettings {
  int count = 4;          ///< cascades (layers), 1..kMaxPartitions
  int resolution = 1024;  ///< texels per side of each layer
  float lambda = 0.5f;    ///< the practical split's blend (GPU Gems 3 ch. 10's default)
};

/// One cascade of cascadeCrops().
struct Cascade {
  LightCrop crop;         ///< of the scene fit, as the fitted techniques' crops
  float nearDepth = 0.0f;  ///< the slice of the camera frustum, in view depth
  float farDepth = 0.0f;   ///< the far end of the slice, in view depth
  /// Sun: the texel grid in the light's rotation frame (light view without its translation, so
  /// it does not move when the scene fit's origin does): texel size, and the map's lower-left
  /// corner, a whole number of texels from the frame's origin.
  float texelSize = 0.0f;
  glm::vec2 lsCorner{0.0f};  ///< sun: the lower-left corner in the rotation frame (see texelSize)
};

/// One cascade per practical split of the camera frustum given by `cameraClipFromWorld` (a
/// perspective camera, depth in [0, 1]). Sun: a bounding sphere per slice, its radius rounded up
/// to 1/16 world unit and its centre snapped to whole texels of the layer. Spot: the bounding
/// rectangle of the slice's corners in the scene fit's projection (not snapped: the perspective
/// texel grid is not uniform), the whole map where a corner lies behind the light.
std::vector<Cascade> cascadeCrops(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld,
                                  const CascadeSettings& settings);

}  // namespace shadowfit
