/// @file
/// The thesis' light frustum adjustment for an engine's own OpenGL 4.5 renderer (thesis Ch. 3-4):
/// from the camera's view of the scene, fit the shadow map to the visible (or visible and shadowed)
/// pixels, on the GPU, every frame, with nothing read back in the frame loop.
///
/// A fitter serves a shadow-map set of settings.partitions layers (one GL_TEXTURE_2D_ARRAY of K
/// layers of res^2, which the engine owns; K = 1 is the thesis' single map): every layer has its
/// own crop T in the light buffer (include/shadowfit/partitions.hpp says how the view is split).
/// A point light's set is its six cube faces (LightFitSettings::cubeFaces; layer k is face k).
///
/// Per frame (README, "Using the library in an engine"):
///   fitter.beginFrame(fitToSceneBounds(light, sceneBounds, res), cameraClipFromWorld);
///   if (fitter.needsCoarsePass()) {            // fit-shadowed: S', the scene fit, coarser
///     bind fitter.coarseFramebuffer(), viewport coarseResolution()^2, clear depth,
///     bind fitter.coarseLightBuffer() as GL_UNIFORM_BUFFER at bindings().lightBlock, draw the casters;
///     (a point light, cubeFaces: six times, face k with viewport coarseResolution()^2 at column
///     k % 3, row k / 3 of coarseSize(), the casters drawn as for layer k of the shadow pass)
///   }
///   fitter.fit(cameraDepthTexture, width, height);  // reduce + crop, on the GPU
///   shadow pass, for each layer k: bind fitter.lightBuffer() as GL_UNIFORM_BUFFER at
///     bindings().lightBlock, draw casters into layer k with gl_Position = shadowfitCasterClip(
///     wsPosition, k, depth) and shadowfitWriteCasterDepth(depth) (glEnable(GL_DEPTH_CLAMP) for
///     tight depth); a layer the fit switched off has a crop that throws every caster off the map;
///   shading: the same buffer, the set on bindings().shadowMapUnit (and the units the filter
///     needs), and shadowfitVisibility() from shadowfit/lookup.glsl.
/// The engine's shaders start with `#version 450`, then glslDefines(), then `#include` the library's
/// GLSL (installed under share/shadowfit/glsl, or the text from glslSource()).
#pragma once

#include <shadowfit/gpu_contract.h>
#include <shadowfit/light_crop.hpp>
#include <shadowfit/light_fit.hpp>
#include <shadowfit/partitions.hpp>
#include <shadowfit/shadow_filter.hpp>

#include <glm/glm.hpp>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadowfit {

