#include "asset/gltf_import.hpp"

#include "asset/asset_error.hpp"
#include "asset/gltf_accessor.hpp"
#include "asset/gltf_animation.hpp"
#include "scene/scene_lights.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <type_traits>

namespace shadowfit {
namespace {

// Positions farther than this from the file's origin are refused: float precision (and the light
// fit) would be meaningless there, and it catches garbage data.
constexpr float kMaxCoordinate = 1.0e6f;
constexpr std::size_t kMaxSkinJoints = 65535;  // SkinnedVertex::joints is 16-bit

// Notes that say each thing once.
class Notes {
 public:
  void add(const std::string& note) {
    if (seen_.insert(note).second) list_.push_back(note);
  }
  std::vector<std::string> take() { return std::move(list_); }

 private:
  std::set<std::string> seen_;
  std::vector<std::string> list_;
};

// One file's hierarchy and chosen animation, shared by its characters. The global transforms of
// the last time asked are cached: every character of the file asks for the same t in turn.
class Rig {
 public:
  Rig(GltfNodeGraph graph, std::unique_ptr<GltfAnimation> animation, const glm::mat4& placement)
      : graph_(std::move(graph)), animation_(std::move(animation)), placement_(placement) {}

  std::vector<glm::mat4> globalsAt(double t) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!cached_.empty() && t == cachedTime_) return cached_;
    std::vector<NodeTransform> locals = graph_.restPose();
    if (animation_) animation_->apply(t, locals);
    cached_ = graph_.globals(locals);
    for (glm::mat4& m : cached_) m = placement_ * m;
    cachedTime_ = t;
    return cached_;
  }
  const GltfNodeGraph& graph() const { return graph_; }
  const GltfAnimation* animation() const { return animation_.get(); }

 private:
  GltfNodeGraph graph_;
  std::unique_ptr<GltfAnimation> animation_;
  glm::mat4 placement_;
  mutable std::mutex mutex_;
  mutable double cachedTime_ = 0.0;
  mutable std::vector<glm::mat4> cached_;
};

// One primitive's vertices, in the file's model space.
struct PrimitiveData {
  std::vector<glm::vec3> positions, normals, colors;
  std::vector<glm::vec2> texcoords;
  std::vector<glm::u16vec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<std::uint32_t> indices;  // a triangle list
};

int attribute(const tinygltf::Primitive& primitive, const char* name) {
  const auto it = primitive.attributes.find(name);
  return it == primitive.attributes.end() ? -1 : it->second;
}

template <typename Vec>
std::vector<Vec> toVectors(const std::vector<float>& flat) {
  constexpr int n = Vec::length();
  std::vector<Vec> out(flat.size() / n);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int c = 0; c < n; ++c) out[i][c] = flat[i * n + static_cast<std::size_t>(c)];
  return out;
}

// Triangle strips and fans to lists (glTF modes 5 and 6).
std::vector<std::uint32_t> triangleList(const std::vector<std::uint32_t>& in, int mode) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return in;
  std::vector<std::uint32_t> out;
  for (std::size_t i = 2; i < in.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      const bool even = (i % 2) == 0;
      out.insert(out.end(), {in[i - 2], even ? in[i - 1] : in[i], even ? in[i] : in[i - 1]});
    } else {
      out.insert(out.end(), {in[0], in[i - 1], in[i]});
    }
  }
  return out;
}

// Throws unless an attribute of `what` has one element per vertex.
void requireVertexCount(std::size_t n, std::size_t count, const char* name, const std::string& what) {
  if (n != count)
    throw AssetError(std::string(name) + " of " + what + " has " + std::to_string(n) + " elements, POSITION " +
                     std::to_string(count));
}

// POSITION, finite and within range.
std::vector<glm::vec3> readPositions(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const std::string& what) {
  const int position = attribute(primitive, "POSITION");
  if (position < 0) throw AssetError(what + ": no POSITION attribute");
  std::vector<glm::vec3> positions = toVectors<glm::vec3>(readAccessorFloats(model, position, 3, "POSITION of " + what));
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const glm::vec3& p = positions[v];
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(p[a])) throw AssetError("POSITION of " + what + ": vertex " + std::to_string(v) + " is not finite");
      if (std::abs(p[a]) > kMaxCoordinate)
        throw AssetError("POSITION of " + what + ": vertex " + std::to_string(v) + " is beyond +-1e6");
    }
  }
  return positions;
}

