#include "lamps/lamp_layout.hpp"

#include <shadowfit/light_fit.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

namespace shadowfit {
namespace {

bool powerOfTwo(int v) { return v > 0 && (v & (v - 1)) == 0; }

glm::vec4 row(const glm::mat4& m, int i) { return {m[0][i], m[1][i], m[2][i], m[3][i]}; }

// The sphere lies wholly outside one of the frustum's planes (clip space z in [0, w]).
bool sphereOutsideFrustum(const glm::vec3& c, float r, const glm::mat4& clipFromWorld) {
  const glm::vec4 x = row(clipFromWorld, 0), y = row(clipFromWorld, 1), z = row(clipFromWorld, 2), w = row(clipFromWorld, 3);
  for (const glm::vec4& plane : {w + x, w - x, w + y, w - y, z, w - z}) {
    const float length = glm::length(glm::vec3(plane));
    if (length > 0.0f && glm::dot(glm::vec3(plane), c) + plane.w < -r * length) return true;
  }
  return false;
}

// Godot's atlas: quadrant q (0..3) split kQuadrantSplits[q] ways, at (0, 0), (h, 0), (0, h), (h, h).
constexpr std::array<int, 4> kQuadrantSplits = {1, 4, 16, 64};

}  // namespace

const char* toString(LampShadowRule rule) {
  switch (rule) {
    case LampShadowRule::None: return "none";
    case LampShadowRule::PerLight: return "per-light";
    case LampShadowRule::QuadrantAtlas: return "atlas";
    case LampShadowRule::FitAtlas: return "fit-atlas";
  }
  return "?";
}

namespace {

constexpr const char* kLampFlags = "+cache, +nocache, +cull, +nocull; fit-atlas also +split, +shadowed, +still";

// A lamp entry refused: "'ENTRY': WHY".
std::invalid_argument refusal(const std::string& entry, const std::string& why) {
  return std::invalid_argument("'" + entry + "': " + why);
}

struct LampFlags {
  std::optional<bool> cache, cull;
  bool split = false, shadowed = false, still = false;
  int count = 0;
};

// The flags after the rule (removed from `text`), each once, never both of a pair; throws the reason.
LampFlags takeLampFlags(std::string_view& text, const std::string& entry) {
  LampFlags f;
  std::set<std::string_view> seen;
  for (std::size_t plus = text.rfind('+'); plus != std::string_view::npos; plus = text.rfind('+')) {
    const std::string_view option = text.substr(plus + 1);
    const std::string flag = std::string("+").append(option);  // appended: GCC 12 warns, wrongly, on "+" + string
    if (!seen.insert(option).second) throw refusal(entry, flag + " is given twice");
    std::optional<bool>* pair = option == "cache" || option == "nocache" ? &f.cache : option == "cull" || option == "nocull" ? &f.cull : nullptr;
    if (pair != nullptr) {
      if (pair->has_value()) throw refusal(entry, flag + " contradicts +" + (option.substr(0, 2) == "no" ? std::string(option.substr(2)) : std::string("no").append(option)));
      *pair = option.substr(0, 2) != "no";
    } else if (option == "split") f.split = true;
    else if (option == "shadowed") f.shadowed = true;
    else if (option == "still") f.still = true;
    else throw refusal(entry, "unknown flag '" + flag + "' (the lamps' flags: " + kLampFlags + ")");
    ++f.count;
    text.remove_suffix(text.size() - plus);
  }
  return f;
}

}  // namespace

bool namesLampRule(std::string_view entry) {
  const std::string_view head = entry.substr(0, entry.find_first_of("@+/"));
  return head == "per-light" || head == "atlas" || head == "fit-atlas" || head == "none";
}

std::optional<LampShadowSettings> parseLampShadows(std::string_view text) {
  if (!namesLampRule(text)) return std::nullopt;
  const std::string_view head = text.substr(0, text.find_first_of("@+/"));
  const std::string entry(text);
  const LampFlags flags = takeLampFlags(text, entry);
  std::optional<ShadowFilter> filter;
  if (const std::size_t slash = text.find('/'); slash != std::string_view::npos) {
    filter = ShadowFilter::parse(std::string(text.substr(slash + 1)));
    if (!filter) throw refusal(entry, "unknown filter '" + std::string(text.substr(slash + 1)) + "'");
    text = text.substr(0, slash);
  }
  if (text == "none") {
    if (filter) throw refusal(entry, "none shadows nothing and takes no /FILTER");
    if (flags.count > 0) throw refusal(entry, "none shadows nothing and takes no flags");
    LampShadowSettings none;
    none.rule = LampShadowRule::None;
    none.resolution = 0;
    none.cache = none.cullByReach = false;
    return none;
  }
  const std::size_t at = text.find('@');
  const std::string side = std::string(head) + (head == "per-light" ? "@RES" : "@SIDE");
  const std::string_view size = at == std::string_view::npos ? std::string_view() : text.substr(at + 1);
  if (text.substr(0, at) != head || size.empty() || size.size() > 5 || size.find_first_not_of("0123456789") != std::string_view::npos)
    throw refusal(entry, side + " takes a power of two in 64..16384");
  LampShadowSettings s;
  s.rule = head == "per-light" ? LampShadowRule::PerLight : head == "atlas" ? LampShadowRule::QuadrantAtlas : LampShadowRule::FitAtlas;
  s.resolution = std::stoi(std::string(size));
  s.cullByReach = flags.cull.value_or(true);
  s.splitReduction = flags.split;
  s.keepShadowed = flags.shadowed;
  s.cache = flags.cache.value_or(false);  // every rule uncached unless +cache
  s.holdStill = flags.still || (s.rule == LampShadowRule::FitAtlas && s.cache);
  s.filter = filter.value_or(kDefaultLampFilter);
  if (const std::optional<SettingsProblem> problem = findProblem(s)) throw refusal(entry, problem->message);
  if (flags.still && s.rule == LampShadowRule::FitAtlas && s.cache) throw refusal(entry, "+still is what +cache implies for fit-atlas; drop it");
  return s;
}

std::string toString(const LampShadowSettings& s) {
  if (s.rule == LampShadowRule::None) return "none";
  const std::string cache = s.cache ? "+cache" : "";
  const std::string filter = s.filter.name() == kDefaultLampFilter.name() ? "" : std::string("/").append(s.filter.name());
  return std::string(toString(s.rule)) + "@" + std::to_string(s.resolution) + filter + cache + (s.cullByReach ? "" : "+nocull") +
         (s.splitReduction ? "+split" : "") + (s.keepShadowed ? "+shadowed" : "") + (s.holdStill && !s.cache ? "+still" : "");
}

std::optional<SettingsProblem> findProblem(const LampShadowSettings& s) {
  const auto problem = [](const char* field, std::string message) { return SettingsProblem{field, std::move(message)}; };
  if (s.rule == LampShadowRule::None) return std::nullopt;
  if (!powerOfTwo(s.resolution) || s.resolution < 64 || s.resolution > 16384)
    return problem("resolution", std::string(s.rule == LampShadowRule::PerLight ? "per-light map side" : "atlas side") +
                                     " must be a power of two in 64..16384, got " + std::to_string(s.resolution));
  const std::string rule = toString(s.rule);
  if (s.splitReduction && s.rule != LampShadowRule::FitAtlas) return problem("splitReduction", "+split splits fit-atlas's reduction; " + rule + " has none");
  if (s.holdStill && s.rule != LampShadowRule::FitAtlas) return problem("holdStill", "+still holds fit-atlas's slots still; " + rule + "'s are");
  if (s.keepShadowed && s.rule != LampShadowRule::FitAtlas) return problem("keepShadowed", "+shadowed is fit-atlas's keep test; " + rule + " fits nothing");
  if (s.filter.kind == ShadowFilter::Kind::Pcss || s.filter.kind == ShadowFilter::Kind::Evsm)
    return problem("filter", "the lamps' lookup filters with point, bilinear, pcf, gauss or castano; " + s.filter.name() +
                                 " serves the sun's LightFitter");
  if (!std::isfinite(s.bias.constantTexels) || !std::isfinite(s.bias.slopeTexels) || !std::isfinite(s.bias.normalOffsetTexels))
    return problem("bias", "every bias must be a finite number of texels");
  return std::nullopt;
}

std::vector<Light> shadedLamps(std::span<const Light> lights) {
  std::vector<Light> lamps;
  for (const Light& light : lights)
    if (light.type != LightType::Sun && lamps.size() < static_cast<std::size_t>(kMaxShadedLamps)) lamps.push_back(light);
  return lamps;
}

int lampFaceCount(const Light& lamp) { return lamp.type == LightType::Point ? 6 : 1; }

float lampReach(const Light& lamp, const glm::vec3& lo, const glm::vec3& hi) {
  if (lamp.range > 0.0f) return lamp.range;
  const glm::vec3 far = glm::max(glm::abs(lo - lamp.wsPosition), glm::abs(hi - lamp.wsPosition));
  return std::max(glm::length(far), 1e-3f);
}

float lampScreenCoverage(const glm::vec3& c, float r, const glm::mat4& clipFromWorld) {
  if (!(r > 0.0f) || sphereOutsideFrustum(c, r, clipFromWorld)) return 0.0f;
  glm::vec2 lo(1.0f), hi(-1.0f);
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 corner = c + r * glm::vec3(k & 1 ? 1.0f : -1.0f, k & 2 ? 1.0f : -1.0f, k & 4 ? 1.0f : -1.0f);
    const glm::vec4 clip = clipFromWorld * glm::vec4(corner, 1.0f);
    if (clip.w <= 1e-6f) return 1.0f;  // the box reaches behind the eye: the camera is at or in the light
    lo = glm::min(lo, glm::vec2(clip) / clip.w);
    hi = glm::max(hi, glm::vec2(clip) / clip.w);
  }
  lo = glm::max(lo, glm::vec2(-1.0f));
  hi = glm::min(hi, glm::vec2(1.0f));
  const float coverage = std::max(hi.x - lo.x, hi.y - lo.y) * 0.5f;
  return std::clamp(coverage, 1e-6f, 1.0f);
}