/// Which pixels the shadow map is fitted to (the technique).
enum class FitTechnique {
  SceneBounds,     ///< "basic": the thesis' Ch. 2 baseline, no reduction
  VisiblePixels,   ///< "fit-visible", thesis §3.1
  ShadowedPixels,  ///< "fit-shadowed", thesis §3.2: pixels clearly lit in S' are left out
  Cascades,        ///< "csm": stable cascades over the camera's depth range, no reduction
  /// "fit-counted", thesis §3.2's counting buffer: no S'; the visible pixels' light depths,
  /// scattered into a light-space grid, say which pixels have a caster the camera sees in front.
  /// Needs ControlSource::CameraDepth.
  CountedPixels,
};
/// Where the reduction reads the camera's pixels from (thesis §4.1).
enum class ControlSource {
  ControlTexture,  ///< the thesis' control texture of light coordinates, written by a camera pass
  CameraDepth,     ///< positions reconstructed from the camera depth inside the reduction
};
/// How the bounding box of the kept pixels is reduced (thesis §4.2, Table 4-1).
enum class Reduction {
  GpuMultiGroup,   ///< many pixels per invocation, shared-memory combine, one atomic per group
  GpuSingleGroup,  ///< the thesis' single 1024-thread group (§4.2)
  Cpu,             ///< read back, min/max on the CPU, upload (Table 4-1's CPU column): stalls
};
/// The light's near/far planes (thesis §3.4).
enum class DepthRange {
  Scene,  ///< the scene fit's near/far
  Tight,  ///< the kept pixels' depth extent; casters in front are pancaked (GL_DEPTH_CLAMP)
};
/// How a set of K > 1 layers splits the kept pixels (include/shadowfit/partitions.hpp): by view
/// depth (SDSM's partitions), into a grid of light-space tiles over their box, or per frame one of
/// the two: tiles when the depth partitions' rectangles together cover more than the kept box
/// (they overlap: depth slices are long bands across the light's view), else depth partitions
/// (shaders/shadowfit/fit.comp). Auto: Adaptive for fit-shadowed, Depth for
/// fit-visible, whose near ground needs the depth partitions' density (tiles raised its mismatch
/// on the default path from 0.137% to 0.170%). Depth, LightTiles and Adaptive are the fit pass's
/// values.
enum class PartitionLayout {
  Depth = 0,       ///< SDSM's log split of the kept view-depth range
  LightTiles = 1,  ///< a grid of light-space tiles over the kept box
  Adaptive = 2,    ///< per frame, tiles where the depth partitions overlap
  Auto = 3,        ///< Adaptive for fit-shadowed, Depth for fit-visible
};
/// The light depth stored in the map (thesis §3.3; matters for the spot light).
enum class LightDepth {
  Projective,  ///< the projection's z / w
  Linear,      ///< distance along the light's axis, uniform over [near, far] (gl_FragDepth)
};
/// Fit-shadowed lookups outside the crop. Lit is the default: the crop holds every pixel S' did
/// not call clearly lit (a 3x3 S' neighbourhood with a 2-texel tolerance), so a lookup outside it
/// is one S' itself calls lit; asking S' again changed no pixel in `shadowfit compare` over the
/// default scene's whole path (sun and spot, 1024^2 and 2048^2) and costs a texture and a sample.
/// How fit-shadowed's keep test reads S' (thesis §3.2): a pixel is kept when some S' texel of
/// the 3 x 3 around it is in front of it by more than a 2-texel tolerance.
enum class KeepTest {
  Neighbourhood,  ///< nine S' fetches per camera pixel
  MinMap,         ///< one: a pass at S' resolution first stores each texel's 3 x 3 minimum
};
/// Fit-shadowed lookups outside the crop (see the comment above OutsideFit).
enum class OutsideFit {
  Lit,        ///< outside every layer is lit
  CoarseMap,  ///< outside every layer asks S'
};

/// Whether a fitted crop may move freely between frames (shaders/shadowfit/fit.comp). A crop
/// recomputed every frame slides and rescales the texel grid under the scene, so shadow edges
/// crawl while the camera moves. Snap quantises each axis of the crop's texel size to a ladder of
/// steps of 2^(1/16) (in world units for the sun, in the projection's NDC for the spot), with
/// hysteresis (it coarsens at once, refines only when two steps finer fit), and puts the crop's
/// corner on a whole texel of that grid, counted from a fixed origin: between two frames the grid
/// stays put or jumps by whole texels. Cascades are snapped their own way (partitions.hpp) and
/// the scene fit does not follow the camera: neither is affected. An axis whose snapped texel
/// would be no finer than the scene fit's takes the scene fit. Snap is the default, chosen by
/// measurement (README, "Shimmering").
enum class Stabilize {
  Off,   ///< the thesis' crop, recomputed freely every frame
  Snap,  ///< the crop's texel size on a ladder, its corner on whole texels (default)
};

/// Where the library's blocks, textures and images bind: its own dispatches use these, and
/// LightFitter::glslDefines() hands them to the engine's shaders. Defaults in
/// shadowfit/gpu_contract.h; change any that collide with the engine's.
struct GpuBindings {
  unsigned lightBlock = SHADOWFIT_DEFAULT_LIGHT_BINDING;            ///< uniform (readers) / storage (fit pass)
  unsigned boundsBlock = SHADOWFIT_DEFAULT_BOUNDS_BINDING;          ///< storage, the reduction's output
  unsigned inputUnit = SHADOWFIT_DEFAULT_INPUT_UNIT;                ///< texture: fit()'s input
  unsigned coarseDepthUnit = SHADOWFIT_DEFAULT_COARSE_DEPTH_UNIT;   ///< texture: S' raw, the keep test
  unsigned controlImageUnit = SHADOWFIT_DEFAULT_CONTROL_IMAGE_UNIT; ///< image: setKeepReconstructedControl
  /// The lookup's textures (shadowfit/lookup.glsl), bound by the engine.
  unsigned shadowMapUnit = SHADOWFIT_DEFAULT_SHADOW_MAP_UNIT;       ///< the set, with comparison
  unsigned shadowDepthUnit = SHADOWFIT_DEFAULT_SHADOW_DEPTH_UNIT;   ///< the set, raw (filters)
  unsigned shadowLinearUnit = SHADOWFIT_DEFAULT_SHADOW_LINEAR_UNIT; ///< the set, GL_LINEAR comparison (Castano)
  unsigned coarseMapUnit = SHADOWFIT_DEFAULT_COARSE_MAP_UNIT;       ///< S', with comparison (OutsideFit::CoarseMap)
};

