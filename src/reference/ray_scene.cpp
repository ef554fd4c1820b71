#include "reference/ray_scene.hpp"

#include "reference/light_disc_samples.hpp"
#include "scene/skeleton.hpp"
#include "util/log.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace shadowfit {
namespace {

// Runs `worker` on every hardware thread, this one included, and waits for all (the tracers share
// rows through an atomic counter inside their workers).
void onEveryThread(const std::function<void()>& worker) {
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

// Lane k of an 8-wide occlusion packet: a ray from `origin` along the unit `direction` up to `far`.
void setPacketRay(RTCRay8& packet, int k, const glm::vec3& origin, const glm::vec3& direction, float far) {
  packet.org_x[k] = origin.x;
  packet.org_y[k] = origin.y;
  packet.org_z[k] = origin.z;
  packet.dir_x[k] = direction.x;
  packet.dir_y[k] = direction.y;
  packet.dir_z[k] = direction.z;
  packet.tnear[k] = 0.0f;
  packet.tfar[k] = far;
  packet.time[k] = 0.0f;
  packet.mask[k] = 0xFFFFFFFFu;
  packet.id[k] = static_cast<unsigned>(k);
  packet.flags[k] = 0;
}

// Shadow rays from one receiver toward an area light's disc, which faces the receiver: across the
// direction to the light's centre. The sun's disc is its directions one unit away, tan of half its
// angular diameter across (close to uniform in solid angle up to the 20-degree limit); a local
// light's is its sphere's disc through the centre.
constexpr int kDiscPacket = 8;
class DiscRays {
 public:
  DiscRays(const Light& light, const glm::vec3& origin)
      : origin_(origin), centre_(light.wsPosition), sun_(light.type == LightType::Sun) {
    axis_ = sun_ ? -glm::normalize(light.wsDirection) : glm::normalize(light.wsPosition - origin);
    u_ = glm::normalize(glm::cross(axis_, std::abs(axis_.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    v_ = glm::cross(axis_, u_);
    radius_ = lightDiscRadius(light);
  }

  // Rays first .. first + 7 of `disc` (unit-disc points) into `packet`; `valid` marks those that exist.
  void fill(RTCRay8& packet, int* valid, const std::vector<glm::vec2>& disc, int first) const {
    const int rays = static_cast<int>(disc.size());
    for (int k = 0; k < kDiscPacket; ++k) {
      valid[k] = first + k < rays ? -1 : 0;
      const glm::vec2 d = disc[static_cast<std::size_t>(std::min(first + k, rays - 1))] * radius_;
      const glm::vec3 across = d.x * u_ + d.y * v_;
      const glm::vec3 direction = sun_ ? axis_ + across : centre_ + across - origin_;
      const float length = std::max(glm::length(direction), 1e-12f);
      setPacketRay(packet, k, origin_, direction / length,
                   sun_ ? std::numeric_limits<float>::infinity() : length * (1.0f - 1e-4f));
    }
  }

 private:
  glm::vec3 origin_, centre_, axis_{0.0f}, u_{0.0f}, v_{0.0f};
  bool sun_;
  float radius_ = 0.0f;
};

void onEmbreeError(void* /*user*/, RTCError code, const char* message) {
  log::warn(std::string("embree error ") + std::to_string(static_cast<int>(code)) + ": " + (message ? message : ""));
}

// A triangle geometry whose vertex buffer the caller fills; indices copied from the mesh.
template <typename Vertex>
RTCGeometry newTriangleGeometry(RTCDevice device, const MeshData<Vertex>& mesh) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                          mesh.vertices.size());
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangleCount()));
  std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
  return geometry;
}

// A smooth character as Embree's Catmull-Clark subdivision surface over its cage: the limit surface
// the ACC patches approximate, which Embree evaluates exactly at the corners of a grid of
RTCGeometry newSubdivisionGeometry(RTCDevice device, const Character& c, float rate) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SUBDIVISION);
  rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), c.mesh.vertices.size());
  auto* faces = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_FACE, 0, RTC_FORMAT_UINT, sizeof(unsigned), c.cageQuads.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), 4 * c.cageQuads.size()));
  for (std::size_t f = 0; f < c.cageQuads.size(); ++f) {
    faces[f] = 4;
    for (std::size_t k = 0; k < 4; ++k) indices[4 * f + k] = c.cageQuads[f][k];
  }
  rtcSetGeometryTessellationRate(geometry, rate);
  return geometry;
}

