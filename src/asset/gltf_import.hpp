// A loaded glTF model turned into testbed scene parts: each mesh primitive becomes a static mesh
// set (instanced per node), a skinned character (node with a skin), or a one-joint character (a
// mesh under an animated node); materials and their base-colour images come along. Everything
// that indexes something is checked; what the testbed does not use is reported once per kind in
// GltfImportResult::notes instead of being dropped silently.
#pragma once

#include "asset/gltf_document.hpp"
#include "scene/scene.hpp"

#include <map>
#include <string>
#include <vector>

namespace shadowfit {

struct GltfImportOptions {
  // Which animation plays: "" the first, "none" the rest pose, a name or a decimal index.
  std::string animation;
  glm::mat4 placement{1.0f};  // world-from-file
  std::string label = "model";  // prefix of the mesh names
  // GltfDocument::imageProblems: why an image a material uses is empty (for the error).
  const std::map<int, std::string>* imageProblems = nullptr;
};

struct GltfImportResult {
  std::vector<std::string> animationNames;
  std::string animation;  // the one that plays, empty for none
  double animationSeconds = 0.0;
  std::vector<std::string> notes;  // unsupported features, one line each
};

// Appends to `scene` (call scene.finalize() afterwards). Throws AssetError.
GltfImportResult importGltf(const tinygltf::Model& model, const GltfImportOptions& options, Scene& scene);
// The same, moving the model's decoded images into the scene instead of copying them (a large
// scene's load spent ~0.6 s of 1.1 s copying them): `model` is left without its images.
GltfImportResult importGltf(tinygltf::Model&& model, const GltfImportOptions& options, Scene& scene);

}  // namespace shadowfit