LampLayout perLightLayout(std::span<const Light> lamps, std::span<const float> coverage, int resolution) {
  LampLayout layout;
  layout.side = resolution;
  int layer = 0;
  for (std::size_t i = 0; i < lamps.size(); ++i) {
    const int faces = lampFaceCount(lamps[i]);
    if (coverage[i] > 0.0f) {
      ++layout.inView;
      for (int f = 0; f < faces; ++f) layout.slots.push_back({static_cast<int>(i), f, layer + f, 0, 0, resolution});
    }
    layer += faces;
  }
  layout.layers = std::max(layer, 1);
  finishFaceSlots(layout, lamps.size());
  return layout;
}

LampLayout quadrantAtlasLayout(std::span<const Light> lamps, std::span<const float> coverage, int side, const LampLayout* previous) {
  LampLayout layout;
  layout.side = side;
  layout.layers = 1;
  const int half = side / 2;
  std::array<std::vector<bool>, 4> taken;  // per quadrant, its cells in row order
  std::array<int, 4> grid{};
  for (int q = 0; q < 4; ++q) {
    taken[static_cast<std::size_t>(q)].assign(static_cast<std::size_t>(kQuadrantSplits[static_cast<std::size_t>(q)]), false);
    grid[static_cast<std::size_t>(q)] = static_cast<int>(std::lround(std::sqrt(static_cast<double>(kQuadrantSplits[static_cast<std::size_t>(q)]))));
  }
  auto cellOf = [&](const LampSlot& s, int q) {
    const int cell = half / grid[static_cast<std::size_t>(q)];
    return ((s.y - (q / 2) * half) / cell) * grid[static_cast<std::size_t>(q)] + (s.x - (q % 2) * half) / cell;
  };
  std::vector<int> order(lamps.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return coverage[static_cast<std::size_t>(a)] > coverage[static_cast<std::size_t>(b)]; });
  // The best fit: the smallest cell at least c x half.
  std::vector<int> best(lamps.size(), 3);
  for (std::size_t i = 0; i < lamps.size(); ++i)
    for (int q = 3; q >= 0; --q)
      if (static_cast<float>(half / grid[static_cast<std::size_t>(q)]) >= coverage[i] * static_cast<float>(half)) {
        best[i] = q;
        break;
      }
  std::vector<std::vector<LampSlot>> slots(lamps.size());
  // Lamps that keep last frame's cells first (their best fit unchanged), then the rest by coverage.
  layout.bestFit = best;
  const bool sticky = previous && previous->side == side && previous->bestFit.size() == lamps.size();
  for (const int i : order) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (!sticky || coverage[k] <= 0.0f || previous->firstSlot[k] < 0) continue;
    if (previous->bestFit[k] != best[k]) continue;
    const LampSlot& first = previous->slots[static_cast<std::size_t>(previous->firstSlot[k])];
    int q = 0;
    while (q < 3 && half / grid[static_cast<std::size_t>(q)] != first.size) ++q;
    for (int f = 0; f < lampFaceCount(lamps[k]); ++f) {
      const LampSlot& s = previous->slots[static_cast<std::size_t>(previous->firstSlot[k] + f)];
      taken[static_cast<std::size_t>(q)][static_cast<std::size_t>(cellOf(s, q))] = true;
      slots[k].push_back(s);
    }
  }
  for (const int i : order) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (coverage[k] <= 0.0f || !slots[k].empty()) continue;
    const int faces = lampFaceCount(lamps[k]);
    std::vector<int> tries;
    for (int q = best[k]; q < 4; ++q) tries.push_back(q);
    for (int q = best[k] - 1; q >= 0; --q) tries.push_back(q);
    for (const int q : tries) {
      std::vector<bool>& cells = taken[static_cast<std::size_t>(q)];
      if (std::count(cells.begin(), cells.end(), false) < faces) continue;
      const int n = grid[static_cast<std::size_t>(q)], cell = half / n;
      for (int c = 0, f = 0; f < faces; ++c) {
        if (cells[static_cast<std::size_t>(c)]) continue;
        cells[static_cast<std::size_t>(c)] = true;
        slots[k].push_back({i, f++, 0, (q % 2) * half + (c % n) * cell, (q / 2) * half + (c / n) * cell, cell});
      }
      break;
    }
  }
  // A lamp's faces consecutive, lamps in coverage order.
  for (const int i : order) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (coverage[k] <= 0.0f) continue;
    ++layout.inView;
    if (slots[k].empty()) {
      ++layout.unshadowedInView;
      continue;
    }
    layout.slots.insert(layout.slots.end(), slots[k].begin(), slots[k].end());
  }
  finishFaceSlots(layout, lamps.size());
  return layout;
}