// Embree's occlusion filter for a cut-out's triangles: a hit where the surface is cut out is no
// hit (the ray goes on).
void passCutouts(const RTCFilterFunctionNArguments* args) {
  const auto* mask = static_cast<const CutoutMask*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned triangle = RTCHitN_primID(args->hit, args->N, i);
    if (!mask->opaqueAt(triangle, RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i))) args->valid[i] = 0;
  }
}

}  // namespace

float subdivisionRate(std::size_t cageQuads) {
  const double rate = std::sqrt(kSubdivisionQuadBudget / static_cast<double>(std::max<std::size_t>(cageQuads, 1)));
  return static_cast<float>(std::clamp(rate, 4.0, 32.0));
}

std::uint64_t rayTracingBytesEstimate(const Scene& scene) {
  // Measured with Embree 3.13 (compare on this machine): ~92 B per distinct triangle (a 4M-triangle
  // grid), ~33 B per subdivision grid quad (a 250k-face cage at rate 32: 8.4 GB).
  constexpr double kBytesPerTriangle = 100.0, kBytesPerGridQuad = 36.0;
  std::size_t triangles = 0, maskBytes = 0;
  for (const StaticMeshSet& set : scene.staticMeshes) {
    triangles += set.mesh.triangleCount();
    // A cut-out set's occlusion filter keeps its texture's alpha and texture coordinates
    // (reference/cutout_mask.hpp).
    const int texture = scene.cutsOut(set) ? scene.materials[static_cast<std::size_t>(set.material)].baseColorTexture : -1;
    if (texture >= 0 && static_cast<std::size_t>(texture) < scene.textures.size())
      maskBytes += scene.textures[static_cast<std::size_t>(texture)].rgba.size() / 4 + set.mesh.vertices.size() * sizeof(glm::vec2);
  }
  for (const Character& c : scene.characters)
    if (!c.smooth()) triangles += c.mesh.triangleCount();
  const std::size_t cageQuads = scene.cageQuadCount();
  const double rate = subdivisionRate(cageQuads);
  return static_cast<std::uint64_t>(kBytesPerTriangle * static_cast<double>(triangles) +
                                    kBytesPerGridQuad * rate * rate * static_cast<double>(cageQuads)) + maskBytes;
}

float rayOriginOffset(const glm::vec3& wsPosition, float floor) {
  const float magnitude = std::max({std::abs(wsPosition.x), std::abs(wsPosition.y), std::abs(wsPosition.z), floor});
  return 2e-4f * magnitude;
}

RayScene::RayScene(const Scene& scene) : scene_(scene) {
  if (const Aabb bounds = scene.evaluate(0.0).wsBounds; !bounds.empty())
    offsetFloor_ = std::max(glm::length(bounds.size()) / 60.0f, 1e-12f);
  device_ = rtcNewDevice(nullptr);
  if (device_ == nullptr) throw std::runtime_error("cannot create an Embree device");
  rtcSetDeviceErrorFunction(device_, onEmbreeError, nullptr);
  top_ = rtcNewScene(device_);
  rtcSetSceneFlags(top_, RTC_SCENE_FLAG_DYNAMIC);

  for (const StaticMeshSet& set : scene.staticMeshes) {
    if (set.mesh.indices.empty() || set.worldFromModel.empty()) continue;
    RTCScene meshScene = rtcNewScene(device_);
    RTCGeometry geometry = newTriangleGeometry(device_, set.mesh);
    attachCutout(geometry, set.mesh, set.material);
    auto* vertices = static_cast<float*>(rtcGetGeometryBufferData(geometry, RTC_BUFFER_TYPE_VERTEX, 0));
    for (std::size_t i = 0; i < set.mesh.vertices.size(); ++i)
      for (int a = 0; a < 3; ++a) vertices[3 * i + static_cast<std::size_t>(a)] = set.mesh.vertices[i].position[a];
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(meshScene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(meshScene);
    meshScenes_.push_back(meshScene);
    for (const glm::mat4& worldFromModel : set.worldFromModel) {
      RTCGeometry instance = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
      rtcSetGeometryInstancedScene(instance, meshScene);
      rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &worldFromModel[0][0]);
      rtcCommitGeometry(instance);
      rtcAttachGeometry(top_, instance);
      rtcReleaseGeometry(instance);
    }
    triangles_ += set.triangleCount();
  }
  const float rate = subdivisionRate(scene.cageQuadCount());
  for (const Character& c : scene.characters) {
    RTCGeometry geometry = c.smooth() ? newSubdivisionGeometry(device_, c, rate) : newTriangleGeometry(device_, c.mesh);
    if (!c.smooth()) attachCutout(geometry, c.mesh, c.material);
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_LOW);  // rebuilt every frame
    characterGeometries_.push_back(rtcAttachGeometry(top_, geometry));
    rtcReleaseGeometry(geometry);
    triangles_ += c.mesh.triangleCount();
  }
  update(scene.evaluate(0.0));
}

