// The static casters each lamp can shadow: per lamp and static mesh set, the instances whose
// bounds its reach sphere touches. The lamps and the static meshes never move, so the lists are
// made once on the CPU at load and drawn from a storage buffer the vertex shader indexes
// (mesh.vert's CULLED_CASTERS); nothing is read back, and a slot draws only what can cast into it.
#pragma once

#include "gl/gl_handles.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shadowfit {

// GL-free: for the sphere (centre, radius), each drawn static mesh set's instances it touches (the
// sets with triangles and instances, in order: SceneGpu's static draws).
std::vector<std::vector<std::uint32_t>> instancesInReach(const Scene& scene, const glm::vec3& centre, float radius);

class LampCasterLists {
 public:
  // `reach` per lamp, measured against the scene's static bounds. Needs a current context.
  LampCasterLists(const Scene& scene, std::span<const Light> lamps, std::span<const float> reach);
  LampCasterLists(LampCasterLists&&) = default;
  LampCasterLists& operator=(LampCasterLists&&) = default;

  // Lamp k's lists, one per static mesh set: (first, count) into visible().
  std::span<const glm::ivec2> ranges(int lamp) const {
    return std::span<const glm::ivec2>(ranges_).subspan(static_cast<std::size_t>(lamp) * meshSets_, meshSets_);
  }
  GLuint visible() const { return visible_.id(); }
  // Static instances listed over all lamps, and what drawing every instance for each would be.
  long long listed() const { return listed_; }
  long long unculled() const { return unculled_; }

 private:
  std::size_t meshSets_ = 0;
  std::vector<glm::ivec2> ranges_;
  gl::Buffer visible_;
  long long listed_ = 0, unculled_ = 0;
};

}  // namespace shadowfit
