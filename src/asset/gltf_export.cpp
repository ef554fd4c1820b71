#include "asset/gltf_export.hpp"

#include "asset/asset_error.hpp"
#include "scene/scene_lights.hpp"
#include "util/atomic_file.hpp"

#include <shadowfit/light_fit.hpp>
#include <tiny_gltf.h>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include "report/image.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

namespace shadowfit {
namespace {

// Appends tightly packed elements to buffer 0 with a buffer view and accessor; returns the
// accessor's index.
class BufferWriter {
 public:
  explicit BufferWriter(tinygltf::Model& model) : model_(model) { model_.buffers.resize(1); }

  template <typename T>
  int add(const std::vector<T>& elements, int componentType, int type, bool withBounds = false) {
    tinygltf::Accessor accessor;
    accessor.bufferView = addView(elements.data(), elements.size() * sizeof(T));
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.count = elements.size();
    if constexpr (requires { T::length(); }) {
      if (withBounds && !elements.empty()) addBounds(accessor, elements);
    }
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  // POSITION and animation inputs must carry min/max.
  template <typename T>
  static void addBounds(tinygltf::Accessor& accessor, const std::vector<T>& elements) {
    {
      const int n = T::length();
      accessor.minValues.assign(static_cast<std::size_t>(n), 1e300);
      accessor.maxValues.assign(static_cast<std::size_t>(n), -1e300);
      for (const T& e : elements)
        for (int c = 0; c < n; ++c) {
          accessor.minValues[static_cast<std::size_t>(c)] = std::min(accessor.minValues[static_cast<std::size_t>(c)], double(e[c]));
          accessor.maxValues[static_cast<std::size_t>(c)] = std::max(accessor.maxValues[static_cast<std::size_t>(c)], double(e[c]));
        }
    }
  }

  // A buffer view over a copy of `bytes`, 4-byte aligned in buffer 0.
  int addView(const void* bytes, std::size_t size) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    data.resize(data.size() + size);
    if (size) std::memcpy(data.data() + view.byteOffset, bytes, size);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

template <typename Vertex>
tinygltf::Primitive primitive(BufferWriter& writer, const MeshData<Vertex>& mesh, int material) {
  std::vector<glm::vec3> positions, normals, colors;
  std::vector<glm::vec2> texcoords;
  for (const Vertex& v : mesh.vertices) {
    positions.push_back(v.position);
    normals.push_back(v.normal);
    colors.push_back(v.albedo);
    texcoords.push_back(v.texcoord);
  }
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  p.attributes["POSITION"] = writer.add(positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, true);
  p.attributes["NORMAL"] = writer.add(normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3);
  p.attributes["COLOR_0"] = writer.add(colors, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3);
  p.attributes["TEXCOORD_0"] = writer.add(texcoords, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2);
  p.indices = writer.add(mesh.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR);
  p.material = material;
  return p;
}

std::vector<double> columnMajor(const glm::mat4& m) {
  std::vector<double> out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push_back(m[c][r]);
  return out;
}

// The scene's textures (as PNG) and materials.
void writeMaterials(const Scene& scene, BufferWriter& writer, tinygltf::Model& model) {
  for (const TextureImage& image : scene.textures) {
    tinygltf::Image out;
    out.name = image.name;
    out.mimeType = "image/png";
    const std::vector<std::uint8_t> png = encodePng(Image{image.width, image.height, image.rgba});
    out.bufferView = writer.addView(png.data(), png.size());
    model.images.push_back(out);
    tinygltf::Texture texture;
    texture.source = static_cast<int>(model.images.size()) - 1;
    model.textures.push_back(texture);
  }
  for (const Material& m : scene.materials) {
    tinygltf::Material out;
    out.name = m.name;
    out.pbrMetallicRoughness.baseColorFactor = {m.baseColorFactor.x, m.baseColorFactor.y, m.baseColorFactor.z,
                                                m.baseColorFactor.w};
    out.pbrMetallicRoughness.baseColorTexture.index = m.baseColorTexture;
    out.alphaMode = m.alphaMode == AlphaMode::Mask ? "MASK" : m.alphaMode == AlphaMode::Blend ? "BLEND" : "OPAQUE";
    out.alphaCutoff = m.alphaCutoff;
    out.doubleSided = m.doubleSided;
    model.materials.push_back(out);
  }
}

// Each static mesh set once, a node per instance.
void writeStaticMeshes(const Scene& scene, BufferWriter& writer, tinygltf::Model& model, tinygltf::Scene& root) {
  for (const StaticMeshSet& set : scene.staticMeshes) {
    if (set.mesh.indices.empty()) continue;
    tinygltf::Mesh mesh;
    mesh.name = set.name;
    mesh.primitives.push_back(primitive(writer, set.mesh, set.material));
    model.meshes.push_back(mesh);
    for (const glm::mat4& m : set.worldFromModel) {
      tinygltf::Node node;
      node.name = set.name;
      node.mesh = static_cast<int>(model.meshes.size()) - 1;
      if (m != glm::mat4(1.0f)) node.matrix = columnMajor(m);
      root.nodes.push_back(static_cast<int>(model.nodes.size()));
      model.nodes.push_back(node);
    }
  }
}

// A character's skin matrices at `times`, decomposed into per-joint keys.
struct JointKeys {
  std::vector<std::vector<glm::vec3>> translations, scales;
  std::vector<std::vector<glm::vec4>> rotations;
};
JointKeys sampleJoints(const Character& c, const std::vector<float>& times) {
  JointKeys k{std::vector<std::vector<glm::vec3>>(c.jointCount()), std::vector<std::vector<glm::vec3>>(c.jointCount()),
              std::vector<std::vector<glm::vec4>>(c.jointCount())};
  for (float t : times) {
    const std::vector<glm::mat4> skinMatrices = c.skinMatrices(t);
    for (std::size_t j = 0; j < c.jointCount(); ++j) {
      glm::vec3 scale, translation, skew;
      glm::quat rotation;
      glm::vec4 perspective;
      glm::decompose(skinMatrices[j], scale, rotation, translation, skew, perspective);
      rotation = glm::normalize(rotation);
      // Keep consecutive keys on the same hemisphere so LINEAR takes the short way.
      if (!k.rotations[j].empty() && glm::dot(glm::vec4(rotation.x, rotation.y, rotation.z, rotation.w), k.rotations[j].back()) < 0.0f)
        rotation = -rotation;
      k.translations[j].push_back(translation);
      k.rotations[j].push_back(glm::vec4(rotation.x, rotation.y, rotation.z, rotation.w));
      k.scales[j].push_back(scale);
    }
  }
  return k;
}

// The joints as root nodes whose global transforms are the skin matrices (identity inverse bind),
// their keys as channels of `animation` on the shared `timesAccessor`; returns the skin.
tinygltf::Skin writeJoints(const Character& c, const JointKeys& keys, int timesAccessor, BufferWriter& writer,
                           tinygltf::Model& model, tinygltf::Scene& root, tinygltf::Animation& animation) {
  tinygltf::Skin skin;
  for (std::size_t j = 0; j < c.jointCount(); ++j) {
    tinygltf::Node joint;
    joint.name = c.jointNames[j];
    const int node = static_cast<int>(model.nodes.size());
    skin.joints.push_back(node);
    root.nodes.push_back(node);
    model.nodes.push_back(joint);
    auto channel = [&](const char* targetPath, int output) {
      tinygltf::AnimationSampler sampler;
      sampler.input = timesAccessor;
      sampler.output = output;
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(sampler);
      tinygltf::AnimationChannel ch;
      ch.sampler = static_cast<int>(animation.samplers.size()) - 1;
      ch.target_node = node;
      ch.target_path = targetPath;
      animation.channels.push_back(ch);
    };
    channel("translation", writer.add(keys.translations[j], TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3));
    channel("rotation", writer.add(keys.rotations[j], TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4));
    const bool scaled = std::any_of(keys.scales[j].begin(), keys.scales[j].end(),
                                    [](const glm::vec3& s) { return glm::length(s - glm::vec3(1.0f)) > 1e-5f; });
    if (scaled) channel("scale", writer.add(keys.scales[j], TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3));
  }
  return skin;
}

// The character's skinned mesh and its node, on the last skin written.
void writeSkinnedMesh(const Character& c, BufferWriter& writer, tinygltf::Model& model, tinygltf::Scene& root) {
  tinygltf::Mesh mesh;
  mesh.name = c.name;
  tinygltf::Primitive p = primitive(writer, c.mesh, c.material);
  std::vector<glm::u16vec4> joints;
  std::vector<glm::vec4> weights;
  for (const SkinnedVertex& v : c.mesh.vertices) {
    joints.push_back(v.joints);
    weights.push_back(v.weights);
  }
  p.attributes["JOINTS_0"] = writer.add(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4);
  p.attributes["WEIGHTS_0"] = writer.add(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4);
  mesh.primitives.push_back(p);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = c.name;
  node.mesh = static_cast<int>(model.meshes.size()) - 1;
  node.skin = static_cast<int>(model.skins.size()) - 1;
  root.nodes.push_back(static_cast<int>(model.nodes.size()));
  model.nodes.push_back(node);
}

}  // namespace

// Scene::lights as KHR_lights_punctual lights, one node each: the light at the node's origin,
// shining down its -z (as the importer reads them back).
void writeLights(const Scene& scene, tinygltf::Model& model, tinygltf::Scene& root) {
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    tinygltf::Light out;
    out.name = "light " + std::to_string(i);
    out.type = punctualTypeName(light.type);
    out.color = {light.color.r, light.color.g, light.color.b};
    out.intensity = light.intensity;
    out.range = light.range;  // 0: written as absent, unbounded
    out.spot.innerConeAngle = light.innerHalfAngle;
    out.spot.outerConeAngle = light.outerHalfAngle;
    tinygltf::Node node;
    node.name = out.name;
    if (light.type != LightType::Sun) node.translation = {light.wsPosition.x, light.wsPosition.y, light.wsPosition.z};
    if (light.type != LightType::Point) {  // the light's own view turned back: its -z is the direction
      const glm::quat q = glm::quat_cast(glm::transpose(glm::mat3(lightViewMatrix(light, glm::vec3(0.0f), 1.0f))));
      node.rotation = {q.x, q.y, q.z, q.w};
    }
    tinygltf::Value::Object extension;
    extension["light"] = tinygltf::Value(static_cast<int>(model.lights.size()));
    node.extensions["KHR_lights_punctual"] = tinygltf::Value(extension);
    root.nodes.push_back(static_cast<int>(model.nodes.size()));
    model.nodes.push_back(node);
    model.lights.push_back(out);
  }
}

void exportGltf(const Scene& scene, const std::string& path, const GltfExportOptions& options) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "shadowfit export";
  BufferWriter writer(model);
  tinygltf::Scene root;
  writeMaterials(scene, writer, model);
  if (!options.charactersOnly) writeStaticMeshes(scene, writer, model, root);
  if (!options.charactersOnly) writeLights(scene, model, root);

