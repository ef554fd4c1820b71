#include "asset/gltf_document.hpp"

#include <nlohmann/json.hpp>
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <optional>
#include <filesystem>
#include <fstream>
#include <set>
#include <map>
#include <sstream>

#include <sys/stat.h>

namespace shadowfit {
namespace {

using nlohmann::json;

// Extensions a file may list as required: only those whose data we read correctly.
const std::set<std::string> kSupportedRequiredExtensions = {"KHR_mesh_quantization", "KHR_lights_punctual"};

std::string firstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

}  // namespace

std::vector<std::uint8_t> readRegularFile(const std::string& path, std::uint64_t maxBytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw AssetError("cannot open '" + path + "': " + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) throw AssetError("'" + path + "' is not a regular file");
  const auto size = static_cast<std::uint64_t>(info.st_size);
  if (size > maxBytes)
    throw AssetError("'" + path + "' is " + std::to_string(size) + " bytes, over the limit of " +
                     std::to_string(maxBytes));
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    throw AssetError("cannot read '" + path + "'");
  return bytes;
}

namespace {

struct CallbackState {
  const GltfLoadLimits* limits;
  std::map<int, std::string>* imageProblems;  // decodeImage's: the images left empty, and why
  std::string baseDir;                         // what tinygltf joins every uri to
};

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  const auto* state = static_cast<const CallbackState*>(user);
  try {
    if (!state->limits->externalFiles) throw AssetError("external file '" + path + "' not allowed here");
    *out = readRegularFile(path, state->limits->maxFileBytes);
    return true;
  } catch (const AssetError& e) {
    if (err) *err += std::string(e.what()) + "\n";
    return false;
  }
}

bool fileExists(const std::string& path, void* user) {
  const auto* state = static_cast<const CallbackState*>(user);
  struct stat info {};
  return state->limits->externalFiles && ::stat(path.c_str(), &info) == 0;
}

// tinygltf joins even an absolute uri to the base folder ("BASE//abs/file"); an absolute uri
// reaches here only when the path policy allows it (checkExternalUris), and means itself.
std::string expandFilePath(const std::string& path, void* user) {
  const auto* state = static_cast<const CallbackState*>(user);
  const std::string prefix = state->baseDir + "/";
  if (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 && path[prefix.size()] == '/')
    return path.substr(prefix.size());
  return path;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing files is not allowed while loading\n";
  return false;
}

// tinygltf's image callback: checks the encoded image's dimensions before stb_image allocates.
// An image that cannot be decoded is left empty, its problem noted: it fails the load only if
// a material the testbed reads uses it (gltf_import.cpp), not when it is, say, an emissive map.
bool decodeImage(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                 const unsigned char* bytes, int size, void* user) {
  const auto* state = static_cast<const CallbackState*>(user);
  auto leaveEmpty = [&](const std::string& problem) {
    (*state->imageProblems)[index] = problem;
    return true;
  };
  int width = 0, height = 0, channels = 0;
  if (size <= 0 || !stbi_info_from_memory(bytes, size, &width, &height, &channels))
    return leaveEmpty("not an image stb_image can read (PNG, JPEG, ...)");
  if (width <= 0 || height <= 0 ||
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) > state->limits->maxImagePixels)
    return leaveEmpty(std::to_string(width) + "x" + std::to_string(height) + ", over the limit of " +
                      std::to_string(state->limits->maxImagePixels) + " pixels an image");
  stbi_uc* pixels = stbi_load_from_memory(bytes, size, &width, &height, &channels, 4);
  if (!pixels) return leaveEmpty(std::string("could not be decoded: ") + (stbi_failure_reason() ? stbi_failure_reason() : ""));
  image->width = width;
  image->height = height;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  stbi_image_free(pixels);
  return true;
}

