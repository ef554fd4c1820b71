// Bounds-checked reads of glTF accessors: every element must lie inside its buffer view and the
// view inside its buffer's data, counts are capped before anything is allocated, sparse
// substitutions are applied, and integer components are converted as the glTF spec says
// (normalized to [0, 1] / [-1, 1] when the accessor says so).
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace shadowfit {

// The most elements one accessor may hold (2^28, ~268M): more is an absurd count.
constexpr std::uint64_t kMaxAccessorElements = std::uint64_t{1} << 28;
// An accessor without a buffer view (all zeros until sparse substitutions) may hold 2^24.
constexpr std::uint64_t kMaxZeroAccessorElements = std::uint64_t{1} << 24;

// `components` values per element, as float. `what` names the accessor's use in errors
// ("POSITION of mesh 2 primitive 0"). Throws AssetError.
std::vector<float> readAccessorFloats(const tinygltf::Model& model, int accessor, int components,
                                      const std::string& what);
// Unsigned integer (byte, short, int) components, not normalized: indices and joints.
std::vector<std::uint32_t> readAccessorUInts(const tinygltf::Model& model, int accessor, int components,
                                             const std::string& what);
// The element count, checked against the cap.
std::size_t accessorCount(const tinygltf::Model& model, int accessor, const std::string& what);

}  // namespace shadowfit