// NORMAL (normalised), TEXCOORD_0 and COLOR_0 where present, with bad values replaced.
void readShadingAttributes(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const std::string& what,
                           PrimitiveData& d) {
  const std::size_t count = d.positions.size();
  auto sameCount = [&](std::size_t n, const char* name) { requireVertexCount(n, count, name, what); };
  if (const int normal = attribute(primitive, "NORMAL"); normal >= 0) {
    d.normals = toVectors<glm::vec3>(readAccessorFloats(model, normal, 3, "NORMAL of " + what));
    sameCount(d.normals.size(), "NORMAL");
    for (glm::vec3& n : d.normals) {
      const float length = glm::length(n);
      n = std::isfinite(length) && length > 1e-12f ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);
    }
  }
  if (const int uv = attribute(primitive, "TEXCOORD_0"); uv >= 0) {
    d.texcoords = toVectors<glm::vec2>(readAccessorFloats(model, uv, 2, "TEXCOORD_0 of " + what));
    sameCount(d.texcoords.size(), "TEXCOORD_0");
    for (glm::vec2& t : d.texcoords)
      if (!std::isfinite(t.x) || !std::isfinite(t.y)) t = glm::vec2(0.0f);
  }
  if (const int color = attribute(primitive, "COLOR_0"); color >= 0) {
    if (static_cast<std::size_t>(color) >= model.accessors.size())
      throw AssetError("COLOR_0 of " + what + ": accessor " + std::to_string(color) + " does not exist");
    const int components = model.accessors[static_cast<std::size_t>(color)].type == TINYGLTF_TYPE_VEC4 ? 4 : 3;
    const std::vector<float> flat = readAccessorFloats(model, color, components, "COLOR_0 of " + what);
    sameCount(flat.size() / static_cast<std::size_t>(components), "COLOR_0");
    d.colors.resize(count);
    for (std::size_t v = 0; v < count; ++v)
      for (int c = 0; c < 3; ++c) {
        const float x = flat[v * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)];
        d.colors[v][c] = std::isfinite(x) ? std::clamp(x, 0.0f, 1.0f) : 1.0f;
      }
  }
}

// The attributes and extensions left out, as notes.
void noteIgnoredAttributes(const tinygltf::Primitive& primitive, Notes& notes) {
  for (const auto& attributeEntry : primitive.attributes) {
    const std::string& name = attributeEntry.first;
    if (name.rfind("TEXCOORD_", 0) == 0) {
      if (name != "TEXCOORD_0") notes.add("texture coordinate sets other than TEXCOORD_0 were ignored");
    } else if (name.rfind("JOINTS_", 0) == 0 || name.rfind("WEIGHTS_", 0) == 0) {
      if (name != "JOINTS_0" && name != "WEIGHTS_0")
        notes.add("joint influences beyond the first four (JOINTS_1, WEIGHTS_1, ...) were ignored");
    } else if (name.rfind("COLOR_", 0) == 0 && name != "COLOR_0") {
      notes.add("vertex colour sets other than COLOR_0 were ignored");
    } else if (name == "TANGENT") {
      notes.add("tangents were ignored (no normal mapping)");
    }
  }
  if (!primitive.targets.empty()) notes.add("morph targets were ignored (the base shape is drawn)");
}

// JOINTS_0 and WEIGHTS_0 of a skinned primitive, joints checked against the skin's, weights normalised.
void readSkinWeights(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const std::string& what,
                     std::size_t skinJoints, PrimitiveData& d, Notes& notes) {
  const std::size_t count = d.positions.size();
  auto sameCount = [&](std::size_t n, const char* name) { requireVertexCount(n, count, name, what); };
  const int joints = attribute(primitive, "JOINTS_0"), weights = attribute(primitive, "WEIGHTS_0");
  if (joints < 0 || weights < 0) throw AssetError(what + ": skinned, but has no JOINTS_0 and WEIGHTS_0");
  const std::vector<std::uint32_t> j = readAccessorUInts(model, joints, 4, "JOINTS_0 of " + what);
  const std::vector<float> w = readAccessorFloats(model, weights, 4, "WEIGHTS_0 of " + what);
  sameCount(j.size() / 4, "JOINTS_0");
  sameCount(w.size() / 4, "WEIGHTS_0");
  d.joints.resize(count);
  d.weights.resize(count);
  for (std::size_t v = 0; v < count; ++v) {
    glm::vec4 weight(0.0f);
    for (int c = 0; c < 4; ++c) {
      const std::uint32_t joint = j[4 * v + static_cast<std::size_t>(c)];
      if (joint >= skinJoints)
        throw AssetError("JOINTS_0 of " + what + ": vertex " + std::to_string(v) + " names joint " +
                         std::to_string(joint) + ", past the skin's " + std::to_string(skinJoints) + " joints");
      d.joints[v][c] = static_cast<std::uint16_t>(joint);
      const float x = w[4 * v + static_cast<std::size_t>(c)];
      weight[c] = std::isfinite(x) && x > 0.0f ? x : 0.0f;
    }
    const float sum = weight.x + weight.y + weight.z + weight.w;
    if (sum > 1e-6f) {
      d.weights[v] = weight / sum;  // glTF requires a sum of 1; normalise rounding in quantised weights
    } else {
      notes.add("vertices with all-zero skin weights were bound to their first joint");
      d.weights[v] = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
    }
  }
}

