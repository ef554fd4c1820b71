/// @file
/// What a LightFitter serves, in two groups: what an engine sets (LightFitSettings: the light,
/// the technique, the set, the lookup's filter and bias, stabilisation, bindings) and, nested, the
/// switches that reproduce the thesis' tables and research variants (ResearchSettings), each
/// ignored unless its technique uses it. validate() holds every rule between the fields, once: the
/// constructor, the testbed's command line and its viewer all call it.
#pragma once

#include <shadowfit/gpu_contract.h>
#include <shadowfit/light.hpp>
#include <shadowfit/light_crop.hpp>
#include <shadowfit/partitions.hpp>
#include <shadowfit/shadow_filter.hpp>

#include <optional>
#include <string>

namespace shadowfit {

/// Which pixels the shadow map is fitted to (the technique).
enum class FitTechnique {
  SceneBounds,     ///< "basic": the thesis' Ch. 2 baseline, no reduction
  VisiblePixels,   ///< "fit-visible", thesis §3.1
  ShadowedPixels,  ///< "fit-shadowed", thesis §3.2: pixels clearly lit in S' are left out
  Cascades,        ///< "csm": stable cascades over the camera's depth range, no reduction
  /// "fit-counted", thesis §3.2's counting buffer: no S'; the visible pixels' light depths,
  /// scattered into a light-space grid, say which pixels have a caster the camera sees in front.
  CountedPixels,
  /// "lispsm": a peer, light-space perspective shadow maps (Wimmer et al. 2004, Filament's
  /// default; shadowfit/lispsm.hpp), for the sun: the scene fit warped toward the camera, no reduction.
  Lispsm,
};
/// The light's near/far planes (thesis §3.4).
enum class DepthRange {
  Scene,  ///< the scene fit's near/far
  Tight,  ///< the kept pixels' depth extent; casters in front are pancaked (GL_DEPTH_CLAMP)
};
/// The light depth stored in the map (thesis §3.3; matters for the spot light).
enum class LightDepth {
  Projective,  ///< the projection's z / w
  Linear,      ///< distance along the light's axis, uniform over [near, far] (gl_FragDepth)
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
/// measurement (docs/results/tables.md, "Shimmering").
enum class Stabilize {
  Off,   ///< the thesis' crop, recomputed freely every frame
  Snap,  ///< the crop's texel size on a ladder, its corner on whole texels (default)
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
/// When fit-shadowed draws S' (thesis §3.2).
enum class CoarsePass {
  Always,  ///< every frame
  /// Not while its keep test keeps nearly every visible pixel (indoors): from a measured keep
  /// share of 85% on, S' is drawn one frame in eight to measure it again and the reduction keeps
  /// every visible pixel the light reaches in the others, until a share under 75% (camera-depth
  /// reductions with lookups outside the map lit only; docs/design/indoors.md).
  Auto,
};

/// What fit-shadowed's keep test compares S' against (thesis §3.2; shaders/shadowfit/keep_pixel.glsl):
/// a pixel is kept when some S' texel of the 3 x 3 around it holds something in front of it.
enum class KeepPlane {
  /// In front of the receiver's plane continued under that texel (never behind the receiver), by
  /// one S' texel plus what the plane's estimate may be off (default): ground lit at a grazing
  /// angle is not kept for its own slope.
  Receiver,
  /// In front of the receiver's depth, by two S' texels: the thesis' test (a slope up to 45 degrees).
  Flat,
};
/// How fit-shadowed's keep test reads S' (thesis §3.2): a pixel is kept when some S' texel of
/// the 3 x 3 around it is in front of it (KeepPlane). Against the receiver's plane the minimum is
/// compared with the plane's lowest point over the nine texel centres.
enum class KeepTest {
  Neighbourhood,  ///< nine S' fetches per camera pixel
  MinMap,         ///< one: a pass at S' resolution first stores each texel's 3 x 3 minimum
};
/// Fit-shadowed lookups outside every layer. Lit is the default: the crop holds every pixel S'
/// did not call clearly lit (a 3x3 S' neighbourhood, KeepPlane), so a lookup outside
/// it is one S' itself calls lit; asking S' again changed no pixel in `shadowfit compare` over the
/// default scene's whole path (sun and spot, 1024^2 and 2048^2) and costs a texture and a sample.
enum class OutsideFit {
  Lit,        ///< outside every layer is lit
  CoarseMap,  ///< outside every layer asks S'
};
/// How a set of K > 1 layers splits the kept pixels (include/shadowfit/partitions.hpp): by view
/// depth (SDSM's partitions), into a grid of light-space tiles over their box, or per frame one of
/// the two: tiles when the depth partitions' rectangles together cover more than the kept box
/// (they overlap: depth slices are long bands across the light's view), else depth partitions
/// (shaders/shadowfit/fit.comp). Auto: Adaptive for fit-shadowed and fit-counted, Depth for
/// fit-visible, whose near ground needs the depth partitions' density (tiles raised its mismatch
/// on the default path from 0.137% to 0.170%). The values are the fit pass's SHADOWFIT_LAYOUT_*.
enum class PartitionLayout {
  Depth = SHADOWFIT_LAYOUT_DEPTH,              ///< SDSM's log split of the kept view-depth range
  LightTiles = SHADOWFIT_LAYOUT_LIGHT_TILES,   ///< a grid of light-space tiles over the kept box
  Adaptive = SHADOWFIT_LAYOUT_ADAPTIVE,        ///< per frame, tiles where the depth partitions overlap
  Auto = 3,                                    ///< Adaptive for the shadowed fits, Depth for fit-visible
};

/// Where the library's blocks, textures and images bind: its own dispatches use these, and
/// LightFitter::preprocess() (or glslDefines()) hands them to the engine's shaders. Defaults in
/// shadowfit/gpu_contract.h; change any that collide with the engine's.
struct GpuBindings {
  unsigned lightBlock = SHADOWFIT_DEFAULT_LIGHT_BINDING;            ///< uniform (readers) / storage (fit pass)
  unsigned boundsBlock = SHADOWFIT_DEFAULT_BOUNDS_BINDING;          ///< storage, the reduction's output
  unsigned inputUnit = SHADOWFIT_DEFAULT_INPUT_UNIT;                ///< texture: fit()'s input
  unsigned coarseDepthUnit = SHADOWFIT_DEFAULT_COARSE_DEPTH_UNIT;   ///< texture: S' raw, the keep test
  unsigned controlImageUnit = SHADOWFIT_DEFAULT_CONTROL_IMAGE_UNIT; ///< image: the library's compute writes
  /// The lookup's textures (shadowfit/lookup.glsl), bound by LightFitter::bindLookup().
  unsigned shadowMapUnit = SHADOWFIT_DEFAULT_SHADOW_MAP_UNIT;       ///< the set, with comparison
  unsigned shadowDepthUnit = SHADOWFIT_DEFAULT_SHADOW_DEPTH_UNIT;   ///< the set, raw (filters)
  unsigned shadowLinearUnit = SHADOWFIT_DEFAULT_SHADOW_LINEAR_UNIT; ///< the set, GL_LINEAR comparison (Castano)
  unsigned coarseMapUnit = SHADOWFIT_DEFAULT_COARSE_MAP_UNIT;       ///< S', with comparison (OutsideFit::CoarseMap)
  unsigned momentsUnit = SHADOWFIT_DEFAULT_MOMENTS_UNIT;            ///< the evsm filter's moments (and their blur's input)
  /// The lamps' (ShadowAtlas, shadowfit/lamps.glsl): storage blocks, textures, and the uniform
  /// locations of the engine's lamp caster programs.
  unsigned lampBlock = SHADOWFIT_DEFAULT_LAMP_BINDING;                        ///< storage: the lamps' records
  unsigned lampSlotBlock = SHADOWFIT_DEFAULT_LAMP_SLOT_BINDING;               ///< storage: the slots' views
  unsigned lampFaceViewsBlock = SHADOWFIT_DEFAULT_LAMP_FACE_VIEWS_BINDING;    ///< storage: fit-atlas's face views
  unsigned lampFaceBoundsBlock = SHADOWFIT_DEFAULT_LAMP_FACE_BOUNDS_BINDING;  ///< storage: fit-atlas's figures
  unsigned lampCountersBlock = SHADOWFIT_DEFAULT_LAMP_COUNTERS_BINDING;       ///< storage: fit-atlas's counters
  unsigned lampCoarseSlotBlock = SHADOWFIT_DEFAULT_LAMP_COARSE_SLOT_BINDING;  ///< storage: +shadowed's S' records
  unsigned lampMapUnit = SHADOWFIT_DEFAULT_LAMP_MAP_UNIT;                     ///< texture: the lamps' map
  unsigned lampCacheUnit = SHADOWFIT_DEFAULT_LAMP_CACHE_UNIT;                 ///< texture: the cache copy's source
  unsigned lampDepthUnit = SHADOWFIT_DEFAULT_LAMP_DEPTH_UNIT;                 ///< texture: the lamps' map, raw (filters)
  unsigned lampCasterSlotLocation = SHADOWFIT_DEFAULT_LAMP_CASTER_SLOT_LOCATION;      ///< int uniform
  unsigned lampCasterStaticLocation = SHADOWFIT_DEFAULT_LAMP_CASTER_STATIC_LOCATION;  ///< int uniform
};

/// The lookup's bias (shadowfit/lookup.glsl), in units of the fitted texel's world size at the
/// receiver, so it follows the fit: the receiver moves along its normal by normalOffset * (1 - N.L)
/// texels, then toward the light by constant + slope * tan(theta) texels.
struct ShadowBias {
  float constantTexels = 0.5f;      ///< toward the light, in fitted texels
  float slopeTexels = 1.0f;         ///< toward the light, in fitted texels per tan(theta)
  float normalOffsetTexels = 0.0f;  ///< along the normal, in fitted texels times (1 - N.L)
  /// Adaptive depth bias (Dou et al. 2014): the point filter too compares against the receiver's
  /// plane at the nearest texel's centre (the filters do so per texel already), and the plane
  /// replaces the slope term (slopeTexels is not applied). The sun, spot and point light's lookup.
  bool receiverPlane = false;
};

/// The thesis' reproduction switches and research variants. Each is ignored unless the technique
/// named with it is in use; the defaults are what measured best and what an engine wants.
struct ResearchSettings {
  /// Ignored unless the fit reduces the view (fit-visible, fit-shadowed). ControlTexture is the
  /// thesis' camera pass of light coordinates (§4.1): the engine then writes it with
  /// shadowfit/keep_pixel.glsl (see light_fitter_probe.hpp) and passes it to fit().
  ControlSource source = ControlSource::CameraDepth;
  /// Ignored unless the fit reduces the view. Cpu is Table 4-1's stalling column (one layer).
  Reduction reduction = Reduction::GpuMultiGroup;
  KeepTest keepTest = KeepTest::MinMap;  ///< ignored unless fit-shadowed
  KeepPlane keepPlane = KeepPlane::Receiver;  ///< ignored unless fit-shadowed
  OutsideFit outside = OutsideFit::Lit;  ///< ignored unless fit-shadowed (sun and spot)
  CoarsePass coarsePass = CoarsePass::Always;  ///< ignored unless fit-shadowed
  /// Ignored unless fit-visible, fit-shadowed or fit-counted with partitions > 1 (sun and spot).
  PartitionLayout layout = PartitionLayout::Auto;
  /// Ignored unless fit-shadowed or fit-counted: S' (and the counting grid) is
  /// sqrt(partitions) * shadowResolution / coarseDivisor per side (per face for a point light).
  int coarseDivisor = 4;
  /// Ignored unless the fit reduces the view: texels kept around the kept pixels; at least the
  /// filter's footprint plus one is kept whatever this says.
  float paddingTexels = 2.0f;
};

/// Everything a LightFitter serves. An engine sets the first group; `research` reproduces the
/// thesis' tables.
struct LightFitSettings {
  /// The light: a point light's set is its six cube faces, each `partitions` layers (layer k is
  /// face k / partitions), served by basic (one layer a face), fit-visible and fit-shadowed.
  LightType light = LightType::Sun;
  FitTechnique technique = FitTechnique::SceneBounds;  ///< the fit
  int shadowResolution = 2048;  ///< texels per side of every layer of the set, a power of two 16..16384
  /// Layers of the shadow-map set, 1..SHADOWFIT_MAX_PARTITIONS (include/shadowfit/partitions.hpp):
  /// depth partitions for the fitted techniques, cascades for Cascades; SceneBounds has one. A
  /// point light's are per cube face, 1..SHADOWFIT_MAX_LAYERS_PER_FACE.
  int partitions = 1;
  ShadowFilter filter;  ///< the lookup's post-filter (thesis §4.3)
  /// The evsm filter's light-bleeding reduction in [0, 1): the factor's bottom share cut to 0 and
  /// the rest stretched (less light leaks where casters overlap, penumbrae darken); ignored unless evsm.
  float evsmBleed = 0.2f;
  ShadowBias bias;      ///< the lookup's bias
  Stabilize stabilize = Stabilize::Snap;      ///< fitted crops: snapped to a stable grid, or free (not under `warp`)
  /// Ignored unless fit-visible or fit-shadowed of the sun with one layer (warpsFit()): the fit
  /// inside LiSPSM's warp (include/shadowfit/lispsm.hpp). The reduction, S' and the crop work in
  /// the warped map; its crop is not snapped (the warp follows the camera). docs/design/lispsm.md, "The fit
  /// inside the warp".
  bool warp = false;
  DepthRange depthRange = DepthRange::Scene;  ///< near/far of the crop
  LightDepth lightDepth = LightDepth::Projective;  ///< depth stored in the map
  /// The blend band between layers, a fraction of a layer's half width (0: off): near a layer's
  /// edge the lookup mixes in the next finest layer that holds the receiver, hiding the seam.
  float layerBlend = 0.0f;
  float splitLambda = 0.5f;  ///< Cascades: the practical split's blend of log and uniform
  GpuBindings bindings;      ///< where the blocks, textures and images bind
  ResearchSettings research;  ///< the thesis' reproduction switches (each "ignored unless ...")

