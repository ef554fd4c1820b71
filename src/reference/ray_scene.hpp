// Ground truth for hard shadows (the thesis' benchmark method): the scene's geometry in Embree 3,
// and occlusion rays from every receiver pixel toward the light.
#pragma once

#include "reference/cutout_mask.hpp"
#include "reference/lamp_samples.hpp"
#include "reference/pixel_samples.hpp"
#include "scene/scene.hpp"

#include <shadowfit/light.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

typedef struct RTCDeviceTy* RTCDevice;
typedef struct RTCSceneTy* RTCScene;
typedef struct RTCGeometryTy* RTCGeometry;

namespace shadowfit {

enum class Truth : std::uint8_t { NotReceiver = 0, Lit = 1, Shadowed = 2 };

// An area light's shadow rays per receiver when none are asked for (compare's --truth-rays).
inline constexpr int kDefaultTruthRays = 64;

class RayScene {
 public:
  // Builds one BVH per static mesh, instanced by its world transforms, and a geometry per
  // character that update() re-skins: triangles, or for a smooth character (Character::cageQuads)
  // Embree's Catmull-Clark subdivision surface over its skinned cage, the exact limit surface.
  // Triangles of a cut-out material (Material::cutsOut) let shadow rays through where their
  // alpha is below the cutoff (CutoutMask, Embree's occlusion filter); smooth characters are opaque.
  explicit RayScene(const Scene& scene);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // Skins every character on the CPU with the frame's bone matrices (the mirror of the vertex
  // shader, scene/skeleton.hpp) and recommits the scene.
  void update(const SceneFrame& frame);

  // For each pixel of `samples`: NotReceiver, or whether the light reaches p + eps * n (sun: a ray
  // of unbounded length along -direction; spot: a segment to the light). 8-wide packets, rows
  // shared over all hardware threads.
  std::vector<Truth> traceShadows(const PixelSamples& samples, const Light& light) const;

  // For each pixel of `samples`, the fraction of an area light (Light::size: the sun's disc of
  // directions, a local light's sphere, seen as its disc facing the receiver) that reaches
  // p + eps * n, from `rays` stratified shadow rays (light_disc_samples.hpp: a fixed set per
  // pixel, the same every run); 0 where the pixel is not a receiver. A light of size 0 gives
  // traceShadows' hard truth (1 lit, 0 shadowed) bit for bit.
  std::vector<float> traceVisibility(const PixelSamples& samples, const Light& light, int rays) const;

  // For each pixel of `samples`, bit k set where lamp k has it as a receiver (samples.receives)
  // and reaches p + eps * n (a segment to the lamp). Rows shared over all hardware threads.
  std::vector<std::uint64_t> traceLampShadows(const LampSamples& samples, std::span<const Light> lamps) const;

  // Distance along the unit `direction` to the nearest surface, or a negative value for none.
  float firstHit(const glm::vec3& origin, const glm::vec3& direction) const;

  std::size_t triangleCount() const { return triangles_; }

 private:
  // Makes a cut-out material's triangles pass shadow rays where their alpha is below its cutoff.
  template <typename Vertex>
  void attachCutout(RTCGeometry geometry, const MeshData<Vertex>& mesh, int material);

  const Scene& scene_;
  RTCDevice device_ = nullptr;
  RTCScene top_ = nullptr;
  std::vector<RTCScene> meshScenes_;
  std::vector<unsigned> characterGeometries_;
  std::vector<std::unique_ptr<CutoutMask>> cutouts_;  // the occlusion filters' user data
  std::size_t triangles_ = 0;
  float offsetFloor_ = 1.0f;  // rayOriginOffset's floor
};

// Embree's tessellation rate for smooth characters with `cageQuads` quads in all: 32 x 32 quads per
// cage face (chords of about 1e-4 m on the built-in serpent, far below a pixel) up to 16k faces,
// then lower so that the scene holds at most kSubdivisionQuadBudget of them (a 250k-face cage at
// rate 32 took 8.4 GB; its faces are then small enough that rate 5.7 stays sub-pixel), never below 4.
inline constexpr double kSubdivisionQuadBudget = 32.0 * 32.0 * 16384.0;
float subdivisionRate(std::size_t cageQuads);
// Bytes the truth's Embree scene will hold for `scene`: BVHs of the distinct triangles (instances
// share theirs) and the subdivision grids, estimated from measured sizes.
std::uint64_t rayTracingBytesEstimate(const Scene& scene);

// The offset along the normal that lifts a ray origin off its own surface: relative to the
// position's magnitude so float rounding of the read-back position stays below it, and near the
// origin to `floor`, the scene's own size (RayScene: its diagonal / 60, 1 m on the default
// scene), so that a scene scaled by 0.01 is traced as at scale 1.
float rayOriginOffset(const glm::vec3& wsPosition, float floor);

}  // namespace shadowfit