// The indices (or 0..count-1), checked, as a triangle list.
std::vector<std::uint32_t> readTriangles(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                         const std::string& what, std::size_t count, Notes& notes) {
  std::vector<std::uint32_t> indices;
  if (primitive.indices >= 0) {
    indices = readAccessorUInts(model, primitive.indices, 1, "indices of " + what);
    for (std::size_t i = 0; i < indices.size(); ++i)
      if (indices[i] >= count)
        throw AssetError("indices of " + what + ": index " + std::to_string(indices[i]) + " at " + std::to_string(i) +
                         " is past the vertex count " + std::to_string(count));
  } else {
    indices.resize(count);
    for (std::size_t i = 0; i < count; ++i) indices[i] = static_cast<std::uint32_t>(i);
  }
  std::vector<std::uint32_t> triangles = triangleList(indices, primitive.mode);
  if (triangles.size() % 3 != 0) {
    notes.add("incomplete trailing triangles were dropped");
    triangles.resize(triangles.size() - triangles.size() % 3);
  }
  return triangles;
}

PrimitiveData readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                            const std::string& what, std::size_t skinJoints, Notes& notes) {
  PrimitiveData d;
  d.positions = readPositions(model, primitive, what);
  readShadingAttributes(model, primitive, what, d);
  noteIgnoredAttributes(primitive, notes);
  if (skinJoints > 0) readSkinWeights(model, primitive, what, skinJoints, d, notes);
  d.indices = readTriangles(model, primitive, what, d.positions.size(), notes);
  return d;
}

// glTF wants flat normals where a primitive has none: split the vertices per triangle.
void addFlatNormals(PrimitiveData& d) {
  PrimitiveData flat;
  const bool uv = !d.texcoords.empty(), color = !d.colors.empty(), skin = !d.joints.empty();
  for (std::size_t t = 0; t + 2 < d.indices.size(); t += 3) {
    const glm::vec3 a = d.positions[d.indices[t]], b = d.positions[d.indices[t + 1]], c = d.positions[d.indices[t + 2]];
    glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    n = length > 1e-20f ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = d.indices[t + k];
      flat.indices.push_back(static_cast<std::uint32_t>(flat.positions.size()));
      flat.positions.push_back(d.positions[v]);
      flat.normals.push_back(n);
      if (uv) flat.texcoords.push_back(d.texcoords[v]);
      if (color) flat.colors.push_back(d.colors[v]);
      if (skin) {
        flat.joints.push_back(d.joints[v]);
        flat.weights.push_back(d.weights[v]);
      }
    }
  }
  d = std::move(flat);
}

// The primitive as testbed vertices. Skinned ones without joints (a rigid mesh under an animated
// node) all follow joint 0.
template <typename Vertex>
MeshData<Vertex> meshOf(const PrimitiveData& d) {
  MeshData<Vertex> mesh;
  mesh.vertices.resize(d.positions.size());
  for (std::size_t v = 0; v < d.positions.size(); ++v) {
    Vertex& out = mesh.vertices[v];
    out.position = d.positions[v];
    out.normal = d.normals[v];
    out.albedo = d.colors.empty() ? glm::vec3(1.0f) : d.colors[v];
    out.texcoord = d.texcoords.empty() ? glm::vec2(0.0f) : d.texcoords[v];
    if constexpr (std::is_same_v<Vertex, SkinnedVertex>) {
      out.joints = d.joints.empty() ? glm::u16vec4(0) : d.joints[v];
      out.weights = d.weights.empty() ? glm::vec4(1.0f, 0.0f, 0.0f, 0.0f) : d.weights[v];
    }
  }
  mesh.indices = d.indices;
  return mesh;
}

