// Which camera pixels the reduction keeps (thesis §3.1, §3.2).
// Fit-shadowed (SHADOWFIT_FIT_SHADOWED) reads the coarse light pass S' raw (no comparison) on
// texture unit SHADOWFIT_COARSE_DEPTH_UNIT: a pixel is kept when some texel of its 3x3 S'
// neighbourhood holds something in front of it by more than a tolerance, so S' texels at shadow
// boundaries never drop a pixel that may be shadowed. With SHADOWFIT_KEEP_RECEIVER_PLANE "in
// front of it" is in front of the receiver's plane continued under that texel (as the filters
// compare: filters.glsl), and never behind the receiver itself (what lies behind it cannot
// shadow it): ground lit at a grazing angle, whose own depth climbs several tolerances from one
// S' texel to the next, is not kept for its own slope. With SHADOWFIT_KEEP_MIN_MAP
// (KeepTest::MinMap) the unit holds instead S''s 3x3 minimum (coarse_min.comp, once per frame
// at S' resolution): one fetch per pixel, compared against the plane's lowest point over the
// nine texel centres; fit-counted (SHADOWFIT_FIT_SHADOWED without the plane) puts its caster
// grid's spread pair cells there, which hold no single surface however sloped.
// With SHADOWFIT_KEEP_PENUMBRA (the pcss filter) a pixel is also kept where a texel up to
// kShadowfitKeepReach (3) S' texels away holds something in front of it that the cone from the
// receiver to the light's disc passes through at that depth: it is in that caster's penumbra,
// which S' at the receiver alone would call lit. The unit then holds S' in r and its 7 x 7
// minimum in g (coarse_min.comp): one fetch rejects the pixels with nothing in front of them there.
#include "shadowfit/light_space.glsl"
#ifdef SHADOWFIT_KEEP_PENUMBRA
#include "shadowfit/pcss.glsl"
const int kShadowfitKeepReach = 3;  // S' texels: the penumbra test's reach
#endif
#ifdef SHADOWFIT_FIT_SHADOWED
layout(binding = SHADOWFIT_COARSE_DEPTH_UNIT) uniform sampler2D shadowfitCoarseDepth;
#endif

// False for pixels the light cannot reach: behind a spot, outside the scene fit's frustum.
bool shadowfitLightReaches(ShadowfitBaseLight b) {
  if (!b.inFront || any(isnan(b.coords)) || any(isinf(b.coords))) return false;
  return all(lessThanEqual(abs(b.coords.xy), vec2(1.0)));
}

#ifdef SHADOWFIT_FIT_SHADOWED
// The size in texels of the S' tile that holds the receiver (a point light's S' is an atlas of
// its six faces, 3 across and 2 down), and the tile's origin.
vec2 shadowfitKeepTile(int face, out ivec2 origin) {
  ivec2 size = textureSize(shadowfitCoarseDepth, 0);
  ivec2 tile = shadowfitIsCube() ? size / ivec2(3, 2) : size;
  origin = shadowfitIsCube() ? ivec2(face % 3, face / 3) * tile : ivec2(0);
  return vec2(tile);
}

// The receiver's plane for the keep test from the scene-fit coordinates of two nearby points of
// the receiver's surface, as differences `a`, `c` from the receiver's own (in its face): x, y:
// d(scene-fit depth) / d(S' texel); z: `uncertainty`, how far the directions to those points
// may be off, in radians. 0 (the flat test) without SHADOWFIT_KEEP_RECEIVER_PLANE and where they
// span no plane the light sees: missing, parallel, or edge-on to the light.
vec3 shadowfitKeepPlaneOf(vec3 a, vec3 c, float uncertainty, ShadowfitBaseLight b) {
#ifdef SHADOWFIT_KEEP_RECEIVER_PLANE
  ivec2 origin;
  vec2 tile = shadowfitKeepTile(b.face, origin);
  vec2 au = a.xy * 0.5 * tile, cu = c.xy * 0.5 * tile;
  float det = au.x * cu.y - au.y * cu.x;
  if (!(abs(det) > 0.01 * length(au) * length(cu))) return vec3(0.0);
  return vec3(vec2(a.z * cu.y - c.z * au.y, c.z * au.x - a.z * cu.x) / det, uncertainty);
#else
  return vec3(0.0);
#endif
}

