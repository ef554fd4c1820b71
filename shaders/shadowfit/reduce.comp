#version 450 core
// The bounding boxes of the kept camera pixels in scene-fit light coordinates (thesis §4.2), one
// per layer of the shadow-map set, as order-preserving uints so that atomicMin/atomicMax give
// float min/max. Each box also bounds the pixels' view depth (its fourth component). Each
// invocation covers tilePixels pixels, strided so neighbouring invocations read neighbouring
// pixels; the work group combines in shared memory; one atomic per group, box and component
// reaches the bounds buffer (shadowfit/bounds_buffer.glsl).
// With K = SHADOWFIT_LAYERS > 1, a first dispatch (SHADOWFIT_REDUCE_RANGE) reduces the box of
// every kept pixel, and the second sends each kept pixel to
//  - its depth partition (SDSM, Lauritzen et al. 2010): the kept view-depth range split
//    logarithmically (shadowfitPartitionSplit). Fit-shadowed splits the depths of the pixels S'
//    may shadow, not of all visible ones: on the default path that lowered fit-shadowed@4x1024's
//    mismatch from 0.100% to 0.092% and its undersampled share from 8.4% to 6.5% (no partition
//    is spent on a depth band without shadow);
//  - and with SHADOWFIT_LIGHT_TILES also to its light-space tile: a grid over the kept box
//    (shadowfitTileOf). The fit pass then chooses one of the two layouts per frame.
// A point light (SHADOWFIT_CUBE_FACES) sends each kept pixel to the cube face that holds it, its
// box in that face's coordinates, and does all of the above within each face: its K =
// SHADOWFIT_LAYERS / 6 layers a face split the face's own kept range and box (kept[face]); one
// layer a face needs no first dispatch.
// Defines: SHADOWFIT_SOURCE_DEPTH (reconstruct from camera depth; else read the control
// texture), SHADOWFIT_SINGLE_GROUP (the thesis' one 1024-thread group), SHADOWFIT_FIT_SHADOWED,
// SHADOWFIT_WRITE_CONTROL (also store each pixel's control texel: the CPU path and tests read them).
#ifdef SHADOWFIT_SINGLE_GROUP
layout(local_size_x = 32, local_size_y = 32) in;
#else
layout(local_size_x = 16, local_size_y = 16) in;
#endif
#ifndef SHADOWFIT_LAYERS
#define SHADOWFIT_LAYERS 1
#endif
#include "shadowfit/light_space.glsl"
#include "shadowfit/keep_pixel.glsl"
#include "shadowfit/light_crop.glsl"
#include "shadowfit/bounds_buffer.glsl"

layout(binding = SHADOWFIT_INPUT_UNIT) uniform sampler2D shadowfitInput;   // control texture, or camera depth
// SHADOWFIT_SOURCE_DEPTH: see shadowfitBaseLightPremultiplied.
layout(location = SHADOWFIT_LOC_WORLD_FROM_CAMERA_CLIP) uniform mat4 worldFromCameraClip;
layout(location = SHADOWFIT_LOC_LIGHT_CLIP_FROM_WORLD) uniform mat4 lightClipFromWorld;
layout(location = SHADOWFIT_LOC_LIGHT_VIEW_Z_ROW) uniform vec4 lightViewZRow;
layout(location = SHADOWFIT_LOC_TILE_PIXELS) uniform ivec2 tilePixels;
#ifdef SHADOWFIT_FIT_SHADOWED
// fit-shadowed this frame without S' (src/shadow/coarse_skip.hpp: its keep test kept nearly every
// visible pixel): every visible pixel the light reaches is kept, as fit-visible keeps them.
layout(location = SHADOWFIT_LOC_KEEP_ALL) uniform int keepAll;
#endif
#ifdef SHADOWFIT_WRITE_CONTROL
layout(rgba32f, binding = SHADOWFIT_CONTROL_IMAGE_UNIT) uniform writeonly image2D shadowfitControlOut;
#endif

