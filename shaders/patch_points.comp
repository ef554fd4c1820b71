#version 450 core
// Every patch control point of a smooth character as its stencil's weighted sum of the skinned
// cage (src/subdiv/acc_patches.hpp builds the stencils once per topology; their terms run in
// increasing vertex order, so a point two patches share sums to the same bits in both).
layout(local_size_x = 64) in;

layout(std430, binding = 16) readonly buffer SkinnedCage { vec4 skinnedCage[]; };
layout(std430, binding = 17) readonly buffer PreviousSkinnedCage { vec4 previousSkinnedCage[]; };
layout(std430, binding = 18) readonly buffer StencilStarts { uint stencilStart[]; };  // points + 1
struct StencilTerm {
  uint vertex;
  float weight;
};
layout(std430, binding = 19) readonly buffer StencilTerms { StencilTerm terms[]; };
layout(std430, binding = 12) writeonly buffer PatchPoints { vec4 patchPoints[]; };
layout(std430, binding = 13) writeonly buffer PreviousPatchPoints { vec4 previousPatchPoints[]; };

void main() {
  uint point = gl_GlobalInvocationID.x;
  if (point + 1u >= uint(stencilStart.length())) return;
  vec3 p = vec3(0.0), previous = vec3(0.0);
  for (uint t = stencilStart[point]; t < stencilStart[point + 1u]; ++t) {
    p += terms[t].weight * skinnedCage[terms[t].vertex].xyz;
    previous += terms[t].weight * previousSkinnedCage[terms[t].vertex].xyz;
  }
  patchPoints[point] = vec4(p, 1.0);
  previousPatchPoints[point] = vec4(previous, 1.0);
}
