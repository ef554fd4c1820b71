// The fuzzer's seed corpus (fuzz/corpus, including every input a fuzzing run found) as a
// regression suite in the ordinary build: each file loads and imports, or is refused with
// AssetError; nothing else may escape, and the sanitizer preset checks the memory.
#include "asset/asset_error.hpp"
#include "asset/gltf_document.hpp"
#include "asset/gltf_import.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace shadowfit {
namespace {

TEST(FuzzCorpus, EveryInputLoadsOrIsRefusedCleanly) {
  const std::filesystem::path folder = std::filesystem::path(SHADOWFIT_SOURCE_DIR) / "fuzz" / "corpus";
  int files = 0, loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ++files;
    GltfLoadLimits limits;
    limits.externalFiles = false;  // as the fuzzer runs it
    try {
      const GltfDocument document = loadGltfMemory(bytes.data(), bytes.size(), folder.string(), limits);
      Scene scene;
      importGltf(document.model, GltfImportOptions{}, scene);
      scene.finalize();
      (void)scene.evaluate(0.5);
      ++loaded;
    } catch (const AssetError&) {
      // refused with a message: fine
    }
  }
  EXPECT_GE(files, 5);
  EXPECT_GE(loaded, 4) << "the sample models (strip .glb/.gltf, quad, grid) load";
}

}  // namespace
}  // namespace shadowfit
