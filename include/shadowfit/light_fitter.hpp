/// @file
/// The thesis' light frustum adjustment for an engine's own OpenGL 4.5 renderer (thesis Ch. 3-4):
/// from the camera's view of the scene, fit the shadow map to the visible (or visible and shadowed)
/// pixels, on the GPU, every frame, with nothing read back in the frame loop.
///
/// A fitter owns one light's shadow-map set (a GL_TEXTURE_2D_ARRAY of settings.layerCount()
/// layers of shadowResolution^2, DEPTH_COMPONENT32F; K = 1 is the thesis' single map), its S'
/// where the technique needs one, the light buffer with every layer's crop T, and the lookup's
/// samplers. The engine draws its casters into the passes the fitter gives and shades with
/// shadowfit/lookup.glsl. A frame (docs/guide/engine.md):
///
///     fitter.beginFrame(fitToSceneBounds(light, sceneBounds, res), cameraClipFromWorld);
///     for (const CasterPass& p : fitter.casterPasses(CasterStage::Coarse)) { p.bind(); drawCasters(p.layer); }
///     // ... the engine's camera depth pass ...
///     fitter.fit(cameraDepthTexture, width, height);
///     for (const CasterPass& p : fitter.casterPasses(CasterStage::Shadow)) { p.bind(); drawCasters(p.layer); }
///     fitter.bindLookup();  // then the engine's shading draws call shadowfitVisibility()
///
/// Shaders: fitter.preprocess(source) puts the library's defines after `#version` and resolves
/// `#include "shadowfit/..."`: a caster's vertex stage includes shadowfit/light_space.glsl and
/// calls shadowfitCasterClip(wsPosition, layer, depth), its fragment stage includes
/// shadowfit/caster_depth.glsl and calls shadowfitWriteCasterDepth(depth), and shading includes
/// shadowfit/lookup.glsl. The library's clip space is glClipControl(GL_LOWER_LEFT,
/// GL_ZERO_TO_ONE): beginFrame() and casterPasses() throw std::logic_error naming glClipControl
/// when the context has another.
///
/// Probes for tests and tools (the reduction's boxes, crops read back, S', a fit of given bounds)
/// are in shadowfit/light_fitter_probe.hpp; the settings and their rules in
/// shadowfit/light_fit_settings.hpp.
#pragma once

#include <shadowfit/light_crop.hpp>
#include <shadowfit/light_fit.hpp>
#include <shadowfit/light_fit_settings.hpp>

#include <glm/glm.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shadowfit {

/// The two stages of caster drawing in a frame: S' before fit() (fit-shadowed only; none
/// otherwise), and the fitted set's layers after it.
enum class CasterStage {
  Coarse,  ///< S': the scene fit, uncropped, coarser (a point light: six faces in an atlas)
  Shadow,  ///< every layer of the set through its crop T
};

/// One caster draw the engine makes: bind(), then draw the casters with the shadow pass's
/// programs, passing `layer` to shadowfitCasterClip().
struct CasterPass {
  unsigned framebuffer = 0;      ///< depth-only, cleared by casterPasses()
  glm::ivec4 viewport{0};        ///< x, y, width, height
  int layer = 0;                 ///< shadowfitCasterClip's layer (a point light's: face f's f * K + i)
  unsigned lightBuffer = 0;      ///< the light block for this pass (S' has its own)
  unsigned lightBinding = SHADOWFIT_DEFAULT_LIGHT_BINDING;  ///< where it binds, a uniform block
  bool depthClamp = false;       ///< tight depth (thesis §3.4), a warped map: casters in front are pancaked
  /// Binds the framebuffer, viewport and light block and sets every state the pass's depths
  /// depend on, whatever the engine left: the depth test on (GL_LESS, writes on, glDepthRange 0..1),
  /// GL_DEPTH_CLAMP as `depthClamp` says, and the scissor test, face culling, polygon offset (fill)
  /// and rasterizer discard off (casters cast from both sides; the lookup's bias is the library's).
  /// Those stay set after the pass: the engine sets its own for its next pass. An engine that wants
  /// front-face culling in its shadow passes enables it after bind().
  void bind() const;
};

/// One layer of the set as the fit left it (read back for tools and displays).
struct LightLayer {
  LightCrop crop;          ///< its crop T
  bool used = true;        ///< false: no kept pixel fell in this partition; it draws nothing
  LightBounds bounds;      ///< the reduced box of its kept pixels
  float farSplit = 0.0f;   ///< depth partitions and cascades: the far end of its slice, in view depth
};

