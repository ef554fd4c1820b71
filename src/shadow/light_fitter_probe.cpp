// The probes (include/shadowfit/light_fitter_probe.hpp): read-backs and internals for tests and tools.
#include <shadowfit/light_fitter_probe.hpp>

#include "shadow/gl_binding_guard.hpp"
#include "shadow/light_block.hpp"
#include "shadow/light_fitter_impl.hpp"

#include <algorithm>

namespace shadowfit::probe {
namespace {

std::size_t clampedLayer(int layer) { return static_cast<std::size_t>(std::clamp(layer, 0, kMaxLayers - 1)); }
std::size_t clampedFace(int face) { return static_cast<std::size_t>(std::clamp(face, 0, 5)); }

}  // namespace

LightBounds readBounds(const LightFitter& f, int layer) {
  return boundsOf(LightFitterAccess::of(f).reduction.read().layers[clampedLayer(layer)]);
}
LightBounds readKeptBounds(const LightFitter& f, int face) {
  return boundsOf(LightFitterAccess::of(f).reduction.read().kept[clampedFace(face)]);
}
LightBounds readDepthRange(const LightFitter& f, int face) {
  return boundsOf(LightFitterAccess::of(f).reduction.read().kept[clampedFace(face)], 3, 1);
}
LightBounds readTileBounds(const LightFitter& f, int tile) {
  return boundsOf(LightFitterAccess::of(f).reduction.read().tiles[clampedLayer(tile)]);
}
bool readUsesTiles(const LightFitter& f) { return (readLightBlock(f.lightBuffer()).flags & SHADOWFIT_FLAG_LIGHT_TILES) != 0u; }
LightCrop readCrop(const LightFitter& f, int layer) {
  return layerOf(readLightBlock(f.lightBuffer()), static_cast<int>(clampedLayer(layer))).crop;
}
std::vector<LightLayer> readLayers(const LightFitter& f) { return layersOf(readLightBlock(f.lightBuffer())); }

void fitBounds(LightFitter& f, const LightBounds& bounds) {
  auto& s = LightFitterAccess::of(f);
  s.reduction.setBounds(bounds);
  const GlBindingGuard restore(f.settings().bindings);
  s.fitPass.run(s.reduction.boundsBuffer(), s.light.id());
}

void setKeepReconstructedControl(LightFitter& f, bool keep) { LightFitterAccess::of(f).reduction.setKeepControl(keep); }
unsigned reconstructedControl(const LightFitter& f) { return LightFitterAccess::of(f).reduction.controlCopy(); }
unsigned casterGrid(const LightFitter& f) {
  const auto& s = LightFitterAccess::of(f);
  return s.grid ? s.grid->grid() : 0u;
}
unsigned coarseMap(const LightFitter& f) { return LightFitterAccess::of(f).keepTest.coarseMap(); }
int coarseResolution(const LightFitSettings& settings) { return coarseSide(settings); }
int casterSpreadCells(const LightFitSettings& settings) { return shadowfit::casterSpreadCells(settings); }
std::size_t lightBufferSize() { return sizeof(FittedLightGpu); }

void bindKeepTest(LightFitter& f) {
  auto& s = LightFitterAccess::of(f);
  s.keepTest.prepare();
  s.keepTest.bind(s.light.id());
}

}  // namespace shadowfit::probe
