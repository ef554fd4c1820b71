// ShadowAtlas (include/shadowfit/shadow_atlas.hpp): the engine's face of the lamps' shadows. It
// keeps the lamps by id, chooses each frame the ones shadowed, and drives one LampShadows (the
// layouts, fit-atlas's passes, the map) over them, remade only when the shadowed set changes.
#include <shadowfit/shadow_atlas.hpp>
#include <shadowfit/shadow_atlas_probe.hpp>

#include "gl/shader_library.hpp"
#include "lamps/lamp_shadows.hpp"
#include "lamps/shadow_atlas_access.hpp"
#include "shadow/binding_checks.hpp"
#include "shadow/engine_source.hpp"
#include "shadow/glsl_defines.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace shadowfit {

void LampCasterPass::bind() const {
  glUniform1i(static_cast<GLint>(slotLocation), record);
  glUniform1i(static_cast<GLint>(staticLocation), casters == Casters::Static ? 1 : 0);
}

struct ShadowAtlas::Impl {
  struct Entry {
    LampId id;
    Light light;
  };
  std::vector<Entry> lamps;       // in id order (ids only grow)
  LampId nextId = 0;
  std::vector<LampId> shadowed;   // this frame's, in id order: LampShadows' lamp k is shadowed[k]
  std::vector<int> shadowedTypes;  // their face counts, when `shadows` was made
  std::unique_ptr<LampShadows> shadows;
  LampShadows::LampFrame frame;

  // `shadows` over the lamps `ids` (remade when the set or a lamp's type changed, else given the
  // lamps' new values).
  void prepare(const std::vector<LampId>& ids, const LampShadowSettings& settings);

  std::vector<Entry>::iterator find(LampId id) {
    const auto it = std::lower_bound(lamps.begin(), lamps.end(), id, [](const Entry& e, LampId v) { return e.id < v; });
    if (it == lamps.end() || it->id != id) throw std::invalid_argument("ShadowAtlas: no lamp with id " + std::to_string(id));
    return it;
  }
  std::vector<LampId> choose(const Frame& f) const;
};

namespace {

// A spot or point light whose shadow's views are finite (else std::invalid_argument naming the field).
void requireLamp(const Light& lamp) {
  auto refuse = [](const char* why) { throw std::invalid_argument(std::string("ShadowAtlas: ").append(why)); };
  if (lamp.type == LightType::Sun) refuse("a sun is not a lamp (LightFitter serves it)");
  const glm::vec3 p = lamp.wsPosition, d = lamp.wsDirection;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) refuse("Light::wsPosition must be finite");
  if (!std::isfinite(lamp.range) || lamp.range < 0.0f) refuse("Light::range must be 0 (unbounded) or a finite distance");
  if (lamp.type == LightType::Spot) {
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || glm::dot(d, d) < 1e-12f)
      refuse("a spot's Light::wsDirection must be a finite, non-zero vector");
    if (!(lamp.outerHalfAngle > 0.0f && lamp.outerHalfAngle < 1.5708f)) refuse("a spot's Light::outerHalfAngle must be in (0, pi/2)");
  }
}

// The scene's bounds, or the eye's point when the engine gave none (an unbounded lamp then
// reaches a millimetre, never infinity).
std::pair<glm::vec3, glm::vec3> boundsOrEye(const ShadowAtlas::Frame& f) {
  if (f.sceneBounds.empty()) return {f.wsEye, f.wsEye};
  return {f.sceneBounds.min, f.sceneBounds.max};
}

}  // namespace

std::vector<LampId> ShadowAtlas::Impl::choose(const Frame& f) const {
  std::vector<std::size_t> order(lamps.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  constexpr std::size_t kMax = SHADOWFIT_MAX_SHADOWED_LAMPS;
  if (order.size() > kMax) {
    // Godot's coverage decides which lamps get shadows; the order keeps ties to the lower id.
    const auto [lo, hi] = boundsOrEye(f);
    std::vector<float> coverage;
    for (const Entry& e : lamps)
      coverage.push_back(lampScreenCoverage(e.light.wsPosition, lampReach(e.light, lo, hi), f.cameraClipFromWorld));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return coverage[a] > coverage[b]; });
    order.resize(kMax);
    std::sort(order.begin(), order.end());
  }
  std::vector<LampId> ids;
  for (std::size_t i : order) ids.push_back(lamps[i].id);
  return ids;
}

ShadowAtlas::ShadowAtlas(const LampShadowSettings& settings) : settings_(settings), impl_(std::make_unique<Impl>()) {
  if (const std::optional<SettingsProblem> p = findProblem(settings))
    throw std::invalid_argument("LampShadowSettings::" + p->field + ": " + p->message);
  checkLampBindings(settings.bindings);
}

ShadowAtlas::~ShadowAtlas() = default;

LampId ShadowAtlas::addLamp(const Light& lamp) {
  requireLamp(lamp);
  impl_->lamps.push_back({impl_->nextId, lamp});
  return impl_->nextId++;
}

void ShadowAtlas::updateLamp(LampId id, const Light& lamp) {
  requireLamp(lamp);
  impl_->find(id)->light = lamp;
}

void ShadowAtlas::removeLamp(LampId id) { impl_->lamps.erase(impl_->find(id)); }

std::size_t ShadowAtlas::lampCount() const { return impl_->lamps.size(); }

