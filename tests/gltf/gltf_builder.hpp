// Writes glTF 2.0 files in code for the tests, the fuzzer's seed corpus and the load-time
// measurement: a JSON document plus one binary buffer, saved as .glb, as .gltf with the buffer in
// a data URI, or as .gltf with an external .bin. The JSON is public so tests can break it on
// purpose.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace shadowfit::test {

class GltfBuilder {
 public:
  GltfBuilder();

  // Appends `object` to the top-level array `array` and returns its index.
  int add(const char* array, nlohmann::json object);
  // A buffer view over `bytes` appended to the binary buffer (4-byte aligned).
  int addView(const void* data, std::size_t bytes);
  // A buffer view and accessor for `values`: `components` per element ("SCALAR", "VEC3", ...);
  // float VEC3 accessors get the min/max the spec asks POSITION to have.
  int addFloats(const std::vector<float>& values, const char* type);
  template <typename T>
  int addIntegers(const std::vector<T>& values, const char* type, bool normalized = false);

  std::vector<std::uint8_t> glb() const;
  std::string gltfWithDataUri() const;
  // FILE.gltf next to BIN_NAME (written in the same folder).
  void writeGltf(const std::string& path, const std::string& binName) const;
  void writeGlb(const std::string& path) const;

  nlohmann::json json;
  std::vector<std::uint8_t> bin;
};

void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes);

// The sample models (tests/gltf/gltf_samples.cpp).
// Two joints: "root" at the origin and "tip" 1 m above it; a vertical strip x in [-0.1, 0.1],
// y in [0, 2] (rows every 0.25 m): rows below y = 1 follow root, above follow tip, the row at 1
// half each. Animations: 0 "bend" (LINEAR: tip rotates about z, 0 at t = 0, 90 degrees at t = 1,
// 0 at t = 2), 1 "slide" (STEP: root at x = 0 until t = 1, then x = 1), 2 "cubic" (CUBICSPLINE
// on root's translation: x(0) = 0, x(2) = 2, out-tangent 4 at key 0, in-tangent 1 at key 1).
GltfBuilder skinnedStrip();
// A 2 x 2 m quad in the z = 0 plane facing +z, textured with a 2x2 PNG: top-left red, top-right
// green, bottom-left blue, bottom-right white (texture coordinate (0, 0) at the top-left).
GltfBuilder texturedQuad();
// A static height-field grid of about `triangles` triangles (indexed, with normals).
GltfBuilder grid(std::size_t triangles);

}  // namespace shadowfit::test