// Cube faces, and the layers of each.
#ifdef SHADOWFIT_CUBE_FACES
#define FACES 6
#else
#define FACES 1
#endif
#define PER_FACE (SHADOWFIT_LAYERS / FACES)

// Boxes this dispatch reduces: the kept box (per face); or the depth partitions, then the tiles.
#ifdef SHADOWFIT_REDUCE_RANGE
#define BOXES FACES
#elif defined(SHADOWFIT_LIGHT_TILES)
#define BOXES (2 * SHADOWFIT_LAYERS)
#else
#define BOXES SHADOWFIT_LAYERS
#endif
shared uint sharedMin[BOXES * 4];
shared uint sharedMax[BOXES * 4];
shared uint sharedCount[BOXES];
// The keep share's denominator, counted once a frame: by the range dispatch, or the only one.
#if defined(SHADOWFIT_REDUCE_RANGE) || PER_FACE == 1
#define SHADOWFIT_COUNT_SEEN 1
#endif
shared uint sharedSeen;  // the group's visible pixels

#if defined(SHADOWFIT_SOURCE_DEPTH) && defined(SHADOWFIT_KEEP_RECEIVER_PLANE)
// The receiver's surface seen at camera pixel `pixel` (at `wsPosition`, scene-fit coordinates `b`)
// toward its neighbour `pixel + toward`, or, across a silhouette, from `pixel - toward`: the
// neighbour's scene-fit coordinates less the pixel's (in the pixel's face) in xyz, and in w its
// world distance; w = 0 when neither neighbour lies within a tenth of the pixel's view depth
// (ground seen at a grazing angle spreads its pixels apart; a silhouette jumps further).
vec4 neighbourAlongSurface(ivec2 pixel, ivec2 toward, ivec2 size, vec3 wsPosition, ShadowfitBaseLight b) {
  float reach = 0.1 * shadowfitViewDepth(wsPosition);
  for (int side = 1; side >= -1; side -= 2) {
    ivec2 n = pixel + side * toward;
    if (any(lessThan(n, ivec2(0))) || any(greaterThanEqual(n, size))) continue;
    float depth = texelFetch(shadowfitInput, n, 0).r;
    if (depth >= 1.0) continue;
    vec3 ws = shadowfitWorldOfCameraPixel(n, size, depth, worldFromCameraClip);
    float away = distance(ws, wsPosition);
    if (!(away < reach)) continue;
    ShadowfitBaseLight nb = shadowfitIsCube() ? shadowfitBaseLightInFace(ws, b.face)
                                              : shadowfitBaseLightPremultiplied(ws, lightClipFromWorld, lightViewZRow);
    return vec4(float(side) * (nb.coords - b.coords), away);
  }
  return vec4(0.0);
}
#endif

