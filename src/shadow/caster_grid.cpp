// Fit-counted's grid: the scatter (caster_grid.comp) and the spread (coarse_min.comp passes).
#include "shadow/caster_grid.hpp"

#include "gl/shader_library.hpp"
#include "shadow/glsl_defines.hpp"
#include "shadow/keep_test.hpp"

#include <algorithm>
#include <iterator>

namespace shadowfit {
namespace {

// Pair cells spread over blocks of this many grid cells per side (coarse_min.comp).
constexpr int kSpreadBlock = 4;

gl::Texture r32f(int side) {
  gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, GL_R32F, side, side);
  return t;
}

}  // namespace

int casterSpreadCells(const LightFitSettings& s) { return std::max(kSpreadBlock, coarseSide(s) / 32); }
int spreadBlocks(const LightFitSettings& s) { return (coarseSide(s) + kSpreadBlock - 1) / kSpreadBlock; }

CasterGrid::CasterGrid(const LightFitSettings& settings, GLuint rawNearest) : settings_(settings), rawNearest_(rawNearest) {
  const int n = coarseSide(settings), blocks = spreadBlocks(settings);
  grid_ = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(grid_.id(), 1, GL_R32UI, 2 * n, n);
  keepMap_ = r32f(blocks);
  for (std::size_t k = 0; k < std::size(scratch_); ++k) scratch_[k] = r32f(k == 0 ? n : blocks);
  const gl::ShaderLibrary shaders;
  const std::string bindings = bindingDefines(settings.bindings);
  scatter_ = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/caster_grid.comp"}}, bindings);
  const gl::ShaderStage minPass{GL_COMPUTE_SHADER, "shadowfit/coarse_min.comp"};
  const std::string radius = "#define SHADOWFIT_MIN_RADIUS " + std::to_string(casterSpreadCells(settings) / kSpreadBlock) + "\n";
  pairCells_ = shaders.build({minPass}, bindings + "#define SHADOWFIT_MIN_FROM_GRID 1\n#define SHADOWFIT_MIN_RADIUS 0\n");
  blocks_ = shaders.build({minPass}, bindings + "#define SHADOWFIT_MIN_BLOCK " + std::to_string(kSpreadBlock) + "\n");
  rows_ = shaders.build({minPass}, bindings + radius + "#define SHADOWFIT_MIN_AXIS 1\n");
  columns_ = shaders.build({minPass}, bindings + radius + "#define SHADOWFIT_MIN_AXIS 2\n");
}

void CasterGrid::build(GLuint input, int width, int height, const ViewTransforms& view, GLuint lightBuffer) {
  const GpuBindings& b = settings_.bindings;
  const GLuint nothing[2] = {0xFFFFFFFFu, 0u};  // empty: nearest above, farthest below every depth
  const int n = coarseSide(settings_);
  glClearTexSubImage(grid_.id(), 0, 0, 0, 0, n, n, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &nothing[0]);
  glClearTexSubImage(grid_.id(), 0, n, 0, 0, n, n, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &nothing[1]);
  glBindBufferBase(GL_UNIFORM_BUFFER, b.lightBlock, lightBuffer);  // the scene fit's depth mapping
  glBindTextureUnit(b.inputUnit, input);
  glBindSampler(b.inputUnit, rawNearest_);
  glBindImageTexture(b.controlImageUnit, grid_.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
  glUseProgram(scatter_.id());
  setViewUniforms(scatter_.id(), view);
  glDispatchCompute(static_cast<GLuint>((width + 15) / 16), static_cast<GLuint>((height + 15) / 16), 1);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);

  // Pair cells, block minima, spread along x, then along y: each pass reads the one before.
  const glm::ivec2 blocks(spreadBlocks(settings_));
  glBindTextureUnit(b.coarseDepthUnit, grid_.id());
  glBindSampler(b.coarseDepthUnit, rawNearest_);
  runMinPass(pairCells_.id(), scratch_[0].id(), glm::ivec2(n), b);
  glBindTextureUnit(b.coarseDepthUnit, scratch_[0].id());
  runMinPass(blocks_.id(), scratch_[1].id(), blocks, b);
  glBindTextureUnit(b.coarseDepthUnit, scratch_[1].id());
  runMinPass(rows_.id(), scratch_[2].id(), blocks, b);
  glBindTextureUnit(b.coarseDepthUnit, scratch_[2].id());
  runMinPass(columns_.id(), keepMap_.id(), blocks, b);
  glBindTextureUnit(b.coarseDepthUnit, keepMap_.id());
}

}  // namespace shadowfit
