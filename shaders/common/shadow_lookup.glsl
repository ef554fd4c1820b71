// Shadow-map lookup (thesis Ch. 2, with the crop T of §3.1 applied to every lookup): a
// point-sampled depth comparison with a slope-scaled bias. Needs common/frame.glsl and
// shadowfit/light_space.glsl. The fitted map is on texture unit 0 and S' (fit-shadowed) on unit 2,
// both depth textures with GL_COMPARE_REF_TO_TEXTURE and nearest filtering.
layout(binding = 0) uniform sampler2DShadow shadowMap;
layout(binding = 2) uniform sampler2DShadow shadowfitCoarseMap;

// The bias is a world-space step toward the light in units of the map's texel size at the
// receiver, so it follows the fit: constant + slope * tan(angle between N and L), since a point
// sample can sit half a texel from the texel centre that recorded the depth.
float shadowBiasDistance(float texelSize, float NdotL) {
  float tanTheta = min(sqrt(max(1.0 - NdotL * NdotL, 0.0)) / max(NdotL, 1e-3), 10.0);
  return texelSize * (frame.shadowBias.x + frame.shadowBias.y * tanTheta);
}

// 1 where lit, 0 where shadowed. `served` tells whether the fitted map answered; receivers outside
// it count as lit, or ask S' when frame.shadowBias.z says so.
float shadowVisibility(vec3 wsPosition, vec3 wsToLight, float NdotL, out bool served) {
  served = false;
  float distance = shadowfitBaseLight(wsPosition).distance;
  float texel = shadowfitTexelSize(distance);
  ShadowfitBaseLight b = shadowfitBaseLight(wsPosition + wsToLight * shadowBiasDistance(texel, NdotL));
  if (!b.inFront) return 1.0;
  vec3 fitted = shadowfitFittedCoords(b.coords);
  if (all(lessThanEqual(abs(fitted.xy), vec2(1.0)))) {
    served = true;
    if (fitted.z > 1.0) return 1.0;
    // With a tight depth range the bias can carry a receiver in front of the near plane, where
    // only casters pancaked to depth 0 live (thesis §3.4): compare from just behind it, so they
    // still shadow and the receiver's own depth still lights it.
    return texture(shadowMap, vec3(fitted.xy * 0.5 + 0.5, max(fitted.z, 1e-6)));
  }
  if (frame.shadowBias.z < 0.5) return 1.0;
  float coarseTexel = (shadowfitLight.baseTexel.x + shadowfitLight.baseTexel.y * distance) * frame.shadowBias.w;
  vec3 coarse = shadowfitBaseLight(wsPosition + wsToLight * shadowBiasDistance(coarseTexel, NdotL)).coords;
  if (any(greaterThan(abs(coarse.xy), vec2(1.0))) || coarse.z > 1.0) return 1.0;
  return texture(shadowfitCoarseMap, vec3(coarse.xy * 0.5 + 0.5, coarse.z));
}