// Rotation + translation + one scale factor: then mat3(m) moves normals correctly (mesh.vert).
bool isSimilarity(const glm::mat4& m) {
  const glm::vec3 x(m[0]), y(m[1]), z(m[2]);
  const float sx = glm::length(x), sy = glm::length(y), sz = glm::length(z);
  const float s = std::max({sx, sy, sz});
  if (s <= 0.0f || m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f) return false;
  const float tolerance = 1e-4f * s;
  return std::abs(sx - sy) < tolerance && std::abs(sx - sz) < tolerance && std::abs(glm::dot(x, y)) < tolerance * s &&
         std::abs(glm::dot(x, z)) < tolerance * s && std::abs(glm::dot(y, z)) < tolerance * s;
}

StaticMesh bakedInto(const StaticMesh& mesh, const glm::mat4& m) {
  StaticMesh out = mesh;
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(m)));
  for (StaticVertex& v : out.vertices) {
    v.position = glm::vec3(m * glm::vec4(v.position, 1.0f));
    const glm::vec3 n = normalMatrix * v.normal;
    const float length = glm::length(n);
    v.normal = std::isfinite(length) && length > 1e-20f ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return out;
}

bool finiteMatrix(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

std::unique_ptr<GltfAnimation> chooseAnimation(const tinygltf::Model& model, const std::string& wanted,
                                               std::vector<std::string>& notes) {
  if (wanted == "none" || model.animations.empty()) {
    if (!wanted.empty() && wanted != "none") throw AssetError("no animation '" + wanted + "': the file has none");
    return nullptr;
  }
  int index = -1;
  if (wanted.empty()) index = 0;
  else if (std::all_of(wanted.begin(), wanted.end(), [](char c) { return c >= '0' && c <= '9'; }) && wanted.size() < 9)
    index = std::stoi(wanted);
  else
    for (std::size_t i = 0; i < model.animations.size(); ++i)
      if (model.animations[i].name == wanted) index = static_cast<int>(i);
  if (index < 0 || static_cast<std::size_t>(index) >= model.animations.size()) {
    std::string names;
    for (std::size_t i = 0; i < model.animations.size(); ++i)
      names += (i ? ", " : "") + std::string("'") + model.animations[i].name + "' (index " + std::to_string(i) + ")";
    const std::size_t n = model.animations.size();
    throw AssetError("no animation '" + wanted + "'; the file has " + std::to_string(n) + (n == 1 ? " animation: " : " animations: ") +
                     names);
  }
  return std::make_unique<GltfAnimation>(model, index, notes);
}

void noteUnsupportedFeatures(const tinygltf::Model& model, Notes& notes) {
  if (!model.cameras.empty()) notes.add("cameras were ignored (the camera path frames the model)");
  for (const std::string& name : model.extensionsUsed) {
    if (name == "KHR_mesh_quantization" || name == "KHR_lights_punctual") continue;
    notes.add("extension " + name + " is not supported and was ignored");
  }
  for (const tinygltf::Material& m : model.materials) {
    if (m.alphaMode == "BLEND")
      notes.add("alphaMode BLEND was drawn as a cut-out below alpha 0.5 (no blending; its shadow is where it is at least half opaque)");
    if (m.normalTexture.index >= 0 || m.occlusionTexture.index >= 0 || m.emissiveTexture.index >= 0 ||
        m.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0)
      notes.add("normal, occlusion, emissive and metallic-roughness maps were ignored (Lambert shading with the base colour)");
    if (m.pbrMetallicRoughness.baseColorTexture.index >= 0 && m.pbrMetallicRoughness.baseColorTexture.texCoord != 0)
      notes.add("base-colour textures on TEXCOORD_1 or later were sampled with TEXCOORD_0");
  }
}

// The file's materials appended to the scene's; returns the scene index of each file material.
// `consumable`: the same model, whose decoded images may be moved into the scene instead of copied
// (nullptr: copy).
std::vector<int> importMaterials(const tinygltf::Model& model, tinygltf::Model* consumable,
                                 const std::map<int, std::string>* imageProblems, Scene& scene, Notes& notes) {
  std::vector<int> materialIndex;
  std::map<int, int> textureOfImage;
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& source = model.materials[i];
    const std::string where = "material " + std::to_string(i);
    Material m;
    m.name = source.name;
    const std::vector<double>& f = source.pbrMetallicRoughness.baseColorFactor;
    if (f.size() == 4) {
      for (int c = 0; c < 4; ++c) {
        if (!std::isfinite(f[static_cast<std::size_t>(c)])) throw AssetError(where + ": baseColorFactor is not finite");
        m.baseColorFactor[c] = static_cast<float>(std::clamp(f[static_cast<std::size_t>(c)], 0.0, 1.0));
      }
    }
    if (source.alphaMode == "MASK") m.alphaMode = AlphaMode::Mask;
    else if (source.alphaMode == "BLEND") m.alphaMode = AlphaMode::Blend;
    else if (source.alphaMode != "OPAQUE" && !source.alphaMode.empty())
      throw AssetError(where + ": alphaMode '" + source.alphaMode.substr(0, 40) + "' is not OPAQUE, MASK or BLEND");
    if (!std::isfinite(source.alphaCutoff) || source.alphaCutoff < 0.0)
      throw AssetError(where + ": alphaCutoff must be a finite number >= 0");
    m.alphaCutoff = static_cast<float>(source.alphaCutoff);
    m.doubleSided = source.doubleSided;
    const int texture = source.pbrMetallicRoughness.baseColorTexture.index;
    if (texture >= 0) {
      if (static_cast<std::size_t>(texture) >= model.textures.size())
        throw AssetError(where + ": texture " + std::to_string(texture) + " does not exist");
      const int image = model.textures[static_cast<std::size_t>(texture)].source;
      if (image < 0) {
        notes.add("textures without a PNG or JPEG source were ignored");
      } else {
        if (static_cast<std::size_t>(image) >= model.images.size())
          throw AssetError("texture " + std::to_string(texture) + ": image " + std::to_string(image) + " does not exist");
        const tinygltf::Image& img = model.images[static_cast<std::size_t>(image)];
        auto [it, added] = textureOfImage.try_emplace(image, static_cast<int>(scene.textures.size()));
        if (added) {  // each file image once (a second material sharing it finds it here, moved or not)
          const std::size_t bytes = static_cast<std::size_t>(std::max(img.width, 0)) *
                                    static_cast<std::size_t>(std::max(img.height, 0)) * 4;
          if (img.image.empty() || img.component != 4 || img.bits != 8 || img.image.size() != bytes) {
            const auto problem = imageProblems ? imageProblems->find(image) : decltype(imageProblems->end()){};
            const bool known = imageProblems && problem != imageProblems->end();
            throw AssetError("image " + std::to_string(image) + (img.uri.empty() ? "" : " ('" + img.uri.substr(0, 200) + "')") +
                             " could not be loaded (" + (known ? problem->second : "missing or unreadable") + ")");
          }
          TextureImage decoded{img.name, img.width, img.height, {}};
          if (consumable) decoded.rgba = std::move(consumable->images[static_cast<std::size_t>(image)].image);
          else decoded.rgba = img.image;
          scene.textures.push_back(std::move(decoded));
        }
        m.baseColorTexture = it->second;
      }
    }
    materialIndex.push_back(static_cast<int>(scene.materials.size()));
    scene.materials.push_back(std::move(m));
  }
  return materialIndex;
}

}  // namespace

