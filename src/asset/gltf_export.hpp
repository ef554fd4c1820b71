// Writes a testbed scene as a glTF 2.0 binary (.glb) through tinygltf's writer: static mesh sets
// as meshes instanced by nodes, characters as skinned meshes whose joints (one node each, at the
// root, identity inverse bind matrices) carry translation / rotation / scale keys sampled from
// the scene's animation. So the built-in walker, or the whole default scene at any --copies,
// becomes a real skinned, animated asset for `--scene FILE.glb` (and a load-time benchmark).
#pragma once

#include "scene/scene.hpp"

#include <string>

namespace shadowfit {

struct GltfExportOptions {
  double seconds = 20.0;  // animation length sampled (the built-in scenes loop in 20 s)
  double fps = 30.0;      // keys per second (LINEAR in between)
  bool charactersOnly = false;  // leave the static meshes out (just the animated figures)
};

// Throws AssetError if the file cannot be written.
void exportGltf(const Scene& scene, const std::string& path, const GltfExportOptions& options = {});

}  // namespace shadowfit