/// The lookup's bias (shadowfit/lookup.glsl), in units of the fitted texel's world size at the
/// receiver, so it follows the fit: the receiver moves along its normal by normalOffset * (1 - N.L)
/// texels, then toward the light by constant + slope * tan(theta) texels.
struct ShadowBias {
  float constantTexels = 0.5f;      ///< toward the light, in fitted texels
  float slopeTexels = 1.0f;         ///< toward the light, in fitted texels per tan(theta)
  float normalOffsetTexels = 0.0f;  ///< along the normal, in fitted texels times (1 - N.L)
};

/// Everything a LightFitter serves: the technique, the set, the lookup and the bindings.
struct LightFitSettings {
  FitTechnique technique = FitTechnique::SceneBounds;  ///< the fit
  ControlSource source = ControlSource::CameraDepth;   ///< what fit() reads
  Reduction reduction = Reduction::GpuMultiGroup;      ///< how it reduces
  DepthRange depthRange = DepthRange::Scene;           ///< near/far of the crop
  LightDepth lightDepth = LightDepth::Projective;      ///< depth stored in the map
  OutsideFit outside = OutsideFit::Lit;                ///< fit-shadowed lookups outside every layer
  KeepTest keepTest = KeepTest::MinMap;                ///< fit-shadowed: how the keep test reads S'
  Stabilize stabilize = Stabilize::Snap;               ///< fitted crops: snapped to a stable grid, or free
  int shadowResolution = 2048;  ///< texels per side of every layer of the set (the one owner)
  int coarseDivisor = 4;        ///< S' is sqrt(partitions) * shadowResolution / coarseDivisor per side
  /// Texels kept around the kept pixels: at least the filter's footprint plus one.
  float paddingTexels = 2.0f;
  ShadowFilter filter;          ///< the lookup's post-filter (thesis §4.3)
  ShadowBias bias;              ///< the lookup's bias
  /// The blend band between layers, a fraction of a layer's half width (0: off): near a layer's
  /// edge the lookup mixes in the next finest layer that holds the receiver, hiding the seam.
  float layerBlend = 0.0f;
  GpuBindings bindings;  ///< where the blocks, textures and images bind
  /// Layers of the shadow-map set, 1..kMaxLayers (include/shadowfit/partitions.hpp): depth
  /// partitions for the fitted techniques, cascades for Cascades; SceneBounds has one.
  int partitions = 1;
  /// The set is a point light's six cube faces (LightType::Point; the scene fit from
  /// fitToSceneBounds): partitions is 6 and layer k is face k; SceneBounds, VisiblePixels and
  /// ShadowedPixels serve it, from the camera depth on the GPU, with OutsideFit::Lit; S' is then
  /// an atlas of six faces (coarseSize()).
  bool cubeFaces = false;
  float splitLambda = 0.5f;  ///< Cascades: the practical split's blend of log and uniform
  PartitionLayout layout = PartitionLayout::Auto;  ///< fit-visible / fit-shadowed with partitions > 1
};

/// One layer of the set as the fit left it (read back for tests and tools).
struct LightLayer {
  LightCrop crop;          ///< its crop T
  bool used = true;        ///< false: no kept pixel fell in this partition; it draws nothing
  LightBounds bounds;      ///< the reduced box of its kept pixels
  float farSplit = 0.0f;   ///< depth partitions and cascades: the far end of its slice, in view depth
};

