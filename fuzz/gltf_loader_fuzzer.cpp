// libFuzzer target for the glTF loader: any bytes, as .glb or .gltf, through tinygltf, our checks,
// the import into scene parts and the animation. A bad file must end in AssetError; anything else
// (a crash, a sanitizer report, another exception, a leak, a hang) is a finding. How to run it:
// README, "Fuzzing the loader".
#include "asset/asset_error.hpp"
#include "asset/gltf_document.hpp"
#include "asset/gltf_import.hpp"
#include "scene/skeleton.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace shadowfit;
  GltfLoadLimits limits;
  limits.externalFiles = false;           // no reads outside the input
  limits.maxFileBytes = 64u << 20;        // keeps each run far below libFuzzer's memory limit
  limits.maxImagePixels = 2048u * 2048u;
  try {
    const GltfDocument document = loadGltfMemory(data, size, "/nonexistent-fuzz-dir", limits);
    for (const char* animation : {"", "1"}) {
      Scene scene;
      GltfImportOptions options;
      options.animation = animation;
      try {
        importGltf(document.model, options, scene);
      } catch (const AssetError&) {
        continue;  // e.g. no animation 1
      }
      scene.finalize();
      for (double t : {0.0, 0.37, 1.9}) {
        const SceneFrame frame = scene.evaluate(t);
        for (std::size_t c = 0; c < scene.characters.size(); ++c) {
          const SkinnedMesh& mesh = scene.characters[c].mesh;
          for (std::size_t v = 0; v < mesh.vertices.size() && v < 4096; ++v)
            (void)skinPosition(mesh.vertices[v], frame.skinMatrices[c]);
        }
      }
    }
  } catch (const AssetError&) {
  }
  return 0;
}
