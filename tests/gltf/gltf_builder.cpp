#include "gltf/gltf_builder.hpp"

#include "asset/gltf_document.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace shadowfit::test {
namespace {

int componentCount(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT4") return 16;
  throw std::invalid_argument("unknown accessor type " + type);
}

template <typename T>
int componentType() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return 5121;
  else if constexpr (std::is_same_v<T, std::uint16_t>) return 5123;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return 5125;
  else if constexpr (std::is_same_v<T, std::int8_t>) return 5120;
  else if constexpr (std::is_same_v<T, std::int16_t>) return 5122;
  else static_assert(sizeof(T) == 0, "unsupported component type");
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = bytes[i], b = i + 1 < bytes.size() ? bytes[i + 1] : 0u, c = i + 2 < bytes.size() ? bytes[i + 2] : 0u;
    const std::uint32_t v = (a << 16) | (b << 8) | c;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[v & 63] : '=';
  }
  return out;
}

}  // namespace

GltfBuilder::GltfBuilder() {
  json = {{"asset", {{"version", "2.0"}, {"generator", "shadowfit tests"}}}};
}

int GltfBuilder::add(const char* array, nlohmann::json object) {
  if (!json.contains(array)) json[array] = nlohmann::json::array();
  json[array].push_back(std::move(object));
  return static_cast<int>(json[array].size()) - 1;
}

int GltfBuilder::addView(const void* data, std::size_t bytes) {
  while (bin.size() % 4) bin.push_back(0);
  const std::size_t offset = bin.size();
  bin.resize(offset + bytes);
  if (bytes) std::memcpy(bin.data() + offset, data, bytes);
  return add("bufferViews", {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
}

int GltfBuilder::addFloats(const std::vector<float>& values, const char* type) {
  const int n = componentCount(type);
  const int view = addView(values.data(), values.size() * sizeof(float));
  nlohmann::json accessor = {{"bufferView", view}, {"componentType", 5126}, {"count", values.size() / static_cast<std::size_t>(n)}, {"type", type}};
  if (n == 3 && !values.empty()) {
    std::vector<float> lo(3, std::numeric_limits<float>::max()), hi(3, -std::numeric_limits<float>::max());
    for (std::size_t i = 0; i < values.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], values[i]);
      hi[i % 3] = std::max(hi[i % 3], values[i]);
    }
    accessor["min"] = lo;
    accessor["max"] = hi;
  }
  return add("accessors", accessor);
}

template <typename T>
int GltfBuilder::addIntegers(const std::vector<T>& values, const char* type, bool normalized) {
  const int n = componentCount(type);
  const int view = addView(values.data(), values.size() * sizeof(T));
  nlohmann::json accessor = {{"bufferView", view}, {"componentType", componentType<T>()},
                             {"count", values.size() / static_cast<std::size_t>(n)}, {"type", type}};
  if (normalized) accessor["normalized"] = true;
  return add("accessors", accessor);
}
template int GltfBuilder::addIntegers(const std::vector<std::uint8_t>&, const char*, bool);
template int GltfBuilder::addIntegers(const std::vector<std::uint16_t>&, const char*, bool);
template int GltfBuilder::addIntegers(const std::vector<std::uint32_t>&, const char*, bool);
template int GltfBuilder::addIntegers(const std::vector<std::int8_t>&, const char*, bool);
template int GltfBuilder::addIntegers(const std::vector<std::int16_t>&, const char*, bool);

std::vector<std::uint8_t> GltfBuilder::glb() const {
  nlohmann::json document = json;
  if (!bin.empty()) document["buffers"] = {{{"byteLength", bin.size()}}};
  return packGlb(document.dump(), bin);
}

std::string GltfBuilder::gltfWithDataUri() const {
  nlohmann::json document = json;
  if (!bin.empty())
    document["buffers"] = {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
  return document.dump(1);
}

void GltfBuilder::writeGltf(const std::string& path, const std::string& binName) const {
  nlohmann::json document = json;
  document["buffers"] = {{{"byteLength", bin.size()}, {"uri", binName}}};
  const std::string text = document.dump(1);
  writeBytes(path, std::vector<std::uint8_t>(text.begin(), text.end()));
  const std::string folder = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));
  writeBytes(folder + "/" + binName, bin);
}

void GltfBuilder::writeGlb(const std::string& path) const { writeBytes(path, glb()); }

void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace shadowfit::test
