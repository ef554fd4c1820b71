#include "asset/gltf_animation.hpp"

#include "asset/asset_error.hpp"
#include "asset/gltf_accessor.hpp"

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/matrix_decompose.hpp>

#include <algorithm>
#include <cmath>

namespace shadowfit {
namespace {

bool allFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

glm::quat quatFromXyzw(float x, float y, float z, float w) {
  glm::quat q;
  q.x = x;
  q.y = y;
  q.z = z;
  q.w = w;
  const float length = glm::length(q);
  return length > 1e-12f ? q / length : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

// Limits on transforms and keys, past which a float pipeline computes nothing meaningful: a
// translation may be far (the scene is re-based, scene_file.cpp), a scale or a time may not.
constexpr double kMaxTranslation = 1e9;   // m
constexpr double kMaxScale = 1e6;
constexpr double kMaxKeyTime = 1e6;       // s

bool allWithin(const std::vector<double>& values, double limit) {
  return std::all_of(values.begin(), values.end(), [limit](double v) { return std::abs(v) <= limit; });
}

// The file's rest transform of `node`, checked.
NodeTransform restTransform(const tinygltf::Node& node, std::size_t index) {
  const std::string where = "node " + std::to_string(index);
  NodeTransform t;
  if (node.matrix.size() == 16) {
    if (!allFinite(node.matrix)) throw AssetError(where + ": matrix is not finite");
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) t.fixedMatrix[c][r] = static_cast<float>(node.matrix[static_cast<std::size_t>(4 * c + r)]);
    t.hasMatrix = true;
    return t;
  }
  if (!node.matrix.empty()) throw AssetError(where + ": matrix has " + std::to_string(node.matrix.size()) + " values, not 16");
  auto vec3From = [&](const std::vector<double>& v, const char* field, glm::vec3 fallback) {
    if (v.empty()) return fallback;
    if (v.size() != 3 || !allFinite(v)) throw AssetError(where + ": " + field + " is not 3 finite numbers");
    return glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  };
  if (!allWithin(node.translation, kMaxTranslation)) throw AssetError(where + ": translation is beyond +-1e9");
  if (!allWithin(node.scale, kMaxScale)) throw AssetError(where + ": scale is beyond +-1e6");
  t.translation = vec3From(node.translation, "translation", glm::vec3(0.0f));
  t.scale = vec3From(node.scale, "scale", glm::vec3(1.0f));
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4 || !allFinite(node.rotation))
      throw AssetError(where + ": rotation is not 4 finite numbers");
    t.rotation = quatFromXyzw(static_cast<float>(node.rotation[0]), static_cast<float>(node.rotation[1]),
                              static_cast<float>(node.rotation[2]), static_cast<float>(node.rotation[3]));
  }
  return t;
}

// Hermite spline of glTF's CUBICSPLINE sampler between keys k and k+1 (spec, Appendix C).
float hermite(float v0, float out0, float v1, float in1, float s, float dt) {
  const float s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v0 + (s3 - 2 * s2 + s) * dt * out0 + (-2 * s3 + 3 * s2) * v1 + (s3 - s2) * dt * in1;
}

}  // namespace

glm::mat4 NodeTransform::matrix() const {
  if (hasMatrix) return fixedMatrix;
  glm::mat4 m = glm::mat4_cast(rotation);
  for (int c = 0; c < 3; ++c) m[c] *= scale[c];
  m[3] = glm::vec4(translation, 1.0f);
  return m;
}

GltfNodeGraph::GltfNodeGraph(const tinygltf::Model& model) {
  const std::size_t n = model.nodes.size();
  parents_.assign(n, -1);
  rest_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    rest_.push_back(restTransform(model.nodes[i], i));
    for (int child : model.nodes[i].children) {
      if (child < 0 || static_cast<std::size_t>(child) >= n)
        throw AssetError("node " + std::to_string(i) + ": child " + std::to_string(child) + " does not exist");
      if (static_cast<std::size_t>(child) == i || parents_[static_cast<std::size_t>(child)] >= 0)
        throw AssetError("node " + std::to_string(child) + " has more than one parent (or is its own child)");
      parents_[static_cast<std::size_t>(child)] = static_cast<int>(i);
    }
  }
  // Breadth-first from the roots, without recursion (a hostile file can nest a million deep).
  order_.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (parents_[i] < 0) order_.push_back(static_cast<int>(i));
  for (std::size_t head = 0; head < order_.size(); ++head)
    for (int child : model.nodes[static_cast<std::size_t>(order_[head])].children) order_.push_back(child);
  if (order_.size() != n) throw AssetError("the node hierarchy has a cycle");
}

