// The view's reduction (thesis §4.2): dispatch sizing, the depth partitions' range pre-pass, the
// control copy, and Table 4-1's CPU column.
#include "shadow/view_reduction.hpp"

#include "gl/shader_library.hpp"
#include "shadow/glsl_defines.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace shadowfit {
namespace {

// std430: uint arrays are tightly packed, so each box is 12 uints; a box array has no padding.
static_assert(offsetof(BoxGpu, maxBits) == 16 && offsetof(BoxGpu, count) == 32 && sizeof(BoxGpu) == 48);
static_assert(offsetof(BoundsGpu, layers) == 48 * 6 && offsetof(BoundsGpu, tiles) == 48 * (6 + kMaxLayers) &&
              sizeof(BoundsGpu) == 48 * (6 + 2 * kMaxLayers));

// Pixels per invocation per axis (multi-group): 16 x 16 invocations x 8 x 8 pixels = SDSM's 128 x 128
// pixel tiles; on llvmpipe 8 beat 4 (13.4 against 17.3 ms at 720p) and 2 (29.4 ms).
constexpr int kTile = 8;

}  // namespace

LightBounds boundsOf(const BoxGpu& box, int first, int n) {
  LightBounds out;
  out.count = box.count;
  if (box.count == 0) return out;
  for (int k = 0; k < n; ++k) {
    out.min[k] = floatFromOrderedBits(box.minBits[first + k]);
    out.max[k] = floatFromOrderedBits(box.maxBits[first + k]);
  }
  return out;
}

ViewTransforms viewTransforms(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld) {
  ViewTransforms v;
  v.worldFromCameraClip = glm::mat4(glm::inverse(glm::dmat4(cameraClipFromWorld)));
  v.lightClipFromWorld = glm::mat4(glm::dmat4(sceneFit.clipFromLight) * glm::dmat4(sceneFit.lightFromWorld));
  const glm::mat4& view = sceneFit.lightFromWorld;
  v.lightViewZRow = glm::vec4(view[0][2], view[1][2], view[2][2], view[3][2]);
  return v;
}

void setViewUniforms(GLuint program, const ViewTransforms& view) {
  glProgramUniformMatrix4fv(program, SHADOWFIT_LOC_WORLD_FROM_CAMERA_CLIP, 1, GL_FALSE,
                            glm::value_ptr(view.worldFromCameraClip));
  glProgramUniformMatrix4fv(program, SHADOWFIT_LOC_LIGHT_CLIP_FROM_WORLD, 1, GL_FALSE,
                            glm::value_ptr(view.lightClipFromWorld));
  glProgramUniform4fv(program, SHADOWFIT_LOC_LIGHT_VIEW_Z_ROW, 1, glm::value_ptr(view.lightViewZRow));
}

ViewReduction::ViewReduction(const LightFitSettings& settings, const std::string& keepDefines, GLuint rawNearest)
    : settings_(settings), rawNearest_(rawNearest) {
  bounds_ = gl::createStorageBuffer(sizeof(BoundsGpu), GL_DYNAMIC_STORAGE_BIT);
  if (!analysesView(settings)) return;
  const ResearchSettings& r = settings.research;
  const bool cube = settings.light == LightType::Point;
  std::string defines = bindingDefines(settings.bindings) + "#define SHADOWFIT_LAYERS " +
                        std::to_string(settings.layerCount()) + "\n";
  if (cube) defines += "#define SHADOWFIT_CUBE_FACES 1\n";
  if (settings.partitions > 1 && resolvedLayout(settings) != PartitionLayout::Depth)
    defines += "#define SHADOWFIT_LIGHT_TILES 1\n";
  if (r.source == ControlSource::CameraDepth) defines += "#define SHADOWFIT_SOURCE_DEPTH 1\n";
  if (r.reduction == Reduction::GpuSingleGroup) defines += "#define SHADOWFIT_SINGLE_GROUP 1\n";
  defines += keepDefines;
  const gl::ShaderLibrary shaders;
  const gl::ShaderStage reduce{GL_COMPUTE_SHADER, "shadowfit/reduce.comp"};
  reduce_ = shaders.build({reduce}, defines);
  if (r.source == ControlSource::CameraDepth)
    reduceWriting_ = shaders.build({reduce}, defines + "#define SHADOWFIT_WRITE_CONTROL 1\n");
  if (settings.partitions > 1)  // the depth range to split (a point light's per face)
    reduceRange_ = shaders.build({reduce}, defines + "#define SHADOWFIT_REDUCE_RANGE 1\n");
}

