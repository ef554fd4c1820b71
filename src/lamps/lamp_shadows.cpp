#include "lamps/lamp_shadows.hpp"

#include "gl/depth_framebuffer.hpp"
#include "lamps/lamp_slot_gpu.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace shadowfit {
namespace {

// The slope-scaled offset of the coarse S' atlas's caster draws (factor, units): its keep test
// (lamp_reduce.comp) compares at a 128-texel face's coarseness, where the lookup's bias alone
// leaves acne that keeps lit pixels (without it, fit-atlas@8192+shadowed's slots sampled 74% of
// the pairs instead of 31%, 0.052% mismatch instead of 0.043%). The slots themselves take none:
// their bias is the lookup's ShadowBias, as the sun's.
constexpr float kCoarsePolygonOffsetFactor = 1.5f, kCoarsePolygonOffsetUnits = 2.0f;

int faceCount(std::span<const Light> lamps) {
  int faces = 0;
  for (const Light& lamp : lamps) faces += lampFaceCount(lamp);
  return faces;
}

// Per-light: a layer per face of every lamp; the atlas: one.
int layersFor(std::span<const Light> lamps, const LampShadowSettings& s) {
  return s.rule == LampShadowRule::PerLight ? std::max(faceCount(lamps), 1) : 1;
}

}  // namespace

long long lampShadowTexels(std::span<const Light> lamps, const LampShadowSettings& s) {
  if (s.rule == LampShadowRule::None || lamps.empty()) return 0;
  return static_cast<long long>(s.resolution) * s.resolution * layersFor(lamps, s);
}