/// "basic", "fit-visible", "fit-shadowed", "csm" or "fit-counted" (the other names:
/// include/shadowfit/names.hpp).
const char* toString(FitTechnique technique);

/// The fit on the GPU for one light and one shadow-map set (see the file's description).
class LightFitter {
 public:
  /// Needs a current OpenGL 4.5 context; compiles what the settings need. Throws
  /// std::invalid_argument for settings it cannot serve (partitions outside 1..kMaxLayers, or
  /// more than one with SceneBounds or the CPU reduction).
  explicit LightFitter(const LightFitSettings& settings);
  ~LightFitter();
  LightFitter(const LightFitter&) = delete;
  LightFitter& operator=(const LightFitter&) = delete;

  /// Uploads the scene fit and resets the crop to identity (what SceneBounds keeps).
  void beginFrame(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld);
  /// Whether the engine must draw S' (fit-shadowed) before fit().
  bool needsCoarsePass() const { return settings_.technique == FitTechnique::ShadowedPixels; }
  /// Whether the keep test leaves out pixels with nothing in front (fit-shadowed, fit-counted).
  bool keepsShadowedOnly() const {
    return settings_.technique == FitTechnique::ShadowedPixels || settings_.technique == FitTechnique::CountedPixels;
  }
  /// Whether fit() reduces anything: false for SceneBounds and Cascades (crops set in beginFrame).
  bool analysesView() const {
    return settings_.technique == FitTechnique::VisiblePixels || keepsShadowedOnly();
  }
  /// Reduces `input` (settings().source says which) and writes the crop into lightBuffer().
  /// Does nothing unless analysesView(). For CameraDepth, `input` is a GL_TEXTURE_2D depth texture
  /// of the camera whose clip-from-world was given to beginFrame(); depth 1 is sky.
  /// GL state: it dispatches compute work, issues the memory barriers its readers need
  /// (storage, uniform and buffer-update), and leaves every binding as it found it: the current
  /// program, the uniform and storage buffers at bindings().lightBlock / boundsBlock (indexed and
  /// generic), the 2D texture and sampler on inputUnit and coarseDepthUnit, and the image on
  /// controlImageUnit. beginFrame() and the read* functions use direct state access only.
  void fit(unsigned input, int width, int height);
  /// Runs only the fit pass on bounds computed elsewhere (an engine's own reduction, or tests);
  /// restores the GL state as fit() does.
  void fitBounds(const LightBounds& bounds);
  /// Binds what a control pass (shadowfit/keep_pixel.glsl) needs when an engine writes the control
  /// texture itself: the light buffer at bindings().lightBlock and, for fit-shadowed, S' raw (or,
  /// with KeepTest::MinMap, its 3 x 3 minimum, computed here once per frame after S' is drawn) on
  /// coarseDepthUnit. Those bindings stay: that is its purpose (the min pass also leaves its
  /// program and image unit bound).
  void bindKeepTest() const;

  /// The light buffer (ShadowfitLight): bind it at bindings().lightBlock for the shadow pass and
  /// the lookups.
  unsigned lightBuffer() const;
  /// The light buffer's size in bytes (both light buffers have it), e.g. to copy it aside.
  static std::size_t lightBufferSize();
  /// S''s light buffer: the scene fit, uncropped, for the coarse pass.
  unsigned coarseLightBuffer() const;
  /// S''s depth-only framebuffer (fit-shadowed; 0 otherwise).
  unsigned coarseFramebuffer() const;
  /// S''s depth texture (GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, coarseSize()): for a point light
  /// an atlas of its six faces, 3 across and 2 down (face k at column k % 3, row k / 3).
  unsigned coarseMap() const;
  /// S''s side in texels (per face for a point light; also fit-counted's grid's).
  int coarseResolution() const;
  /// S''s size in texels: coarseResolution() square, or 3 x 2 faces of it for a point light.
  glm::ivec2 coarseSize() const;
  /// fit-counted: how many grid cells a pair cell's nearest depth reaches (coarseResolution() / 32,
  /// a square of that radius: the camera sees about half of each caster's light-space footprint).
  int casterSpreadCells() const;
  /// fit-counted: the side of its keep-test map, one texel per block of 4 x 4 grid cells.
  int spreadBlocks() const;
  /// S' texel size over the fitted map's scene-fit texel size (the light buffer carries it).
  float coarseTexelScale() const;
  /// The reduction's storage buffer (ShadowfitBounds).
  unsigned boundsBuffer() const;
  /// The settings it was made with.
  const LightFitSettings& settings() const { return settings_; }
  /// settings().bindings.
  const GpuBindings& bindings() const { return settings_.bindings; }
  /// The padding is at least the filter's footprint plus one texel.
  CropSettings cropSettings() const;

