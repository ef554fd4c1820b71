// LiSPSM's warp for the sun (include/shadowfit/lispsm.hpp).
#include <shadowfit/lispsm.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace shadowfit {
namespace {

// A convex hexahedron as the clip volume of a matrix (clip = M p, inside where -w <= x, y <= w and
// 0 <= z <= w): its six planes as linear functions of p, and its corners and edges.
struct ClipVolume {
  std::array<glm::dvec4, 6> planes;  // inside where dot(plane, (p, 1)) >= 0
  std::array<glm::dvec3, 8> corners;
  glm::dmat4 pointFromClip;

  explicit ClipVolume(const glm::dmat4& clipFromPoint) : pointFromClip(glm::inverse(clipFromPoint)) {
    const glm::dmat4 t = glm::transpose(clipFromPoint);  // t[i]: row i of the matrix
    planes = {t[3] + t[0], t[3] - t[0], t[3] + t[1], t[3] - t[1], t[2], t[3] - t[2]};
    for (int i = 0; i < 8; ++i) {
      const glm::dvec4 c = pointFromClip * glm::dvec4(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : 0.0, 1.0);
      corners[static_cast<std::size_t>(i)] = glm::dvec3(c) / c.w;
    }
  }
  // The twelve edges: corner pairs differing in one bit.
  template <typename F>
  void forEachEdge(F&& f) const {
    for (int i = 0; i < 8; ++i)
      for (int bit = 1; bit < 8; bit <<= 1)
        if (!(i & bit)) f(corners[static_cast<std::size_t>(i)], corners[static_cast<std::size_t>(i | bit)]);
  }
};

// The part of segment a -> b inside `v` (Liang-Barsky): its ends into `out`.
void clipSegment(const glm::dvec3& a, const glm::dvec3& b, const ClipVolume& v, std::vector<glm::dvec3>& out) {
  double t0 = 0.0, t1 = 1.0;
  for (const glm::dvec4& q : v.planes) {
    const double fa = glm::dot(q, glm::dvec4(a, 1.0)), fb = glm::dot(q, glm::dvec4(b, 1.0));
    if (fa < 0.0 && fb < 0.0) return;
    if (fa < 0.0) t0 = std::max(t0, fa / (fa - fb));
    if (fb < 0.0) t1 = std::min(t1, fa / (fa - fb));
  }
  if (t0 > t1) return;
  out.push_back(a + (b - a) * t0);
  out.push_back(a + (b - a) * t1);
}

// The range of the numbers added.
struct Range {
  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // scale and bias taking [lo, hi] (widened by `margin` of its size each side) onto [a, b]
  glm::dvec2 onto(double a, double b, double margin) const {
    const double size = std::max(hi - lo, 1e-9), l = lo - margin * size, h = hi + margin * size;
    const double s = (b - a) / (h - l);
    return {s, a - l * s};
  }
};

// The matrix taking warp-frame points (P's centre at the origin, looking down -z, y the light's
// axis toward the light) to clip: x the map's u (P's image x), y the map's v (P's depth, near n
// to far f onto -1..1), z the light's depth (-y / w: smaller toward the light), w = -z; fitted so
// that `body` fills the map and depth 0..1. `n` and `f` as the paper's frustum.
glm::dmat4 warpClip(const std::vector<glm::dvec3>& body, double n, double f) {
  const double a = -(f + n) / (f - n), b = -2.0 * f * n / (f - n);
  Range u, v, d;
  for (const glm::dvec3& p : body) {
    const double w = -p.z;
    u.add(p.x / w);
    v.add((a * p.z + b) / w);
    d.add(-p.y / w);
  }
  const glm::dvec2 su = u.onto(-1.0, 1.0, 0.0), sv = v.onto(-1.0, 1.0, 0.0), sd = d.onto(0.0, 1.0, 0.01);
  glm::dmat4 m(0.0);  // m[column][row]
  m[0][0] = su.x;                    // clip.x = su * x + bu * w
  m[2][0] = -su.y;
  m[2][1] = sv.x * a - sv.y;         // clip.y = sv * (a z + b) + bv * w
  m[3][1] = sv.x * b;
  m[1][2] = -sd.x;                   // clip.z = sd * (-y) + bd * w
  m[2][2] = -sd.y;
  m[2][3] = -1.0;                    // clip.w = -z
  return m;
}

// The uniform map of `body` in the light's view: orthographic, depth 0..1 toward -z.
glm::dmat4 uniformClip(const std::vector<glm::dvec3>& body) {
  Range x, y, z;
  for (const glm::dvec3& p : body) {
    x.add(p.x);
    y.add(p.y);
    z.add(-p.z);
  }
  const glm::dvec2 sx = x.onto(-1.0, 1.0, 0.0), sy = y.onto(-1.0, 1.0, 0.0), sz = z.onto(0.0, 1.0, 0.01);
  glm::dmat4 m(1.0);
  m[0][0] = sx.x;
  m[3][0] = sx.y;
  m[1][1] = sy.x;
  m[3][1] = sy.y;
  m[2][2] = -sz.x;
  m[3][2] = sz.y;
  return m;
}

constexpr double kMinSinGamma = 0.02;

// The scene fit's box and the camera frustum, both in the light's view.
struct FocusVolumes {
  ClipVolume box, frustum;
  FocusVolumes(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld)
      : box(glm::dmat4(sceneFit.clipFromLight)),
        frustum(glm::dmat4(cameraClipFromWorld) * glm::inverse(glm::dmat4(sceneFit.lightFromWorld))) {}

