// Where the light comes from at a surface point, shared by shading and metrics so both agree on
// who is a receiver. Needs common/frame.glsl.
struct LightSample {
  vec3 wsToLight;  // unit vector toward the light
  float NdotL;     // clamped to [0, 1]
  float cone;      // spot cone falloff in [0, 1]; 1 for the sun and a point light
};

// Thin geometry is seen from both sides: the normal is turned to face the camera.
vec3 cameraFacingNormal(vec3 wsNormal, vec3 wsPosition) {
  vec3 N = normalize(wsNormal);
  return dot(N, frame.wsCameraPosition.xyz - wsPosition) < 0.0 ? -N : N;
}

LightSample sampleLight(vec3 wsPosition, vec3 N) {
  LightSample s;
  s.cone = 1.0;
  if (frame.wsLightDirection.w == 0.0) {
    s.wsToLight = -frame.wsLightDirection.xyz;
  } else {
    s.wsToLight = normalize(frame.wsLightPosition.xyz - wsPosition);
    // A point light shines every way, evenly (no distance falloff: the testbed's lamp lights the
    // whole plaza, so every pixel it reaches is a receiver to measure).
    if (frame.wsLightDirection.w < 1.5)
      s.cone = smoothstep(frame.spotCosines.y, frame.spotCosines.x, dot(-s.wsToLight, frame.wsLightDirection.xyz));
  }
  s.NdotL = max(dot(N, s.wsToLight), 0.0);
  return s;
}

// Receivers of the light: the pixels a shadow can darken.
bool isReceiver(LightSample s) { return s.NdotL > 0.0 && s.cone > 0.0; }