std::uint64_t unsignedField(const json& object, const char* key, const std::string& where, std::uint64_t fallback) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (!it->is_number_unsigned() && !(it->is_number_integer() && it->get<std::int64_t>() >= 0))
    throw AssetError(where + "." + key + " is not a non-negative integer");
  return it->get<std::uint64_t>();
}

const json& arrayField(const json& root, const char* key) {
  static const json empty = json::array();
  const auto it = root.find(key);
  if (it == root.end()) return empty;
  if (!it->is_array()) throw AssetError(std::string("'") + key + "' is not an array");
  return *it;
}

// %XX decoded, as tinygltf does before it opens the file.
std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// Buffers' and images' external uris under the path policy (GltfLoadLimits::allowOutsidePaths).
void checkExternalUris(const json& root, const char* array, const GltfLoadLimits& limits) {
  const json& items = arrayField(root, array);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!items[i].is_object() || !items[i].contains("uri") || !items[i]["uri"].is_string()) continue;
    const std::string uri = items[i]["uri"].get<std::string>();
    if (uri.rfind("data:", 0) == 0) continue;
    const std::string where = std::string(array) + "[" + std::to_string(i) + "].uri";
    if (const std::string problem = outsidePathProblem(percentDecoded(uri), where, limits.allowOutsidePaths); !problem.empty())
      throw AssetError(problem);
  }
}

}  // namespace

std::string outsidePathProblem(const std::string& path, const std::string& where, bool allowOutside) {
  if (allowOutside) return {};
  const std::filesystem::path p(path);
  if (p.is_absolute() || path.find("://") != std::string::npos || path.rfind("file:", 0) == 0)
    return where + " '" + path + "' is absolute: only paths inside the asset's folder are read (--allow-outside-paths reads it)";
  const std::string normal = p.lexically_normal().generic_string();
  if (normal == ".." || normal.rfind("../", 0) == 0)
    return where + " '" + path + "' climbs out of the asset's folder (--allow-outside-paths reads it)";
  return {};
}

namespace {

// The file's KHR_lights_punctual lights (an empty array when it has none).
const json& punctualLights(const json& root) {
  static const json none = json::array();
  const auto extensions = root.find("extensions");
  if (extensions == root.end() || !extensions->is_object() || !extensions->contains("KHR_lights_punctual")) return none;
  return arrayField((*extensions)["KHR_lights_punctual"], "lights");
}

// A field tinygltf reads with a silent fallback when its type is wrong: present, it must be a
// finite number (arrays: of `count` numbers).
void requireNumbers(const json& object, const char* key, const std::string& where, std::size_t count = 1) {
  const auto it = object.find(key);
  if (it == object.end()) return;
  auto finite = [](const json& v) { return v.is_number() && std::isfinite(v.get<double>()); };
  const bool ok = count == 1 ? finite(*it) : it->is_array() && it->size() == count && std::all_of(it->begin(), it->end(), finite);
  if (!ok) throw AssetError(where + "." + key + " must be " + (count == 1 ? "a number" : std::to_string(count) + " numbers") + ", not " + it->dump());
}

const json& objectAt(const json& items, std::size_t i, const std::string& where) {
  if (!items[i].is_object()) throw AssetError(where + " is not an object");
  return items[i];
}

// The values tinygltf would replace by a default without a word (a light's intensity "x" read as 1,
// color "red" as white, alphaCutoff "x" as 0.5), and values that make a surface or a light vanish
// silently: refused by name.
void checkSilentDefaults(const json& root) {
  const json& materials = arrayField(root, "materials");
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const std::string where = "materials[" + std::to_string(i) + "]";
    const json& m = objectAt(materials, i, where);
    requireNumbers(m, "alphaCutoff", where);
    if (m.contains("alphaCutoff") && !(m["alphaCutoff"].get<double>() >= 0.0 && m["alphaCutoff"].get<double>() <= 1.0))
      throw AssetError(where + ".alphaCutoff " + m["alphaCutoff"].dump() + " is outside 0..1 (above 1 every texel is cut out: the surface vanishes)");
  }
  const json& nodes = arrayField(root, "nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string where = "nodes[" + std::to_string(i) + "]";
    const json& n = objectAt(nodes, i, where);
    requireNumbers(n, "rotation", where, 4);
    requireNumbers(n, "matrix", where, 16);
    if (n.contains("rotation") && std::all_of(n["rotation"].begin(), n["rotation"].end(), [](const json& c) { return c.get<double>() == 0.0; }))
      throw AssetError(where + ".rotation is a zero quaternion, not a rotation");
  }
  const json& lights = punctualLights(root);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const std::string where = "KHR_lights_punctual.lights[" + std::to_string(i) + "]";
    const json& l = objectAt(lights, i, where);
    if (!l.contains("type") || !l["type"].is_string()) throw AssetError(where + ".type is missing (point, spot or directional)");
    if (l["type"] == "spot" && !l.contains("spot")) throw AssetError(where + " is a spot light without its \"spot\" cone");
    requireNumbers(l, "intensity", where);
    requireNumbers(l, "color", where, 3);
    requireNumbers(l, "range", where);
    if (l.contains("spot")) {
      if (!l["spot"].is_object()) throw AssetError(where + ".spot is not an object");
      requireNumbers(l["spot"], "innerConeAngle", where + ".spot");
      requireNumbers(l["spot"], "outerConeAngle", where + ".spot");
    }
  }
}

