// Depth partitions and stable cascades (see include/shadowfit/partitions.hpp).
#include <shadowfit/partitions.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace shadowfit {

float logPartitionSplit(float lo, float hi, int k, int count) {
  if (k + 1 >= count) return hi;
  const float near = std::max(lo, 1e-6f);
  return near * std::pow(std::max(hi, near) / near, static_cast<float>(k + 1) / static_cast<float>(count));
}

std::vector<float> practicalSplits(float nearPlane, float farPlane, int count, float lambda) {
  std::vector<float> splits;
  const double n = std::max(static_cast<double>(nearPlane), 1e-6), f = std::max(static_cast<double>(farPlane), n);
  const double l = std::clamp(static_cast<double>(lambda), 0.0, 1.0);
  for (int i = 1; i <= count; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(count);
    const double logarithmic = n * std::pow(f / n, t);
    const double uniform = n + (f - n) * t;
    splits.push_back(static_cast<float>(l * logarithmic + (1.0 - l) * uniform));
  }
  splits.back() = static_cast<float>(f);
  return splits;
}

namespace {

// The camera frustum's corners at NDC depth 0 and 1, and the view depth (clip w) there.
struct Frustum {
  std::array<glm::dvec3, 4> nearCorners, farCorners;
  double nearDepth = 0.0, farDepth = 1.0;

  glm::dvec3 corner(int i, double depth) const {
    const double t = (depth - nearDepth) / std::max(farDepth - nearDepth, 1e-12);
    return nearCorners[static_cast<std::size_t>(i)] +
           (farCorners[static_cast<std::size_t>(i)] - nearCorners[static_cast<std::size_t>(i)]) * t;
  }
};

Frustum cameraFrustum(const glm::mat4& cameraClipFromWorld) {
  const glm::dmat4 clipFromWorld(cameraClipFromWorld);
  const glm::dmat4 worldFromClip = glm::inverse(clipFromWorld);
  Frustum f;
  const std::array<glm::dvec2, 4> xy = {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(-1, 1), glm::dvec2(1, 1)};
  for (std::size_t i = 0; i < 4; ++i) {
    const glm::dvec4 n = worldFromClip * glm::dvec4(xy[i], 0.0, 1.0);
    const glm::dvec4 r = worldFromClip * glm::dvec4(xy[i], 1.0, 1.0);
    f.nearCorners[i] = glm::dvec3(n) / n.w;
    f.farCorners[i] = glm::dvec3(r) / r.w;
  }
  const glm::dvec4 row(clipFromWorld[0][3], clipFromWorld[1][3], clipFromWorld[2][3], clipFromWorld[3][3]);
  f.nearDepth = glm::dot(row, glm::dvec4(f.nearCorners[0], 1.0));
  f.farDepth = glm::dot(row, glm::dvec4(f.farCorners[0], 1.0));
  return f;
}

// The crop of the scene fit that maps the NDC rectangle [lo, hi] onto the whole layer.
LightCrop cropOfRectangle(const glm::dvec2& lo, const glm::dvec2& hi) {
  const glm::dvec2 extent = glm::max(hi - lo, glm::dvec2(1e-9));
  LightCrop crop;
  crop.scale = glm::vec3(static_cast<float>(2.0 / extent.x), static_cast<float>(2.0 / extent.y), 1.0f);
  crop.bias = glm::vec3(static_cast<float>(-(hi.x + lo.x) / extent.x), static_cast<float>(-(hi.y + lo.y) / extent.y),
                        0.0f);
  crop.fitted = true;
  return crop;
}

void fitSunCascade(Cascade& c, const std::array<glm::dvec3, 8>& corners, const LightTransform& sceneFit, int resolution) {
  glm::dvec3 center(0.0);
  for (const glm::dvec3& p : corners) center += p / 8.0;
  double radius = 0.0;
  for (const glm::dvec3& p : corners) radius = std::max(radius, glm::length(p - center));
  // A slice's sphere has the same radius wherever the camera looks; rounding it up absorbs the
  // small changes of the camera's near/far (they follow the scene bounds).
  radius = std::max(std::ceil(radius * 16.0) / 16.0, 1.0 / 16.0);
  const double texel = 2.0 * radius / static_cast<double>(resolution);
  const glm::dmat4 view(sceneFit.lightFromWorld);
  const glm::dmat3 rotation(view);
  const glm::dvec3 translation(view[3]);
  // Snap the sphere's lower-left corner to the texel grid of the rotation frame.
  const glm::dvec3 rsCenter = rotation * center;
  const glm::dvec2 rsCorner = glm::floor((glm::dvec2(rsCenter) - radius) / texel + 0.5) * texel;
  const glm::dvec2 vsLo = rsCorner + glm::dvec2(translation), vsHi = vsLo + 2.0 * radius;
  // The scene fit's orthographic projection is x_ndc = P00 x + P30 (and the same for y).
  const glm::dmat4 projection(sceneFit.clipFromLight);
  const glm::dvec2 scale(projection[0][0], projection[1][1]), offset(projection[3][0], projection[3][1]);
  c.crop = cropOfRectangle(vsLo * scale + offset, vsHi * scale + offset);
  c.texelSize = static_cast<float>(texel);
  c.lsCorner = glm::vec2(rsCorner);
}

void fitSpotCascade(Cascade& c, const std::array<glm::dvec3, 8>& corners, const LightTransform& sceneFit) {
  const glm::dmat4 clipFromWorld = glm::dmat4(sceneFit.clipFromLight) * glm::dmat4(sceneFit.lightFromWorld);
  glm::dvec2 lo(1.0), hi(-1.0);
  for (const glm::dvec3& p : corners) {
    const glm::dvec4 clip = clipFromWorld * glm::dvec4(p, 1.0);
    if (clip.w <= 1e-9) {
      lo = glm::dvec2(-1.0);
      hi = glm::dvec2(1.0);
      break;
    }
    lo = glm::min(lo, glm::dvec2(clip) / clip.w);
    hi = glm::max(hi, glm::dvec2(clip) / clip.w);
  }
  lo = glm::clamp(lo, glm::dvec2(-1.0), glm::dvec2(1.0));
  hi = glm::clamp(hi, glm::dvec2(-1.0), glm::dvec2(1.0));
  if (!(hi.x > lo.x && hi.y > lo.y)) {
    lo = glm::dvec2(-1.0);
    hi = glm::dvec2(1.0);
  }
  c.crop = cropOfRectangle(lo, hi);
}

}  // namespace