std::vector<glm::mat4> GltfNodeGraph::globals(const std::vector<NodeTransform>& locals) const {
  std::vector<glm::mat4> out(size());
  for (int node : order_) {
    const auto i = static_cast<std::size_t>(node);
    const glm::mat4 local = locals[i].matrix();
    out[i] = parents_[i] < 0 ? local : out[static_cast<std::size_t>(parents_[i])] * local;
  }
  return out;
}

GltfAnimation::GltfAnimation(const tinygltf::Model& model, int index, std::vector<std::string>& notes) {
  const tinygltf::Animation& animation = model.animations[static_cast<std::size_t>(index)];
  name_ = animation.name.empty() ? "animation " + std::to_string(index) : animation.name;
  for (std::size_t c = 0; c < animation.channels.size(); ++c) {
    const tinygltf::AnimationChannel& source = animation.channels[c];
    const std::string what = "animation " + std::to_string(index) + " channel " + std::to_string(c);
    Channel channel;
    if (source.target_path == "weights") {
      notes.push_back("morph-target weight animations are not supported and were ignored");
      continue;
    }
    if (source.target_path == "translation") channel.path = Path::Translation;
    else if (source.target_path == "rotation") channel.path = Path::Rotation;
    else if (source.target_path == "scale") channel.path = Path::Scale;
    else throw AssetError(what + ": unknown target path '" + source.target_path + "'");
    if (source.target_node < 0 || static_cast<std::size_t>(source.target_node) >= model.nodes.size())
      throw AssetError(what + ": target node " + std::to_string(source.target_node) + " does not exist");
    channel.node = source.target_node;
    if (source.sampler < 0 || static_cast<std::size_t>(source.sampler) >= animation.samplers.size())
      throw AssetError(what + ": sampler " + std::to_string(source.sampler) + " does not exist");
    const tinygltf::AnimationSampler& sampler = animation.samplers[static_cast<std::size_t>(source.sampler)];
    if (sampler.interpolation == "STEP") channel.interpolation = Interpolation::Step;
    else if (sampler.interpolation == "CUBICSPLINE") channel.interpolation = Interpolation::CubicSpline;
    else if (sampler.interpolation == "LINEAR" || sampler.interpolation.empty()) channel.interpolation = Interpolation::Linear;
    else throw AssetError(what + ": unknown interpolation '" + sampler.interpolation + "'");

    channel.times = readAccessorFloats(model, sampler.input, 1, what + " input");
    const int components = channel.path == Path::Rotation ? 4 : 3;
    channel.values = readAccessorFloats(model, sampler.output, components, what + " output");
    if (channel.times.empty()) throw AssetError(what + ": no keyframes");
    for (std::size_t k = 0; k < channel.times.size(); ++k)
      if (!std::isfinite(channel.times[k]) || channel.times[k] < 0.0f || (k > 0 && channel.times[k] < channel.times[k - 1]))
        throw AssetError(what + ": key times must be finite, non-negative and increasing");
    if (channel.times.back() > kMaxKeyTime) throw AssetError(what + ": a key time is beyond 1e6 s");
    const std::size_t perKey = (channel.interpolation == Interpolation::CubicSpline ? 3u : 1u) * static_cast<std::size_t>(components);
    if (channel.values.size() != channel.times.size() * perKey)
      throw AssetError(what + ": " + std::to_string(channel.values.size() / static_cast<std::size_t>(components)) +
                       " output values for " + std::to_string(channel.times.size()) + " keys");
    if (!std::all_of(channel.values.begin(), channel.values.end(), [](float v) { return std::isfinite(v); }))
      throw AssetError(what + ": output values are not finite");
    // Rotations (and cubic tangents) under the scale's limit: quaternions are normalised after.
    const bool translation = channel.path == Path::Translation;
    const double limit = translation ? kMaxTranslation : kMaxScale;
    if (!std::all_of(channel.values.begin(), channel.values.end(), [limit](float v) { return std::abs(v) <= limit; }))
      throw AssetError(what + ": " + source.target_path + " keys are beyond +-" + (translation ? "1e9" : "1e6"));
    duration_ = std::max(duration_, static_cast<double>(channel.times.back()));
    channels_.push_back(std::move(channel));
  }
}