  /// Layers of the set (settings().partitions).
  int layerCount() const { return settings_.partitions; }
  /// settings().layout with Auto resolved for the technique.
  PartitionLayout layout() const;
  /// The reduction's result read back (tests and tools only: they wait for the GPU).
  LightBounds readBounds(int layer = 0) const;
  /// Sets of K > 1: the box of every kept pixel.
  LightBounds readKeptBounds() const;
  /// Sets of K > 1: the kept pixels' view-depth range, in min.x and max.x.
  LightBounds readDepthRange() const;
  /// The box of light-space tile `tile` (sets of K > 1 with tiles).
  LightBounds readTileBounds(int tile) const;
  /// Whether this frame's layers are the light-space tiles (else the depth partitions).
  bool readUsesTiles() const;
  /// The crop of one layer.
  LightCrop readCrop(int layer = 0) const;
  /// Every layer of the set.
  std::vector<LightLayer> readLayers() const;
  /// For a display in a frame loop (the viewer's): copies this frame's layers aside on the GPU and
  /// returns the newest earlier copy the GPU has finished, a frame or two late, never waiting;
  /// empty until one has finished. Call after fit().
  std::optional<std::vector<LightLayer>> recentLayers();
  /// CameraDepth source only: the per-pixel control texels the reduction computed in its last
  /// fit(), as an RGBA32F texture (xyz coordinates, w the view depth if kept, else 0; as
  /// control.frag writes). Requires setKeepReconstructedControl(true).
  unsigned reconstructedControl() const;
  /// fit-counted: the caster grid of the last fit() (GL_R32UI, 2 coarseResolution() x
  /// coarseResolution()): per cell the float bits of the nearest light depth of the visible pixels
  /// in it (left half; 0xFFFFFFFF where none) and of the farthest (right half; 0 where none); 0
  /// for the other techniques.
  unsigned casterGrid() const;
  /// Keep (or stop keeping) reconstructedControl() in fit().
  void setKeepReconstructedControl(bool keep);

  /// The `#define` lines an engine's shaders put after `#version`, before including the library's
  /// GLSL: the filter (SHADOWFIT_FILTER_*), linear light depth (SHADOWFIT_LINEAR_DEPTH), the keep
  /// test's S' (SHADOWFIT_FIT_SHADOWED, SHADOWFIT_KEEP_MIN_MAP), the S' fallback of OutsideFit::CoarseMap
  /// (SHADOWFIT_OUTSIDE_COARSE_MAP) and every binding (SHADOWFIT_*_BINDING, SHADOWFIT_*_UNIT).
  std::string glslDefines() const;

  /// The text of one of the library's GLSL files, e.g. "shadowfit/lookup.glsl" (throws
  /// std::invalid_argument for another name), for an engine's own `#include` handling; the same
  /// files are installed under share/shadowfit/glsl.
  static std::string glslSource(const std::string& path);
  /// The names of all of them.
  static std::vector<std::string> glslFiles();

 private:
  void runFitPass();  ///< bounds buffer -> crop in the light buffer (fit.comp)
  void scatterCasterGrid(unsigned input, int width, int height);  ///< fit-counted (caster_grid.comp)
  void createKeepMaps();  ///< the keep test's min map and fit-counted's grid (constructor)
  bool usesKeepMinMap() const;  ///< the keep test reads a one-fetch map (min-map S', or fit-counted)
  std::string keepTestDefines() const;  ///< SHADOWFIT_FIT_SHADOWED, SHADOWFIT_KEEP_MIN_MAP as they apply

  struct Impl;
  LightFitSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shadowfit