std::vector<Cascade> cascadeCrops(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld,
                                  const CascadeSettings& settings) {
  const Frustum frustum = cameraFrustum(cameraClipFromWorld);
  const int count = std::clamp(settings.count, 1, kMaxPartitions);
  const std::vector<float> splits = practicalSplits(static_cast<float>(frustum.nearDepth),
                                                    static_cast<float>(frustum.farDepth), count, settings.lambda);
  std::vector<Cascade> cascades(static_cast<std::size_t>(count));
  double sliceNear = frustum.nearDepth;
  for (int k = 0; k < count; ++k) {
    Cascade& c = cascades[static_cast<std::size_t>(k)];
    const double sliceFar = splits[static_cast<std::size_t>(k)];
    std::array<glm::dvec3, 8> corners;
    for (int i = 0; i < 4; ++i) {
      corners[static_cast<std::size_t>(i)] = frustum.corner(i, sliceNear);
      corners[static_cast<std::size_t>(i + 4)] = frustum.corner(i, sliceFar);
    }
    if (sceneFit.perspective)
      fitSpotCascade(c, corners, sceneFit);
    else
      fitSunCascade(c, corners, sceneFit, settings.resolution);
    c.nearDepth = static_cast<float>(sliceNear);
    c.farDepth = static_cast<float>(sliceFar);
    sliceNear = sliceFar;
  }
  return cascades;
}

}  // namespace shadowfit