LampLayout lampLayout(const LampShadowSettings& settings, std::span<const Light> lamps, std::span<const float> coverage,
                      const LampLayout* previous) {
  if (settings.rule == LampShadowRule::PerLight) return perLightLayout(lamps, coverage, settings.resolution);
  if (settings.rule == LampShadowRule::QuadrantAtlas) return quadrantAtlasLayout(lamps, coverage, settings.resolution, previous);
  LampLayout none;
  none.side = 1;
  none.layers = 1;
  for (const float c : coverage) none.inView += c > 0.0f ? 1 : 0;
  none.unshadowedInView = none.inView;
  finishFaceSlots(none, lamps.size());
  return none;
}

namespace {

// A face's view from world to its eye space (-z forward), and tan of its half-angle unpadded.
std::pair<glm::mat4, float> faceEye(const Light& lamp, int face) {
  if (lamp.type == LightType::Point) {
    // cubeFaceView is linear in the direction: its images of the axes are the rotation's columns.
    glm::mat3 turn;
    for (int a = 0; a < 3; ++a) turn[a] = cubeFaceView(glm::vec3(a == 0, a == 1, a == 2), face);
    return {glm::mat4(turn) * glm::translate(glm::mat4(1.0f), -lamp.wsPosition), 1.0f};
  }
  const glm::vec3 d = glm::normalize(lamp.wsDirection);
  const glm::vec3 up = std::abs(d.y) > 0.99f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  return {glm::lookAt(lamp.wsPosition, lamp.wsPosition + d, up), std::tan(std::clamp(lamp.outerHalfAngle, 0.01f, glm::radians(85.0f)))};
}

float nearOf(float reach) { return std::max(reach * kLampNearOverReach, 1e-4f); }

}  // namespace

