// The testbed's side of the GPU contract (the core's is tests/core/contract_test.cpp): the Frame
// uniform block and the lamps' storage blocks, compiled through the testbed's shader library, hold
// the driver's offsets, strides and sizes (glGetProgramResourceiv) to their C++ mirrors.
#include "core/contract_support.hpp"
#include "core/gl_program.hpp"
#include "test_support.hpp"

#include "lamps/lamp_slot_gpu.hpp"
#include "render/frame_uniforms.hpp"
#include "render/testbed_shaders.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace shadowfit {
namespace {

// A compute program of the testbed's files `includes`, touching one member of each block.
GLuint testbedProgram(const std::string& includes, const std::string& body) {
  std::map<std::string, std::string, std::less<>> files;
  for (const gl::EmbeddedShader& s : gl::coreShaders()) files.emplace(s.path, s.source);
  for (const gl::EmbeddedShader& s : gl::testbedShaders()) files.emplace(s.path, s.source);
  files.emplace("contract.comp", "#version 450 core\n" + includes +
                                     "layout(local_size_x = 1) in;\nlayout(std430, binding = 7) buffer Out { vec4 outValue; };\n"
                                     "void main() {\n" + body + "}\n");
  return test::linkProgram({{GL_COMPUTE_SHADER, gl::ShaderLibrary(std::move(files)).preprocess("contract.comp").text}});
}

std::vector<test::MemberOffset> lampMembers(const std::string& at, std::size_t base) {
  return {{at + "positionReach", base + offsetof(LampGpu, positionReach)}, {at + "directionKind", base + offsetof(LampGpu, directionKind)},
          {at + "radiance", base + offsetof(LampGpu, radiance)},           {at + "cosines", base + offsetof(LampGpu, cosines)},
          {at + "faceSlotsA", base + offsetof(LampGpu, faceSlotsA)},       {at + "faceSlotsB", base + offsetof(LampGpu, faceSlotsB)}};
}

TEST(Contract, TheFrameBlockAndTheLampsRecordsHaveTheirMirrorsOffsets) {
  test::glContext();
  const GLuint frame = testbedProgram("#include \"common/frame.glsl\"\n", "  outValue = frame.ambient;\n");
  ASSERT_NE(frame, 0u);
  using F = FrameUniforms;
  test::expectBlockMatches(frame, GL_UNIFORM_BLOCK, GL_UNIFORM, "Frame", test::MemberNames::Qualified, sizeof(F),
                           {{"wsCameraPosition", offsetof(F, wsCameraPosition)}, {"wsLightDirection", offsetof(F, wsLightDirection)},
                            {"wsLightPosition", offsetof(F, wsLightPosition)}, {"lightRadiance", offsetof(F, lightRadiance)},
                            {"spotCosines", offsetof(F, spotCosines)}, {"ambient", offsetof(F, ambient)}});
  glDeleteProgram(frame);

  // The lamps (the records after Lamps' head: the count, the filter and the bias) and the slot
  // views, as the lookups read them.
  const GLuint lamps = testbedProgram("#include \"shadowfit/lamps.glsl\"\n",
                                      "  outValue = lamps[0].radiance + lampSlots[0].rect + vec4(lampCount) + lampBias;\n");
  ASSERT_NE(lamps, 0u);
  std::vector<test::MemberOffset> lamp = lampMembers("lamps[0].", sizeof(LampsHeaderGpu));
  lamp.insert(lamp.begin(), {{"lampCount", offsetof(LampsHeaderGpu, countFilter)}, {"lampBias", offsetof(LampsHeaderGpu, bias)}});
  test::expectBlockMatches(lamps, GL_SHADER_STORAGE_BLOCK, GL_BUFFER_VARIABLE, "Lamps", test::MemberNames::Bare, 0, lamp);
  test::expectArrayStride(lamps, "lamps[0].positionReach", sizeof(LampGpu));
  using S = LampSlotGpu;
  test::expectBlockMatches(lamps, GL_SHADER_STORAGE_BLOCK, GL_BUFFER_VARIABLE, "LampSlotViews", test::MemberNames::Bare, 0,
                           {{"lampSlots[0].clipFromWorld", offsetof(S, clipFromWorld)}, {"lampSlots[0].rect", offsetof(S, rect)},
                            {"lampSlots[0].params", offsetof(S, params)}, {"lampSlots[0].crop", offsetof(S, crop)},
                            {"lampSlots[0].state", offsetof(S, state)}});
  test::expectArrayStride(lamps, "lampSlots[0].clipFromWorld", sizeof(S));
  glDeleteProgram(lamps);

  // fit-atlas's per-face figures, as its reduction writes them.
  const GLuint faces = testbedProgram("#define LAMP_FACES_ACCESS\n#include \"shadowfit/lamp_faces.glsl\"\n",
                                      "  faceBounds[0].count = 1u;\n  outValue = lampFaceViews[0][0];\n");
  ASSERT_NE(faces, 0u);
  using B = FaceBoundsGpu;
  test::expectBlockMatches(faces, GL_SHADER_STORAGE_BLOCK, GL_BUFFER_VARIABLE, "LampFaceBoundsBuffer", test::MemberNames::Bare, 0,
                           {{"faceBounds[0].minBits[0]", offsetof(B, minBits)}, {"faceBounds[0].maxBits[0]", offsetof(B, maxBits)},
                            {"faceBounds[0].count", offsetof(B, count)}, {"faceBounds[0].demanded", offsetof(B, demanded)},
                            {"faceBounds[0].unused[0]", offsetof(B, unused)}, {"faceBounds[0].demand[0]", offsetof(B, demand)}});
  test::expectArrayStride(faces, "faceBounds[0].count", sizeof(B));
  glDeleteProgram(faces);
}

}  // namespace
}  // namespace shadowfit
