// The lamps' shadows on the GPU: each frame the slot layout (the peers' per-light maps or Godot's
// quadrant atlas from the lamps and the camera alone, on the CPU; fit-atlas from its one
// reduction over the camera depth, on the GPU), the lamp and slot buffers that
// shaders/shadowfit/lamps.glsl reads, and one depth texture array the caster draws fill slot by slot.
// Nothing is read back on the frame's path.
#pragma once

#include "gl/gl_handles.hpp"
#include "gl/shader_library.hpp"
#include "lamps/lamp_allocation.hpp"
#include "lamps/lamp_coarse.hpp"
#include "lamps/lamp_layout.hpp"
#include "lamps/lamp_reduction.hpp"
#include "lamps/lamp_slot_cache.hpp"

#include <functional>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace shadowfit {

class LampShadows {
 public:
  // Needs a current OpenGL 4.5 context. `lamps` as shadedLamps() gives them; `shaders` builds
  // fit-atlas's reduction (the testbed's library).
  LampShadows(std::vector<Light> lamps, const LampShadowSettings& settings, const gl::ShaderLibrary& shaders);

  // What a frame's layout reads: the camera, the scene's bounds (an unbounded lamp's reach) and,
  // for fit-atlas, the camera depth of the visible surface (already drawn).
  struct LampFrame {
    glm::mat4 clipFromWorld{1.0f};
    glm::vec3 wsEye{0.0f};
    glm::vec3 wsBoundsMin{0.0f}, wsBoundsMax{0.0f};
    GLuint cameraDepth = 0;
    int width = 0, height = 0;
  };
  // This frame's reach and coverage; the peers' layout and views, both buffers uploaded; for
  // fit-atlas the lamp buffer and the faces the camera may see (its layout comes from fit()).
  void update(const LampFrame& frame);
  // fit-atlas +shadowed, after update: the coarse S' atlas (lamp_coarse.hpp), every face the camera
  // may see drawn whole (the casters as render() draws them). A no-op otherwise.
  using DrawCasters = std::function<void(int lamp, int record)>;
  void renderCoarse(const DrawCasters& drawStatic, const DrawCasters& drawMoving);
  // fit-atlas, after update (and renderCoarse): the one reduction's dispatch, then the
  // allocation's, which writes the slot buffer. A no-op for the peers.
  void fit(const LampFrame& frame);
  // Fills every slot: `drawStatic(lamp, record)` then `drawMoving(lamp, record)`, `record` the
  // slot buffer's record the caster programs (LAMP_CASTER, shadowfit/lamp_caster.glsl) place and clip
  // the slot by, with the slot's layer attached, the viewport on the whole layer, clip distances
  // 0..3, depth test on and no polygon offset (the lookup's ShadowBias is the bias). fit-atlas draws every face the camera
  // may see (lampFaceMayBeSeen) into its record (a face without a slot clips all), the static
  // casters of every face first, then the moving ones; cached, the static draws skip the slots
  // the GPU found holding last frame's view (LampSlotCache). Cached peers (settings.cache): a slot
  // that holds the view it held last frame at the same place starts from a copy of its static
  // depth instead and draws only the moving casters; a slot that does not is cleared, drawn
  // static, copied to the cache, then drawn moving.
  void render(const DrawCasters& drawStatic, const DrawCasters& drawMoving);
  // Binds the buffers and the map (with its comparison sampler) where lamps.glsl reads them.
  void bind() const;

  // The same lamps moved or changed (position, direction, cone, range, colour), each keeping its
  // type: what the next update() reads. A moved lamp's slots miss the cache by their views.
  void setLamps(std::vector<Light> lamps);
  const std::vector<Light>& lamps() const { return lamps_; }
  const LampShadowSettings& settings() const { return settings_; }
  // The layout and its views (one per slot). fit-atlas: read back from the GPU on the first ask
  // after a frame (a stall, for the metrics and the tests; never on the frame's path).
  const LampLayout& layout() const;
  const std::vector<LampView>& views() const;
  const std::vector<float>& coverage() const { return coverage_; }
  const std::vector<float>& reach() const { return reach_; }
  // fit-atlas: the last reduction's figures, 6 per lamp, read back alike (empty for the other rules).
  const std::vector<LampFaceDemand>& demands() const;
  GLuint depthTexture() const { return depth_.id(); }
  // The texels the map holds (what equal-memory comparisons hold equal).
  long long texels() const { return static_cast<long long>(side_) * side_ * layers_; }
  int side() const { return side_; }
  int layers() const { return layers_; }
  // Since construction: slots filled, and of those how many started from the cache (fit-atlas:
  // counted on the GPU, read back).
  long long slotsFilled() const;
  long long cacheHits() const;

  // A slot's key: where it is and the view it holds.
  struct CachedSlot {
    LampSlot slot;
    glm::mat4 clipFromWorld;
  };
  // What the cache holds and the counters: a timing harness that renders one frame twice (bench:
  // untimed, then timed) restores it between the two, so that the second sees the first's hits
  // and misses rather than a cache the first just filled. The texels a restored key points at
  // stay right: a frame rewrites only the slots it fills, each with what its own key says.
  struct CacheState {
    std::vector<CachedSlot> slots;
    long long filled = 0, hits = 0;
    std::vector<std::byte> records;  // fit-atlas: the slot buffer (last frame's records, on the GPU)
  };
  // fit-atlas not held still keeps no records (its layout reads nothing of last frame's).
  CacheState cacheState() const;
  void restoreCacheState(const CacheState& state);

 private:
  std::vector<Light> lamps_;
  LampShadowSettings settings_;
  int side_ = 1, layers_ = 1;
  mutable LampLayout layout_;
  std::vector<float> coverage_, reach_;
  mutable std::vector<LampView> views_;
  std::unique_ptr<LampReduction> reduction_;  // fit-atlas
  std::unique_ptr<LampAllocation> allocation_;
  std::unique_ptr<LampSlotCache> slotCache_;  // fit-atlas +cache
  std::unique_ptr<LampCoarseAtlas> coarse_;   // fit-atlas +shadowed
  std::vector<std::pair<int, int>> facesSeen_;  // fit-atlas: (lamp, record) of the faces the camera may see
  mutable std::vector<LampFaceDemand> demands_;
  mutable bool readBack_ = true;  // fit-atlas: layout_, views_, demands_ hold this frame's
  void readBack() const;
  void uploadLamps();
  void renderPeerSlots(const DrawCasters& drawStatic, const DrawCasters& drawMoving);
  void beginCasterDraws() const;  // depth test, no polygon offset, clip distances 0..3
  void endCasterDraws() const;
  bool cached(const LampSlot& slot, const glm::mat4& clipFromWorld) const;
  void copyRect(GLuint from, GLuint to, const LampSlot& slot) const;

  std::vector<CachedSlot> cachedSlots_;  // what the cache holds: the last frame's slots
  long long slotsFilled_ = 0, cacheHits_ = 0;
  gl::Texture depth_, cache_;  // cache_: the static casters' depth of each cached slot
  gl::Sampler compare_, raw_;  // GL_LINEAR comparison (Castano, the coarse keep test); raw nearest (the filters)
  gl::Framebuffer framebuffer_;
  gl::Buffer lampBuffer_, slotBuffer_;
};

// The bytes of the lamps' map for `lamps` under `settings` (the memory checks).
long long lampShadowTexels(std::span<const Light> lamps, const LampShadowSettings& settings);

}  // namespace shadowfit