namespace {

// The nodes of the scene to show: the default scene's (or the first), else every root.
std::vector<int> sceneRoots(const tinygltf::Model& model, const GltfNodeGraph& graph, Notes& notes) {
  std::vector<int> roots;
  if (model.scenes.empty()) {
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (graph.parent(static_cast<int>(i)) < 0) roots.push_back(static_cast<int>(i));
    return roots;
  }
  const int sceneIndex =
      model.defaultScene >= 0 && static_cast<std::size_t>(model.defaultScene) < model.scenes.size() ? model.defaultScene : 0;
  for (int node : model.scenes[static_cast<std::size_t>(sceneIndex)].nodes) {
    if (node < 0 || static_cast<std::size_t>(node) >= model.nodes.size())
      throw AssetError("scene " + std::to_string(sceneIndex) + ": node " + std::to_string(node) + " does not exist");
    if (graph.parent(node) >= 0) throw AssetError("scene " + std::to_string(sceneIndex) + ": node " + std::to_string(node) + " is not a root");
    roots.push_back(node);
  }
  if (model.scenes.size() > 1) notes.add("only one of the file's scenes is shown (the default one)");
  return roots;
}

// Per node: whether it is shown (under a root) and whether it moves (it or an ancestor is animated).
struct NodeStates {
  std::vector<char> shown, moves;
};
NodeStates nodeStates(const tinygltf::Model& model, const Rig& rig, const std::vector<int>& roots) {
  NodeStates s{std::vector<char>(model.nodes.size(), 0), std::vector<char>(model.nodes.size(), 0)};
  for (int r : roots) s.shown[static_cast<std::size_t>(r)] = 1;
  const GltfAnimation* animation = rig.animation();
  for (int node : rig.graph().order()) {
    const auto i = static_cast<std::size_t>(node);
    const int parent = rig.graph().parent(node);
    if (parent >= 0) {
      s.shown[i] = s.shown[static_cast<std::size_t>(parent)];
      s.moves[i] = s.moves[static_cast<std::size_t>(parent)];
    }
    if (animation && animation->animates(node)) s.moves[i] = 1;
  }
  return s;
}

// A skinned node's joints and inverse bind matrices (empty without a skin). Its skin matrices are
// the joints' globals times these; the node's own transform is ignored, as the spec says.
struct NodeSkin {
  std::vector<int> joints;
  std::vector<glm::mat4> inverseBind;
};
NodeSkin readNodeSkin(const tinygltf::Model& model, int node) {
  const tinygltf::Node& n = model.nodes[static_cast<std::size_t>(node)];
  NodeSkin out;
  if (n.skin < 0) return out;
  if (static_cast<std::size_t>(n.skin) >= model.skins.size())
    throw AssetError("node " + std::to_string(node) + ": skin " + std::to_string(n.skin) + " does not exist");
  const tinygltf::Skin& skin = model.skins[static_cast<std::size_t>(n.skin)];
  const std::string where = "skin " + std::to_string(n.skin);
  if (skin.joints.empty()) throw AssetError(where + " has no joints");
  if (skin.joints.size() > kMaxSkinJoints) throw AssetError(where + " has more than 65535 joints");
  for (int j : skin.joints)
    if (j < 0 || static_cast<std::size_t>(j) >= model.nodes.size())
      throw AssetError(where + ": joint node " + std::to_string(j) + " does not exist");
  out.joints = skin.joints;
  out.inverseBind.assign(out.joints.size(), glm::mat4(1.0f));
  if (skin.inverseBindMatrices < 0) return out;
  const std::vector<float> m = readAccessorFloats(model, skin.inverseBindMatrices, 16, "inverse bind matrices of " + where);
  if (m.size() / 16 < out.joints.size())
    throw AssetError(where + ": " + std::to_string(m.size() / 16) + " inverse bind matrices for " +
                     std::to_string(out.joints.size()) + " joints");
  for (std::size_t j = 0; j < out.joints.size(); ++j) {
    for (int k = 0; k < 16; ++k) out.inverseBind[j][k / 4][k % 4] = m[16 * j + static_cast<std::size_t>(k)];
    if (!finiteMatrix(out.inverseBind[j])) throw AssetError(where + ": inverse bind matrix " + std::to_string(j) + " is not finite");
  }
  return out;
}

// What the primitives of one shown node share while they are imported.
struct NodeImport {
  const tinygltf::Model& model;
  std::shared_ptr<Rig> rig;
  int node;
  bool moves;
  NodeSkin skin;
  glm::mat4 restWorld;
};

// A skinned or moving primitive: a character whose skin matrices follow the rig.
void importMovingPrimitive(const NodeImport& n, PrimitiveData d, std::string name, int material, Scene& scene) {
  Character c;
  c.name = std::move(name);
  c.mesh = meshOf<SkinnedVertex>(d);
  c.material = material;
  const std::shared_ptr<Rig> rig = n.rig;
  if (!n.skin.joints.empty()) {
    for (int j : n.skin.joints) c.jointNames.push_back(n.model.nodes[static_cast<std::size_t>(j)].name);
    c.skinMatrices = [rig, skin = n.skin](double t) {
      const std::vector<glm::mat4> globals = rig->globalsAt(t);
      std::vector<glm::mat4> matrices(skin.joints.size());
      for (std::size_t j = 0; j < skin.joints.size(); ++j)
        matrices[j] = globals[static_cast<std::size_t>(skin.joints[j])] * skin.inverseBind[j];
      return matrices;
    };
  } else {
    c.jointNames.push_back(n.model.nodes[static_cast<std::size_t>(n.node)].name);
    c.skinMatrices = [rig, node = n.node](double t) {
      return std::vector<glm::mat4>{rig->globalsAt(t)[static_cast<std::size_t>(node)]};
    };
  }
  scene.characters.push_back(std::move(c));
}

using InstancedSets = std::map<std::pair<int, int>, std::size_t>;  // (mesh, primitive) -> static mesh set

// The primitives of one shown node's mesh: characters where they move, else static mesh sets
// (instanced where the node's transform is a similarity, baked otherwise).
void importNodeMesh(const NodeImport& n, const GltfImportOptions& options, const std::vector<int>& materials,
                    InstancedSets& instancedSet, Scene& scene, Notes& notes) {
  const int meshIndex = n.model.nodes[static_cast<std::size_t>(n.node)].mesh;
  const tinygltf::Mesh& mesh = n.model.meshes[static_cast<std::size_t>(meshIndex)];
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& primitive = mesh.primitives[p];
    const std::string what = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(p);
    if (primitive.mode >= 0 && primitive.mode < TINYGLTF_MODE_TRIANGLES) {
      notes.add("point and line primitives were skipped");
      continue;
    }
    if (primitive.mode > TINYGLTF_MODE_TRIANGLE_FAN) throw AssetError(what + ": unknown mode " + std::to_string(primitive.mode));
    if (primitive.material >= 0 && static_cast<std::size_t>(primitive.material) >= materials.size())
      throw AssetError(what + ": material " + std::to_string(primitive.material) + " does not exist");
    const int material = primitive.material >= 0 ? materials[static_cast<std::size_t>(primitive.material)] : -1;
    std::string name = options.label + "/" + (mesh.name.empty() ? "mesh " + std::to_string(meshIndex) : mesh.name);
    if (mesh.primitives.size() > 1) name += ":" + std::to_string(p);

    if (!n.skin.joints.empty() || n.moves) {
      PrimitiveData d = readPrimitive(n.model, primitive, what, n.skin.joints.size(), notes);
      if (d.normals.empty()) addFlatNormals(d);
      if (!d.indices.empty()) importMovingPrimitive(n, std::move(d), std::move(name), material, scene);
      continue;
    }
    const bool instanced = isSimilarity(n.restWorld);  // else baked: normals need the inverse transpose
    const auto key = std::make_pair(meshIndex, static_cast<int>(p));
    const auto it = instancedSet.find(key);
    if (instanced && it != instancedSet.end()) {
      scene.staticMeshes[it->second].worldFromModel.push_back(n.restWorld);
      continue;
    }
    PrimitiveData d = readPrimitive(n.model, primitive, what, 0, notes);
    if (d.normals.empty()) addFlatNormals(d);
    if (d.indices.empty()) continue;
    StaticMeshSet set{name, meshOf<StaticVertex>(d), {}, material};
    if (instanced) {
      set.worldFromModel.push_back(n.restWorld);
      instancedSet[key] = scene.staticMeshes.size();
    } else {
      set.mesh = bakedInto(set.mesh, n.restWorld);
      set.worldFromModel.push_back(glm::mat4(1.0f));
    }
    scene.staticMeshes.push_back(std::move(set));
  }
}

}  // namespace

