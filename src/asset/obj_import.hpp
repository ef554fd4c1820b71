// Catmull-Clark control cages from Wavefront OBJ files (read by tinyobjloader, Debian's
// libtinyobjloader-dev, whose parser src/asset/tinyobj_impl.cpp compiles): the file's vertices
// (`v`) and faces (`f`) become one smooth character (Character::cageQuads), standing still,
// drawn as ACC patches. Everything else in the file (normals, texture coordinates, groups,
// materials) is left out; a cage must be consistently oriented, manifold quads, closed or open
// (what subdiv::analyseCage serves), every vertex in a face.
#pragma once

#include "scene/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace shadowfit {

inline constexpr std::size_t kMaxCageQuads = 250'000;
inline constexpr std::uint64_t kMaxObjFileBytes = 256u << 20;

struct ObjImportOptions {
  glm::mat4 placement{1.0f};  // world from the file's coordinates (rotation, translation, uniform scale)
  std::string label;          // the character's name
};

struct ObjImportResult {
  Character cage;
  std::vector<std::string> notes;  // what the parser warned of, one line each
};

// Throws AssetError naming the problem (faces and vertices numbered from 1, as in the file).
ObjImportResult importObjCage(std::string_view text, const ObjImportOptions& options);
// Reads the file (a regular file of at most kMaxObjFileBytes) and imports it.
ObjImportResult importObjFile(const std::string& path, const ObjImportOptions& options);

}  // namespace shadowfit