// The same from two world directions `alongA`, `alongB` in the receiver's surface (a fragment
// shader's screen derivatives: exact on the triangle), each stepped one S' texel.
vec3 shadowfitKeepPlane(vec3 wsPosition, vec3 alongA, vec3 alongB, float uncertainty, ShadowfitBaseLight b) {
  float lengthA = length(alongA), lengthB = length(alongB);
  if (!(lengthA > 0.0 && lengthB > 0.0)) return vec3(0.0);
  float step = shadowfitCoarseTexelSizeAt(b);
  vec3 at = shadowfitBaseLightForFace(wsPosition, b.face).coords;
  vec3 a = shadowfitBaseLightForFace(wsPosition + alongA * (step / lengthA), b.face).coords - at;
  vec3 c = shadowfitBaseLightForFace(wsPosition + alongB * (step / lengthB), b.face).coords - at;
  return shadowfitKeepPlaneOf(a, c, uncertainty, b);
}

// The keep test's tolerance in scene-fit depth at the receiver `b` with the plane `plane`: two S'
// texels flat (a surface sloped up to 45 degrees, S''s coarseness); against a plane one texel,
// and what the plane's uncertainty tilts it by over the neighbourhood's reach (1.5 texels): a
// slope m (depth per unit across) tilted by e radians moves by e (1 + m^2).
float shadowfitKeepToleranceFor(ShadowfitBaseLight b, vec3 plane) {
  float flatTolerance = shadowfitKeepToleranceAt(b);
  if (plane.xy == vec2(0.0)) return flatTolerance;
  float perTexel = flatTolerance / kShadowfitCoarseTolerance;  // one S' texel across, in depth
  float m = length(plane.xy) / perTexel;
  return min(perTexel * (1.0 + 1.5 * plane.z * (1.0 + m * m)), flatTolerance + 1.5 * length(plane.xy));
}
#endif

// What the reduction keeps: pixels the light reaches and, in fit-shadowed, that S' does not call
// clearly lit. `plane` is shadowfitKeepPlane's (not read without SHADOWFIT_FIT_SHADOWED), the
// depth tolerance shadowfitKeepToleranceFor's.
bool shadowfitKeepPixelWith(ShadowfitBaseLight b, vec3 plane, float tolerance) {
  if (!shadowfitLightReaches(b)) return false;
#ifdef SHADOWFIT_FIT_SHADOWED
  // The neighbourhood may reach into the next face's tile at a tile's edge, which only keeps more.
  ivec2 origin;
  vec2 tile = shadowfitKeepTile(b.face, origin);
  ivec2 size = textureSize(shadowfitCoarseDepth, 0);
  vec2 at = (b.coords.xy * 0.5 + 0.5) * tile;  // the receiver in texels of its tile
  ivec2 texel = clamp(ivec2(floor(at)), ivec2(0), ivec2(tile) - 1);
  vec2 toCentre = vec2(texel) + 0.5 - at;      // from the receiver to its texel's centre
#ifdef SHADOWFIT_KEEP_MIN_MAP
  // The plane's lowest point over the nine texel centres stands for all of them.
  vec2 low = min(plane.xy * (toCentre - 1.0), plane.xy * (toCentre + 1.0));
  float nearest = texelFetch(shadowfitCoarseDepth, clamp(origin + texel, ivec2(0), size - 1), 0).r;
  return b.coords.z + min(low.x + low.y, 0.0) > nearest + tolerance;  // something within a texel is in front: keep
#else
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 offset = ivec2(dx, dy);
      float stored = texelFetch(shadowfitCoarseDepth, clamp(origin + texel + offset, ivec2(0), size - 1), 0).r;
      float receiver = b.coords.z + min(dot(plane.xy, toCentre + vec2(offset)), 0.0);
      if (receiver > stored + tolerance) return true;  // possibly shadowed here: keep
    }
  }