// KHR_lights_punctual: light `index` of the file at a node whose world transform is `world` (its
// position the origin, its direction -z). Throws AssetError naming the light and the problem.
Light punctualLight(const tinygltf::Model& model, int index, const glm::mat4& world, int node) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.lights.size())
    throw AssetError("node " + std::to_string(node) + ": KHR_lights_punctual light " + std::to_string(index) + " does not exist");
  const tinygltf::Light& source = model.lights[static_cast<std::size_t>(index)];
  const std::string where = "KHR_lights_punctual light " + std::to_string(index) + (source.name.empty() ? "" : " '" + source.name + "'");
  const std::optional<LightType> type = punctualType(source.type);
  if (!type) throw AssetError(where + ": type must be point, spot or directional, not '" + source.type + "'");
  // A singular transform (a zero scale, an all-zero matrix) places nothing: the light would sit at
  // the origin or point down by default.
  if (!(std::abs(glm::determinant(glm::mat3(world))) > 1e-18f))
    throw AssetError("node " + std::to_string(node) + " (" + where + "): its transform is singular (a zero scale or matrix), so the light has no place or direction");
  Light light;
  light.type = *type;
  light.wsPosition = glm::vec3(world[3]);
  light.wsDirection = glm::normalize(glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f));
  if (!source.color.empty()) {
    if (source.color.size() != 3) throw AssetError(where + ": color must be 3 numbers");
    light.color = glm::vec3(static_cast<float>(source.color[0]), static_cast<float>(source.color[1]), static_cast<float>(source.color[2]));
  }
  light.intensity = static_cast<float>(source.intensity);
  light.range = static_cast<float>(source.range);  // 0: unbounded, as tinygltf reads an absent range
  light.innerHalfAngle = static_cast<float>(source.spot.innerConeAngle);
  light.outerHalfAngle = static_cast<float>(source.spot.outerConeAngle);
  if (const std::string problem = sceneLightProblem(light); !problem.empty()) throw AssetError(where + ": " + problem);
  return light;
}