// KHR_lights_punctual fields its type gives no meaning (a directional light's range, a point or
// directional light's spot cone): loaded as the type says, each said once.
std::vector<std::string> punctualFieldNotes(const json& root) {
  std::vector<std::string> notes;
  const json& lights = punctualLights(root);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const std::string type = lights[i].value("type", ""), where = "KHR_lights_punctual.lights[" + std::to_string(i) + "]";
    if (type == "directional" && lights[i].contains("range")) notes.push_back(where + ".range means nothing for a directional light: ignored");
    if (type != "spot" && lights[i].contains("spot")) notes.push_back(where + ".spot means nothing for a " + type + " light: ignored");
  }
  return notes;
}

// What tinygltf takes on trust: buffer sizes, buffer views inside their buffers, images' buffer
// views, required extensions. `binChunkBytes` is the GLB's BIN chunk length (-1 for .gltf).
json precheckJson(const char* text, std::size_t length, std::int64_t binChunkBytes, const GltfLoadLimits& limits) {
  json root;
  try {
    const int maxDepth = limits.maxJsonDepth;
    root = json::parse(text, text + length, [maxDepth](int depth, json::parse_event_t, json&) {
      if (depth > maxDepth) throw AssetError("JSON nested deeper than " + std::to_string(maxDepth) + " levels");
      return true;
    });
  } catch (const json::exception& e) {
    throw AssetError(std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) throw AssetError("the JSON is not an object");
  const auto asset = root.find("asset");
  if (asset == root.end() || !asset->is_object() || !asset->contains("version") || !(*asset)["version"].is_string())
    throw AssetError("no asset.version: not a glTF 2.0 file");
  const std::string version = (*asset)["version"].get<std::string>();
  if (version.rfind("2.", 0) != 0) throw AssetError("asset.version is '" + version + "', only glTF 2.x is supported");

  checkExternalUris(root, "buffers", limits);
  checkExternalUris(root, "images", limits);
  for (const json& name : arrayField(root, "extensionsRequired"))
    if (!name.is_string() || !kSupportedRequiredExtensions.count(name.get<std::string>()))
      throw AssetError("the file requires extension " + name.dump() + ", which shadowfit does not support");

  std::vector<std::uint64_t> bufferBytes;
  const json& buffers = arrayField(root, "buffers");
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const std::string where = "buffers[" + std::to_string(i) + "]";
    if (!buffers[i].is_object()) throw AssetError(where + " is not an object");
    const std::uint64_t bytes = unsignedField(buffers[i], "byteLength", where, 0);
    if (bytes > limits.maxFileBytes) throw AssetError(where + ".byteLength " + std::to_string(bytes) + " is over the limit");
    if (!buffers[i].contains("uri")) {
      if (binChunkBytes < 0) throw AssetError(where + " has no uri");
      if (i != 0) throw AssetError(where + " has no uri; only buffer 0 may use the GLB's BIN chunk");
      if (bytes > static_cast<std::uint64_t>(binChunkBytes))
        throw AssetError(where + ".byteLength " + std::to_string(bytes) + " is past the GLB's BIN chunk (" +
                         std::to_string(binChunkBytes) + " bytes)");
    }
    bufferBytes.push_back(bytes);
  }
  const json& views = arrayField(root, "bufferViews");
  for (std::size_t i = 0; i < views.size(); ++i) {
    const std::string where = "bufferViews[" + std::to_string(i) + "]";
    if (!views[i].is_object()) throw AssetError(where + " is not an object");
    const std::uint64_t buffer = unsignedField(views[i], "buffer", where, bufferBytes.size());
    if (buffer >= bufferBytes.size()) throw AssetError(where + ".buffer is not a buffer of the file");
    const std::uint64_t offset = unsignedField(views[i], "byteOffset", where, 0);
    const std::uint64_t bytes = unsignedField(views[i], "byteLength", where, 0);
    if (offset > bufferBytes[buffer] || bytes > bufferBytes[buffer] - offset)
      throw AssetError(where + " (bytes " + std::to_string(offset) + "+" + std::to_string(bytes) + ") is past buffer " +
                       std::to_string(buffer) + " (" + std::to_string(bufferBytes[buffer]) + " bytes)");
  }
  const json& images = arrayField(root, "images");
  for (std::size_t i = 0; i < images.size(); ++i) {
    const std::string where = "images[" + std::to_string(i) + "]";
    if (!images[i].is_object()) throw AssetError(where + " is not an object");
    if (images[i].contains("bufferView") && unsignedField(images[i], "bufferView", where, 0) >= views.size())
      throw AssetError(where + ".bufferView is not a buffer view of the file");
  }
  checkSilentDefaults(root);
  return root;
}

