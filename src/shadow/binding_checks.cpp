#include "shadow/binding_checks.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

namespace shadowfit {
namespace {

unsigned contextLimit(GLenum what) {
  GLint value = 0;
  glGetIntegerv(what, &value);
  return static_cast<unsigned>(std::max(value, 0));
}

// What a check throws: "OWNER::bindings: WHAT".
struct Require {
  const char* owner;
  void operator()(bool ok, const std::string& what) const {
    if (!ok) throw std::invalid_argument(std::string(owner).append("::bindings: ").append(what));
  }
};

}  // namespace

void checkFitBindings(const GpuBindings& b) {
  const Require require{"LightFitSettings"};
  const unsigned blocks = std::min(contextLimit(GL_MAX_UNIFORM_BUFFER_BINDINGS), contextLimit(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS));
  const unsigned units = contextLimit(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  require(b.lightBlock < blocks && b.boundsBlock < blocks, "buffer bindings must be below " + std::to_string(blocks));
  require(b.lightBlock != b.boundsBlock, "the light and bounds blocks need different bindings (the fit pass reads both)");
  for (unsigned unit : {b.inputUnit, b.coarseDepthUnit, b.shadowMapUnit, b.shadowDepthUnit, b.shadowLinearUnit, b.coarseMapUnit})
    require(unit < units, "texture units must be below " + std::to_string(units));
  require(b.inputUnit != b.coarseDepthUnit, "the reduction's input and S' need different texture units");
  require(b.controlImageUnit < contextLimit(GL_MAX_IMAGE_UNITS), "the control image unit is beyond GL_MAX_IMAGE_UNITS");
}

void checkLampBindings(const GpuBindings& b) {
  const Require require{"LampShadowSettings"};
  const unsigned blocks = contextLimit(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS), units = contextLimit(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS);
  const unsigned storage[] = {b.lampBlock, b.lampSlotBlock, b.lampFaceViewsBlock, b.lampFaceBoundsBlock, b.lampCountersBlock,
                              b.lampCoarseSlotBlock};
  for (unsigned i = 0; i < std::size(storage); ++i) {
    require(storage[i] < blocks, "storage block bindings must be below " + std::to_string(blocks) + ", got " + std::to_string(storage[i]));
    for (unsigned j = 0; j < i; ++j) require(storage[i] != storage[j], "the lamps' six storage blocks need six bindings");
  }
  for (unsigned unit : {b.lampMapUnit, b.lampDepthUnit, b.lampCacheUnit, b.inputUnit})
    require(unit < units, "texture units must be below " + std::to_string(units));
  require(b.lampMapUnit != b.lampDepthUnit && b.lampMapUnit != b.inputUnit && b.lampDepthUnit != b.inputUnit,
          "the lamps' map (compared and raw) and the reduction's input need three texture units");
  require(b.lampCasterSlotLocation != b.lampCasterStaticLocation, "the caster's two uniforms need two locations");
}

}  // namespace shadowfit