bool lampFaceMayBeSeen(const Light& lamp, int face, float reach, const glm::mat4& clipFromWorld) {
  const auto [eye, tanHalf] = faceEye(lamp, face);
  // The pyramid from the lamp to depth `reach` holds every point of the face within reach.
  const glm::mat4 clipFromEye = clipFromWorld * glm::inverse(eye);
  const float r = reach, t = tanHalf * reach;
  const std::array<glm::vec4, 5> corners = {glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), glm::vec4(t, t, -r, 1.0f), glm::vec4(-t, t, -r, 1.0f),
                                            glm::vec4(t, -t, -r, 1.0f), glm::vec4(-t, -t, -r, 1.0f)};
  std::array<glm::vec4, 5> clip{};
  for (std::size_t i = 0; i < corners.size(); ++i) clip[i] = clipFromEye * corners[i];
  // Half-spaces in clip coordinates are linear in the point: all corners outside one, all outside.
  auto allOutside = [&](auto outside) { return std::all_of(clip.begin(), clip.end(), outside); };
  return !(allOutside([](const glm::vec4& c) { return c.x < -c.w; }) || allOutside([](const glm::vec4& c) { return c.x > c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.y < -c.w; }) || allOutside([](const glm::vec4& c) { return c.y > c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.w < 0.0f; }));
}