  /// Layers of the set: six faces of `partitions` for a point light, else `partitions`.
  int layerCount() const { return light == LightType::Point ? 6 * partitions : partitions; }
};

/// A setting validate() refuses: the field (as spelled in the struct, e.g. "partitions" or
/// "research.reduction") and why.
struct SettingsProblem {
  std::string field;    ///< the field, e.g. "partitions" or "research.reduction"
  std::string message;  ///< why it is refused
};
/// The first rule `settings` breaks, or nullopt. The rules: the resolution, divisor and padding in
/// range; partitions 1..SHADOWFIT_MAX_PARTITIONS and one for basic; a point light serves basic,
/// fit-visible and fit-shadowed from the camera depth on the GPU, lit outside its faces, with
/// 1..SHADOWFIT_MAX_LAYERS_PER_FACE partitions per face (basic one); the warp serves fit-visible and
/// fit-shadowed of the sun with one layer; fit-counted reduces the camera depth; the CPU reduction serves one layer;
/// bias, blend and lambda finite and in range.
std::optional<SettingsProblem> findProblem(const LightFitSettings& settings);
/// Throws std::invalid_argument("LightFitSettings::FIELD: MESSAGE") for findProblem()'s problem.
void validate(const LightFitSettings& settings);

/// Whether the fit reduces the camera's view (fit-visible, fit-shadowed, fit-counted); basic and
/// cascades set their crops from the CPU.
bool analysesView(const LightFitSettings& settings);
/// Whether the fit works inside LiSPSM's warp: `warp` with fit-visible or fit-shadowed of the sun
/// and one layer (a set of warped layers measured worse).
bool warpsFit(const LightFitSettings& settings);
/// Whether the map is LiSPSM's warped one: lispsm, or the fit inside the warp (warpsFit()).
bool warpsMap(const LightFitSettings& settings);
/// Whether the keep test leaves out pixels with nothing in front (fit-shadowed, fit-counted).
bool keepsShadowedOnly(const LightFitSettings& settings);
/// Whether the technique draws S' before fit() (fit-shadowed).
bool needsCoarsePass(const LightFitSettings& settings);
/// research.layout with Auto resolved for the technique (Depth for a point light's faces).
PartitionLayout resolvedLayout(const LightFitSettings& settings);
/// The crop's settings: the padding is at least the filter's footprint plus one texel.
CropSettings cropSettings(const LightFitSettings& settings);

/// "basic", "fit-visible", "fit-shadowed", "csm" or "fit-counted" (the other names:
/// include/shadowfit/names.hpp).
const char* toString(FitTechnique technique);

}  // namespace shadowfit
