// The GPU contract, member by member: every block the library's GLSL and C++ share is compiled,
// and the driver's offsets and sizes (glGetProgramResourceiv) must be the C++ mirror's offsetof
// and sizeof. A member added, reordered or retyped on one side only fails here, on the driver that
// runs the tests, instead of reading garbage.
#include "core_support.hpp"
#include "contract_support.hpp"

#include "shadow/light_block.hpp"
#include "shadow/view_reduction.hpp"

#include <shadowfit/light_fitter.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

namespace shadowfit {
namespace {

// FittedLightGpu's members and GLSL's names for them, layers and snap records 0 and 1 (the stride).
// Mesa lists no snap record for the storage block (the uniform block and both sizes cover it).
std::vector<test::MemberOffset> lightBlockMembers(bool withSnap) {
  using L = FittedLightGpu;
  std::vector<test::MemberOffset> m = {
      {"lightViewFromWorld", offsetof(L, lightViewFromWorld)}, {"lightClipFromView", offsetof(L, lightClipFromView)},
      {"cameraDepthRow", offsetof(L, cameraDepthRow)},         {"nearPlane", offsetof(L, nearPlane)},
      {"farPlane", offsetof(L, farPlane)},                     {"texelSizeAt0", offsetof(L, texelSizeAt0)},
      {"texelSizePerDistance", offsetof(L, texelSizePerDistance)}, {"flags", offsetof(L, flags)},
      {"layerCount", offsetof(L, layerCount)},                 {"layerResolution", offsetof(L, layerResolution)},
      {"coarseTexelScale", offsetof(L, coarseTexelScale)},     {"biasConstant", offsetof(L, biasConstant)},
      {"biasSlope", offsetof(L, biasSlope)},                   {"biasNormalOffset", offsetof(L, biasNormalOffset)},
      {"layerBlend", offsetof(L, layerBlend)},                 {"depthCoverage", offsetof(L, depthCoverage)},
      {"lightSize", offsetof(L, lightSize)},                   {"evsmBleed", offsetof(L, evsmBleed)},
      {"keepShare", offsetof(L, keepShare)},                        {"faceCrops[0]", offsetof(L, faceCrops)},
  };
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t layer = offsetof(L, layers) + k * sizeof(LayerGpu), snap = offsetof(L, snap) + k * sizeof(SnapGpu);
    const std::string l = "layers[" + std::to_string(k) + "].", s = "snap[" + std::to_string(k) + "].";
    m.insert(m.end(), {{l + "cropScale", layer + offsetof(LayerGpu, cropScale)}, {l + "flags", layer + offsetof(LayerGpu, flags)},
                       {l + "cropBias", layer + offsetof(LayerGpu, cropBias)}, {l + "farSplit", layer + offsetof(LayerGpu, farSplit)},
                       {l + "boundsMin", layer + offsetof(LayerGpu, boundsMin)},
                       {l + "keptPixels", layer + offsetof(LayerGpu, keptPixels)},
                       {l + "boundsMax", layer + offsetof(LayerGpu, boundsMax)}, {l + "unused", layer + offsetof(LayerGpu, unused)}});
    if (withSnap)
      m.insert(m.end(), {{s + "steps", snap + offsetof(SnapGpu, steps)}, {s + "isSet", snap + offsetof(SnapGpu, isSet)},
                         {s + "unused", snap + offsetof(SnapGpu, unused)}});
  }
  return m;
}

// BoundsGpu's first box of each array (a storage block lists a top-level array's first element;
// its stride is checked apart).
std::vector<test::MemberOffset> boundsMembers() {
  std::vector<test::MemberOffset> m;
  auto box = [&m](const std::string& name, std::size_t at) {
    m.insert(m.end(), {{name + ".minBits[0]", at + offsetof(BoxGpu, minBits)}, {name + ".maxBits[0]", at + offsetof(BoxGpu, maxBits)},
                       {name + ".count", at + offsetof(BoxGpu, count)}, {name + ".seen", at + offsetof(BoxGpu, seen)},
                       {name + ".unused[0]", at + offsetof(BoxGpu, unused)}});
  };
  box("kept[0]", offsetof(BoundsGpu, kept));
  box("layers[0]", offsetof(BoundsGpu, layers));
  box("tiles[0]", offsetof(BoundsGpu, tiles));
  return m;
}

// A compute program through the library's preprocessor that includes `files` and touches one
// member of each block (the rest of a std140 block is active by rule; std430 ones as Mesa keeps them).
GLuint contractProgram(const std::string& defines, const std::string& body) {
  LightFitSettings settings;
  const LightFitter fitter(settings);
  const std::string source = fitter.preprocess("#version 450 core\n" + defines +
                                               "#include \"shadowfit/light_space.glsl\"\n#include \"shadowfit/bounds_buffer.glsl\"\n"
                                               "layout(local_size_x = 1) in;\nlayout(std430, binding = 7) buffer Out { float outValue; };\n"
                                               "void main() {\n" + body + "}\n");
  return test::linkProgram({{GL_COMPUTE_SHADER, source}});
}

TEST(Contract, TheLightBlockHasTheMirrorsOffsetsAsUniformAndAsStorage) {
  test::context();
  const GLuint reader = contractProgram("", "  outValue = shadowfitLight.nearPlane;\n");
  ASSERT_NE(reader, 0u);
  test::expectBlockMatches(reader, GL_UNIFORM_BLOCK, GL_UNIFORM, "ShadowfitLight", test::MemberNames::Qualified, sizeof(FittedLightGpu), lightBlockMembers(true));
  glDeleteProgram(reader);
  const GLuint writer = contractProgram("#define SHADOWFIT_LIGHT_WRITABLE 1\n",
                                        "  shadowfitLight.nearPlane = 1.0;\n  outValue = float(bounds.kept[0].count);\n");
  ASSERT_NE(writer, 0u);
  test::expectBlockMatches(writer, GL_SHADER_STORAGE_BLOCK, GL_BUFFER_VARIABLE, "ShadowfitLight", test::MemberNames::Qualified, sizeof(FittedLightGpu),
                           lightBlockMembers(false));
  test::expectBlockMatches(writer, GL_SHADER_STORAGE_BLOCK, GL_BUFFER_VARIABLE, "ShadowfitBounds", test::MemberNames::Qualified, sizeof(BoundsGpu), boundsMembers());
  for (const char* array : {"kept", "layers", "tiles"})
    test::expectArrayStride(writer, std::string("ShadowfitBounds.") + array + "[0].count", sizeof(BoxGpu));
  glDeleteProgram(writer);
}

}  // namespace
}  // namespace shadowfit