// The pixel's control texel: scene-fit coordinates and shadowfitControlW's view depth (0: not kept),
// and for a point light the cube face whose coordinates those are; `seen` whether it shows
// geometry. Fit-shadowed's keep test takes the receiver's plane from the neighbouring pixels' positions.
vec4 pixelControl(ivec2 pixel, ivec2 size, out int face, out bool seen) {
  face = 0;
  seen = false;
#ifdef SHADOWFIT_SOURCE_DEPTH
  float depth = texelFetch(shadowfitInput, pixel, 0).r;
  if (depth >= 1.0) return vec4(0.0);  // sky
  seen = true;
  vec3 wsPosition;
  ShadowfitBaseLight b = shadowfitBaseLightOfCameraPixel(pixel, size, depth, worldFromCameraClip, lightClipFromWorld,
                                                         lightViewZRow, wsPosition);
  face = b.face;
#ifdef SHADOWFIT_FIT_SHADOWED
  if (keepAll != 0) return vec4(b.coords, shadowfitLightReaches(b) ? shadowfitViewDepth(wsPosition) : 0.0);
#endif
  vec3 plane = vec3(0.0);
#ifdef SHADOWFIT_KEEP_RECEIVER_PLANE
  if (shadowfitMayKeepAgainstAPlane(b)) {  // else kept by no plane: skip the neighbours
    vec4 alongX = neighbourAlongSurface(pixel, ivec2(1, 0), size, wsPosition, b);
    vec4 alongY = neighbourAlongSurface(pixel, ivec2(0, 1), size, wsPosition, b);
    if (alongX.w > 0.0 && alongY.w > 0.0) {
      // How far a neighbour may sit off the surface: the camera depth's rounding (2^-23 either way).
      float rounding = distance(shadowfitWorldOfCameraPixel(pixel, size, depth + exp2(-23.0), worldFromCameraClip), wsPosition);
      plane = shadowfitKeepPlaneOf(alongX.xyz, alongY.xyz, 2.0 * rounding / min(alongX.w, alongY.w), b);
    }
  }
#endif
  return vec4(b.coords, shadowfitControlW(b, plane, shadowfitViewDepth(wsPosition)));
#else
  vec4 control = texelFetch(shadowfitInput, pixel, 0);
  seen = control.w > 0.0;
  return control;
#endif
}

// The group's boxes, empty (by its first invocation; the caller waits at a barrier).
void clearSharedBoxes() {
  if (gl_LocalInvocationIndex != 0u) return;
  for (int i = 0; i < BOXES * 4; ++i) {
    sharedMin[i] = 0xFFFFFFFFu;
    sharedMax[i] = 0u;
  }
  for (int k = 0; k < BOXES; ++k) sharedCount[k] = 0u;
  sharedSeen = 0u;
}

// One invocation's boxes into the group's.
void shareBoxes(uvec4 lo[BOXES], uvec4 hi[BOXES], uint n[BOXES]) {
  for (int k = 0; k < BOXES; ++k) {
    if (n[k] == 0u) continue;
    for (int c = 0; c < 4; ++c) {
      atomicMin(sharedMin[k * 4 + c], lo[k][c]);
      atomicMax(sharedMax[k * 4 + c], hi[k][c]);
    }
    atomicAdd(sharedCount[k], n[k]);
  }
}

// The group's boxes into the bounds buffer, one atomic per component (by its first invocation,
// after a barrier): the view-depth range into `kept`, else the layers' and the tiles' boxes.
void publishSharedBoxes() {
  if (gl_LocalInvocationIndex != 0u) return;
#ifdef SHADOWFIT_COUNT_SEEN
  atomicAdd(bounds.kept[0].seen, sharedSeen);
#endif
  for (int k = 0; k < BOXES; ++k) {
    if (sharedCount[k] == 0u) continue;
    for (int c = 0; c < 4; ++c) {
#ifdef SHADOWFIT_REDUCE_RANGE
      atomicMin(bounds.kept[k].minBits[c], sharedMin[k * 4 + c]);
      atomicMax(bounds.kept[k].maxBits[c], sharedMax[k * 4 + c]);
#else
      if (k < SHADOWFIT_LAYERS) {
        atomicMin(bounds.layers[k].minBits[c], sharedMin[k * 4 + c]);
        atomicMax(bounds.layers[k].maxBits[c], sharedMax[k * 4 + c]);
      } else {
        atomicMin(bounds.tiles[k - SHADOWFIT_LAYERS].minBits[c], sharedMin[k * 4 + c]);
        atomicMax(bounds.tiles[k - SHADOWFIT_LAYERS].maxBits[c], sharedMax[k * 4 + c]);
      }
#endif
    }
#ifdef SHADOWFIT_REDUCE_RANGE
    atomicAdd(bounds.kept[k].count, sharedCount[k]);
#else
    if (k < SHADOWFIT_LAYERS) atomicAdd(bounds.layers[k].count, sharedCount[k]);
    else atomicAdd(bounds.tiles[k - SHADOWFIT_LAYERS].count, sharedCount[k]);
#endif
  }
}

