// shadowfit's light buffer and the light-space functions that the shadow pass, the lookups and
// the reduction share. The buffer holds the scene fit (written by the CPU each frame) and the crop
// T (written by the fit pass on the GPU, thesis §3.1): an engine binds LightFitter::lightBuffer()
// as a uniform buffer at binding 3 and calls these. Only the fit pass writes it, as a storage
// buffer; everything else reads it as a uniform block, which is far cheaper per fragment than
// storage-buffer loads (twice the shading time on llvmpipe). Both layouts are the same here: only
// vec4 and mat4 members. Mirrors FittedLightGpu in src/shadow/light_fitter.cpp.
#ifdef SHADOWFIT_LIGHT_WRITABLE
layout(std430, binding = 3) buffer ShadowfitLight {
#else
layout(std140, binding = 3) uniform ShadowfitLight {
#endif
  mat4 lightViewFromWorld;  // scene fit: the light's view
  mat4 lightClipFromView;   // scene fit: orthographic (sun) or perspective (spot), depth in [0, 1]
  vec4 baseParams;          // x near, y far, z 1 = linear depth (thesis §3.3), w 1 = perspective
  vec4 baseTexel;           // world texel size of the scene fit at this map's resolution:
                            // x at distance 0, y per unit of light distance
  vec4 cropScale;           // xyz: T's scale
  vec4 cropBias;            // xyz: T's bias; w 1 when fitted, 0 for the scene-fit fallback
  vec4 boundsMin;           // the reduced box (xyz) and the count of kept pixels (w)
  vec4 boundsMax;
} shadowfitLight;

struct ShadowfitBaseLight {
  vec3 coords;     // x, y: scene-fit NDC; z: NDC depth, or linear depth in LightDepth::Linear
  float distance;  // along the light's view axis
  bool inFront;    // in front of the light (always, for the sun)
};

// Scene-fit light coordinates from the scene fit's clip position and the light-view distance.
ShadowfitBaseLight shadowfitBaseLightFromClip(vec4 clip, float distance) {
  ShadowfitBaseLight b;
  b.distance = distance;
  b.inFront = clip.w > 0.0;
  float w = b.inFront ? clip.w : 1.0;
  float near = shadowfitLight.baseParams.x, far = shadowfitLight.baseParams.y;
  float depth = shadowfitLight.baseParams.z > 0.5 ? (distance - near) / (far - near) : clip.z / w;
  b.coords = vec3(clip.xy / w, depth);
  return b;
}

// Scene-fit light coordinates of a world position: what the control texture stores.
ShadowfitBaseLight shadowfitBaseLight(vec3 wsPosition) {
  vec4 view = shadowfitLight.lightViewFromWorld * vec4(wsPosition, 1.0);
  return shadowfitBaseLightFromClip(shadowfitLight.lightClipFromView * view, -view.z);
}

// The same from a camera clip-space position (x, y, depth, 1), for the reduction in --control depth
// mode: world = worldFromCameraClip * p (divided by w), then the light's clip from world with the
// projection and view premultiplied on the CPU (two matrix products instead of three; folding the
// camera's inverse in as well loses the depth precision the spot's keep test needs).
ShadowfitBaseLight shadowfitBaseLightFromCameraClip(vec4 cameraClip, mat4 worldFromCameraClip, mat4 lightClipFromWorld,
                                                    vec4 lightViewZRow) {
  vec4 world = worldFromCameraClip * cameraClip;
  vec4 wsPosition = vec4(world.xyz / world.w, 1.0);
  return shadowfitBaseLightFromClip(lightClipFromWorld * wsPosition, -dot(lightViewZRow, wsPosition));
}

// Light coordinates in the fitted map: T applied to the scene-fit coordinates. Inside the map
// when x and y are in [-1, 1]; z is the depth to compare.
vec3 shadowfitFittedCoords(vec3 baseCoords) {
  return baseCoords * shadowfitLight.cropScale.xyz + shadowfitLight.cropBias.xyz;
}

// The shadow pass's clip position: the scene fit's projection, then T post-projection. With
// linear depth the rasterized z is z_l * w (thesis §3.3), and `fittedDepth` carries the exact,
// perspective-correct value for gl_FragDepth (the rasterizer interpolates z/w linearly in screen
// space, which bends z_l across large triangles).
vec4 shadowfitCasterClip(vec3 wsPosition, out float fittedDepth) {
  vec4 view = shadowfitLight.lightViewFromWorld * vec4(wsPosition, 1.0);
  vec4 clip = shadowfitLight.lightClipFromView * view;
  float near = shadowfitLight.baseParams.x, far = shadowfitLight.baseParams.y;
  if (shadowfitLight.baseParams.z > 0.5) clip.z = (-view.z - near) / (far - near) * clip.w;
  clip.xyz = clip.xyz * shadowfitLight.cropScale.xyz + shadowfitLight.cropBias.xyz * clip.w;
  fittedDepth = ((-view.z - near) / (far - near)) * shadowfitLight.cropScale.z + shadowfitLight.cropBias.z;
  return clip;
}

// World size of one fitted texel at the given light distance (the bias scales with it).
float shadowfitTexelSize(float distance) {
  float base = shadowfitLight.baseTexel.x + shadowfitLight.baseTexel.y * max(distance, 0.0);
  return base / min(shadowfitLight.cropScale.x, shadowfitLight.cropScale.y);
}

// How much the scene-fit depth coordinate changes per unit of light distance at `distance`.
float shadowfitDepthPerDistance(float distance) {
  float near = shadowfitLight.baseParams.x, far = shadowfitLight.baseParams.y;
  bool projectivePerspective = shadowfitLight.baseParams.w > 0.5 && shadowfitLight.baseParams.z < 0.5;
  return projectivePerspective ? far * near / ((far - near) * max(distance * distance, 1e-12)) : 1.0 / (far - near);
}