template <typename Vertex>
void RayScene::attachCutout(RTCGeometry geometry, const MeshData<Vertex>& mesh, int material) {
  if (material < 0 || static_cast<std::size_t>(material) >= scene_.materials.size()) return;
  const Material& m = scene_.materials[static_cast<std::size_t>(material)];
  if (!m.cutsOut()) return;
  const bool textured = m.baseColorTexture >= 0 && static_cast<std::size_t>(m.baseColorTexture) < scene_.textures.size();
  cutouts_.push_back(std::make_unique<CutoutMask>(mesh, m, textured ? &scene_.textures[static_cast<std::size_t>(m.baseColorTexture)] : nullptr));
  rtcSetGeometryUserData(geometry, cutouts_.back().get());
  rtcSetGeometryOccludedFilterFunction(geometry, passCutouts);
}

RayScene::~RayScene() {
  if (top_) rtcReleaseScene(top_);
  for (RTCScene s : meshScenes_) rtcReleaseScene(s);
  if (device_) rtcReleaseDevice(device_);
}

void RayScene::update(const SceneFrame& frame) {
  for (std::size_t i = 0; i < characterGeometries_.size() && i < frame.skinMatrices.size(); ++i) {
    RTCGeometry geometry = rtcGetGeometry(top_, characterGeometries_[i]);
    auto* vertices = static_cast<float*>(rtcGetGeometryBufferData(geometry, RTC_BUFFER_TYPE_VERTEX, 0));
    const SkinnedMesh& mesh = scene_.characters[i].mesh;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
      const glm::vec3 p = skinPosition(mesh.vertices[v], frame.skinMatrices[i]);
      vertices[3 * v] = p.x;
      vertices[3 * v + 1] = p.y;
      vertices[3 * v + 2] = p.z;
    }
    rtcUpdateGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(geometry);
  }
  rtcCommitScene(top_);
}

float RayScene::firstHit(const glm::vec3& origin, const glm::vec3& direction) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit hit{};
  hit.ray.org_x = origin.x;
  hit.ray.org_y = origin.y;
  hit.ray.org_z = origin.z;
  hit.ray.dir_x = direction.x;
  hit.ray.dir_y = direction.y;
  hit.ray.dir_z = direction.z;
  hit.ray.tnear = 0.0f;
  hit.ray.tfar = std::numeric_limits<float>::infinity();
  hit.ray.mask = 0xFFFFFFFFu;
  hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(top_, &context, &hit);
  return hit.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1.0f : hit.ray.tfar;
}

std::vector<Truth> RayScene::traceShadows(const PixelSamples& samples, const Light& light) const {
  const std::size_t count = samples.position.size();
  std::vector<Truth> truth(count, Truth::NotReceiver);
  const glm::vec3 toSun = -glm::normalize(light.wsDirection);
  const bool isSun = light.type == LightType::Sun;
  constexpr int kPacket = 8;

  std::atomic<int> nextRow{0};
  auto worker = [&]() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = isSun ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    alignas(32) RTCRay8 rays;
    alignas(32) int valid[kPacket];
    std::size_t lane[kPacket];
    for (int y = nextRow.fetch_add(1); y < samples.height; y = nextRow.fetch_add(1)) {
      for (int x0 = 0; x0 < samples.width; x0 += kPacket) {
        bool any = false;
        for (int k = 0; k < kPacket; ++k) {
          valid[k] = 0;
          const int x = x0 + k;
          if (x >= samples.width) continue;
          const std::size_t i = samples.index(x, y);
          lane[k] = i;
          if (!samples.isReceiver(i)) continue;
          const glm::vec3 p = glm::vec3(samples.position[i]);
          const glm::vec3 n = glm::vec3(samples.normal[i]);
          const glm::vec3 origin = p + rayOriginOffset(p, offsetFloor_) * n;
          glm::vec3 direction = toSun;
          float far = std::numeric_limits<float>::infinity();
          if (!isSun) {
            const glm::vec3 toLight = light.wsPosition - origin;
            far = glm::length(toLight) * (1.0f - 1e-4f);
            direction = toLight / std::max(glm::length(toLight), 1e-12f);
          }
          setPacketRay(rays, k, origin, direction, far);
          valid[k] = -1;
          any = true;
        }
        if (!any) continue;
        rtcOccluded8(valid, top_, &context, &rays);
        for (int k = 0; k < kPacket; ++k)
          if (valid[k] != 0) truth[lane[k]] = rays.tfar[k] < 0.0f ? Truth::Shadowed : Truth::Lit;
      }
    }
  };
  onEveryThread(worker);
  return truth;
}