// base64 (RFC 4648, padding optional); nullopt on any other character.
std::optional<std::vector<std::uint8_t>> decodeBase64(const char* text, std::size_t length) {
  static const auto table = [] {
    std::array<std::int8_t, 256> t{};
    t.fill(-1);
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(alphabet[i])] = static_cast<std::int8_t>(i);
    return t;
  }();
  while (length > 0 && text[length - 1] == '=') --length;
  std::vector<std::uint8_t> out;
  out.reserve(length / 4 * 3 + 3);
  std::uint32_t bits = 0;
  int count = 0;
  for (std::size_t i = 0; i < length; ++i) {
    const std::int8_t v = table[static_cast<unsigned char>(text[i])];
    if (v < 0) return std::nullopt;
    bits = (bits << 6) | static_cast<std::uint32_t>(v);
    if (++count == 4) {
      out.insert(out.end(), {static_cast<std::uint8_t>(bits >> 16), static_cast<std::uint8_t>(bits >> 8), static_cast<std::uint8_t>(bits)});
      bits = 0;
      count = 0;
    }
  }
  if (count == 1) return std::nullopt;
  if (count == 2) out.push_back(static_cast<std::uint8_t>(bits >> 4));
  if (count == 3) out.insert(out.end(), {static_cast<std::uint8_t>(bits >> 10), static_cast<std::uint8_t>(bits >> 2)});
  return out;
}

