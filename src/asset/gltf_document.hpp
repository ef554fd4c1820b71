// Reading a glTF 2.0 file (.gltf with its external or data-URI buffers and images, or .glb) into
// tinygltf's model, defensively: the file, every buffer and image are size-limited, the JSON is
// checked for depth and for buffer views that leave their buffer before tinygltf sees it (it
// trusts them), and images are decoded only after their dimensions are checked. What this does not
// check (accessor ranges, indices, joints, hierarchy) gltf_import.cpp checks as it reads.
#pragma once

#include "asset/asset_error.hpp"

#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace shadowfit {

struct GltfLoadLimits {
  std::uint64_t maxFileBytes = std::uint64_t{2} << 30;  // the file and each external buffer or image
  std::uint64_t maxImagePixels = std::uint64_t{8192} * 8192;
  int maxJsonDepth = 64;
  bool externalFiles = true;  // false: any uri that is not a data URI is an error (the fuzzer)
  // false: a buffer or image uri must stay inside the asset's folder (no absolute paths, no ".."
  // climbing out, checked on the percent-decoded path); true: --allow-outside-paths.
  bool allowOutsidePaths = false;
};

// Why `path` (a uri's percent-decoded path, or a scene file's model path) may not be read from
// `where` under the path policy above, or empty when it may.
std::string outsidePathProblem(const std::string& path, const std::string& where, bool allowOutside);

struct GltfDocument {
  tinygltf::Model model;
  std::vector<std::string> warnings;  // tinygltf's, one per line, and the images left empty
  std::map<int, std::string> imageProblems;  // images that could not be decoded (left empty), and why
};

// The whole of a regular file, refusing devices, pipes and files over `maxBytes` (which would hang
// or exhaust memory). Throws AssetError.
std::vector<std::uint8_t> readRegularFile(const std::string& path, std::uint64_t maxBytes);

// Throws AssetError naming the problem (without the file name; callers add it).
GltfDocument loadGltfFile(const std::string& path, const GltfLoadLimits& limits = {});
// A GLB (glTF binary) of this JSON text and BIN payload (no BIN chunk when empty), padded as the
// spec asks. Under 4 GiB in all.
std::vector<std::uint8_t> packGlb(std::string json, const std::vector<std::uint8_t>& bin);

// `baseDir` resolves relative uris; a .glb is recognised by its magic.
GltfDocument loadGltfMemory(const std::uint8_t* bytes, std::size_t size, const std::string& baseDir,
                            const GltfLoadLimits& limits = {});

}  // namespace shadowfit
