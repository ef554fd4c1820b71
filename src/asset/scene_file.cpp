#include "asset/scene_file.hpp"

#include "asset/asset_error.hpp"
#include "asset/gltf_document.hpp"
#include "asset/gltf_import.hpp"
#include "asset/obj_import.hpp"
#include "scene/scene_lights.hpp"
#include "scene/shapes.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

namespace shadowfit {
namespace {

using nlohmann::json;
constexpr double kCameraLoopSeconds = 20.0;
constexpr float kDefaultFovDegrees = 50.0f;

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Field readers that name the field in their errors ("models[1].scale must be ...").
class Fields {
 public:
  Fields(const json& object, std::string where, std::set<std::string> allowed) : object_(object), where_(std::move(where)) {
    if (!object.is_object())
      throw AssetError((where_.empty() ? std::string("the scene file's top level") : where_) + " must be a JSON object, not " +
                       object.type_name());
    for (const auto& item : object.items())
      if (!allowed.count(item.key())) throw AssetError(field(item.key()) + " is not a known field");
  }
  bool has(const char* key) const { return object_.contains(key); }
  std::string field(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  const json& at(const char* key) const { return object_.at(key); }

  double number(const char* key, double fallback, double min, double max) const {
    if (!has(key)) return fallback;
    const json& v = object_.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < min || v.get<double>() > max)
      throw AssetError(field(key) + " must be a number in [" + trim(min) + ", " + trim(max) + "]");
    return v.get<double>();
  }
  std::string string(const char* key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    if (!object_.at(key).is_string()) throw AssetError(field(key) + " must be a string");
    return object_.at(key).get<std::string>();
  }
  bool boolean(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    if (!object_.at(key).is_boolean()) throw AssetError(field(key) + " must be true or false");
    return object_.at(key).get<bool>();
  }
  template <int N>
  glm::vec<N, float> vector(const char* key, glm::vec<N, float> fallback, float limit = 1.0e6f) const {
    return glm::vec<N, float>(vectorD<N>(key, glm::vec<N, double>(fallback), limit));
  }
  // The same in double: positions, re-based on the scene's origin before they become floats.
  template <int N>
  glm::vec<N, double> vectorD(const char* key, glm::vec<N, double> fallback, double limit = 1.0e6) const {
    if (!has(key)) return fallback;
    const json& v = object_.at(key);
    glm::vec<N, double> out;
    const bool ok = v.is_array() && v.size() == N && std::all_of(v.begin(), v.end(), [&](const json& x) {
                      return x.is_number() && std::isfinite(x.get<double>()) && std::abs(x.get<double>()) <= limit;
                    });
    if (!ok)
      throw AssetError(field(key) + " must be an array of " + std::to_string(N) + " numbers within +-" + trim(limit));
    for (int i = 0; i < N; ++i) out[i] = v[static_cast<std::size_t>(i)].get<double>();
    return out;
  }

