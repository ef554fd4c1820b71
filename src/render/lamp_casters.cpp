#include "render/lamp_casters.hpp"

#include <algorithm>

namespace shadowfit {

std::vector<std::vector<std::uint32_t>> instancesInReach(const Scene& scene, const glm::vec3& centre, float radius) {
  std::vector<std::vector<std::uint32_t>> lists;
  for (const StaticMeshSet& set : scene.staticMeshes) {
    if (set.mesh.indices.empty() || set.worldFromModel.empty()) continue;
    const Aabb local = set.mesh.bounds();
    std::vector<std::uint32_t>& list = lists.emplace_back();
    for (std::size_t i = 0; i < set.worldFromModel.size(); ++i) {
      const Aabb box = local.transformed(set.worldFromModel[i]);
      const glm::vec3 nearest = glm::clamp(centre, box.min, box.max);
      const glm::vec3 d = nearest - centre;
      if (glm::dot(d, d) <= radius * radius) list.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return lists;
}

LampCasterLists::LampCasterLists(const Scene& scene, std::span<const Light> lamps, std::span<const float> reach) {
  std::vector<std::uint32_t> all;
  std::vector<long long> instances;  // per drawn set
  for (const StaticMeshSet& set : scene.staticMeshes)
    if (!set.mesh.indices.empty() && !set.worldFromModel.empty()) instances.push_back(static_cast<long long>(set.worldFromModel.size()));
  meshSets_ = instances.size();
  for (std::size_t k = 0; k < lamps.size(); ++k) {
    const std::vector<std::vector<std::uint32_t>> lists = instancesInReach(scene, lamps[k].wsPosition, reach[k]);
    for (std::size_t d = 0; d < lists.size(); ++d) {
      ranges_.emplace_back(static_cast<int>(all.size()), static_cast<int>(lists[d].size()));
      all.insert(all.end(), lists[d].begin(), lists[d].end());
      unculled_ += instances[d];
    }
  }
  listed_ = static_cast<long long>(all.size());
  visible_ = gl::createStorageBuffer(all);
}

}  // namespace shadowfit