void main() {
  clearSharedBoxes();
  barrier();
#if PER_FACE > 1 && !defined(SHADOWFIT_REDUCE_RANGE)
  // The far end of every depth partition, and the kept box for the tiles, from the first dispatch
  // (layer f * PER_FACE + k: face f's partition k).
  float splits[SHADOWFIT_LAYERS];
  vec2 keptLo[FACES], keptHi[FACES];
  for (int f = 0; f < FACES; ++f) {
    float rangeLo = shadowfitFloatFromOrderedBits(bounds.kept[f].minBits[3]);
    float rangeHi = shadowfitFloatFromOrderedBits(bounds.kept[f].maxBits[3]);
    for (int k = 0; k < PER_FACE; ++k) splits[f * PER_FACE + k] = shadowfitPartitionSplit(rangeLo, rangeHi, k, PER_FACE);
    keptLo[f] = vec2(shadowfitFloatFromOrderedBits(bounds.kept[f].minBits[0]), shadowfitFloatFromOrderedBits(bounds.kept[f].minBits[1]));
    keptHi[f] = vec2(shadowfitFloatFromOrderedBits(bounds.kept[f].maxBits[0]), shadowfitFloatFromOrderedBits(bounds.kept[f].maxBits[1]));
  }
#endif
  ivec2 size = textureSize(shadowfitInput, 0);
  ivec2 groupSize = ivec2(gl_WorkGroupSize.xy);
  ivec2 origin = ivec2(gl_WorkGroupID.xy) * groupSize * tilePixels + ivec2(gl_LocalInvocationID.xy);
  uvec4 lo[BOXES], hi[BOXES];
  uint n[BOXES];
  uint seenHere = 0u;
  for (int k = 0; k < BOXES; ++k) {
    lo[k] = uvec4(0xFFFFFFFFu);
    hi[k] = uvec4(0u);
    n[k] = 0u;
  }
  for (int j = 0; j < tilePixels.y; ++j) {
    for (int i = 0; i < tilePixels.x; ++i) {
      ivec2 pixel = origin + ivec2(i, j) * groupSize;
      if (any(greaterThanEqual(pixel, size))) continue;
      int face;
      bool seen;
      vec4 control = pixelControl(pixel, size, face, seen);
#ifdef SHADOWFIT_COUNT_SEEN
      seenHere += seen ? 1u : 0u;
#endif
#ifdef SHADOWFIT_WRITE_CONTROL
      imageStore(shadowfitControlOut, pixel, control);
#endif
      if (!(control.w > 0.0)) continue;
      uvec4 bits = uvec4(shadowfitOrderedBits(control.x), shadowfitOrderedBits(control.y),
                         shadowfitOrderedBits(control.z), shadowfitOrderedBits(control.w));
#ifdef SHADOWFIT_REDUCE_RANGE
      int box = face;
#else
      int box = face * PER_FACE;
#if PER_FACE > 1
      for (int k = 0; k + 1 < PER_FACE; ++k)
        if (control.w >= splits[face * PER_FACE + k]) box = face * PER_FACE + k + 1;
#endif
#endif
      lo[box] = min(lo[box], bits);
      hi[box] = max(hi[box], bits);
      ++n[box];
#if defined(SHADOWFIT_LIGHT_TILES) && PER_FACE > 1 && !defined(SHADOWFIT_REDUCE_RANGE)
      int tile = SHADOWFIT_LAYERS + face * PER_FACE + shadowfitTileOf(control.xy, keptLo[face], keptHi[face], PER_FACE);
      lo[tile] = min(lo[tile], bits);
      hi[tile] = max(hi[tile], bits);
      ++n[tile];
#endif
    }
  }
  shareBoxes(lo, hi, n);
#ifdef SHADOWFIT_COUNT_SEEN
  atomicAdd(sharedSeen, seenHere);
#endif
  barrier();
  publishSharedBoxes();
}