 private:
  static std::string trim(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  const json& object_;
  std::string where_;
};

glm::vec3 direction(const Fields& f, const char* key, const glm::vec3& fallback) {
  const glm::vec3 d = f.vector<3>(key, fallback);
  if (glm::length(d) < 1e-6f) throw AssetError(f.field(key) + " must not be zero");
  return glm::normalize(d);
}

// The model's placement in render space: its translation less the scene's origin, in double.
glm::mat4 modelPlacement(const Fields& f, const glm::dvec3& origin) {
  const glm::vec3 translation(f.vectorD<3>("translation", glm::dvec3(0.0)) - origin);
  const auto scale = static_cast<float>(f.number("scale", 1.0, 1e-6, 1e6));
  glm::quat rotation(1.0f, 0.0f, 0.0f, 0.0f);
  if (f.has("rotation") && f.has("rotationDegrees"))
    throw AssetError(f.field("rotation") + " and rotationDegrees are exclusive");
  if (f.has("rotation")) {
    const glm::vec4 q = f.vector<4>("rotation", glm::vec4(0, 0, 0, 1));
    if (glm::length(q) < 1e-6f) throw AssetError(f.field("rotation") + " must be a non-zero quaternion [x, y, z, w]");
    rotation.x = q.x, rotation.y = q.y, rotation.z = q.z, rotation.w = q.w;
    rotation = glm::normalize(rotation);
  } else if (f.has("rotationDegrees")) {
    const glm::vec3 e = glm::radians(f.vector<3>("rotationDegrees", glm::vec3(0.0f), 1e5f));
    rotation = glm::angleAxis(e.z, glm::vec3(0, 0, 1)) * glm::angleAxis(e.y, glm::vec3(0, 1, 0)) *
               glm::angleAxis(e.x, glm::vec3(1, 0, 0));
  }
  return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
         glm::scale(glm::mat4(1.0f), glm::vec3(scale));
}

// Where a scene JSON's render space is centred: for models far out (their mean translation, read
// in double, beyond kRebaseDistance) that mean rounded to whole units, so that models at a million
// units render as near the origin; else the file's own origin.
glm::dvec3 modelsOrigin(const json& models) {
  glm::dvec3 sum(0.0);
  for (const json& m : models) {
    if (!m.is_object() || !m.contains("translation")) continue;  // at the origin
    const json& t = m["translation"];
    if (!t.is_array() || t.size() != 3 || !std::all_of(t.begin(), t.end(), [](const json& x) {
          return x.is_number() && std::isfinite(x.get<double>()) && std::abs(x.get<double>()) <= 1e6;
        }))
      continue;  // Fields reports it
    sum += glm::dvec3(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  }
  const glm::dvec3 mean = models.empty() ? glm::dvec3(0.0) : sum / static_cast<double>(models.size());
  return glm::length(mean) >= kRebaseDistance ? glm::round(mean) : glm::dvec3(0.0);
}

// Geometry far from the origin inside the model files themselves (a node translated by 1e6):
// instances and joints moved by the rounded centre of the static bounds (of the characters' joints
// at t = 0 when there is no static geometry), computed in double, so that render space stays near
// the origin where float precision is fine. Returns the shift (also added to worldOrigin); the
// automatic camera and lights are placed after this, from the re-based bounds. The model files'
// own matrices were already floats: a far character keeps float's precision at its distance (6 cm
// at 1e6) in its joints' placement; a scene JSON translation places it exactly (modelsOrigin).
glm::dvec3 rebaseFarGeometry(Scene& scene) {
  Aabb bounds;
  for (const StaticMeshSet& s : scene.staticMeshes) bounds.extend(s.bounds());
  if (bounds.empty())
    for (const Character& c : scene.characters)
      for (const glm::mat4& m : c.skinMatrices(0.0)) bounds.extend(glm::vec3(m[3]));
  if (bounds.empty() || glm::length(bounds.center()) < kRebaseDistance) return glm::dvec3(0.0);
  const glm::dvec3 shift = glm::round(glm::dvec3(bounds.center()));
  auto moved = [shift](glm::mat4 m) {
    m[3] = glm::vec4(glm::vec3(glm::dvec3(m[3]) - shift), m[3].w);
    return m;
  };
  for (StaticMeshSet& s : scene.staticMeshes)
    for (glm::mat4& m : s.worldFromModel) m = moved(m);
  for (Light& light : scene.lights) light.wsPosition = glm::vec3(glm::dvec3(light.wsPosition) - shift);
  for (Character& c : scene.characters)
    c.skinMatrices = [skin = std::move(c.skinMatrices), moved](double t) {
      std::vector<glm::mat4> matrices = skin(t);
      for (glm::mat4& m : matrices) m = moved(m);
      return matrices;
    };
  scene.worldOrigin += shift;
  return shift;
}

// A camera path moved by -shift (the keys a scene file gave, after rebaseFarGeometry).
CameraPath shifted(const CameraPath& path, const glm::dvec3& shift) {
  std::vector<CameraKey> keys = path.keys();
  for (CameraKey& k : keys) {
    k.pose.wsEye = glm::vec3(glm::dvec3(k.pose.wsEye) - shift);
    k.pose.wsTarget = glm::vec3(glm::dvec3(k.pose.wsTarget) - shift);
  }
  return CameraPath(std::move(keys));
}

// Radius of the sphere around the box, never 0 (a single point still gets a view and a cone).
float boundingRadius(const Aabb& box) { return std::max(0.5f * glm::length(box.size()), 1e-3f); }

// An error inside a model file; its message already starts with that file's path.
class ModelFileError : public AssetError {
 public:
  using AssetError::AssetError;
};

// The notes as lines: each text once, with its file, or with how many files share it (a scene of
// 103 glTF files used to print the same two notes 103 times each).
std::vector<std::string> groupedNotes(const std::vector<std::pair<std::string, std::string>>& perFile) {
  std::vector<std::string> texts;
  std::map<std::string, std::vector<std::string>> files;
  for (const auto& [file, text] : perFile) {
    std::vector<std::string>& these = files[text];
    if (these.empty()) texts.push_back(text);
    if (std::find(these.begin(), these.end(), file) == these.end()) these.push_back(file);
  }
  std::vector<std::string> lines;
  for (const std::string& text : texts) {
    const std::vector<std::string>& these = files[text];
    if (these.size() == 1) {
      lines.push_back(these.front() + ": " + text);
      continue;
    }
    std::string names;
    for (std::size_t i = 0; i < std::min<std::size_t>(these.size(), 3); ++i) names += (i ? ", " : "") + these[i];
    if (these.size() > 3) names += " and " + std::to_string(these.size() - 3) + " more";
    lines.push_back(text + " (" + std::to_string(these.size()) + " files: " + names + ")");
  }
  return lines;
}

// One glTF entry's import: its meshes, materials and characters, its notes and animation line.
// `lastUse`: no later entry imports `document` again, so its decoded images move into the scene.
void importGltfModel(Scene& scene, LoadedSceneFile& out, const std::string& path, const GltfImportOptions& options,
                     GltfDocument& document, bool lastUse) {
  GltfImportOptions withProblems = options;
  withProblems.imageProblems = &document.imageProblems;
  const GltfImportResult imported =
      lastUse ? importGltf(std::move(document.model), withProblems, scene) : importGltf(document.model, withProblems, scene);
  for (const std::string& w : document.warnings) out.perFile.emplace_back(path, w);
  for (const std::string& n : imported.notes) out.perFile.emplace_back(path, n);
  if (!imported.animation.empty()) {
    std::ostringstream line;
    line << path << ": animation '" << imported.animation << "' (" << imported.animationSeconds << " s)";
    out.animations.push_back(line.str());
    out.animationSeconds = std::max(out.animationSeconds, imported.animationSeconds);
  }
}

// What one entry added to the scene: its static sets' range and first instances, the placement
// it had, its triangles, and whether it added nothing else (no characters), so that a later
// entry of the same file and animation can reuse its meshes as more instances.
struct ImportedModel {
  std::size_t firstSet = 0;
  std::vector<std::size_t> instances;  // per set of the range: the instances this entry added
  glm::dmat4 placement{1.0};
  std::size_t triangles = 0;
  bool staticOnly = false;
};

// The triangles an entry would add, checked before it allocates anything: a list naming one large
// model many times is refused at the entry that passes the limit, not after all are loaded.
void requireRoomFor(const Scene& scene, std::size_t triangles, const std::string& path) {
  const std::size_t total = scene.triangleCount() + triangles;
  if (total > kMaxSceneTriangles)
    throw AssetError(path + ": the models add up to " + std::to_string(total) + " triangles, over the limit of " +
                     std::to_string(kMaxSceneTriangles));
}

// Each distinct model file read and parsed once, however many entries name it; and what each
// (file, animation) entry imported first.
class DocumentCache {
 public:
  explicit DocumentCache(bool allowOutsidePaths) { limits_.allowOutsidePaths = allowOutsidePaths; }
  GltfDocument& get(const std::string& path) {
    if (const auto failure = failed_.find(path); failure != failed_.end()) std::rethrow_exception(failure->second);
    auto it = documents_.find(path);
    if (it == documents_.end()) it = documents_.emplace(path, loadGltfFile(path, limits_)).first;
    return it->second;
  }
  // Reads and parses the glTF files among `paths` not read yet on every core, their images decoded
  // there (a 100-file scene's load is mostly image decoding). A file that fails keeps its error for
  // get(), so that errors still surface in the list's order.
  void prefetch(const std::vector<std::string>& paths) {
    std::vector<std::string> todo;
    for (const std::string& p : paths)
      if (lowerExtension(p) != ".obj" && !documents_.count(p) && std::find(todo.begin(), todo.end(), p) == todo.end()) todo.push_back(p);
    if (todo.size() < 2) return;
    std::vector<std::optional<GltfDocument>> loaded(todo.size());
    std::vector<std::exception_ptr> errors(todo.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      for (std::size_t i = next++; i < todo.size(); i = next++) try {
          loaded[i].emplace(loadGltfFile(todo[i], limits_));
        } catch (...) {
          errors[i] = std::current_exception();
        }
    };
    std::vector<std::thread> threads(std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), todo.size()) - 1);
    for (std::thread& t : threads) t = std::thread(work);
    work();
    for (std::thread& t : threads) t.join();
    for (std::size_t i = 0; i < todo.size(); ++i)
      if (errors[i]) failed_.emplace(todo[i], errors[i]);
      else documents_.emplace(todo[i], std::move(*loaded[i]));
  }
  // How many entries name each file (a file named once gives its images to the scene: namedOnce).
  void countUses(const std::vector<std::string>& paths) {
    for (const std::string& p : paths) ++uses_[p];
  }
  bool namedOnce(const std::string& path) const {
    const auto it = uses_.find(path);
    return it == uses_.end() || it->second == 1;
  }
  const ImportedModel* imported(const std::string& key) const {
    const auto it = imported_.find(key);
    return it == imported_.end() ? nullptr : &it->second;
  }
  void remember(const std::string& key, ImportedModel model) { imported_.emplace(key, std::move(model)); }