float lampFaceTanHalf(const Light& lamp) { return faceEye(lamp, 0).second; }

glm::mat4 lampFaceView(const Light& lamp, int face, float reach) {
  const auto [eye, tanHalf] = faceEye(lamp, face);
  return glm::perspectiveRH_ZO(2.0f * std::atan(tanHalf), 1.0f, nearOf(reach), reach) * eye;
}

LampView lampSlotView(const Light& lamp, const LampSlot& slot, float reach) {
  const auto [eye, tanHalf] = faceEye(lamp, slot.face);
  // The crop T of the face's whole view (thesis §3.1): [lo, hi] onto the slot, post-projection,
  // its sides on the face's edge widened by the seam (the peers' whole face on every side).
  glm::vec2 lo(slot.crop.x, slot.crop.y), hi(slot.crop.z, slot.crop.w);
  const glm::vec2 seam = kLampSeamTexels * (hi - lo) / static_cast<float>(std::max(slot.size, 8));
  lo -= glm::mix(glm::vec2(0.0f), seam, glm::lessThanEqual(lo, glm::vec2(-1.0f)));
  hi += glm::mix(glm::vec2(0.0f), seam, glm::greaterThanEqual(hi, glm::vec2(1.0f)));
  const glm::vec2 extent = glm::max(hi - lo, glm::vec2(1e-6f));
  const glm::vec2 scale = 2.0f / extent, offset = -(hi + lo) / extent;
  glm::mat4 crop(1.0f);
  crop[0][0] = scale.x;
  crop[1][1] = scale.y;
  crop[3][0] = offset.x;
  crop[3][1] = offset.y;
  LampView view;
  view.clipFromWorld = crop * glm::perspectiveRH_ZO(2.0f * std::atan(tanHalf), 1.0f, nearOf(reach), reach) * eye;
  view.texelPerDistance = tanHalf * std::max(hi.x - lo.x, hi.y - lo.y) / static_cast<float>(slot.size);
  return view;
}

void finishFaceSlots(LampLayout& layout, std::size_t lampCount) {
  layout.faceSlots.assign(lampCount, {-1, -1, -1, -1, -1, -1});
  layout.firstSlot.assign(lampCount, -1);
  for (std::size_t s = 0; s < layout.slots.size(); ++s) {
    const LampSlot& slot = layout.slots[s];
    layout.faceSlots[static_cast<std::size_t>(slot.lamp)][static_cast<std::size_t>(slot.face)] = static_cast<int>(s);
    int& first = layout.firstSlot[static_cast<std::size_t>(slot.lamp)];
    if (first < 0) first = static_cast<int>(s);
  }
}

}  // namespace shadowfit
