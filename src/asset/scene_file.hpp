// Scenes from files: one glTF model (.gltf / .glb) or Catmull-Clark cage (.obj, obj_import.hpp)
// framed automatically, or a JSON scene file (.json) composing several models with transforms, the lights, the ground and a camera path
// (schema in docs/reference/scene-files.md). Loaded models get a tiled ground plane under them, a
// low sun for long shadows, a spot light aimed at them and a looping camera path that orbits
// from a wide view to a close-up of the shadows and back; each is overridable.
#pragma once

#include "scene/scene.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shadowfit {

// Limits of a loaded scene (scene files and the glTF they name): the model entries of a scene
// JSON, and the triangles of the whole scene (instances counted: what is drawn).
inline constexpr std::size_t kMaxSceneModels = 1000;
inline constexpr std::size_t kMaxSceneTriangles = 20'000'000;
// Geometry whose static bounds centre lies farther than this from the origin is re-based (see
// Scene::worldOrigin).
inline constexpr float kRebaseDistance = 1000.0f;

struct SceneFileOptions {
  std::string animation;       // for every model that does not name one ("" the first, "none")
  std::optional<bool> ground;  // overrides the file's choice (default on)
  // Model, buffer and image paths may leave the scene file's (or asset's) folder: absolute or
  // climbing out with "..". Off by default (--allow-outside-paths).
  bool allowOutsidePaths = false;
};

struct LoadedSceneFile {
  Scene scene;
  // "FILE: unsupported thing ...", one each; a note many files share is one line naming how many
  // ("TEXT (103 files: a.glb, b.glb, c.glb and 100 more)").
  std::vector<std::string> notes;
  std::vector<std::pair<std::string, std::string>> perFile;  // (file, text) as noted while loading
  std::vector<std::string> animations;  // "FILE: animation 'NAME' (S s)" per animated model
  double animationSeconds = 0.0;         // the longest
};

bool isSceneFilePath(const std::string& name);  // ends in .gltf, .glb, .obj or .json
// Throws AssetError whose message starts with the offending file's path.
LoadedSceneFile loadSceneFile(const std::string& path, const SceneFileOptions& options = {});

// The automatic parts, for scenes built in code too: bounds of everything the scene shows over
// [0, seconds] (sampled), and the ground, lights and camera path fitted to them.
Aabb animatedBounds(const Scene& scene, double seconds);
void addGroundPlane(Scene& scene, const Aabb& bounds);
void placeLights(Scene& scene, const Aabb& bounds);
// Orbits once in 20 s: wide on `bounds`, closing in on the characters (their bounds at each key)
// around t = 10..12.5, wide again. Needs scene.finalize().
CameraPath framingCameraPath(const Scene& scene, const Aabb& bounds);

}  // namespace shadowfit
