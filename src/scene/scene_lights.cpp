#include "scene/scene_lights.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shadowfit {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string number(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::vector<Light> defaultSceneLamps(int count) {
  // The grid's cells, nearest the plaza's centre first (ties in a fixed order): x, z in
  // {-17.5, -12.5, ..., 17.5}. The row z = -7.5 runs along the colonnade (z = -6), 1.5 m behind
  // it, its lamps at x = -7.5, -2.5, 2.5, 7.5 midway between columns (x = -8.75 + 2.5 i).
  std::vector<glm::ivec2> cells;
  for (int z = 0; z < 8; ++z)
    for (int x = 0; x < 8; ++x) cells.emplace_back(x, z);
  auto position = [](const glm::ivec2& c) { return glm::vec2(-17.5f + 5.0f * static_cast<float>(c.x), -17.5f + 5.0f * static_cast<float>(c.y)); };
  std::stable_sort(cells.begin(), cells.end(), [&](const glm::ivec2& a, const glm::ivec2& b) {
    return glm::dot(position(a), position(a)) < glm::dot(position(b), position(b));
  });
  const glm::vec3 tints[] = {{1.0f, 0.82f, 0.6f}, {1.0f, 0.9f, 0.75f}, {0.95f, 0.75f, 0.55f}};
  std::vector<Light> lamps;
  for (int k = 0; k < std::clamp(count, 0, kMaxDefaultSceneLamps); ++k) {
    const glm::vec2 p = position(cells[static_cast<std::size_t>(k)]);
    Light lamp;
    lamp.wsPosition = {p.x, k % 2 == 0 ? 2.6f : 3.4f, p.y};
    lamp.color = tints[k % 3];
    if (k % 3 == 2) {
      lamp.type = LightType::Spot;
      lamp.wsDirection = glm::normalize(glm::vec3(0.15f * (k % 4 == 0 ? 1.0f : -1.0f), -1.0f, 0.1f));
      lamp.innerHalfAngle = glm::radians(25.0f);
      lamp.outerHalfAngle = glm::radians(35.0f);
      lamp.intensity = 12.0f;
      lamp.range = 9.0f;
    } else {
      lamp.type = LightType::Point;
      lamp.intensity = 8.0f;
      lamp.range = 7.0f;
    }
    lamps.push_back(lamp);
  }
  return lamps;
}

const char* punctualTypeName(LightType type) {
  return type == LightType::Sun ? "directional" : type == LightType::Spot ? "spot" : "point";
}

std::optional<LightType> punctualType(std::string_view name) {
  for (LightType type : {LightType::Sun, LightType::Spot, LightType::Point})
    if (name == punctualTypeName(type)) return type;
  return std::nullopt;
}

std::string sceneLightProblem(const Light& light) {
  if (!finite(light.wsPosition) || glm::length(light.wsPosition) > 1e9f) return "position must be finite, within 1e9 of the origin";
  if (!finite(light.wsDirection) || std::abs(glm::length(light.wsDirection) - 1.0f) > 1e-3f)
    return "direction must be a finite unit vector";
  if (!finite(light.color) || glm::any(glm::lessThan(light.color, glm::vec3(0.0f))) || glm::any(glm::greaterThan(light.color, glm::vec3(1e3f))))
    return "color must be 3 numbers in [0, 1000]";
  if (!std::isfinite(light.intensity) || light.intensity < 0.0f || light.intensity > 1e6f)
    return "intensity must be a number in [0, 1e6], got " + number(light.intensity);
  if (!std::isfinite(light.range) || light.range < 0.0f || light.range > 1e9f)
    return "range must be a number in [0, 1e9] (0: unbounded), got " + number(light.range);
  if (light.type == LightType::Spot) {
    const float inner = light.innerHalfAngle, outer = light.outerHalfAngle;
    if (!std::isfinite(inner) || !std::isfinite(outer) || inner < 0.0f || outer <= inner || outer > glm::half_pi<float>() + 1e-6f)
      return "the spot's cone needs 0 <= inner < outer <= 90 degrees, got " + number(glm::degrees(inner)) + " and " +
             number(glm::degrees(outer));
  }
  return {};
}

}  // namespace shadowfit