bool GltfAnimation::animates(int node) const {
  return std::any_of(channels_.begin(), channels_.end(), [node](const Channel& c) { return c.node == node; });
}

void GltfAnimation::apply(double time, std::vector<NodeTransform>& locals) const {
  const double t = duration_ > 0.0 ? time - duration_ * std::floor(time / duration_) : 0.0;
  for (const Channel& c : channels_) {
    const int components = c.path == Path::Rotation ? 4 : 3;
    const std::size_t keys = c.times.size();
    const bool cubic = c.interpolation == Interpolation::CubicSpline;
    // The value (not tangent) of key k, component i.
    auto value = [&](std::size_t k, int i) {
      const std::size_t base = k * (cubic ? 3u : 1u) * static_cast<std::size_t>(components);
      return c.values[base + (cubic ? static_cast<std::size_t>(components) : 0u) + static_cast<std::size_t>(i)];
    };
    float out[4];
    const auto tf = static_cast<float>(t);
    const std::size_t next = static_cast<std::size_t>(std::upper_bound(c.times.begin(), c.times.end(), tf) - c.times.begin());
    if (next == 0 || next >= keys) {
      const std::size_t k = next == 0 ? 0 : keys - 1;  // clamp outside the keys
      for (int i = 0; i < components; ++i) out[i] = value(k, i);
    } else {
      const std::size_t k = next - 1;
      const float dt = c.times[next] - c.times[k];
      const float s = dt > 0.0f ? (tf - c.times[k]) / dt : 0.0f;
      if (c.interpolation == Interpolation::Step) {
        for (int i = 0; i < components; ++i) out[i] = value(k, i);
      } else if (cubic) {
        const std::size_t stride = 3u * static_cast<std::size_t>(components);
        for (int i = 0; i < components; ++i) {
          const auto ci = static_cast<std::size_t>(i), n = static_cast<std::size_t>(components);
          out[i] = hermite(c.values[k * stride + n + ci], c.values[k * stride + 2 * n + ci],
                           c.values[next * stride + n + ci], c.values[next * stride + ci], s, dt);
        }
      } else if (c.path == Path::Rotation) {
        const glm::quat a = quatFromXyzw(value(k, 0), value(k, 1), value(k, 2), value(k, 3));
        const glm::quat b = quatFromXyzw(value(next, 0), value(next, 1), value(next, 2), value(next, 3));
        const glm::quat q = glm::slerp(a, glm::dot(a, b) < 0.0f ? -b : b, s);  // the shorter arc
        out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
      } else {
        for (int i = 0; i < components; ++i) out[i] = value(k, i) + s * (value(next, i) - value(k, i));
      }
    }
    NodeTransform& local = locals[static_cast<std::size_t>(c.node)];
    if (local.hasMatrix) {  // the spec forbids animating matrix nodes; decompose rather than fail
      glm::vec3 skew;
      glm::vec4 perspective;
      glm::decompose(local.fixedMatrix, local.scale, local.rotation, local.translation, skew, perspective);
      local.hasMatrix = false;
    }
    if (c.path == Path::Translation) local.translation = glm::vec3(out[0], out[1], out[2]);
    else if (c.path == Path::Scale) local.scale = glm::vec3(out[0], out[1], out[2]);
    else local.rotation = quatFromXyzw(out[0], out[1], out[2], out[3]);
  }
}

}  // namespace shadowfit