LampShadows::LampShadows(std::vector<Light> lamps, const LampShadowSettings& settings, const gl::ShaderLibrary& shaders)
    : lamps_(std::move(lamps)), settings_(settings) {
  if (settings.rule == LampShadowRule::FitAtlas) {
    reduction_ = std::make_unique<LampReduction>(shaders, settings.bindings, lamps_.size(), settings.keepShadowed);
    if (settings.keepShadowed) coarse_ = std::make_unique<LampCoarseAtlas>(settings.bindings, lamps_.size());
    allocation_ = std::make_unique<LampAllocation>(shaders, settings.bindings);
  }
  if (settings.rule != LampShadowRule::None) {
    side_ = settings.resolution;
    layers_ = layersFor(lamps_, settings);
  }
  depth_ = gl::createTexture(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(depth_.id(), 1, GL_DEPTH_COMPONENT32F, side_, side_, layers_);
  if (settings.cache) {
    cache_ = gl::createTexture(GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(cache_.id(), 1, GL_DEPTH_COMPONENT32F, side_, side_, layers_);
  }
  compare_ = gl::createSampler();
  glSamplerParameteri(compare_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glSamplerParameteri(compare_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(compare_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(compare_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(compare_.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glSamplerParameteri(compare_.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  raw_ = gl::createSampler();
  for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER}) glSamplerParameteri(raw_.id(), p, GL_NEAREST);
  for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T}) glSamplerParameteri(raw_.id(), p, GL_CLAMP_TO_EDGE);
  framebuffer_ = gl::createDepthFramebuffer(depth_.id(), 0, "lamp shadows");
  const std::size_t maxSlots = std::max<std::size_t>(6 * lamps_.size(), 1);  // fit-atlas: a record per lamp and face
  lampBuffer_ = gl::createStorageBuffer(static_cast<GLsizeiptr>(sizeof(LampsHeaderGpu) + std::max<std::size_t>(lamps_.size(), 1) * sizeof(LampGpu)),
                                        GL_DYNAMIC_STORAGE_BIT);
  // Zeros: fit-atlas's "last frame" has no slot anywhere.
  slotBuffer_ = gl::createStorageBuffer(std::vector<LampSlotGpu>(maxSlots, LampSlotGpu{}), GL_DYNAMIC_STORAGE_BIT);
  if (reduction_ && cache_) slotCache_ = std::make_unique<LampSlotCache>(shaders, settings.bindings, cache_.id());
}

void LampShadows::setLamps(std::vector<Light> lamps) {
  if (lamps.size() != lamps_.size()) throw std::logic_error("LampShadows::setLamps: the lamps' count changed");
  for (std::size_t k = 0; k < lamps.size(); ++k)
    if (lampFaceCount(lamps[k]) != lampFaceCount(lamps_[k])) throw std::logic_error("LampShadows::setLamps: a lamp's type changed");
  lamps_ = std::move(lamps);
}

void LampShadows::uploadLamps() {
  std::vector<LampGpu> lamps;
  for (std::size_t k = 0; k < lamps_.size(); ++k) {
    const Light& l = lamps_[k];
    std::array<int, 6> f = {-1, -1, -1, -1, -1, -1};
    if (reduction_)
      for (int face = 0; face < lampFaceCount(l); ++face) f[static_cast<std::size_t>(face)] = static_cast<int>(6 * k) + face;  // lamp_allocate.comp's records
    else if (k < layout_.faceSlots.size())
      f = layout_.faceSlots[k];
    lamps.push_back({glm::vec4(l.wsPosition, reach_[k]),
                     glm::vec4(glm::normalize(l.wsDirection), l.type == LightType::Spot ? 1.0f : 2.0f),
                     glm::vec4(l.color * l.intensity, 0.0f),
                     glm::vec4(std::cos(l.innerHalfAngle), std::cos(l.outerHalfAngle), lampFaceTanHalf(l), 0.0f),
                     glm::ivec4(f[0], f[1], f[2], f[3]), glm::ivec4(f[4], f[5], -1, -1)});
  }
  const ShadowFilter& f = settings_.filter;
  const int size = f.kind == ShadowFilter::Kind::Point ? 0 : f.kind == ShadowFilter::Kind::Bilinear ? 1 : f.size;
  const int kind = f.kind == ShadowFilter::Kind::Gaussian ? 1 : f.kind == ShadowFilter::Kind::Castano ? 2 : 0;
  const ShadowBias& b = settings_.bias;
  const LampsHeaderGpu head{glm::ivec4(static_cast<int>(lamps.size()), size, kind, 0),
                            glm::vec4(b.constantTexels, b.slopeTexels, b.normalOffsetTexels, 0.0f)};
  glNamedBufferSubData(lampBuffer_.id(), 0, sizeof(head), &head);
  if (!lamps.empty())
    glNamedBufferSubData(lampBuffer_.id(), sizeof(head), static_cast<GLsizeiptr>(lamps.size() * sizeof(LampGpu)), lamps.data());
}

void LampShadows::update(const LampFrame& frame) {
  coverage_.clear();
  reach_.clear();
  for (const Light& lamp : lamps_) {
    reach_.push_back(lampReach(lamp, frame.wsBoundsMin, frame.wsBoundsMax));
    coverage_.push_back(lampScreenCoverage(lamp.wsPosition, reach_.back(), frame.clipFromWorld));
  }
  if (reduction_) {
    // fit-atlas: the layout comes from fit(); the faces the camera cannot see get no caster draws
    // (their records hold no slot anyway).
    uploadLamps();
    facesSeen_.clear();
    for (std::size_t k = 0; k < lamps_.size(); ++k)
      for (int f = 0; f < lampFaceCount(lamps_[k]); ++f)
        if (coverage_[k] > 0.0f && lampFaceMayBeSeen(lamps_[k], f, reach_[k], frame.clipFromWorld))
          facesSeen_.push_back({static_cast<int>(k), static_cast<int>(6 * k) + f});
    if (coarse_) coarse_->update(lamps_, reach_);
    return;
  }
  layout_ = lampLayout(settings_, lamps_, coverage_, &layout_);  // sticky: the last frame's slots where they still fit
  views_.clear();
  std::vector<LampSlotGpu> slots;
  for (const LampSlot& slot : layout_.slots) {
    const std::size_t k = static_cast<std::size_t>(slot.lamp);
    views_.push_back(lampSlotView(lamps_[k], slot, reach_[k]));
    slots.push_back(lampSlotRecord(slot, views_.back(), side_));
  }
  uploadLamps();
  if (!slots.empty()) glNamedBufferSubData(slotBuffer_.id(), 0, static_cast<GLsizeiptr>(slots.size() * sizeof(LampSlotGpu)), slots.data());
}

void LampShadows::renderCoarse(const DrawCasters& drawStatic, const DrawCasters& drawMoving) {
  if (!coarse_) return;
  beginCasterDraws();
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(kCoarsePolygonOffsetFactor, kCoarsePolygonOffsetUnits);
  coarse_->render(facesSeen_, drawStatic, drawMoving);
  endCasterDraws();
}

void LampShadows::fit(const LampFrame& frame) {
  if (!reduction_) return;
  // The one reduction over the camera depth (with +shadowed, its keep test against the coarse
  // atlas), then the slots from its figures, both on the GPU; the CPU learns the layout only when
  // asked (readBack).
  bind();
  if (coarse_) coarse_->bindForReduction(compare_.id());
  std::vector<glm::mat4> faceViews;
  for (std::size_t k = 0; k < lamps_.size(); ++k)
    for (int f = 0; f < 6; ++f) faceViews.push_back(lampFaceView(lamps_[k], std::min(f, lampFaceCount(lamps_[k]) - 1), reach_[k]));
  reduction_->run(frame.cameraDepth, frame.width, frame.height, glm::inverse(frame.clipFromWorld), frame.wsEye, faceViews,
                  settings_.splitReduction);
  allocation_->run(side_, settings_.holdStill, settings_.cache);
  readBack_ = false;
}

void LampShadows::readBack() const {
  if (!reduction_ || readBack_) return;
  demands_ = reduction_->read();
  std::vector<int> counts;
  for (const LampFaceDemand& d : demands_) counts.push_back(d.count);
  LampAllocation::Read read = LampAllocation::readLayout(slotBuffer_.id(), lamps_, counts, side_);
  layout_ = std::move(read.layout);
  views_ = std::move(read.views);
  readBack_ = true;
}

const LampLayout& LampShadows::layout() const {
  readBack();
  return layout_;
}

const std::vector<LampView>& LampShadows::views() const {
  readBack();
  return views_;
}

const std::vector<LampFaceDemand>& LampShadows::demands() const {
  readBack();
  return demands_;
}

LampShadows::CacheState LampShadows::cacheState() const {
  const auto [filled, hits] = reduction_ ? allocation_->counters() : std::pair{slotsFilled_, cacheHits_};  // one read-back
  CacheState state{cachedSlots_, filled, hits, {}};
  if (reduction_ && settings_.holdStill) {
    // fit-atlas held still: last frame's records are what the allocation compares with.
    state.records.resize(6 * lamps_.size() * sizeof(LampSlotGpu));
    glGetNamedBufferSubData(slotBuffer_.id(), 0, static_cast<GLsizeiptr>(state.records.size()), state.records.data());
  }
  return state;
}

void LampShadows::restoreCacheState(const CacheState& state) {
  cachedSlots_ = state.slots;
  slotsFilled_ = state.filled;
  cacheHits_ = state.hits;
  if (reduction_) {
    allocation_->setCounters(state.filled, state.hits);
    if (!state.records.empty())
      glNamedBufferSubData(slotBuffer_.id(), 0, static_cast<GLsizeiptr>(state.records.size()), state.records.data());
  }
}

long long LampShadows::slotsFilled() const { return reduction_ ? allocation_->counters().first : slotsFilled_; }
long long LampShadows::cacheHits() const { return reduction_ ? allocation_->counters().second : cacheHits_; }

bool LampShadows::cached(const LampSlot& slot, const glm::mat4& clipFromWorld) const {
  for (const CachedSlot& c : cachedSlots_)
    if (c.slot.lamp == slot.lamp && c.slot.face == slot.face && c.slot.layer == slot.layer && c.slot.x == slot.x &&
        c.slot.y == slot.y && c.slot.size == slot.size && c.clipFromWorld == clipFromWorld)
      return true;
  return false;
}

void LampShadows::copyRect(GLuint from, GLuint to, const LampSlot& slot) const {
  glCopyImageSubData(from, GL_TEXTURE_2D_ARRAY, 0, slot.x, slot.y, slot.layer, to, GL_TEXTURE_2D_ARRAY, 0, slot.x, slot.y,
                     slot.layer, slot.size, slot.size, 1);
}

void LampShadows::beginCasterDraws() const {
  // Every state the slots' depths depend on, whatever the caller left (CasterPass::bind's rule).
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDepthRange(0.0, 1.0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_RASTERIZER_DISCARD);
  glDisable(GL_POLYGON_OFFSET_FILL);
  for (GLenum d = 0; d < 4; ++d) glEnable(GL_CLIP_DISTANCE0 + d);
}

void LampShadows::endCasterDraws() const {
  for (GLenum d = 0; d < 4; ++d) glDisable(GL_CLIP_DISTANCE0 + d);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void LampShadows::render(const DrawCasters& drawStatic, const DrawCasters& drawMoving) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, settings_.bindings.lampSlotBlock, slotBuffer_.id());  // the casters' records
  beginCasterDraws();
  // One viewport, the layer: shadowfit/lamp_caster.glsl places each slot in it and clips at its edges.
  glViewport(0, 0, side_, side_);
  const float far = 1.0f;
  if (reduction_) {
    // fit-atlas: the slots live on the GPU; every face the camera may see is drawn into its
    // record, which throws every vertex away when the face got no slot. Cached: the hits start
    // from the cache, the static casters skip them, the misses are stored.
    glNamedFramebufferTextureLayer(framebuffer_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0, 0);
    const int records = static_cast<int>(6 * lamps_.size());
    glClearBufferfv(GL_DEPTH, 0, &far);
    if (slotCache_) slotCache_->restore(framebuffer_.id(), records);
    for (const auto& [lamp, record] : facesSeen_) drawStatic(lamp, record);
    if (slotCache_) {
      slotCache_->store(depth_.id(), records);
      glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    }
    for (const auto& [lamp, record] : facesSeen_) drawMoving(lamp, record);
  } else {
    renderPeerSlots(drawStatic, drawMoving);
  }
  endCasterDraws();
}

void LampShadows::renderPeerSlots(const DrawCasters& drawStatic, const DrawCasters& drawMoving) {
  glEnable(GL_SCISSOR_TEST);  // holds each slot's clear
  const float far = 1.0f;
  int attached = -1;
  std::vector<CachedSlot> filled;
  for (std::size_t s = 0; s < layout_.slots.size(); ++s) {
    const LampSlot& slot = layout_.slots[s];
    const glm::mat4& clipFromWorld = views_[s].clipFromWorld;
    if (slot.layer != attached) {
      glNamedFramebufferTextureLayer(framebuffer_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0, slot.layer);
      attached = slot.layer;
    }
    glScissor(slot.x, slot.y, slot.size, slot.size);
    ++slotsFilled_;
    if (cache_ && cached(slot, clipFromWorld)) {
      ++cacheHits_;
      copyRect(cache_.id(), depth_.id(), slot);
    } else {
      glClearBufferfv(GL_DEPTH, 0, &far);
      drawStatic(slot.lamp, static_cast<int>(s));
      if (cache_) copyRect(depth_.id(), cache_.id(), slot);
    }
    drawMoving(slot.lamp, static_cast<int>(s));
    if (cache_) filled.push_back({slot, clipFromWorld});
  }
  cachedSlots_ = std::move(filled);
  glDisable(GL_SCISSOR_TEST);
}

void LampShadows::bind() const {
  const GpuBindings& b = settings_.bindings;
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b.lampBlock, lampBuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b.lampSlotBlock, slotBuffer_.id());
  glBindTextureUnit(b.lampMapUnit, depth_.id());
  glBindSampler(b.lampMapUnit, compare_.id());
  glBindTextureUnit(b.lampDepthUnit, depth_.id());
  glBindSampler(b.lampDepthUnit, raw_.id());
}

}  // namespace shadowfit
