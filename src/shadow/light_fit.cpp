// Thesis Ch. 2 baseline: the light frustum that holds the whole scene.
#include <shadowfit/light_fit.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace shadowfit {
namespace {
// The scene fit's depth margin on either side of the bounds, as a fraction of their depth extent.
constexpr float kDepthMarginOfRange = 0.01f;

// One axis of a face crop: [lo, hi] of the face's NDC widened by 2% (the filters' footprint at the
// edge), then held on a ladder: an extent of 2 / 2^k and a corner on a grid of half that, so
// that bounds moving a little leave the crop (and the fits' snapped grids inside it) unchanged.
// Returns the axis' scale and bias; (1, 0), the whole face, when the bounds nearly fill it.
glm::vec2 faceCropAxis(float lo, float hi) {
  const float pad = 0.02f * (hi - lo) + 1e-6f;
  lo = std::max(lo - pad, -1.0f);
  hi = std::min(hi + pad, 1.0f);
  for (float extent = 2.0f / 1024.0f; extent < 2.0f; extent *= 2.0f) {
    if (extent < hi - lo) continue;
    const float step = 0.5f * extent;
    const float start = std::floor((lo + 1.0f) / step) * step - 1.0f;
    if (start + extent >= hi) return {2.0f / extent, -(2.0f * start + extent) / extent};
  }
  return {1.0f, 0.0f};
}

// A point light's face crops to the box (LightTransform::faceCrops).
std::array<glm::vec4, 6> faceCropsOf(const Aabb& box, const glm::vec3& light, const glm::mat4& clipFromLight, float near) {
  std::array<glm::vec4, 6> crops = identityFaceCrops();
  for (int face = 0; face < 6; ++face) {
    glm::vec2 lo(1.0f), hi(-1.0f);
    bool inFront = true;
    for (const glm::vec3& corner : box.corners()) {
      const glm::vec3 view = cubeFaceView(corner - light, face);
      if (view.z > -near) inFront = false;  // behind the face's plane, or nearer than its near plane
      const glm::vec4 clip = clipFromLight * glm::vec4(view, 1.0f);
      if (inFront) {
        lo = glm::min(lo, glm::vec2(clip) / clip.w);
        hi = glm::max(hi, glm::vec2(clip) / clip.w);
      }
    }
    lo = glm::max(lo, glm::vec2(-1.0f));
    hi = glm::min(hi, glm::vec2(1.0f));
    if (!inFront || lo.x >= hi.x || lo.y >= hi.y) continue;  // straddles the face, or outside it
    const glm::vec2 x = faceCropAxis(lo.x, hi.x), y = faceCropAxis(lo.y, hi.y);
    crops[static_cast<std::size_t>(face)] = glm::vec4(x.x, y.x, x.y, y.y);
  }
  return crops;
}
}  // namespace

glm::vec3 cubeFaceView(const glm::vec3& d, int face) {
  const float s = face % 2 == 0 ? 1.0f : -1.0f;
  switch (face / 2) {
    case 0: return {s * d.z, d.y, -s * d.x};
    case 1: return {s * d.x, d.z, -s * d.y};
    default: return {-s * d.x, d.y, -s * d.z};
  }
}

int cubeFaceOf(const glm::vec3& d) {
  const glm::vec3 a = glm::abs(d);
  const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  return 2 * axis + (d[axis] < 0.0f ? 1 : 0);
}

glm::mat4 lightViewMatrix(const Light& light, const glm::vec3& wsCenter, float radius) {
  if (light.type == LightType::Point) return glm::translate(glm::mat4(1.0f), -light.wsPosition);
  const glm::vec3 direction = glm::normalize(light.wsDirection);
  // lookAt needs an up vector that is not parallel to the view direction.
  const glm::vec3 up = std::abs(direction.y) > 0.99f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
  const glm::vec3 eye = light.type == LightType::Spot ? light.wsPosition : wsCenter - direction * radius;
  return glm::lookAtRH(eye, eye + direction, up);
}