// A .gltf whose largest buffer is a base64 data URI, rewritten as the equivalent GLB (that buffer
// decoded into the BIN chunk, moved to index 0): tinygltf then skips copying and decoding a
// string of tens of megabytes, which made a 1M-triangle embedded .gltf take ~2.7 s instead of
// ~0.4 s. Nullopt when the file has no data-URI buffer.
std::optional<std::vector<std::uint8_t>> embeddedBufferAsGlb(json root) {
  if (!root.contains("buffers")) return std::nullopt;
  json& buffers = root["buffers"];
  std::optional<std::size_t> largest;
  std::size_t largestLength = 0;
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const auto uri = buffers[i].find("uri");
    if (uri == buffers[i].end() || !uri->is_string()) continue;
    const std::string& text = uri->get_ref<const std::string&>();
    if (text.rfind("data:", 0) == 0 && text.find(";base64,") != std::string::npos && text.size() > largestLength) {
      largest = i;
      largestLength = text.size();
    }
  }
  if (!largest) return std::nullopt;
  const std::string& uri = buffers[*largest]["uri"].get_ref<const std::string&>();
  const std::size_t start = uri.find(";base64,") + 8;
  std::optional<std::vector<std::uint8_t>> data = decodeBase64(uri.data() + start, uri.size() - start);
  const std::string where = "buffers[" + std::to_string(*largest) + "]";
  if (!data) throw AssetError(where + ": the data URI is not valid base64");
  const std::uint64_t declared = buffers[*largest].value("byteLength", std::uint64_t{0});
  if (data->size() < declared)
    throw AssetError(where + ": the data URI holds " + std::to_string(data->size()) + " bytes, byteLength says " +
                     std::to_string(declared));
  data->resize(static_cast<std::size_t>(declared));
  // Move the buffer to index 0 (only buffer 0 may live in the BIN chunk) and renumber the views.
  const auto moved = static_cast<std::uint64_t>(*largest);
  std::swap(buffers[0], buffers[*largest]);
  buffers[0].erase("uri");
  if (root.contains("bufferViews"))
    for (json& view : root["bufferViews"]) {
      const std::uint64_t b = view.value("buffer", std::uint64_t{0});
      if (b == moved) view["buffer"] = 0;
      else if (b == 0) view["buffer"] = moved;
    }
  std::string text = root.dump();
  // Headers (28 bytes) and padding (up to 6) included, a GLB must stay under 4 GiB; else tinygltf's own path.
  if (std::uint64_t{text.size()} + data->size() + 34 > 0xFFFFFFFFu) return std::nullopt;
  return packGlb(std::move(text), *data);
}

std::uint32_t readU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

}  // namespace

std::vector<std::uint8_t> packGlb(std::string json, const std::vector<std::uint8_t>& bin) {
  auto appendU32 = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  while (json.size() % 4) json += ' ';
  const std::size_t binBytes = (bin.size() + 3) / 4 * 4;
  const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + binBytes);
  std::vector<std::uint8_t> glb = {'g', 'l', 'T', 'F'};
  glb.reserve(total);
  appendU32(glb, 2);
  appendU32(glb, static_cast<std::uint32_t>(total));
  appendU32(glb, static_cast<std::uint32_t>(json.size()));
  appendU32(glb, 0x4E4F534Au);  // "JSON"
  glb.insert(glb.end(), json.begin(), json.end());
  if (!bin.empty()) {
    appendU32(glb, static_cast<std::uint32_t>(binBytes));
    appendU32(glb, 0x004E4942u);  // "BIN\0"
    glb.insert(glb.end(), bin.begin(), bin.end());
    glb.resize(total, 0);
  }
  return glb;
}