  std::vector<glm::dvec3> body() const {
    std::vector<glm::dvec3> out;
    frustum.forEachEdge([&](const glm::dvec3& a, const glm::dvec3& b) { clipSegment(a, b, box, out); });
    box.forEachEdge([&](const glm::dvec3& a, const glm::dvec3& b) { clipSegment(a, b, frustum, out); });
    return out;  // every corner of either inside the other is an end of one of its clipped edges
  }
};

}  // namespace

std::vector<glm::dvec3> lispsmFocusBody(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld) {
  return FocusVolumes(sceneFit, cameraClipFromWorld).body();
}

LispsmWarp lispsmWarp(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld) {
  LispsmWarp warp;
  warp.clipFromLight = sceneFit.clipFromLight;
  const FocusVolumes volumes(sceneFit, cameraClipFromWorld);
  const std::vector<glm::dvec3> body = volumes.body();
  if (body.empty()) return warp;
  warp.empty = false;
  // The camera's eye and view direction in the light's view (the light looks down -z).
  const glm::dmat4& lightFromClip = volumes.frustum.pointFromClip;
  auto point = [&](double x, double y, double z) {
    const glm::dvec4 p = lightFromClip * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(p) / p.w;
  };
  const glm::dvec3 nearCentre = point(0.0, 0.0, 0.0), farCentre = point(0.0, 0.0, 1.0);
  const glm::dvec4 eyeH = lightFromClip * glm::dvec4(0.0, 0.0, 1.0, 0.0);  // clip w = 0: the eye
  const glm::dvec3 eye = std::abs(eyeH.w) > 1e-12 ? glm::dvec3(eyeH) / eyeH.w : nearCentre;
  const glm::dvec3 view = glm::normalize(farCentre - nearCentre);
  const double sinGamma = std::sqrt(std::max(0.0, 1.0 - view.z * view.z));
  warp.sinGamma = static_cast<float>(sinGamma);
  if (!(sinGamma >= kMinSinGamma)) {
    warp.clipFromLight = glm::mat4(uniformClip(body));
    return warp;
  }
  const glm::dvec3 across = glm::normalize(glm::dvec3(view.x, view.y, 0.0));  // the view across the light
  // B's view depths (from the eye, along the view) and its extent along `across`.
  Range viewDepth, along;
  for (const glm::dvec3& p : body) {
    viewDepth.add(glm::dot(p - nearCentre, view));
    along.add(glm::dot(p - nearCentre, across));
  }
  // z_n no nearer than a 64th of the scene fit's box (Filament's shadowNearHint, 1 m, made relative
  // to the scene): the camera's near plane, a 3000th of the scene here, would spend most of the
  // map on what lies right before the eye.
  const double nearHint = glm::distance(volumes.box.corners[0], volumes.box.corners[7]) / 64.0;
  const double nearDepth = glm::length(nearCentre - eye) + std::max(viewDepth.lo, 0.0);
  const double zn = std::max(nearDepth, nearHint), zf = std::max(glm::length(nearCentre - eye) + viewDepth.hi, zn * (1.0 + 1e-6));
  const double n = (zn + std::sqrt(zn * zf)) / sinGamma, depth = std::max(along.hi - along.lo, 1e-9);
  // P's centre: n before B's nearest point along `across`, level with the eye across it.
  const glm::dvec3 centre = nearCentre + across * (along.lo - n);
  const glm::dmat4 warpFromLight = glm::lookAtRH(centre, centre + across, glm::dvec3(0.0, 0.0, 1.0));
  std::vector<glm::dvec3> warped;
  for (const glm::dvec3& p : body) warped.push_back(glm::dvec3(warpFromLight * glm::dvec4(p, 1.0)));
  warp.clipFromLight = glm::mat4(warpClip(warped, n, n + depth) * warpFromLight);
  warp.warped = true;
  warp.n = static_cast<float>(n);
  return warp;
}

}  // namespace shadowfit