/// The fit on the GPU for one light and one shadow-map set (see the file's description).
class LightFitter {
 public:
  /// Needs a current OpenGL 4.5 context; validate()s the settings (std::invalid_argument naming
  /// the field) and the bindings against the context, makes the set and compiles what it needs.
  explicit LightFitter(const LightFitSettings& settings);
  ~LightFitter();
  LightFitter(const LightFitter&) = delete;
  LightFitter& operator=(const LightFitter&) = delete;

  /// Uploads the scene fit (a point light's for LightType::Point) and the camera, and resets the
  /// crops (cascades: sets them). Throws std::logic_error without the library's clip convention.
  void beginFrame(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld);
  /// The stage's passes, their depth targets cleared (whatever the engine's depth mask, scissor
  /// test and rasterizer discard are; those are left as found): S' (empty unless fit-shadowed, and in
/// the frames ResearchSettings::coarsePass = CoarsePass::Auto leaves it out) before fit(),
  /// the set's layers after it. A layer the fit switched off has a crop that throws every caster
  /// off the map. Valid until the fitter is destroyed.
  std::span<const CasterPass> casterPasses(CasterStage stage);
  /// Reduces the camera depth (a GL_TEXTURE_2D depth texture of the camera given to beginFrame(),
  /// depth 1 sky; research.source ControlTexture: the control texture) and writes the crops into
  /// the light buffer, on the GPU. Does nothing for basic and cascades. Dispatches compute work,
  /// issues the barriers its readers need, and leaves the program, the uniform and storage buffers
  /// at bindings.lightBlock / boundsBlock, the textures and samplers on inputUnit and
  /// coarseDepthUnit and the image on controlImageUnit as it found them.
  void fit(unsigned cameraDepth, int width, int height);
  /// Binds what shadowfit/lookup.glsl reads: the light buffer at bindings.lightBlock and the set
  /// (and S') on the lookup's units with the library's samplers (clamped to a far border, so a
  /// footprint past the map reads "lit"). Those bindings stay.
  void bindLookup() const;

  /// The engine's own include files, for preprocess(): the text of `#include "NAME"` for a NAME
  /// outside shadowfit/, or std::nullopt to leave that line as written.
  using IncludeResolver = std::function<std::optional<std::string>(std::string_view name)>;
  /// An engine shader's source with the library's defines after `#version` and every
  /// `#include "shadowfit/NAME"` replaced by the library's file (each once; `#line` directives keep
  /// the engine's line numbers). Any other `#include` goes to `engineIncludes` (its text is
  /// expanded the same way) or, without one or where it gives std::nullopt, stays as written for
  /// the engine's own include handling. Throws std::invalid_argument for an unknown shadowfit/
  /// file or a source without `#version`.
  std::string preprocess(std::string_view source, const IncludeResolver& engineIncludes = {}) const;
  /// The `#define` lines preprocess() inserts (filter, light depth, keep test, bindings), for an
  /// engine with its own include handling (glslSource() gives the files).
  std::string glslDefines() const;

  /// The settings it was made with.
  const LightFitSettings& settings() const { return settings_; }
  /// Layers of the set (settings().layerCount()).
  int layerCount() const { return settings_.layerCount(); }
  /// The shadow-map set (GL_TEXTURE_2D_ARRAY), e.g. for a debug view.
  unsigned shadowMap() const;
  /// The light buffer (the ShadowfitLight block): what bindLookup() and the shadow passes bind,
  /// for an engine's own passes (a GPU caster cull, say).
  unsigned lightBuffer() const;
  /// For a display in a frame loop: copies this frame's layers aside on the GPU and returns the
  /// newest earlier copy the GPU has finished, a frame or two late, never waiting; empty until
  /// one has finished. Call after fit().
  std::optional<std::vector<LightLayer>> recentLayers();

 private:
  struct Impl;
  friend struct LightFitterAccess;  // the probes (light_fitter_probe.hpp) and the library's passes
  LightFitSettings settings_;
  std::unique_ptr<Impl> impl_;
};

/// The text of one of the library's GLSL files, e.g. "shadowfit/lookup.glsl" (throws
/// std::invalid_argument for another name); the same files are installed under share/shadowfit/glsl.
std::string glslSource(std::string_view path);
/// The names of all of them.
std::vector<std::string> glslFiles();

}  // namespace shadowfit