GltfDocument loadGltfMemory(const std::uint8_t* bytes, std::size_t size, const std::string& baseDir,
                            const GltfLoadLimits& limits) {
  if (size > limits.maxFileBytes || size > 0xFFFFFFFFu) throw AssetError("file is over the size limit");
  const bool binary = size >= 4 && std::memcmp(bytes, "glTF", 4) == 0;
  std::vector<std::string> fieldNotes;
  if (binary) {
    // GLB: 12-byte header, then a JSON chunk and an optional BIN chunk (8-byte chunk headers).
    if (size < 20) throw AssetError("truncated GLB: " + std::to_string(size) + " bytes, shorter than its header");
    const std::uint32_t version = readU32(bytes + 4), total = readU32(bytes + 8);
    const std::uint32_t jsonBytes = readU32(bytes + 12), jsonType = readU32(bytes + 16);
    if (version != 2) throw AssetError("GLB version " + std::to_string(version) + ", only 2 is supported");
    if (total > size)
      throw AssetError("truncated GLB: header says " + std::to_string(total) + " bytes, file has " + std::to_string(size));
    if (total < 20) throw AssetError("truncated GLB: header says " + std::to_string(total) + " bytes, less than a header");
    if (jsonType != 0x4E4F534Au) throw AssetError("GLB's first chunk is not JSON");
    if (std::uint64_t{jsonBytes} + 20 > total) throw AssetError("truncated GLB: JSON chunk runs past the end of the file");
    std::int64_t binBytes = -1;
    const std::uint64_t binHeader = 20ull + jsonBytes;
    if (binHeader + 8 <= total && readU32(bytes + binHeader + 4) == 0x004E4942u) {
      const std::uint32_t chunk = readU32(bytes + binHeader);
      if (chunk > total - binHeader - 8) throw AssetError("truncated GLB: BIN chunk runs past the end of the file");
      binBytes = chunk;
    }
    fieldNotes = punctualFieldNotes(precheckJson(reinterpret_cast<const char*>(bytes + 20), jsonBytes, binBytes < 0 ? 0 : binBytes, limits));
  } else {
    if (size == 0) throw AssetError("empty file");
    if (bytes[0] != '{' && bytes[0] != ' ' && bytes[0] != '\n' && bytes[0] != '\r' && bytes[0] != '\t' &&
        bytes[0] != 0xEF)
      throw AssetError("neither glTF JSON nor GLB (bad magic)");
    json root = precheckJson(reinterpret_cast<const char*>(bytes), size, -1, limits);
    fieldNotes = punctualFieldNotes(root);  // the GLB it may become says the same
    if (const std::optional<std::vector<std::uint8_t>> glb = embeddedBufferAsGlb(std::move(root)))
      return loadGltfMemory(glb->data(), glb->size(), baseDir, limits);
  }

  GltfDocument document;
  CallbackState state{&limits, &document.imageProblems, baseDir};
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(decodeImage, &state);
  loader.SetFsCallbacks(tinygltf::FsCallbacks{fileExists, expandFilePath, readWholeFile, refuseWrite, &state});
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromMemory(&document.model, &err, &warn, bytes,
                                                       static_cast<unsigned>(size), baseDir)
                         : loader.LoadASCIIFromString(&document.model, &err, &warn,
                                                      reinterpret_cast<const char*>(bytes),
                                                      static_cast<unsigned>(size), baseDir);
  if (!ok) throw AssetError(err.empty() ? "tinygltf could not parse the file" : firstLine(err));
  std::istringstream lines(warn);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) document.warnings.push_back(line);
  for (const auto& [index, problem] : document.imageProblems)
    document.warnings.push_back("image " + std::to_string(index) + " " + problem + ": ignored unless a material uses it");
  for (std::string& note : fieldNotes) document.warnings.push_back(std::move(note));
  return document;
}

GltfDocument loadGltfFile(const std::string& path, const GltfLoadLimits& limits) {
  const std::vector<std::uint8_t> bytes = readRegularFile(path, limits.maxFileBytes);
  const std::string baseDir = std::filesystem::path(path).parent_path().string();
  return loadGltfMemory(bytes.data(), bytes.size(), baseDir.empty() ? "." : baseDir, limits);
}

}  // namespace shadowfit
