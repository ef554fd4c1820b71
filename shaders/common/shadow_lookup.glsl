// Shadow-map lookup (thesis Ch. 2): a point-sampled depth comparison with a slope-scaled bias.
// Needs common/frame.glsl. The shadow map is a depth texture with GL_COMPARE_REF_TO_TEXTURE and
// nearest filtering on texture unit 0.
layout(binding = 0) uniform sampler2DShadow shadowMap;

// The bias is a world-space step toward the light, in units of the shadow-map texel's world size
// at the receiver, so it follows the fit: constant + slope * tan(angle between N and L), since a
// point sample can sit half a texel from the texel centre that recorded the depth.
float shadowBiasDistance(vec3 wsPosition, float NdotL) {
  float lightDistance = max(dot(wsPosition - frame.wsLightPosition.xyz, frame.wsLightDirection.xyz), 0.0);
  float texel = frame.shadowTexel.x + frame.shadowTexel.y * lightDistance;
  float tanTheta = min(sqrt(max(1.0 - NdotL * NdotL, 0.0)) / max(NdotL, 1e-3), 10.0);
  return texel * (frame.shadowTexel.z + frame.shadowTexel.w * tanTheta);
}

// 1 where lit, 0 where shadowed; receivers outside the map count as lit.
float shadowVisibility(vec3 wsPosition, vec3 wsToLight, float NdotL) {
  vec3 wsBiased = wsPosition + wsToLight * shadowBiasDistance(wsPosition, NdotL);
  vec4 clip = frame.lightClipFromWorld * vec4(wsBiased, 1.0);
  if (clip.w <= 0.0) return 1.0;
  vec3 ndc = clip.xyz / clip.w;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
  return texture(shadowMap, vec3(uv, ndc.z));
}
