// A glTF file's node hierarchy and one of its animations, evaluated at any time: the local
// translation / rotation / scale of every node (animated channels over the rest values), then
// the global transforms, parents before children. Built from a tinygltf model with every index,
// count and value checked; the hierarchy must be a forest (no cycles, one parent per node).
#pragma once

#include <tiny_gltf.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <string>
#include <vector>

namespace shadowfit {

// A node's local transform: translation, rotation, scale, or the file's fixed matrix (replaced by
// its decomposition once an animation channel targets the node).
struct NodeTransform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
  bool hasMatrix = false;
  glm::mat4 fixedMatrix{1.0f};
  glm::mat4 matrix() const;
};

class GltfNodeGraph {
 public:
  explicit GltfNodeGraph(const tinygltf::Model& model);

  std::size_t size() const { return parents_.size(); }
  int parent(int node) const { return parents_[static_cast<std::size_t>(node)]; }
  const std::vector<NodeTransform>& restPose() const { return rest_; }
  // Parents before children; every node of the file.
  const std::vector<int>& order() const { return order_; }
  // Global (model-space) transforms for the given local poses.
  std::vector<glm::mat4> globals(const std::vector<NodeTransform>& locals) const;

 private:
  std::vector<int> parents_;
  std::vector<int> order_;
  std::vector<NodeTransform> rest_;
};

class GltfAnimation {
 public:
  enum class Path { Translation, Rotation, Scale };
  enum class Interpolation { Linear, Step, CubicSpline };
  struct Channel {
    int node = 0;
    Path path = Path::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;   // non-decreasing
    std::vector<float> values;  // 3 or 4 per key (x3 for cubic spline: in-tangent, value, out-tangent)
  };

  GltfAnimation() = default;
  // Throws AssetError for bad samplers; `notes` collects what is ignored (morph-target weights).
  GltfAnimation(const tinygltf::Model& model, int index, std::vector<std::string>& notes);

  const std::string& name() const { return name_; }
  double duration() const { return duration_; }  // the last key time
  bool animates(int node) const;
  // Overwrites the animated channels of `locals` with their values at `time`, which loops over
  // [0, duration].
  void apply(double time, std::vector<NodeTransform>& locals) const;
  const std::vector<Channel>& channels() const { return channels_; }

 private:
  std::string name_;
  double duration_ = 0.0;
  std::vector<Channel> channels_;
};

}  // namespace shadowfit