 private:
  GltfLoadLimits limits_;
  std::map<std::string, GltfDocument> documents_;
  std::map<std::string, std::exception_ptr> failed_;  // prefetch's
  std::map<std::string, int> uses_;
  std::map<std::string, ImportedModel> imported_;
};

// A repeat of a static-only entry: its sets gain the same instances, moved from the first
// entry's placement to this one's (both similarities, so the product is one too).
void addInstancesOf(const ImportedModel& first, const glm::mat4& placement, Scene& scene) {
  const glm::mat4 move(glm::dmat4(placement) * glm::inverse(first.placement));
  for (std::size_t k = 0; k < first.instances.size(); ++k) {
    std::vector<glm::mat4>& worldFromModel = scene.staticMeshes[first.firstSet + k].worldFromModel;
    for (std::size_t j = 0; j < first.instances[k]; ++j)  // the first entry's are the set's first
      worldFromModel.push_back(move * worldFromModel[j]);
  }
}

// Appends one glTF file to the scene; notes and animation names prefixed with the file (once per
// file). A file named again with the same animation and no characters shares the first entry's
// meshes and materials: instances, not copies.
void addModel(Scene& scene, LoadedSceneFile& out, const std::string& path, const GltfImportOptions& options,
              DocumentCache& documents) {
  const std::string key = path + "\n" + options.animation;
  if (const ImportedModel* first = documents.imported(key)) {
    requireRoomFor(scene, first->triangles, path);
    if (first->staticOnly) return addInstancesOf(*first, options.placement, scene);
  }
  ImportedModel record;
  record.firstSet = scene.staticMeshes.size();
  record.placement = glm::dmat4(options.placement);
  const std::size_t trianglesBefore = scene.triangleCount(), charactersBefore = scene.characters.size();
  try {
    if (lowerExtension(path) == ".obj") {
      ObjImportResult imported = importObjFile(path, ObjImportOptions{options.placement, options.label});
      for (const std::string& n : imported.notes) out.perFile.emplace_back(path, n);
      scene.characters.push_back(std::move(imported.cage));
    } else {
      importGltfModel(scene, out, path, options, documents.get(path), documents.namedOnce(path));
    }
  } catch (const AssetError& e) {
    throw ModelFileError(path + ": " + e.what());
  }
  for (std::size_t k = record.firstSet; k < scene.staticMeshes.size(); ++k)
    record.instances.push_back(scene.staticMeshes[k].worldFromModel.size());
  record.triangles = scene.triangleCount() - trianglesBefore;
  record.staticOnly = scene.characters.size() == charactersBefore;
  requireRoomFor(scene, 0, path);
  documents.remember(key, std::move(record));
}

void requireTriangles(const Scene& scene, const std::string& path) {
  const std::size_t triangles = scene.triangleCount();
  if (triangles == 0) throw AssetError(path + ": no triangles to draw");
  if (triangles > kMaxSceneTriangles)
    throw AssetError(path + ": " + std::to_string(triangles) + " triangles, over the limit of " +
                     std::to_string(kMaxSceneTriangles));
}

}  // namespace

bool isSceneFilePath(const std::string& name) {
  const std::string ext = lowerExtension(name);
  return ext == ".gltf" || ext == ".glb" || ext == ".obj" || ext == ".json";
}

Aabb animatedBounds(const Scene& scene, double seconds) {
  Aabb bounds = scene.staticBounds();
  const int samples = scene.characters.empty() || seconds <= 0.0 ? 1 : 48;
  for (int i = 0; i < samples; ++i) bounds.extend(scene.evaluate(seconds * i / std::max(1, samples - 1)).wsBounds);
  return bounds;
}

void addGroundPlane(Scene& scene, const Aabb& bounds) {
  const glm::vec3 size = bounds.size();
  const float extent = std::max({size.x, size.z, 0.5f * size.y, 1e-3f});
  const float half = 2.0f * extent;  // room for a low sun's long shadows
  const glm::vec2 center(bounds.center().x, bounds.center().z);
  StaticMeshSet ground{"ground", {}, {glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, bounds.min.y - 1e-3f * extent, 0.0f))}};
  shapes::addTiledGround(ground.mesh, center - half, center + half, 16, 16, {0.55f, 0.52f, 0.47f}, {0.62f, 0.60f, 0.55f});
  scene.staticMeshes.push_back(std::move(ground));
}