#ifdef SHADOWFIT_KEEP_PENUMBRA
  // Beyond the 3 x 3, a texel in front counts where the light's cone reaches it. None can unless
  // the receiver's highest point over the reach lies behind the nearest depth there (g).
  vec2 highest = max(plane.xy * (toCentre - float(kShadowfitKeepReach)), plane.xy * (toCentre + float(kShadowfitKeepReach)));
  float nearestInReach = texelFetch(shadowfitCoarseDepth, clamp(origin + texel, ivec2(0), size - 1), 0).g;
  if (!(b.coords.z + min(highest.x + highest.y, 0.0) > nearestInReach + tolerance)) return false;
  // The widest cone there is the nearest blocker's (the largest gap, and a local light's smallest
  // texels): no texel farther than it reaches can count. Under a small light none beyond the 3 x 3.
  float nearestBlocker = shadowfitDistanceFromDepth(nearestInReach);
  float texelNearest = shadowfitPerspective() ? shadowfitCoarseTexelSize(nearestBlocker, b.face) : shadowfitCoarseTexelSizeAt(b);
  int reach = min(int(shadowfitLightConeRadius(b.distance, nearestBlocker) / texelNearest + 0.71), kShadowfitKeepReach);
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (max(abs(dx), abs(dy)) <= 1) continue;  // the 3 x 3, above
      ivec2 offset = ivec2(dx, dy);
      float stored = texelFetch(shadowfitCoarseDepth, clamp(origin + texel + offset, ivec2(0), size - 1), 0).r;
      float receiver = b.coords.z + min(dot(plane.xy, toCentre + vec2(offset)), 0.0);
      if (!(receiver > stored + tolerance)) continue;
      float blocker = shadowfitDistanceFromDepth(stored);
      float texelThere = shadowfitPerspective() ? shadowfitCoarseTexelSize(blocker, b.face) : shadowfitCoarseTexelSizeAt(b);
      if (length(vec2(offset)) - 0.71 <= shadowfitLightConeRadius(b.distance, blocker) / texelThere) return true;
    }
  }
#endif
  return false;
#endif
#else
  return true;
#endif
}

bool shadowfitKeepPixel(ShadowfitBaseLight b, vec3 plane) {
#ifdef SHADOWFIT_FIT_SHADOWED
  return shadowfitKeepPixelWith(b, plane, shadowfitKeepToleranceFor(b, plane));
#else
  return shadowfitKeepPixelWith(b, plane, 0.0);
#endif
}

#ifdef SHADOWFIT_FIT_SHADOWED
// Whether the pixel may be kept against any plane: the flat test with the plane's least
// tolerance, one S' texel (a plane only lowers the receiver's depth and never tolerates less).
// False: no need to estimate the plane (most lit pixels: nothing in front of them at all).
bool shadowfitMayKeepAgainstAPlane(ShadowfitBaseLight b) {
  return shadowfitKeepPixelWith(b, vec3(0.0), shadowfitKeepToleranceAt(b) / kShadowfitCoarseTolerance);
}
#endif

// What a control texture texel holds in w (control.frag, and the reduction's control copy): the
// pixel's view depth where the reduction keeps the pixel (depth partitions split it), 0 where it
// does not (sky, pixels the light cannot reach, and in fit-shadowed pixels S' calls lit).
float shadowfitControlW(ShadowfitBaseLight b, vec3 plane, float viewDepth) {
  return shadowfitKeepPixel(b, plane) ? viewDepth : 0.0;
}