// The lights at the shown nodes (KHR_lights_punctual's node extension), at rest.
void importPunctualLights(const tinygltf::Model& model, const GltfNodeGraph& graph, const NodeStates& states,
                          const std::vector<glm::mat4>& restGlobals, Scene& scene) {
  for (int node : graph.order()) {
    const auto i = static_cast<std::size_t>(node);
    if (!states.shown[i]) continue;
    const auto extension = model.nodes[i].extensions.find("KHR_lights_punctual");
    if (extension == model.nodes[i].extensions.end()) continue;
    const tinygltf::Value& light = extension->second.Get("light");
    if (!light.IsInt()) throw AssetError("node " + std::to_string(node) + ": KHR_lights_punctual.light must be an index");
    if (scene.lights.size() == kMaxSceneLights)  // each node carrying a light is a light of its own
      throw AssetError("more than " + std::to_string(kMaxSceneLights) + " nodes carry KHR_lights_punctual lights (the file defines " +
                       std::to_string(model.lights.size()) + "), over the limit of " + std::to_string(kMaxSceneLights) + " lights in a scene");
    scene.lights.push_back(punctualLight(model, light.Get<int>(), restGlobals[i], node));
  }
}

namespace {

GltfImportResult importModel(const tinygltf::Model& model, tinygltf::Model* consumable, const GltfImportOptions& options,
                             Scene& scene) {
  Notes notes;
  GltfImportResult result;
  for (std::size_t i = 0; i < model.animations.size(); ++i)
    result.animationNames.push_back(model.animations[i].name.empty() ? "animation " + std::to_string(i)
                                                                     : model.animations[i].name);
  if (!finiteMatrix(options.placement)) throw AssetError("the model's placement is not finite");
  noteUnsupportedFeatures(model, notes);
  const std::vector<int> materials = importMaterials(model, consumable, options.imageProblems, scene, notes);

  std::vector<std::string> animationNotes;
  auto rig = std::make_shared<Rig>(GltfNodeGraph(model), chooseAnimation(model, options.animation, animationNotes),
                                   options.placement);
  for (const std::string& note : animationNotes) notes.add(note);
  if (const GltfAnimation* a = rig->animation()) {
    result.animation = a->name();
    result.animationSeconds = a->duration();
  }
  const NodeStates states = nodeStates(model, *rig, sceneRoots(model, rig->graph(), notes));
  const std::vector<glm::mat4> restGlobals = rig->globalsAt(0.0);
  for (const glm::mat4& m : restGlobals)
    if (!finiteMatrix(m)) throw AssetError("a node's transform is not finite");

  InstancedSets instancedSet;
  for (int node : rig->graph().order()) {
    const auto i = static_cast<std::size_t>(node);
    const tinygltf::Node& n = model.nodes[i];
    if (!states.shown[i] || n.mesh < 0) continue;
    if (static_cast<std::size_t>(n.mesh) >= model.meshes.size())
      throw AssetError("node " + std::to_string(node) + ": mesh " + std::to_string(n.mesh) + " does not exist");
    const NodeImport import{model, rig, node, states.moves[i] != 0, readNodeSkin(model, node), restGlobals[i]};
    importNodeMesh(import, options, materials, instancedSet, scene, notes);
  }
  importPunctualLights(model, rig->graph(), states, restGlobals, scene);
  result.notes = notes.take();
  return result;
}

}  // namespace

GltfImportResult importGltf(const tinygltf::Model& model, const GltfImportOptions& options, Scene& scene) {
  return importModel(model, nullptr, options, scene);
}

GltfImportResult importGltf(tinygltf::Model&& model, const GltfImportOptions& options, Scene& scene) {
  return importModel(model, &model, options, scene);
}

}  // namespace shadowfit