void placeLights(Scene& scene, const Aabb& bounds) {
  const glm::vec3 center = bounds.center();
  const float radius = boundingRadius(bounds);
  // The default scene's low sun (about 30 degrees up): long shadows across the ground.
  scene.sun.type = LightType::Sun;
  scene.sun.wsDirection = glm::normalize(glm::vec3(-0.75f, -0.5f, 0.35f));
  scene.sun.color = {1.0f, 0.95f, 0.85f};
  scene.sun.intensity = 2.2f;
  // A spot light up and to the side, its cone a little wider than the model.
  scene.spot.type = LightType::Spot;
  scene.spot.wsPosition = center + radius * glm::vec3(1.2f, 2.4f, 1.6f);
  scene.spot.wsDirection = glm::normalize(center - scene.spot.wsPosition);
  const float distance = glm::length(center - scene.spot.wsPosition);
  scene.spot.outerHalfAngle = std::min(1.2f, 1.3f * std::atan(radius / distance));
  scene.spot.innerHalfAngle = 0.8f * scene.spot.outerHalfAngle;
  scene.spot.color = {1.0f, 0.9f, 0.75f};
  scene.spot.intensity = 1.8f;
  // A lamp beside the model at two thirds of its height, just outside its bounds: shadows thrown
  // outward on every side, and onto the ground.
  scene.point.type = LightType::Point;
  scene.point.wsPosition = glm::vec3(bounds.max.x + 0.3f * radius, bounds.min.y + 0.67f * bounds.size().y + 0.2f * radius,
                                     center.z + 0.3f * radius);
  scene.point.color = {1.0f, 0.85f, 0.65f};
  scene.point.intensity = 2.0f;
}