  // The characters: their joints' keys sampled at `times` into one animation.
  const int keyCount = std::max(2, static_cast<int>(std::lround(options.seconds * options.fps)) + 1);
  std::vector<float> times;
  for (int k = 0; k < keyCount; ++k) times.push_back(static_cast<float>(options.seconds * k / (keyCount - 1)));
  tinygltf::Animation animation;
  animation.name = "scene";
  int timesAccessor = -1;
  for (const Character& c : scene.characters) {
    if (c.mesh.indices.empty() || c.jointCount() == 0) continue;
    if (timesAccessor < 0) {
      std::vector<glm::vec1> t;
      for (float x : times) t.push_back(glm::vec1(x));
      timesAccessor = writer.add(t, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, true);
    }
    model.skins.push_back(writeJoints(c, sampleJoints(c, times), timesAccessor, writer, model, root, animation));
    writeSkinnedMesh(c, writer, model, root);
  }
  if (!animation.channels.empty()) model.animations.push_back(animation);
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4);
  model.scenes.push_back(root);
  model.defaultScene = 0;

  tinygltf::TinyGLTF gltf;
  std::ostringstream glb;
  if (!gltf.WriteGltfSceneToStream(&model, glb, false, true)) throw AssetError("cannot encode " + path);
  try {
    writeFileAtomically(path, glb.str());
  } catch (const FileWriteError& e) {
    throw AssetError(e.what());
  }
}

}  // namespace shadowfit