LightTransform fitToSceneBounds(const Light& light, const Aabb& wsSceneBounds, int resolution) {
  // An empty scene still gets a valid, finite frustum.
  const Aabb bounds = wsSceneBounds.empty() ? Aabb{glm::vec3(-1.0f), glm::vec3(1.0f)} : wsSceneBounds;
  const float radius = std::max(0.5f * glm::length(bounds.size()), 1e-3f);
  const float texels = static_cast<float>(std::max(resolution, 1));
  LightTransform fit;
  fit.lightFromWorld = lightViewMatrix(light, bounds.center(), radius);
  const Aabb lsBounds = bounds.transformed(fit.lightFromWorld);
  // Keep every extent above a sliver of the scene size so a flat or empty box stays invertible.
  const float minExtent = 1e-4f * radius;

  if (light.type == LightType::Sun) {
    glm::vec3 lo = lsBounds.min, hi = lsBounds.max;
    for (int axis = 0; axis < 3; ++axis) {
      if (hi[axis] - lo[axis] < minExtent) {
        const float mid = 0.5f * (lo[axis] + hi[axis]);
        lo[axis] = mid - 0.5f * minExtent;
        hi[axis] = mid + 0.5f * minExtent;
      }
    }
    // Depth keeps a margin beyond the bounds: a receiver on the surface nearest the light (the
    // top of the scene under an overhead sun) must not store depth 0, where the lookup's bias
    // carries it in front of the near plane and the clamped reference (lookup.glsl) would then
    // shadow it by its own depth. The tight crop keeps the same margin (light_crop.glsl).
    const float margin = kDepthMarginOfRange * (hi.z - lo.z) + minExtent;
    fit.nearPlane = -hi.z - margin;
    fit.farPlane = -lo.z + margin;
    fit.clipFromLight = glm::orthoRH_ZO(lo.x, hi.x, lo.y, hi.y, fit.nearPlane, fit.farPlane);
    fit.texelSizeAt0 = std::max(hi.x - lo.x, hi.y - lo.y) / texels;
    fit.texelSizePerDistance = 0.0f;
  } else if (light.type == LightType::Point) {
    // A face's view depth of a point it holds is the largest component of the light-centred
    // position; over the box that runs from its L-infinity distance to the light (0 inside) to
    // its farthest corner's.
    const glm::vec3 gap = glm::max(glm::max(bounds.min - light.wsPosition, light.wsPosition - bounds.max), glm::vec3(0.0f));
    const float nearest = std::max({gap.x, gap.y, gap.z});
    const glm::vec3 reach = glm::max(glm::abs(bounds.min - light.wsPosition), glm::abs(bounds.max - light.wsPosition));
    const float farthest = std::max({reach.x, reach.y, reach.z});
    const float margin = kDepthMarginOfRange * std::max(farthest - nearest, 0.0f) + minExtent;
    fit.farPlane = std::max(farthest + margin, 2.0f * minExtent);
    fit.nearPlane = std::clamp(nearest - margin, fit.farPlane * 1e-3f, fit.farPlane - minExtent);
    const float tanHalf = 1.0f / (1.0f - 2.0f * kCubeSeamTexels / std::max(texels, 4.0f * kCubeSeamTexels));
    fit.clipFromLight = glm::perspectiveRH_ZO(2.0f * std::atan(tanHalf), 1.0f, fit.nearPlane, fit.farPlane);
    fit.texelSizeAt0 = 0.0f;
    fit.texelSizePerDistance = 2.0f * tanHalf / texels;
    fit.perspective = true;
    fit.cubeFaces = true;
    fit.faceCrops = faceCropsOf(bounds, light.wsPosition, fit.clipFromLight, fit.nearPlane);
  } else {
    // Distances along the view axis (-z in light space).
    const float farthest = -lsBounds.min.z;
    const float nearest = -lsBounds.max.z;
    const float margin = kDepthMarginOfRange * std::max(farthest - nearest, 0.0f) + minExtent;
    fit.farPlane = std::max(farthest + margin, 2.0f * minExtent);
    // Near stays above far / 1000 so depth precision survives a light inside the bounds.
    fit.nearPlane = std::clamp(nearest - margin, fit.farPlane * 1e-3f, fit.farPlane - minExtent);
    const float halfAngle = std::clamp(light.outerHalfAngle, 1e-3f, 1.5f);
    fit.clipFromLight = glm::perspectiveRH_ZO(2.0f * halfAngle, 1.0f, fit.nearPlane, fit.farPlane);
    fit.texelSizeAt0 = 0.0f;
    fit.texelSizePerDistance = 2.0f * std::tan(halfAngle) / texels;
    fit.perspective = true;
  }
  fit.lightSize = lightDiscRadius(light);
  return fit;
}

float lightDiscRadius(const Light& light) {
  const float size = std::isfinite(light.size) ? std::max(light.size, 0.0f) : 0.0f;
  return light.type == LightType::Sun ? std::tan(0.5f * std::min(size, 0.5f)) : size;
}

}  // namespace shadowfit