CameraPath framingCameraPath(const Scene& scene, const Aabb& bounds) {
  const float fov = glm::radians(kDefaultFovDegrees);
  auto fitDistance = [fov](const Aabb& box) {  // the whole bounding sphere in view
    return boundingRadius(box) / std::sin(0.5f * fov);
  };
  // Closeness over the loop: wide at the start and end, a close-up low on the moving figures and
  // their shadows around t = 10..12.5. Keys every 2.5 s orbit once; targets follow the figures.
  const double step = 2.5;
  const float closeness[] = {0.0f, 0.35f, 0.7f, 0.9f, 1.0f, 1.0f, 0.6f, 0.3f, 0.0f};
  std::vector<CameraKey> keys;
  for (int k = 0; k <= 8; ++k) {
    const double t = k * step;
    Aabb focus;
    if (!scene.characters.empty()) {
      const SceneFrame frame = scene.evaluate(t);
      for (std::size_t c = 0; c < scene.characters.size(); ++c)
        focus.extend(skinnedBounds(scene.characters[c].influenceBounds, frame.skinMatrices[c]));
    }
    if (focus.empty()) focus = bounds;
    const float w = closeness[k];
    const glm::vec3 low(focus.center().x, focus.min.y + 0.3f * focus.size().y, focus.center().z);
    const glm::vec3 target = glm::mix(bounds.center(), low, w);
    const float distance = glm::mix(1.4f * fitDistance(bounds), 1.1f * fitDistance(focus), w);
    const float az = glm::radians(30.0f + 360.0f * static_cast<float>(t / kCameraLoopSeconds));
    const float el = glm::radians(glm::mix(28.0f, 12.0f, w));
    const glm::vec3 offset = distance * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    keys.push_back(CameraKey{t, CameraPose{target + offset, target, fov}});
  }
  keys.back().pose = keys.front().pose;  // seamless loop
  return CameraPath(std::move(keys));
}

