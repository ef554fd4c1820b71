#version 450 core
// Lamp metrics pass (testbed only): per camera pixel, what the lamps' truth comparison needs. The
// same receivers and shadow test as shading.frag's lamps (shadowfit/lamps.glsl).
//   outPosition: xyz world position, w = 1 on geometry (0 where the sky was cleared)
//   outNormal:   xyz camera-facing normal, w = 1
//   outLamps:    bit k of x (lamps 0..31) and y (32..63) where lamp k has the pixel as a receiver,
//                the same bits of z and w where its shadow test calls it lit (factor >= 1/2)
#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "shadowfit/lamps.glsl"

#include "common/mesh_varyings.glsl"
#include "common/alpha_cutout.glsl"

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out uvec4 outLamps;

void main() {
  if (alphaCutOut(mesh.texcoord)) discard;
  vec3 N = cameraFacingNormal(mesh.wsNormal, mesh.wsPosition);
  uvec4 bits = uvec4(0u);
  for (int k = 0; k < lampCount.x; ++k) {
    LampSample s = sampleLamp(k, mesh.wsPosition, N);
    if (!s.receiver) continue;
    uint bit = 1u << uint(k & 31);
    bool lit = lampVisibility(k, mesh.wsPosition, N, s.NdotL) >= 0.5;
    if (k < 32) {
      bits.x |= bit;
      if (lit) bits.z |= bit;
    } else {
      bits.y |= bit;
      if (lit) bits.w |= bit;
    }
  }
  outPosition = vec4(mesh.wsPosition, 1.0);
  outNormal = vec4(N, 1.0);
  outLamps = bits;
}
