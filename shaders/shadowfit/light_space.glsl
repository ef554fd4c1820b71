// shadowfit's light buffer and the light-space functions that the shadow pass, the lookups and
// the reduction share. The buffer holds the scene fit and the lookup's parameters (written by the
// CPU each frame) and up to SHADOWFIT_MAX_LAYERS crops T, one per layer of the shadow-map array
// (written by the fit pass on the GPU, thesis §3.1, or by the CPU for cascades): an engine binds
// LightFitter::lightBuffer() as a uniform buffer at SHADOWFIT_LIGHT_BINDING and calls these. Only the fit pass writes it, as a storage
// buffer; everything else reads it as a uniform block, which is far cheaper per fragment than
// storage-buffer loads (twice the shading time on llvmpipe). Both layouts are the same here: only
// scalars after vec3s and structs of 16-byte multiples. Mirrors FittedLightGpu in src/shadow/light_block.hpp (whose
// static_asserts pin every offset); the flags are SHADOWFIT_FLAG_* and SHADOWFIT_LAYER_* of gpu_contract.h.
#ifndef SHADOWFIT_LIGHT_SPACE_GLSL
#define SHADOWFIT_LIGHT_SPACE_GLSL
#include "shadowfit/bindings.glsl"
// One layer of the set: its crop T and what the fit left (64 bytes, the same in std140 and std430).
struct ShadowfitLayer {
  vec3 cropScale;    // T's scale per axis
  uint flags;        // SHADOWFIT_LAYER_USED (drawn and looked up), SHADOWFIT_LAYER_FITTED (not the scene fit)
  vec3 cropBias;     // T's bias per axis
  float farSplit;    // depth partitions and cascades: the far end of its slice in view depth (0 if none)
  vec3 boundsMin;    // the reduced box of its kept pixels
  float keptPixels;  // how many
  vec3 boundsMax;
  float unused;
};
// The fit pass's own state per layer, kept from frame to frame (Stabilize::Snap).
struct ShadowfitSnap {
  vec2 steps;  // the ladder steps of the crop's texel size, x and y
  uint isSet;  // 1 once steps hold a frame's values
  uint unused;
};
#ifdef SHADOWFIT_LIGHT_WRITABLE
layout(std430, binding = SHADOWFIT_LIGHT_BINDING) buffer ShadowfitLight {
#else
layout(std140, binding = SHADOWFIT_LIGHT_BINDING) uniform ShadowfitLight {
#endif
  mat4 lightViewFromWorld;  // scene fit: the light's view (a point light's: only the move to its origin)
  mat4 lightClipFromView;   // scene fit: orthographic (sun) or perspective (spot), depth in [0, 1]
  vec4 cameraDepthRow;      // the camera's clip-space w row: view depth of a world position
  float nearPlane, farPlane;  // scene fit
  float texelSizeAt0;          // world texel size of the scene fit at this map's resolution at distance 0,
  float texelSizePerDistance;  // and its growth per unit of light distance
  uint flags;                  // SHADOWFIT_FLAG_*: linear depth, perspective, cube faces; the fit pass adds light tiles
  int layerCount;              // K
  float layerResolution;       // texels per side of each layer
  float coarseTexelScale;      // S' texel size over the fitted map's scene-fit texel (keep test, S' fallback)
  float biasConstant;          // lookup.glsl, in fitted texels: toward the light,
  float biasSlope;             // toward the light per tan(theta),
  float biasNormalOffset;      // along the normal, times 1 - N.L
  float layerBlend;            // the blend band between layers, a fraction of a layer's half width (0 off)
  float depthCoverage;         // fit pass, K > 1: how many times the depth partitions cover the kept box
  float lightSize;             // pcss: the sun's tan of half its angular diameter, a local light's radius (LightTransform::lightSize)
  float evsmBleed;             // evsm: the bleed reduction (LightFitSettings::evsmBleed)
  float keepShare;             // fit pass, fit-shadowed: the visible pixels its keep test kept, a share (-1: none looked at)
  vec4 faceCrops[6];           // a point light's crop of each face to the scene: clip.xy * xy + zw * clip.w
  ShadowfitLayer layers[SHADOWFIT_MAX_LAYERS];
  ShadowfitSnap snap[SHADOWFIT_MAX_LAYERS];  // written by the fit pass only; last, so the CPU's upload leaves it
} shadowfitLight;

struct ShadowfitBaseLight {
  vec3 coords;     // x, y: scene-fit NDC; z: NDC depth, or linear depth in LightDepth::Linear
  float distance;  // along the light's view axis
  bool inFront;    // in front of the light (always, for the sun)
  int face;        // a point light's cube face whose frustum holds the point (0 for sun and spot)
  vec4 clip;       // the scene fit's clip position (before the divide; a warped map's texel sizes come from it)
};

// Point lights: the six faces of the cube, face f looking along +x, -x, +y, -y, +z, -z (f =
// 0..5), each K = layerCount / 6 layers of the set (layers f * K .. f * K + K - 1). Each face's
// view turns a light-centred position `d` so that the face looks down -z (x right, y up,
// right-handed); src/shadow/light_fit.cpp's cubeFaceView mirrors it.
bool shadowfitIsCube() { return (shadowfitLight.flags & SHADOWFIT_FLAG_CUBE_FACES) != 0u; }
// Layers of one cube face (a point light's), else of the whole set.
int shadowfitLayersPerFace() { return shadowfitIsCube() ? max(shadowfitLight.layerCount / 6, 1) : shadowfitLight.layerCount; }
// The cube face that layer `layer` belongs to (0 for the sun and the spot).
int shadowfitFaceOfLayer(int layer) { return shadowfitIsCube() ? layer / shadowfitLayersPerFace() : 0; }
bool shadowfitLinearDepth() { return (shadowfitLight.flags & SHADOWFIT_FLAG_LINEAR_DEPTH) != 0u; }
bool shadowfitPerspective() { return (shadowfitLight.flags & SHADOWFIT_FLAG_PERSPECTIVE) != 0u; }

vec3 shadowfitFaceView(vec3 d, int face) {
  float s = (face & 1) == 0 ? 1.0 : -1.0;
  int axis = face >> 1;
  if (axis == 0) return vec3(s * d.z, d.y, -s * d.x);
  if (axis == 1) return vec3(s * d.x, d.z, -s * d.y);
  return vec3(-s * d.x, d.y, -s * d.z);
}

// The face a light-centred direction falls in: its largest component's axis and sign.
int shadowfitFaceOf(vec3 d) {
  vec3 a = abs(d);
  int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  return 2 * axis + (d[axis] < 0.0 ? 1 : 0);
}

// Scene-fit light coordinates from the scene fit's clip position and the light-view distance.
ShadowfitBaseLight shadowfitBaseLightFromClip(vec4 clip, float distance) {
  ShadowfitBaseLight b;
  b.face = 0;
  b.clip = clip;
  b.distance = distance;
  b.inFront = clip.w > 0.0;
  float w = b.inFront ? clip.w : 1.0;
  float near = shadowfitLight.nearPlane, far = shadowfitLight.farPlane;
  float depth = shadowfitLinearDepth() ? (distance - near) / (far - near) : clip.z / w;
  b.coords = vec3(clip.xy / w, depth);
  return b;
}

// A point light's face `face` cropped to the scene (LightTransform::faceCrops): its clip position
// with the crop applied, and the crop's smaller scale (what divides its texel size; 1 for the sun
// and the spot, whose faceCrops are not read).
vec4 shadowfitFaceCropped(vec4 clip, int face) {
  vec4 crop = shadowfitLight.faceCrops[face];
  return vec4(clip.xy * crop.xy + crop.zw * clip.w, clip.zw);
}
float shadowfitFaceScale(int face) {
  return shadowfitIsCube() ? min(shadowfitLight.faceCrops[face].x, shadowfitLight.faceCrops[face].y) : 1.0;
}

// Scene-fit light coordinates of a world position in cube face `face` (a point light's; its
// frustum is a little wider than 90 degrees, so a lookup's footprint next to a seam stays inside),
// in the face's crop to the scene.
ShadowfitBaseLight shadowfitBaseLightInFace(vec3 wsPosition, int face) {
  vec3 d = (shadowfitLight.lightViewFromWorld * vec4(wsPosition, 1.0)).xyz;
  vec4 view = vec4(shadowfitFaceView(d, face), 1.0);
  vec4 clip = shadowfitFaceCropped(shadowfitLight.lightClipFromView * view, face);
  ShadowfitBaseLight b = shadowfitBaseLightFromClip(clip, -view.z);
  b.face = face;
  return b;
}

// Scene-fit light coordinates of a world position: what the control texture stores. For a point
// light, in the face that holds it.
ShadowfitBaseLight shadowfitBaseLight(vec3 wsPosition) {
  vec4 view = shadowfitLight.lightViewFromWorld * vec4(wsPosition, 1.0);
  if (shadowfitIsCube()) return shadowfitBaseLightInFace(wsPosition, shadowfitFaceOf(view.xyz));
  return shadowfitBaseLightFromClip(shadowfitLight.lightClipFromView * view, -view.z);
}

// The coordinates face `face`'s crops apply to: the scene fit's (sun, spot), or a point light's in
// that face (which, near a seam, is not always the face that holds the point).
ShadowfitBaseLight shadowfitBaseLightForFace(vec3 wsPosition, int face) {
  return shadowfitIsCube() ? shadowfitBaseLightInFace(wsPosition, face) : shadowfitBaseLight(wsPosition);
}
// The coordinates layer `layer`'s crop applies to: those of its face.
ShadowfitBaseLight shadowfitBaseLightForLayer(vec3 wsPosition, int layer) {
  return shadowfitBaseLightForFace(wsPosition, shadowfitFaceOfLayer(layer));
}

// The world position of a camera clip-space position (x, y, depth, 1).
vec3 shadowfitWorldFromCameraClip(vec4 cameraClip, mat4 worldFromCameraClip) {
  vec4 world = worldFromCameraClip * cameraClip;
  return world.xyz / world.w;
}

// Scene-fit light coordinates of a world position, with the light's clip from world premultiplied
// on the CPU (for the reduction in --control depth mode: two matrix products from the camera's clip
// instead of three; folding the camera's inverse in as well loses the depth precision the spot's
// keep test needs).
ShadowfitBaseLight shadowfitBaseLightPremultiplied(vec3 wsPosition, mat4 lightClipFromWorld, vec4 lightViewZRow) {
  if (shadowfitIsCube()) return shadowfitBaseLight(wsPosition);  // six views: nothing to premultiply
  vec4 p = vec4(wsPosition, 1.0);
  return shadowfitBaseLightFromClip(lightClipFromWorld * p, -dot(lightViewZRow, p));
}

// The world position of camera pixel `pixel` of a `size` camera depth image at depth `depth`.
vec3 shadowfitWorldOfCameraPixel(ivec2 pixel, ivec2 size, float depth, mat4 worldFromCameraClip) {
  vec2 ndc = (vec2(pixel) + 0.5) / vec2(size) * 2.0 - 1.0;
  return shadowfitWorldFromCameraClip(vec4(ndc, depth, 1.0), worldFromCameraClip);
}

// The world position and scene-fit light coordinates of camera pixel `pixel` of a `size` camera
// depth image holding `depth` (the reduction's and fit-counted's grid's reconstruction).
ShadowfitBaseLight shadowfitBaseLightOfCameraPixel(ivec2 pixel, ivec2 size, float depth, mat4 worldFromCameraClip,
                                                   mat4 lightClipFromWorld, vec4 lightViewZRow, out vec3 wsPosition) {
  wsPosition = shadowfitWorldOfCameraPixel(pixel, size, depth, worldFromCameraClip);
  return shadowfitBaseLightPremultiplied(wsPosition, lightClipFromWorld, lightViewZRow);
}

// Light coordinates in layer `layer` of the fitted map: its T applied to the scene-fit
// coordinates. Inside the layer when x and y are in [-1, 1]; z is the depth to compare.
vec3 shadowfitFittedCoords(vec3 baseCoords, int layer) {
  return baseCoords * shadowfitLight.layers[layer].cropScale + shadowfitLight.layers[layer].cropBias;
}

int shadowfitLayerCount() { return shadowfitLight.layerCount; }
bool shadowfitLayerUsed(int layer) { return (shadowfitLight.layers[layer].flags & SHADOWFIT_LAYER_USED) != 0u; }

// The camera's view depth of a world position (what depth partitions split).
float shadowfitViewDepth(vec3 wsPosition) { return dot(shadowfitLight.cameraDepthRow, vec4(wsPosition, 1.0)); }

// The layer that serves scene-fit coordinates `baseCoords` (a point light's in face `face`, of
// whose layers it chooses; 0 for the sun and the spot): of the layers in use that hold them
// with `marginTexels` fitted texels to spare on every side (the filter's footprint), the finest
// (the smallest rectangle: most texels per unit of light space); failing that, the finest that
// holds them at all; -1 when none does. A layer holds a point inside its rectangle and its depth
// range: with tight depth (thesis §3.4) a point in front of a layer's near plane is one its fit
// left out (S' calls it lit, or another partition's), and comparing it with the casters pancaked
// there would shadow it wrongly. The finest rather than the first: a near partition's rectangle
// can be large (its pixels span the whole width of the view) and also hold far pixels that a
// far partition's smaller rectangle samples more densely. `fitted` receives the coordinates in
// the chosen layer.
int shadowfitChooseLayerExcept(vec3 baseCoords, int face, float marginTexels, int excluded, out vec3 fitted) {
  int first = face * shadowfitLayersPerFace(), end = first + shadowfitLayersPerFace();
  float inner = 1.0 - 2.0 * marginTexels / shadowfitLight.layerResolution;
  int best = -1, fallback = -1;
  float bestDensity = 0.0, fallbackDensity = 0.0;
  for (int k = first; k < end; ++k) {
    if (!shadowfitLayerUsed(k) || k == excluded) continue;
    vec3 c = shadowfitFittedCoords(baseCoords, k);
    float reach = max(abs(c.x), abs(c.y));
    if (reach > 1.0 || c.z < 0.0 || c.z > 1.0) continue;
    float density = shadowfitLight.layers[k].cropScale.x * shadowfitLight.layers[k].cropScale.y;
    if (reach <= inner && density > bestDensity) {
      best = k;
      bestDensity = density;
    }
    if (density > fallbackDensity) {
      fallback = k;
      fallbackDensity = density;
    }
  }
  int layer = best >= 0 ? best : fallback;
  fitted = layer >= 0 ? shadowfitFittedCoords(baseCoords, layer) : baseCoords;
  return layer;
}

int shadowfitChooseLayer(vec3 baseCoords, int face, float marginTexels, out vec3 fitted) {
  return shadowfitChooseLayerExcept(baseCoords, face, marginTexels, -1, fitted);
}

// For a blend band between layers: 0 inside a layer, rising to 1 at the edge of the part of it
// that keeps `marginTexels` to spare, over the outer `band` (a fraction of the layer's half
// width) of that part. Where it is above 0, a lookup mixes in the next finest layer.
float shadowfitLayerEdgeWeight(vec3 fitted, float marginTexels, float band) {
  float inner = 1.0 - 2.0 * marginTexels / shadowfitLight.layerResolution;
  float reach = max(abs(fitted.x), abs(fitted.y));
  float start = inner * (1.0 - clamp(band, 0.0, 1.0));
  return band > 0.0 ? clamp((reach - start) / max(inner - start, 1e-6), 0.0, 1.0) : 0.0;
}

// The shadow pass's clip position in layer `layer`: the scene fit's projection, then that layer's
// T post-projection. With linear depth the rasterized z is z_l * w (thesis §3.3), and
// `fittedDepth` carries the exact, perspective-correct value for gl_FragDepth (the rasterizer
// interpolates z/w linearly in screen space, which bends z_l across large triangles).
vec4 shadowfitCasterClip(vec3 wsPosition, int layer, out float fittedDepth) {
  vec4 view = shadowfitLight.lightViewFromWorld * vec4(wsPosition, 1.0);
  int face = shadowfitFaceOfLayer(layer);
  if (shadowfitIsCube()) view.xyz = shadowfitFaceView(view.xyz, face);
  vec4 clip = shadowfitLight.lightClipFromView * view;
  if (shadowfitIsCube()) clip = shadowfitFaceCropped(clip, face);
  float near = shadowfitLight.nearPlane, far = shadowfitLight.farPlane;
  if (shadowfitLinearDepth()) clip.z = (-view.z - near) / (far - near) * clip.w;
  clip.xyz = clip.xyz * shadowfitLight.layers[layer].cropScale + shadowfitLight.layers[layer].cropBias * clip.w;
  fittedDepth = ((-view.z - near) / (far - near)) * shadowfitLight.layers[layer].cropScale.z + shadowfitLight.layers[layer].cropBias.z;
  return clip;
}

// World size of one fitted texel of layer `layer` at the given light distance (the bias scales with it).
float shadowfitTexelSize(float distance, int layer) {
  float base = shadowfitLight.texelSizeAt0 + shadowfitLight.texelSizePerDistance * max(distance, 0.0);
  return base / (shadowfitFaceScale(shadowfitFaceOfLayer(layer)) * min(shadowfitLight.layers[layer].cropScale.x, shadowfitLight.layers[layer].cropScale.y));
}

bool shadowfitWarped() { return (shadowfitLight.flags & SHADOWFIT_FLAG_WARPED) != 0u; }
bool shadowfitReceiverPlaneBias() { return (shadowfitLight.flags & SHADOWFIT_FLAG_RECEIVER_PLANE) != 0u; }

// The world size of one texel of layer `layer` at `wsPosition`: shadowfitTexelSize, or for a
// warped map (lispsm) the side of the world square that one texel's area covers across the
// light there, from the map's scale over a step of about a texel along the light's x and y.
float shadowfitTexelSizeAt(vec3 wsPosition, float distance, int layer) {
  if (!shadowfitWarped()) return shadowfitTexelSize(distance, layer);
  mat4 V = shadowfitLight.lightViewFromWorld;
  vec3 acrossX = vec3(V[0][0], V[1][0], V[2][0]), acrossY = vec3(V[0][1], V[1][1], V[2][1]);
  float step = shadowfitLight.texelSizeAt0;
  vec2 at = shadowfitBaseLight(wsPosition).coords.xy;
  vec2 dx = shadowfitBaseLight(wsPosition + acrossX * step).coords.xy - at;
  vec2 dy = shadowfitBaseLight(wsPosition + acrossY * step).coords.xy - at;
  float ndcAreaPerWorldArea = abs(dx.x * dy.y - dx.y * dy.x) / (step * step);
  float texelNdc = 2.0 / (shadowfitLight.layerResolution * min(shadowfitLight.layers[layer].cropScale.x, shadowfitLight.layers[layer].cropScale.y));
  return ndcAreaPerWorldArea > 0.0 ? texelNdc / sqrt(ndcAreaPerWorldArea) : shadowfitTexelSize(distance, layer);
}

// The light distance of a scene-fit depth coordinate (the inverse of shadowfitBaseLight's depth).
float shadowfitDistanceFromDepth(float depth) {
  float near = shadowfitLight.nearPlane, far = shadowfitLight.farPlane;
  bool projectivePerspective = shadowfitPerspective() && !shadowfitLinearDepth();
  return projectivePerspective ? near / max(1.0 - depth * (far - near) / far, 1e-6) : near + depth * (far - near);
}

// How much the scene-fit depth coordinate changes per unit of light distance at `distance`.
float shadowfitDepthPerDistance(float distance) {
  float near = shadowfitLight.nearPlane, far = shadowfitLight.farPlane;
  bool projectivePerspective = shadowfitPerspective() && !shadowfitLinearDepth();
  return projectivePerspective ? far * near / ((far - near) * max(distance * distance, 1e-12)) : 1.0 / (far - near);
}

// The keep test's tolerance (keep_pixel.glsl), in scene-fit depth at light distance `distance`:
// light passes S' (or fit-counted's grid) when its depth is within this many S' texels (world
// size) behind the stored depth.
const float kShadowfitCoarseTolerance = 2.0;
// World size of one S' texel at light distance `distance` (fit-counted's grid cells are the same),
// in a point light's face `face` (its crop to the scene; 0 for the sun and the spot).
float shadowfitCoarseTexelSize(float distance, int face) {
  return (shadowfitLight.texelSizeAt0 + shadowfitLight.texelSizePerDistance * distance) * shadowfitLight.coarseTexelScale /
         shadowfitFaceScale(face);
}
float shadowfitKeepTolerance(float distance, int face) {
  return kShadowfitCoarseTolerance * shadowfitCoarseTexelSize(distance, face) * shadowfitDepthPerDistance(distance);
}

// The same at the point `b`. A warped map's (the fit inside the warp) vary over it: from the
// derivatives of its NDC x, y and depth along the light view's axes at b's clip position (light
// view units are world units).
float shadowfitCoarseTexelSizeAt(ShadowfitBaseLight b) {
  if (!shadowfitWarped()) return shadowfitCoarseTexelSize(b.distance, b.face);
  mat4 P = shadowfitLight.lightClipFromView;
  vec4 c = b.clip;
  vec2 alongX = (P[0].xy * c.w - c.xy * P[0].w) / (c.w * c.w), alongY = (P[1].xy * c.w - c.xy * P[1].w) / (c.w * c.w);
  float ndcAreaPerWorldArea = abs(alongX.x * alongY.y - alongX.y * alongY.x);
  float coarseTexelNdc = 2.0 * shadowfitLight.coarseTexelScale / shadowfitLight.layerResolution;
  return coarseTexelNdc / sqrt(max(ndcAreaPerWorldArea, 1e-30));
}
float shadowfitKeepToleranceAt(ShadowfitBaseLight b) {
  if (!shadowfitWarped() || shadowfitLinearDepth()) return kShadowfitCoarseTolerance * shadowfitCoarseTexelSizeAt(b) *
                                                           shadowfitDepthPerDistance(b.distance);
  mat4 P = shadowfitLight.lightClipFromView;
  vec4 c = b.clip;
  float depthPerDistance = abs((P[2].z * c.w - c.z * P[2].w) / (c.w * c.w));  // along the view axis
  return kShadowfitCoarseTolerance * shadowfitCoarseTexelSizeAt(b) * depthPerDistance;
}
#endif