namespace {

// A scene file's JSON, size- and depth-limited.
json parseSceneJson(const std::string& path) {
  constexpr std::uint64_t kMaxSceneFileBytes = 16u << 20;
  constexpr int kMaxDepth = 16;  // the schema nests 4 deep
  try {
    const std::vector<std::uint8_t> text = readRegularFile(path, kMaxSceneFileBytes);
    return json::parse(text.begin(), text.end(), [](int depth, json::parse_event_t, json&) {
      if (depth > kMaxDepth) throw AssetError("JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
      return true;
    });
  } catch (const json::exception& e) {
    // nlohmann's "[json.exception.parse_error.101] parse error at line L, column C: WHAT" as
    // "FILE line L column C: WHAT".
    static const std::regex located(R"(^\[json\.exception\.[a-z_]+\.\d+\] parse error at line (\d+), column (\d+): (.*)$)");
    std::smatch m;
    const std::string what = e.what();
    if (std::regex_match(what, m, located))
      throw AssetError(path + " line " + m[1].str() + " column " + m[2].str() + ": not valid JSON: " + m[3].str());
    throw AssetError(path + ": not valid JSON: " + what);
  } catch (const AssetError& e) {
    throw AssetError(path + ": " + e.what());
  }
}

// A model's "animation": a name, "none", or an index (as a number or its digits).
std::string animationChoice(const Fields& model, const std::string& fallback) {
  if (model.has("animation") && model.at("animation").is_number_unsigned())
    return std::to_string(model.at("animation").get<std::uint64_t>());
  if (model.has("animation") && !model.at("animation").is_string())
    throw AssetError(model.field("animation") + " must be a name, \"none\" or an index (a whole number from 0)");
  return model.string("animation", fallback);
}

// The file's models, placed around the scene's world origin (set here from them).
void addSceneModels(const json& models, const std::filesystem::path& folder, const SceneFileOptions& options,
                    LoadedSceneFile& out, DocumentCache& documents) {
  Scene& scene = out.scene;
  if (models.size() > kMaxSceneModels)
    throw AssetError("models names " + std::to_string(models.size()) + " models, over the limit of " +
                     std::to_string(kMaxSceneModels));
  scene.worldOrigin = modelsOrigin(models);
  std::vector<std::pair<std::string, GltfImportOptions>> planned;  // every entry checked, then the files read at once
  for (std::size_t i = 0; i < models.size(); ++i) {
    const Fields model(models[i], "models[" + std::to_string(i) + "]",
                       {"file", "translation", "rotation", "rotationDegrees", "scale", "animation"});
    const std::string file = model.string("file", "");
    if (file.empty()) throw AssetError(model.field("file") + " must name a .gltf, .glb or .obj file");
    GltfImportOptions import;
    import.placement = modelPlacement(model, scene.worldOrigin);
    import.animation = animationChoice(model, options.animation);
    import.label = std::filesystem::path(file).stem().string();
    if (const std::string problem = outsidePathProblem(file, model.field("file"), options.allowOutsidePaths); !problem.empty())
      throw AssetError(problem);
    const std::filesystem::path resolved = std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : folder / file;
    std::error_code error;
    if (std::filesystem::is_directory(resolved, error))
      throw AssetError(model.field("file") + " names a folder ('" + file + "'), not a .gltf, .glb or .obj file");
    planned.emplace_back(resolved.lexically_normal().string(), import);
  }
  std::vector<std::string> paths;
  for (const auto& [path, import] : planned) paths.push_back(path);
  documents.countUses(paths);
  documents.prefetch(paths);
  for (const auto& [path, import] : planned) addModel(scene, out, path, import, documents);
}

// The file's camera keys, in the scene's re-based coordinates.
CameraPath readCameraPath(const json& keys, const glm::dvec3& worldOrigin) {
  if (!keys.is_array() || keys.empty()) throw AssetError("camera must be a non-empty array of keys");
  std::vector<CameraKey> cameraKeys;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Fields k(keys[i], "camera[" + std::to_string(i) + "]", {"time", "eye", "target", "fovDegrees"});
    const double previous = cameraKeys.empty() ? -1.0 : cameraKeys.back().time;
    const double t = k.number("time", i == 0 ? 0.0 : previous + 1.0, 0.0, 1e6);
    if (i == 0 && t != 0.0) throw AssetError(k.field("time") + " must be 0 for the first key");
    if (i > 0 && t <= previous) throw AssetError(k.field("time") + " must increase");
    if (!k.has("eye") || !k.has("target")) throw AssetError(k.field("eye") + " and target are required");
    CameraPose pose{glm::vec3(k.vectorD<3>("eye", {}) - worldOrigin), glm::vec3(k.vectorD<3>("target", {}) - worldOrigin),
                    glm::radians(static_cast<float>(k.number("fovDegrees", kDefaultFovDegrees, 1.0, 170.0)))};
    if (glm::length(pose.wsTarget - pose.wsEye) < 1e-6f) throw AssetError(k.field("target") + " must differ from eye");
    cameraKeys.push_back(CameraKey{t, pose});
  }
  return CameraPath(std::move(cameraKeys));
}

// What a scene JSON file says besides its models' geometry.
struct SceneFileExtras {
  bool ground = true;
  std::optional<CameraPath> cameraPath;
  const json* sun = nullptr;
  const json* spot = nullptr;
  const json* point = nullptr;
  const json* lights = nullptr;
};

SceneFileExtras readSceneJson(const json& root, const std::string& path, const SceneFileOptions& options,
                              LoadedSceneFile& out, DocumentCache& documents) {
  SceneFileExtras extras;
  const Fields top(root, "", {"models", "ground", "sun", "spot", "point", "lights", "camera"});
  if (!top.has("models") || !top.at("models").is_array() || top.at("models").empty())
    throw AssetError("models must be a non-empty array");
  extras.ground = top.boolean("ground", true);
  addSceneModels(top.at("models"), std::filesystem::path(path).parent_path(), options, out, documents);
  if (top.has("sun")) extras.sun = &top.at("sun");
  if (top.has("spot")) extras.spot = &top.at("spot");
  if (top.has("point")) extras.point = &top.at("point");
  if (top.has("lights")) extras.lights = &top.at("lights");
  if (top.has("camera")) extras.cameraPath = readCameraPath(top.at("camera"), out.scene.worldOrigin);
  return extras;
}

// A light's size (Light::size) for soft shadows: a directional light's "angularDiameterDegrees"
// (0..20), a spot's or point's "radius" in metres (0..1000); `fallback` where the field is absent.
float lightSizeField(const Fields& f, LightType type, float fallback) {
  if (type == LightType::Sun && f.has("radius")) throw AssetError(f.field("radius") + " is a local light's; a directional light takes angularDiameterDegrees");
  if (type == LightType::Sun)
    return f.has("angularDiameterDegrees") ? glm::radians(static_cast<float>(f.number("angularDiameterDegrees", 0.0, 0.0, 20.0))) : fallback;
  if (f.has("angularDiameterDegrees")) throw AssetError(f.field("angularDiameterDegrees") + " is a directional light's; a local light takes radius");
  return f.has("radius") ? static_cast<float>(f.number("radius", 0.0, 0.0, 1e3)) : fallback;
}

// A field that means nothing for the light's type is a mistake, not a default: a directional
// light has no position or range, a point light no direction, target or cone.
void refuseFieldsOfOtherTypes(const Fields& f, LightType type) {
  const std::vector<const char*> foreign = type == LightType::Sun     ? std::vector<const char*>{"position", "range"}
                                           : type == LightType::Point ? std::vector<const char*>{"direction", "target", "innerAngleDegrees", "outerAngleDegrees"}
                                                                      : std::vector<const char*>{};
  for (const char* key : foreign)
    if (f.has(key))
      throw AssetError(f.field(key) + " means nothing for a " + (type == LightType::Sun ? "directional" : "point") + " light");
}

// One entry of "lights" (KHR_lights_punctual's vocabulary): type point, spot or directional; a
// position (point, spot) in the file's coordinates; a direction or a target (spot, directional);
// range in metres (0 or absent: unbounded), cone angles in degrees, colour and intensity.
Light readListedLight(const json& entry, const std::string& where, const glm::dvec3& origin) {
  const Fields f(entry, where,
                 {"type", "position", "direction", "target", "range", "innerAngleDegrees", "outerAngleDegrees", "color", "intensity",
                  "radius", "angularDiameterDegrees"});
  const std::string type = f.string("type", "");
  const std::optional<LightType> known = punctualType(type);
  if (!known) throw AssetError(f.field("type") + " must be \"point\", \"spot\" or \"directional\"");
  Light light;
  light.type = *known;
  refuseFieldsOfOtherTypes(f, light.type);
  if (light.type != LightType::Sun) {
    if (!f.has("position")) throw AssetError(f.field("position") + " is required for a " + type + " light");
    light.wsPosition = glm::vec3(f.vectorD<3>("position", glm::dvec3(0.0)) - origin);
  }
  if (light.type != LightType::Point) {
    if (f.has("direction") && f.has("target")) throw AssetError(f.field("direction") + " and target are exclusive");
    if (f.has("target")) {
      const glm::vec3 target(f.vectorD<3>("target", glm::dvec3(0.0)) - origin);
      if (glm::length(target - light.wsPosition) < 1e-6f) throw AssetError(f.field("target") + " must differ from position");
      light.wsDirection = glm::normalize(target - light.wsPosition);
    } else {
      light.wsDirection = direction(f, "direction", glm::vec3(0.0f, -1.0f, 0.0f));
    }
  }
  light.range = static_cast<float>(f.number("range", 0.0, 0.0, 1e9));
  light.outerHalfAngle = glm::radians(static_cast<float>(f.number("outerAngleDegrees", 45.0, 0.01, 90.0)));
  light.innerHalfAngle = glm::radians(static_cast<float>(
      f.number("innerAngleDegrees", 0.0, 0.0, std::nextafter(glm::degrees(static_cast<double>(light.outerHalfAngle)), 0.0))));
  light.color = f.vector<3>("color", glm::vec3(1.0f), 1e3f);
  light.intensity = static_cast<float>(f.number("intensity", 1.0, 0.0, 1e6));
  light.size = lightSizeField(f, light.type, 0.0f);
  if (const std::string problem = sceneLightProblem(light); !problem.empty()) throw AssetError(where + ": " + problem);
  return light;
}

// The lights the file sets, over the placed defaults; positions in the file's coordinates.
void readSceneLights(const SceneFileExtras& extras, Scene& scene, std::vector<std::string>& notes) {
  const glm::dvec3 origin = scene.worldOrigin;
  if (extras.sun) {
    const Fields sun(*extras.sun, "sun", {"direction", "color", "intensity", "angularDiameterDegrees"});
    scene.sun.size = lightSizeField(sun, LightType::Sun, scene.sun.size);
    scene.sun.wsDirection = direction(sun, "direction", scene.sun.wsDirection);
    scene.sun.color = sun.vector<3>("color", scene.sun.color, 1e3f);
    scene.sun.intensity = static_cast<float>(sun.number("intensity", scene.sun.intensity, 0.0, 1e3));
  }
  if (extras.spot) {
    const Fields spot(*extras.spot, "spot",
                      {"position", "target", "innerAngleDegrees", "outerAngleDegrees", "color", "intensity", "radius"});
    scene.spot.size = lightSizeField(spot, LightType::Spot, scene.spot.size);
    scene.spot.wsPosition = glm::vec3(spot.vectorD<3>("position", glm::dvec3(scene.spot.wsPosition) + origin) - origin);
    const glm::vec3 target(spot.vectorD<3>("target", glm::dvec3(scene.spot.wsPosition + scene.spot.wsDirection) + origin) - origin);
    if (glm::length(target - scene.spot.wsPosition) < 1e-6f) throw AssetError("spot.target must differ from spot.position");
    scene.spot.wsDirection = glm::normalize(target - scene.spot.wsPosition);
    scene.spot.outerHalfAngle = glm::radians(static_cast<float>(
        spot.number("outerAngleDegrees", glm::degrees(scene.spot.outerHalfAngle), 1.0, 80.0)));
    scene.spot.innerHalfAngle = glm::radians(static_cast<float>(
        spot.number("innerAngleDegrees", glm::degrees(scene.spot.innerHalfAngle), 0.0, glm::degrees(scene.spot.outerHalfAngle))));
    scene.spot.color = spot.vector<3>("color", scene.spot.color, 1e3f);
    scene.spot.intensity = static_cast<float>(spot.number("intensity", scene.spot.intensity, 0.0, 1e3));
  }
  if (extras.lights) {
    const json& list = *extras.lights;
    if (!list.is_array()) throw AssetError("lights must be an array");
    if (scene.lights.size() + list.size() > kMaxSceneLights)
      throw AssetError("lights: " + std::to_string(scene.lights.size() + list.size()) + " lights, over the limit of " +
                       std::to_string(kMaxSceneLights));
    for (std::size_t i = 0; i < list.size(); ++i) {
      scene.lights.push_back(readListedLight(list[i], "lights[" + std::to_string(i) + "]", origin));
      if (scene.lights.back().type != LightType::Sun && scene.lights.back().size > 0.0f)
        notes.push_back("lights[" + std::to_string(i) + "].radius: the lamps' shadows are hard (soft shadows and their truth are the main "
                        "light's: \"spot\" or \"point\" with radius, --light spot|point); kept, unused");
    }
  }
  if (extras.point) {
    const Fields point(*extras.point, "point", {"position", "color", "intensity", "radius"});
    scene.point.size = lightSizeField(point, LightType::Point, scene.point.size);
    scene.point.wsPosition = glm::vec3(point.vectorD<3>("position", glm::dvec3(scene.point.wsPosition) + origin) - origin);
    scene.point.color = point.vector<3>("color", scene.point.color, 1e3f);
    scene.point.intensity = static_cast<float>(point.number("intensity", scene.point.intensity, 0.0, 1e3));
  }
}

}  // namespace

