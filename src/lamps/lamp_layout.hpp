// Where each lamp's shadow lives (GL-free): the lamps a frame shades (Scene::lights' spot and point
// lights), their screen coverage, and the two peer layouts engines ship for many shadowed local
// lights: `per-light` (every lamp its own maps of a fixed size, a cube's six faces for a point
// light) and `atlas` (one square atlas whose slots are handed out by Godot 4's quadrant rule).
// A slot is one view: a spot's frustum over its range, or one cube face of a point light.
#pragma once

#include <shadowfit/lamp_shadow_settings.hpp>
#include <shadowfit/light.hpp>

#include <glm/glm.hpp>

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <string>
#include <vector>

namespace shadowfit {

// The lamps a frame shades and shadows at most (the camera pass loops over them per pixel; the
// metrics keep one bit per lamp in two 32-bit words).
inline constexpr int kMaxShadedLamps = SHADOWFIT_MAX_SHADOWED_LAMPS;


struct LampSlot {
  int lamp = 0;   // index into the shaded lamps
  int face = 0;   // a point light's cube face (0..5: +x, -x, +y, -y, +z, -z); 0 for a spot
  int layer = 0;  // the texture layer
  int x = 0, y = 0, size = 0;  // the texels of the layer it holds
  // fit-atlas: the part of the face's whole view (lampFaceView) the slot holds, (lo.x, lo.y, hi.x,
  // hi.y) in its coordinates; the whole face (-1, -1, 1, 1) for the peers. The view widens the
  // sides on the face's edge by kLampSeamTexels (lampSlotView).
  glm::vec4 crop{-1.0f, -1.0f, 1.0f, 1.0f};
  int requested = 0;  // fit-atlas: the side the face asked for, before the atlas' room
};

struct LampLayout {
  int side = 0;    // every layer's side
  int layers = 0;  // per-light: one per face of every lamp (fixed memory); atlas: 1
  std::vector<LampSlot> slots;  // a lamp's faces consecutive, in face order
  // Both from the slots (finishFaceSlots): per lamp its first slot and per lamp and face its
  // slot, -1 for none (unshadowed there).
  std::vector<int> firstSlot;
  std::vector<std::array<int, 6>> faceSlots;
  std::vector<int> bestFit;     // atlas, per lamp: the quadrant its coverage asked for
  int inView = 0;               // lamps whose range reaches the view
  int unshadowedInView = 0;     // of those, lamps left without a slot (the atlas ran out)
  long long texels() const { return static_cast<long long>(side) * side * layers; }
};

// Fills layout.faceSlots from its slots.
void finishFaceSlots(LampLayout& layout, std::size_t lampCount);

// Scene::lights' spot and point lights, the first kMaxShadedLamps of them (directional entries
// are not lamps: the sun's own machinery serves a directional light).
std::vector<Light> shadedLamps(std::span<const Light> lights);
// 1 for a spot, 6 for a point light.
int lampFaceCount(const Light& lamp);
// A lamp's reach: its range, or for an unbounded lamp (range 0) the farthest corner of `wsBounds`.
float lampReach(const Light& lamp, const glm::vec3& wsBoundsMin, const glm::vec3& wsBoundsMax);

// Godot's coverage: 0 when the sphere of `reach` around the lamp lies outside the camera's
// frustum, else the larger side of its screen rectangle (clamped to the screen) over the screen's,
// in (0, 1]; 1 when the camera is inside the sphere.
float lampScreenCoverage(const glm::vec3& wsPosition, float reach, const glm::mat4& clipFromWorld);

// Every lamp with coverage > 0 its faces at `resolution`, each on its own layer (layer = the
// lamp's first face over all lamps, in order).
LampLayout perLightLayout(std::span<const Light> lamps, std::span<const float> coverage, int resolution);
// Godot's quadrant rule on an atlas of `side`, at Godot 3's split: four quadrants split 1, 4, 16
// and 64 ways (slots of side/2, /4, /8, /16; Godot 4 ships 4, 4, 16, 64 with a point light's two
// paraboloid halves in two slots: not modelled, docs/design/lamps.md); lamps by coverage, largest first, each asks for the smallest slot at
// least coverage x side/2 and takes its faces (all six of a point light's in one quadrant) there,
// or in the next smaller quadrant with room, or else the next larger; a lamp that finds none
// stays unshadowed and is counted. With `previous` (the last frame's layout of the same lamps and
// side), a lamp whose best fit did not change keeps its cells, as Godot keeps a light's slot
// while its size holds, so that cached slots keep hitting.
LampLayout quadrantAtlasLayout(std::span<const Light> lamps, std::span<const float> coverage, int side,
                               const LampLayout* previous = nullptr);
LampLayout lampLayout(const LampShadowSettings& settings, std::span<const Light> lamps, std::span<const float> coverage,
                      const LampLayout* previous = nullptr);

// The slot's view: the face's whole view (lampFaceView: a spot's frustum over its outer cone, or
// the cube face, from near = reach x kLampNearOverReach to the reach; depth 0..1) cropped to
// slot.crop, its sides on the face's edge widened by kLampSeamTexels of the slot (the peers' whole
// face: past 90 degrees on every side), so that lookups near a cube's edge find their footprint.
inline constexpr float kLampSeamTexels = 1.5f;
inline constexpr float kLampNearOverReach = 1.0f / 500.0f;
struct LampView {
  glm::mat4 clipFromWorld{1.0f};
  float texelPerDistance = 0.0f;  // a texel's world size at view depth 1 (2 tan(fov / 2) / size)
};
LampView lampSlotView(const Light& lamp, const LampSlot& slot, float reach);
// Whether any of a face's view out to the reach can lie in the camera's view (`clipFromWorld`):
// false when the face's pyramid lies wholly behind one side of the camera's frustum or behind
// the eye. Conservative, on the CPU: fit-atlas draws no caster into a face that cannot be seen.
bool lampFaceMayBeSeen(const Light& lamp, int face, float reach, const glm::mat4& clipFromWorld);
// tan of a face's half-angle: 1 for a cube face, the spot's outer half-angle (capped at 85 degrees).
float lampFaceTanHalf(const Light& lamp);
// A face's whole view, unpadded (what fit-atlas's reduction measures in and its crops cut):
// the spot's outer cone or the 90-degree cube face, depth 0..1 from near to the reach.
glm::mat4 lampFaceView(const Light& lamp, int face, float reach);

}  // namespace shadowfit