std::vector<float> RayScene::traceVisibility(const PixelSamples& samples, const Light& light, int rays) const {
  const std::size_t count = samples.position.size();
  std::vector<float> visibility(count, 0.0f);
  if (!(light.size > 0.0f) || rays <= 1) {
    const std::vector<Truth> hard = traceShadows(samples, light);
    for (std::size_t i = 0; i < count; ++i) visibility[i] = hard[i] == Truth::Lit ? 1.0f : 0.0f;
    return visibility;
  }
  std::atomic<int> nextRow{0};
  auto worker = [&]() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = light.type == LightType::Sun ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    alignas(32) RTCRay8 packet;
    alignas(32) int valid[kDiscPacket];
    std::vector<glm::vec2> disc;
    for (int y = nextRow.fetch_add(1); y < samples.height; y = nextRow.fetch_add(1))
      for (int x = 0; x < samples.width; ++x) {
        const std::size_t i = samples.index(x, y);
        if (!samples.isReceiver(i)) continue;
        const glm::vec3 p = glm::vec3(samples.position[i]);
        const DiscRays toLight(light, p + rayOriginOffset(p, offsetFloor_) * glm::vec3(samples.normal[i]));
        stratifiedDisc(rays, static_cast<std::uint32_t>(i), disc);
        int lit = 0;
        for (int first = 0; first < rays; first += kDiscPacket) {
          toLight.fill(packet, valid, disc, first);
          rtcOccluded8(valid, top_, &context, &packet);
          for (int k = 0; k < kDiscPacket; ++k) lit += valid[k] != 0 && packet.tfar[k] >= 0.0f ? 1 : 0;
        }
        visibility[i] = static_cast<float>(lit) / static_cast<float>(rays);
      }
  };
  onEveryThread(worker);
  return visibility;
}

std::vector<std::uint64_t> RayScene::traceLampShadows(const LampSamples& samples, std::span<const Light> lamps) const {
  std::vector<std::uint64_t> lit(samples.position.size(), 0);
  std::atomic<int> nextRow{0};
  auto worker = [&]() {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    for (int y = nextRow.fetch_add(1); y < samples.height; y = nextRow.fetch_add(1))
      for (int x = 0; x < samples.width; ++x) {
        const std::size_t i = samples.index(x, y);
        const std::uint64_t receives = samples.receives[i];
        if (receives == 0) continue;
        const glm::vec3 p = glm::vec3(samples.position[i]);
        const glm::vec3 origin = p + rayOriginOffset(p, offsetFloor_) * glm::vec3(samples.normal[i]);
        for (std::size_t k = 0; k < lamps.size() && k < 64; ++k) {
          if ((receives >> k & 1u) == 0) continue;
          const glm::vec3 toLight = lamps[k].wsPosition - origin;
          const float distance = glm::length(toLight);
          RTCRay ray{};
          ray.org_x = origin.x;
          ray.org_y = origin.y;
          ray.org_z = origin.z;
          const glm::vec3 d = toLight / std::max(distance, 1e-12f);
          ray.dir_x = d.x;
          ray.dir_y = d.y;
          ray.dir_z = d.z;
          ray.tnear = 0.0f;
          ray.tfar = distance * (1.0f - 1e-4f);
          ray.mask = 0xFFFFFFFFu;
          rtcOccluded1(top_, &context, &ray);
          if (ray.tfar >= 0.0f) lit[i] |= std::uint64_t{1} << k;
        }
      }
  };
  onEveryThread(worker);
  return lit;
}

}  // namespace shadowfit
