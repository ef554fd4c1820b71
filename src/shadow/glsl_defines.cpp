#include "shadow/glsl_defines.hpp"

namespace shadowfit {

std::string bindingDefines(const GpuBindings& b) {
  std::string out;
  auto add = [&](const char* name, unsigned value) { out += std::string("#define ") + name + " " + std::to_string(value) + "\n"; };
  add("SHADOWFIT_LIGHT_BINDING", b.lightBlock);
  add("SHADOWFIT_BOUNDS_BINDING", b.boundsBlock);
  add("SHADOWFIT_INPUT_UNIT", b.inputUnit);
  add("SHADOWFIT_COARSE_DEPTH_UNIT", b.coarseDepthUnit);
  add("SHADOWFIT_CONTROL_IMAGE_UNIT", b.controlImageUnit);
  add("SHADOWFIT_SHADOW_MAP_UNIT", b.shadowMapUnit);
  add("SHADOWFIT_SHADOW_DEPTH_UNIT", b.shadowDepthUnit);
  add("SHADOWFIT_SHADOW_LINEAR_UNIT", b.shadowLinearUnit);
  add("SHADOWFIT_COARSE_MAP_UNIT", b.coarseMapUnit);
  add("SHADOWFIT_MOMENTS_UNIT", b.momentsUnit);
  add("SHADOWFIT_LAMP_BINDING", b.lampBlock);
  add("SHADOWFIT_LAMP_SLOT_BINDING", b.lampSlotBlock);
  add("SHADOWFIT_LAMP_FACE_VIEWS_BINDING", b.lampFaceViewsBlock);
  add("SHADOWFIT_LAMP_FACE_BOUNDS_BINDING", b.lampFaceBoundsBlock);
  add("SHADOWFIT_LAMP_COUNTERS_BINDING", b.lampCountersBlock);
  add("SHADOWFIT_LAMP_COARSE_SLOT_BINDING", b.lampCoarseSlotBlock);
  add("SHADOWFIT_LAMP_MAP_UNIT", b.lampMapUnit);
  add("SHADOWFIT_LAMP_CACHE_UNIT", b.lampCacheUnit);
  add("SHADOWFIT_LAMP_DEPTH_UNIT", b.lampDepthUnit);
  add("SHADOWFIT_LAMP_CASTER_SLOT_LOCATION", b.lampCasterSlotLocation);
  add("SHADOWFIT_LAMP_CASTER_STATIC_LOCATION", b.lampCasterStaticLocation);
  return out;
}

bool usesKeepMinMap(const LightFitSettings& s) {
  // pcss's penumbra test (SHADOWFIT_KEEP_PENUMBRA) reads S' itself: it weighs each texel's depth.
  return (needsCoarsePass(s) && s.research.keepTest == KeepTest::MinMap && !keepsPenumbra(s)) ||
         s.technique == FitTechnique::CountedPixels;
}

bool keepsPenumbra(const LightFitSettings& s) {
  return keepsShadowedOnly(s) && s.technique != FitTechnique::CountedPixels && s.filter.kind == ShadowFilter::Kind::Pcss;
}

std::string keepTestDefines(const LightFitSettings& s) {
  std::string defines;
  if (keepsShadowedOnly(s)) defines += "#define SHADOWFIT_FIT_SHADOWED 1\n";
  if (usesKeepMinMap(s)) defines += "#define SHADOWFIT_KEEP_MIN_MAP 1\n";
  // Against S' (not fit-counted's grid of pair cells): the receiver's plane continued under each texel.
  if (needsCoarsePass(s) && s.research.keepPlane == KeepPlane::Receiver) defines += "#define SHADOWFIT_KEEP_RECEIVER_PLANE 1\n";
  // pcss: keep the whole penumbra, not only what S' shadows at the receiver (keep_pixel.glsl).
  if (keepsPenumbra(s)) defines += "#define SHADOWFIT_KEEP_PENUMBRA 1\n";
  return defines;
}

std::string lookupDefines(const LightFitSettings& s) {
  std::string defines = s.filter.glslDefines();
  if (s.lightDepth == LightDepth::Linear) defines += "#define SHADOWFIT_LINEAR_DEPTH 1\n";
  defines += keepTestDefines(s);
  if (needsCoarsePass(s) && s.research.outside == OutsideFit::CoarseMap) defines += "#define SHADOWFIT_OUTSIDE_COARSE_MAP 1\n";
  return defines + bindingDefines(s.bindings);
}

}  // namespace shadowfit