void ShadowAtlas::Impl::prepare(const std::vector<LampId>& ids, const LampShadowSettings& settings) {
  std::vector<Light> lights;
  std::vector<int> types;
  for (LampId id : ids) {
    lights.push_back(find(id)->light);
    types.push_back(lampFaceCount(lights.back()));
  }
  if (!shadows || ids != shadowed || types != shadowedTypes) {
    shadows = std::make_unique<LampShadows>(std::move(lights), settings, gl::ShaderLibrary());
    shadowed = ids;
    shadowedTypes = types;
  } else {
    shadows->setLamps(std::move(lights));
  }
}

void ShadowAtlas::beginFrame(const Frame& frame) {
  Impl& m = *impl_;
  m.prepare(m.choose(frame), settings_);
  const auto [lo, hi] = boundsOrEye(frame);
  m.frame = LampShadows::LampFrame{frame.cameraClipFromWorld, frame.wsEye, lo, hi, 0, 0, 0};
  m.shadows->update(m.frame);
}

void ShadowAtlas::drawCasters(CasterStage stage, const DrawCasters& draw) {
  Impl& m = *impl_;
  if (!m.shadows) throw std::logic_error("ShadowAtlas::drawCasters before beginFrame");
  const std::vector<float>& reach = m.shadows->reach();
  // fit-atlas's records (and the coarse atlas's cells) are 6 k + f; the peers' are their slots.
  const bool faceRecords = stage == CasterStage::Coarse || settings_.rule == LampShadowRule::FitAtlas;
  auto drawer = [&](LampCasterPass::Casters casters) {
    return [&, casters](int lamp, int record) {
      const std::size_t k = static_cast<std::size_t>(lamp);
      LampCasterPass pass;
      pass.lamp = m.shadowed[k];
      pass.face = faceRecords ? record % 6 : m.shadows->layout().slots[static_cast<std::size_t>(record)].face;
      pass.wsPosition = m.shadows->lamps()[k].wsPosition;
      pass.reach = reach[k];
      pass.casters = casters;
      pass.record = record;
      pass.slotLocation = settings_.bindings.lampCasterSlotLocation;
      pass.staticLocation = settings_.bindings.lampCasterStaticLocation;
      draw(pass);
    };
  };
  const LampShadows::DrawCasters drawStatic = drawer(LampCasterPass::Casters::Static);
  const LampShadows::DrawCasters drawMoving = drawer(LampCasterPass::Casters::Moving);
  if (stage == CasterStage::Coarse) m.shadows->renderCoarse(drawStatic, drawMoving);
  else m.shadows->render(drawStatic, drawMoving);
}

void ShadowAtlas::fit(unsigned cameraDepth, int width, int height) {
  Impl& m = *impl_;
  if (!m.shadows) throw std::logic_error("ShadowAtlas::fit before beginFrame");
  m.frame.cameraDepth = cameraDepth;
  m.frame.width = width;
  m.frame.height = height;
  m.shadows->fit(m.frame);
}

void ShadowAtlas::bindLookup() const {
  if (impl_->shadows) impl_->shadows->bind();
}

int ShadowAtlas::shaderIndex(LampId id) const {
  const std::vector<LampId>& ids = impl_->shadowed;
  const auto it = std::lower_bound(ids.begin(), ids.end(), id);
  return it != ids.end() && *it == id ? static_cast<int>(it - ids.begin()) : -1;
}

std::string ShadowAtlas::glslDefines() const { return bindingDefines(settings_.bindings); }

std::string ShadowAtlas::preprocess(std::string_view source, const LightFitter::IncludeResolver& engineIncludes) const {
  return preprocessEngineSource(source, glslDefines(), engineIncludes, "ShadowAtlas::preprocess");
}

unsigned ShadowAtlas::shadowMap() const { return impl_->shadows ? impl_->shadows->depthTexture() : 0; }

struct ShadowAtlasAccess {
  static const ShadowAtlas::Impl& of(const ShadowAtlas& atlas) { return *atlas.impl_; }
  static LampShadows& shadows(ShadowAtlas& atlas) {
    ShadowAtlas::Impl& m = *atlas.impl_;
    if (!m.shadows) {
      // No frame yet: the first lamps by id (the frame's choice when there are at most 64).
      std::vector<LampId> ids;
      for (std::size_t i = 0; i < m.lamps.size() && i < SHADOWFIT_MAX_SHADOWED_LAMPS; ++i) ids.push_back(m.lamps[i].id);
      m.prepare(ids, atlas.settings_);
    }
    return *m.shadows;
  }
};

LampShadows& lampShadowsOf(ShadowAtlas& atlas) { return ShadowAtlasAccess::shadows(atlas); }

const LampShadows* lampShadowsOf(const ShadowAtlas& atlas) { return ShadowAtlasAccess::of(atlas).shadows.get(); }

std::vector<probe::LampSlotRead> probe::readLampSlots(const ShadowAtlas& atlas) {
  const auto& m = ShadowAtlasAccess::of(atlas);
  std::vector<LampSlotRead> out;
  if (!m.shadows) return out;
  for (const LampSlot& s : m.shadows->layout().slots)
    out.push_back({m.shadowed[static_cast<std::size_t>(s.lamp)], s.face, s.layer, s.x, s.y, s.size});
  return out;
}

}  // namespace shadowfit