LoadedSceneFile loadSceneFile(const std::string& path, const SceneFileOptions& options) {
  LoadedSceneFile out;
  Scene& scene = out.scene;
  DocumentCache documents(options.allowOutsidePaths);
  scene.name = std::filesystem::path(path).filename().string();
  SceneFileExtras extras;
  json root;  // outlives `extras`, which points into it
  if (lowerExtension(path) == ".json") {
    root = parseSceneJson(path);
    try {
      extras = readSceneJson(root, path, options, out, documents);
    } catch (const ModelFileError&) {
      throw;
    } catch (const AssetError& e) {
      throw AssetError(path + ": " + e.what());
    }
  } else {
    GltfImportOptions import;
    import.animation = options.animation;
    import.label = std::filesystem::path(path).stem().string();
    addModel(scene, out, path, import, documents);
  }
  const bool ground = options.ground ? *options.ground : extras.ground;
  requireTriangles(scene, path);

  std::optional<CameraPath> cameraPath = extras.cameraPath;
  if (const glm::dvec3 shift = rebaseFarGeometry(scene); cameraPath && shift != glm::dvec3(0.0))
    cameraPath = shifted(*cameraPath, shift);
  scene.finalize();
  const Aabb bounds = animatedBounds(scene, out.animationSeconds);
  if (ground) addGroundPlane(scene, bounds);
  placeLights(scene, bounds);
  scene.cameraPath = cameraPath ? *cameraPath : framingCameraPath(scene, bounds);
  std::vector<std::string> lightNotes;
  try {
    readSceneLights(extras, scene, lightNotes);
  } catch (const AssetError& e) {
    throw AssetError(path + ": " + e.what());
  }
  for (const std::string& n : lightNotes) out.perFile.emplace_back(path, n);
  out.notes = groupedNotes(out.perFile);
  scene.finalize();
  return out;
}

}  // namespace shadowfit