void ViewReduction::dispatch(GLuint program, int width, int height, const ViewTransforms& view) const {
  const bool single = settings_.research.reduction == Reduction::GpuSingleGroup;
  const int groupSide = single ? 32 : 16;
  const glm::ivec2 tile = single ? glm::ivec2((width + 31) / 32, (height + 31) / 32) : glm::ivec2(kTile);
  const GLuint groupsX = single ? 1u : static_cast<GLuint>((width + groupSide * kTile - 1) / (groupSide * kTile));
  const GLuint groupsY = single ? 1u : static_cast<GLuint>((height + groupSide * kTile - 1) / (groupSide * kTile));
  glUseProgram(program);
  setViewUniforms(program, view);
  glProgramUniform2i(program, SHADOWFIT_LOC_TILE_PIXELS, tile.x, tile.y);
  if (settings_.technique == FitTechnique::ShadowedPixels && settings_.research.source == ControlSource::CameraDepth)
    glProgramUniform1i(program, SHADOWFIT_LOC_KEEP_ALL, keepAll_ ? 1 : 0);
  glDispatchCompute(groupsX, groupsY, 1);
}

void ViewReduction::run(GLuint input, int width, int height, const ViewTransforms& view) {
  const GpuBindings& b = settings_.bindings;
  const BoundsGpu empty{};
  glNamedBufferSubData(bounds_.id(), 0, sizeof(BoundsGpu), &empty);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b.boundsBlock, bounds_.id());
  glBindTextureUnit(b.inputUnit, input);
  glBindSampler(b.inputUnit, rawNearest_);

  const bool fromDepth = settings_.research.source == ControlSource::CameraDepth;
  const bool gpuReduce = settings_.research.reduction != Reduction::Cpu;
  const bool writeControl = fromDepth && (keepControl_ || !gpuReduce);
  if (writeControl && (controlWidth_ != width || controlHeight_ != height)) {
    controlCopy_ = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(controlCopy_.id(), 1, GL_RGBA32F, width, height);
    controlWidth_ = width;
    controlHeight_ = height;
  }
  if (gpuReduce || fromDepth) {
    // Depth partitions: the view-depth range first, then the bounds pass splits it.
    if (reduceRange_) {
      dispatch(reduceRange_.id(), width, height, view);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    if (writeControl)
      glBindImageTexture(b.controlImageUnit, controlCopy_.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    dispatch(writeControl ? reduceWriting_.id() : reduce_.id(), width, height, view);
  }
  if (!gpuReduce) reduceOnCpu(fromDepth ? controlCopy_.id() : input, width, height);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

// Table 4-1's CPU column: the frame waits here for the GPU, then min/max over the kept control
// texels exactly as the GPU does it (ordered bits; one layer), and the upload.
void ViewReduction::reduceOnCpu(GLuint control, int width, int height) {
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  std::vector<glm::vec4> texels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  glGetTextureImage(control, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(texels.size() * sizeof(glm::vec4)), texels.data());
  BoundsGpu out{};
  BoxGpu& box = out.layers[0];
  for (const glm::vec4& c : texels) {
    if (!(c.w > 0.0f)) continue;
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t bits = orderedBitsFromFloat(c[k]);
      box.minBits[k] = std::min(box.minBits[k], bits);
      box.maxBits[k] = std::max(box.maxBits[k], bits);
    }
    ++box.count;
  }
  glNamedBufferSubData(bounds_.id(), 0, sizeof(BoundsGpu), &out);
}

void ViewReduction::setBounds(const LightBounds& bounds) {
  BoundsGpu b{};
  for (int k = 0; k < 3; ++k) {
    b.layers[0].minBits[k] = orderedBitsFromFloat(bounds.min[k]);
    b.layers[0].maxBits[k] = orderedBitsFromFloat(bounds.max[k]);
  }
  b.layers[0].count = bounds.count;
  glNamedBufferSubData(bounds_.id(), 0, sizeof(BoundsGpu), &b);
}

BoundsGpu ViewReduction::read() const {
  BoundsGpu b{};
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(bounds_.id(), 0, sizeof(b), &b);
  return b;
}

}  // namespace shadowfit
