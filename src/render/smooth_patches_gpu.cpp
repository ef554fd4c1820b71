#include "render/smooth_patches_gpu.hpp"

#include "subdiv/acc_patches.hpp"

#include <glm/glm.hpp>

#include <algorithm>

namespace shadowfit {
namespace {

// Storage bindings of shaders/common/smooth_patch.glsl, skin_cage.comp and patch_points.comp.
constexpr GLuint kPatchPointsBinding = 12;
constexpr GLuint kPreviousPatchPointsBinding = 13;
constexpr GLuint kPatchCornersBinding = 14;
constexpr GLuint kCageBinding = 15;
constexpr GLuint kSkinnedCageBinding = 16;
constexpr GLuint kPreviousSkinnedCageBinding = 17;
constexpr GLuint kStencilStartsBinding = 18;
constexpr GLuint kStencilTermsBinding = 19;
constexpr int kPointsPerPatch = 40;  // 16 geometry, 12 + 12 tangent
constexpr GLuint kGroupSize = 64;
constexpr GLint kPatchBaseLocation = 27;  // shaders/common/smooth_patch.glsl
// Patches per draw call. llvmpipe loses the tessellator's output past 65,536 vertices in one draw
// (measured: at 24 segments per edge and more, whole patches and the shadow went missing); eight
// patches make at most 8 x 65^2 = 33,800 vertices at the largest factor.
constexpr int kPatchesPerDraw = 8;

// Mirror the std430 structs of the shaders.
struct CageVertexGpu {
  glm::vec4 position;
  glm::uvec4 joints;
  glm::vec4 weights;
};
struct StencilTermGpu {
  std::uint32_t vertex;
  float weight;
};
struct PatchCornerGpu {
  glm::vec4 albedo;
  glm::vec4 texcoord;  // xy; corner 0's z: the reversed-edge bits
};

GLuint groups(int count) { return (static_cast<GLuint>(count) + kGroupSize - 1) / kGroupSize; }

}  // namespace

SmoothPatchesGpu::SmoothPatchesGpu(const Character& character) {
  const SkinnedMesh& mesh = character.mesh;
  const std::vector<subdiv::AccStencils> patches = subdiv::accPatchStencils(controlCage(character));

  std::vector<CageVertexGpu> vertices;
  for (const SkinnedVertex& v : mesh.vertices) vertices.push_back({glm::vec4(v.position, 1.0f), glm::uvec4(v.joints), v.weights});
  std::vector<std::uint32_t> starts;
  std::vector<StencilTermGpu> terms;
  auto add = [&](const subdiv::Stencil& s) {
    starts.push_back(static_cast<std::uint32_t>(terms.size()));
    for (const auto& [vertex, weight] : s.terms) terms.push_back({static_cast<std::uint32_t>(vertex), static_cast<float>(weight)});
  };
  std::vector<PatchCornerGpu> corners;
  for (std::size_t f = 0; f < patches.size(); ++f) {
    for (const subdiv::Stencil& s : patches[f].b) add(s);
    for (const subdiv::Stencil& s : patches[f].tu) add(s);
    for (const subdiv::Stencil& s : patches[f].tv) add(s);
    const std::array<std::uint32_t, 4>& q = character.cageQuads[f];
    int reversed = 0;
    for (int e = 0; e < 4; ++e)
      if (q[static_cast<std::size_t>(e)] > q[static_cast<std::size_t>((e + 1) % 4)]) reversed |= 1 << e;
    for (int c = 0; c < 4; ++c) {
      const SkinnedVertex& v = mesh.vertices[q[static_cast<std::size_t>(c)]];
      corners.push_back({glm::vec4(v.albedo, 1.0f), glm::vec4(v.texcoord, c == 0 ? static_cast<float>(reversed) : 0.0f, 0.0f)});
    }
  }
  starts.push_back(static_cast<std::uint32_t>(terms.size()));

  cageVertices_ = static_cast<int>(vertices.size());
  patchCount_ = static_cast<int>(patches.size());
  pointCount_ = patchCount_ * kPointsPerPatch;
  cage_ = gl::createStorageBuffer(vertices);
  stencilStarts_ = gl::createStorageBuffer(starts);
  stencilTerms_ = gl::createStorageBuffer(terms);
  corners_ = gl::createStorageBuffer(corners);
  const auto vec4s = [](int count) { return static_cast<GLsizeiptr>(count) * static_cast<GLsizeiptr>(sizeof(glm::vec4)); };
  skinned_ = gl::createStorageBuffer(vec4s(cageVertices_));
  previousSkinned_ = gl::createStorageBuffer(vec4s(cageVertices_));
  points_ = gl::createStorageBuffer(vec4s(pointCount_));
  previousPoints_ = gl::createStorageBuffer(vec4s(pointCount_));
}

void SmoothPatchesGpu::update(GLuint skinProgram, GLuint pointsProgram) const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCageBinding, cage_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSkinnedCageBinding, skinned_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPreviousSkinnedCageBinding, previousSkinned_.id());
  glUseProgram(skinProgram);
  glDispatchCompute(groups(cageVertices_), 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStencilStartsBinding, stencilStarts_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStencilTermsBinding, stencilTerms_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPatchPointsBinding, points_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPreviousPatchPointsBinding, previousPoints_.id());
  glUseProgram(pointsProgram);
  glDispatchCompute(groups(pointCount_), 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void SmoothPatchesGpu::draw(GLuint program, int copies) const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPatchPointsBinding, points_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPreviousPatchPointsBinding, previousPoints_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPatchCornersBinding, corners_.id());
  glPatchParameteri(GL_PATCH_VERTICES, 1);
  for (int first = 0; first < patchCount_; first += kPatchesPerDraw) {
    glProgramUniform1i(program, kPatchBaseLocation, first);
    glDrawArraysInstanced(GL_PATCHES, 0, std::min(kPatchesPerDraw, patchCount_ - first), copies);
  }
}

}  // namespace shadowfit
