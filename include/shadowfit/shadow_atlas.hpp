/// @file
/// Many spot and point lights ("lamps") shadowed in one map, for an engine's own OpenGL 4.5
/// renderer: the peers' per-light maps, Godot's quadrant atlas, or the thesis' fit for every lamp
/// at once (fit-atlas: one reduction over the camera depth sizes and crops each face's slot to
/// what the view demands of it). The rule is LampShadowSettings::rule
/// (shadowfit/lamp_shadow_settings.hpp). Lamps have stable ids: added, updated and removed between
/// frames. A frame (docs/guide/engine.md):
///
///     atlas.beginFrame({cameraClipFromWorld, wsEye, sceneBounds});
///     atlas.drawCasters(CasterStage::Coarse, draw);  // fit-atlas +shadowed only; nothing otherwise
///     // ... the engine's camera depth pass ...
///     atlas.fit(cameraDepthTexture, width, height);   // fit-atlas only; nothing otherwise
///     atlas.drawCasters(CasterStage::Shadow, draw);
///     atlas.bindLookup();  // then shading calls shadowfitLampShadow(atlas.shaderIndex(id), p, N)
///
/// `draw(pass)` is the engine's: with its lamp caster program bound (a vertex stage that includes
/// shadowfit/lamp_caster.glsl and writes gl_Position = shadowfitLampCasterPosition(wsPosition)),
/// it calls pass.bind() and draws the static casters when pass.casters is Static, the moving ones
/// when Moving. With caching on, a slot that holds last frame's view keeps its static depth: the
/// static draw is skipped there (fit-atlas: on the GPU, the pass still comes). Nothing is read
/// back on the frame's path.
///
/// At most SHADOWFIT_MAX_SHADOWED_LAMPS (64) lamps are shadowed in a frame; with more, the 64
/// whose reach covers the most of the screen (Godot's coverage: lampScreenCoverage), ties to the
/// lower id. A frame whose shadowed set differs from the last one's (a lamp added, removed, or
/// changed between a spot and a point, or the 64 changing) remakes the atlas's GPU objects; a lamp
/// that moves or changes colour, range or cone does not.
#pragma once

#include <shadowfit/bounds.hpp>
#include <shadowfit/lamp_shadow_settings.hpp>
#include <shadowfit/light.hpp>
#include <shadowfit/light_fitter.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace shadowfit {

/// A lamp's id in its ShadowAtlas: given by addLamp(), never reused.
using LampId = std::uint32_t;

/// One caster draw for one lamp face's slot (see the file's description).
struct LampCasterPass {
  LampId lamp = 0;         ///< the lamp
  int face = 0;            ///< a point light's cube face (0..5: +x, -x, +y, -y, +z, -z); 0 for a spot
  glm::vec3 wsPosition{0.0f};  ///< the lamp's position
  float reach = 0.0f;      ///< its range, or for an unbounded lamp the scene's farthest corner: casters beyond cast nothing here
  /// Which of the engine's casters a draw is for.
  enum class Casters {
    Static,  ///< the casters that never move (a cached slot keeps their depth)
    Moving,  ///< the others, drawn every frame
  } casters = Casters::Static;  ///< which casters this draw is for
  int record = 0;                     ///< the slot record shadowfit/lamp_caster.glsl places the draw by
  unsigned slotLocation = SHADOWFIT_DEFAULT_LAMP_CASTER_SLOT_LOCATION;      ///< GpuBindings::lampCasterSlotLocation
  unsigned staticLocation = SHADOWFIT_DEFAULT_LAMP_CASTER_STATIC_LOCATION;  ///< GpuBindings::lampCasterStaticLocation
  /// Sets the record and the casters on the current program (glUniform1i at the two locations):
  /// call it with the engine's lamp caster program bound.
  void bind() const;
};

/// The lamps' shadows (see the file's description).
class ShadowAtlas {
 public:
  /// Needs a current OpenGL 4.5 context; throws std::invalid_argument naming the field for
  /// settings findProblem() refuses, and for bindings the context lacks or two passes would share
  /// (the default storage blocks 20..25 need GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS above 25,
  /// which GL 4.5 does not promise: its minimum is 8).
  explicit ShadowAtlas(const LampShadowSettings& settings);
  ~ShadowAtlas();
  ShadowAtlas(const ShadowAtlas&) = delete;
  ShadowAtlas& operator=(const ShadowAtlas&) = delete;

  /// A spot or point light (std::invalid_argument for a sun: LightFitter serves it); its id.
  LampId addLamp(const Light& lamp);
  /// The lamp's new position, direction, cone, range or colour (std::invalid_argument for an
  /// unknown id or a sun).
  void updateLamp(LampId id, const Light& lamp);
  /// Removes the lamp (std::invalid_argument for an unknown id).
  void removeLamp(LampId id);
  /// Lamps added and not removed.
  std::size_t lampCount() const;

  /// What a frame's layout reads: the camera and the scene's bounds (an unbounded lamp's reach).
  struct Frame {
    glm::mat4 cameraClipFromWorld{1.0f};  ///< the camera, in the library's clip convention
    glm::vec3 wsEye{0.0f};                ///< the camera's position
    Aabb sceneBounds;                     ///< every caster and receiver
  };
  /// Chooses the shadowed lamps, their reach and screen coverage; the peers' layout, uploaded.
  void beginFrame(const Frame& frame);
  /// The engine's draw of one pass's casters.
  using DrawCasters = std::function<void(const LampCasterPass& pass)>;
  /// The stage's caster draws (see the file's description): Coarse before fit() (fit-atlas
  /// +shadowed's S' atlas, every face the camera may see whole; none otherwise), Shadow after it.
  /// Sets every depth state the slots depend on (as CasterPass::bind does: no polygon offset, the
  /// bias is the lookup's), clip distances 0..3 on; leaves the map's framebuffer bound.
  void drawCasters(CasterStage stage, const DrawCasters& draw);
  /// fit-atlas: the one reduction over the camera depth (a GL_TEXTURE_2D depth texture of the
  /// camera given to beginFrame(), depth 1 sky) and the slots' allocation, on the GPU. Nothing for
  /// the peers.
  void fit(unsigned cameraDepth, int width, int height);
  /// Binds what shadowfit/lamps.glsl reads: the lamps' and the slots' blocks and the map with its
  /// comparison sampler.
  void bindLookup() const;
  /// The lamp's index in the lookup's Lamps block this frame, for shadowfitLampShadow(); -1 when
  /// it is not shadowed this frame (the lookup then says lit).
  int shaderIndex(LampId id) const;

  /// An engine shader's source with the lamps' defines (bindings) after `#version` and the
  /// library's includes expanded, as LightFitter::preprocess().
  std::string preprocess(std::string_view source, const LightFitter::IncludeResolver& engineIncludes = {}) const;
  /// The `#define` lines preprocess() inserts.
  std::string glslDefines() const;

  /// The settings it was made with.
  const LampShadowSettings& settings() const { return settings_; }
  /// The map (a GL_TEXTURE_2D_ARRAY of DEPTH_COMPONENT32F), e.g. for a debug view; 0 before the
  /// first beginFrame().
  unsigned shadowMap() const;

 private:
  struct Impl;
  friend struct ShadowAtlasAccess;  // the probes (shadowfit/shadow_atlas_probe.hpp)
  LampShadowSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shadowfit
