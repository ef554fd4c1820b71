#include "asset/obj_import.hpp"

#include "asset/asset_error.hpp"
#include "asset/gltf_document.hpp"

#include <tiny_obj_loader.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace shadowfit {
namespace {

constexpr double kMaxCoordinate = 1e15;  // far beyond any scene, well inside float range
const glm::vec3 kCageAlbedo(0.72f, 0.68f, 0.62f);

std::string firstLine(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.empty() ? "unreadable" : line;
}

// The lines tinyobjloader is given: geometry, groups, comments. Its extensions (skin weights `vw`,
// subdivision tags `t`, curves, points, lines) and the materials (a cage is drawn in one albedo) are
// left out before it parses: a cage needs none of them, and its `vw` parser converts any number to
// int (fuzz_obj_loader found `vw 1 1e38` undefined behaviour within seconds).
bool keptKeyword(std::string_view keyword) {
  for (std::string_view kept : {"v", "vt", "vn", "f", "o", "g", "s"})
    if (keyword == kept) return true;
  return keyword.empty() || keyword.front() == '#';
}

// The corners an `f` line names (its tokens after the keyword).
std::size_t faceCorners(std::string_view body) {
  std::size_t corners = 0;
  for (std::size_t at = body.find_first_of(" \t"); at < body.size();) {
    const std::size_t start = body.find_first_not_of(" \t", at);
    if (start == std::string_view::npos) break;
    ++corners;
    at = body.find_first_of(" \t", start);
  }
  return corners;
}

struct LeftOut {
  std::string keyword;
  std::size_t count = 0, firstLine = 0;
};

// The text without the lines keptKeyword() refuses, and a note per kind left out with the line of
// its first. A face that is not a quad is refused here, where its line is known. Lines end at '\n',
// '\r' or "\r\n".
std::string keptLines(std::string_view text, std::vector<std::string>& notes) {
  std::string kept;
  kept.reserve(text.size());
  std::vector<LeftOut> leftOut;
  for (std::size_t lineNumber = 1; !text.empty(); ++lineNumber) {
    const std::size_t end = std::min(text.find_first_of("\r\n"), text.size());
    const std::string_view line = text.substr(0, end);
    const bool crlf = text.compare(end, 2, "\r\n") == 0;  // one line end, not two
    text.remove_prefix(std::min(end + (crlf ? 2 : 1), text.size()));
    const std::size_t start = line.find_first_not_of(" \t");
    const std::string_view body = start == std::string_view::npos ? std::string_view() : line.substr(start);
    const std::string_view keyword = body.substr(0, std::min(body.find_first_of(" \t"), body.size()));
    if (keyword == "f" && faceCorners(body) != 4)
      throw AssetError("line " + std::to_string(lineNumber) + ": a face of " + std::to_string(faceCorners(body)) +
                       " corners: a Catmull-Clark cage here is quads only");
    if (keptKeyword(keyword)) {
      kept.append(line).push_back('\n');
      continue;
    }
    const std::string name(keyword.substr(0, 16));
    auto it = std::find_if(leftOut.begin(), leftOut.end(), [&](const LeftOut& k) { return k.keyword == name; });
    if (it == leftOut.end()) leftOut.push_back({name, 1, lineNumber});
    else ++it->count;
  }
  for (const LeftOut& k : leftOut)
    if (notes.size() < 16)
      notes.push_back(std::to_string(k.count) + " '" + k.keyword + "' line(s) left out, the first on line " +
                      std::to_string(k.firstLine) + " (not part of a cage)");
  return kept;
}

// tinyobjloader's warnings in our words. With materials and non-quads left out before it parses,
// what it can still say is an unnamed group; anything else is passed on as one trimmed line.
std::string cageWarning(const std::string& warning) {
  const std::string emptyGroup = "Empty group name. line: ";
  if (warning.rfind(emptyGroup, 0) == 0)
    return "line " + warning.substr(emptyGroup.size()) + ": a 'g' line without a name (the group is unnamed)";
  return warning;
}

}  // namespace

ObjImportResult importObjCage(std::string_view text, const ObjImportOptions& options) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;   // the cage's quads as they are
  config.vertex_color = false;  // "v x y z r g b" colours are left out
  tinyobj::ObjReader reader;
  ObjImportResult out;
  // An empty material text: `mtllib` names nothing to open.
  if (!reader.ParseFromString(keptLines(text, out.notes), "", config))
    throw AssetError("not a readable OBJ file: " + firstLine(reader.Error()));
  std::istringstream warnings(reader.Warning());
  for (std::string line; std::getline(warnings, line);)
    if (line.find_first_not_of(" .\t") != std::string::npos) out.notes.push_back(cageWarning(line));

  Character& c = out.cage;
  c.name = options.label.empty() ? "cage" : options.label;
  const std::vector<tinyobj::real_t>& v = reader.GetAttrib().vertices;
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    const glm::dvec3 p(v[i], v[i + 1], v[i + 2]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || glm::length(p) > kMaxCoordinate)
      throw AssetError("vertex " + std::to_string(i / 3 + 1) + " is not a finite position within 1e15 of the origin");
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  // The cage about its own centre, the centre in its placement: a cage far from the origin keeps
  // its shape's precision and is re-based with the scene (scene_file.cpp) like any model.
  const glm::dvec3 centre = v.size() >= 3 ? glm::round(0.5 * (lo + hi)) : glm::dvec3(0.0);
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    const glm::dvec3 p(v[i], v[i + 1], v[i + 2]);
    SkinnedVertex sv{};
    sv.position = glm::vec3(p - centre);
    sv.albedo = kCageAlbedo;
    sv.weights = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);  // joint 0: the placement
    c.mesh.vertices.push_back(sv);
  }
  std::vector<std::array<std::uint32_t, 4>> quads;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const unsigned char count : shape.mesh.num_face_vertices) {
      const std::size_t face = quads.size() + 1;
      if (count != 4)
        throw AssetError("face " + std::to_string(face) + " has " + std::to_string(count) +
                         " vertices: a Catmull-Clark cage here is quads only");
      if (quads.size() == kMaxCageQuads) throw AssetError("more than " + std::to_string(kMaxCageQuads) + " faces, over the limit");
      std::array<std::uint32_t, 4> q{};
      for (std::size_t k = 0; k < 4; ++k) {
        const int index = offset + k < shape.mesh.indices.size() ? shape.mesh.indices[offset + k].vertex_index : -1;
        if (index < 0 || static_cast<std::size_t>(index) >= c.mesh.vertices.size())
          throw AssetError("face " + std::to_string(face) + " names a vertex the file does not have (" +
                           std::to_string(c.mesh.vertices.size()) + " vertices)");
        q[k] = static_cast<std::uint32_t>(index);
      }
      quads.push_back(q);
      offset += count;
    }
  }
  if (quads.empty()) throw AssetError("no faces: a cage needs quads (f lines)");
  setControlCage(c, std::move(quads));  // indices checked above
  subdiv::QuadCage cage = controlCage(c);
  cage.firstNumber = 1;
  try {
    (void)subdiv::analyseCage(cage);
  } catch (const std::invalid_argument& e) {
    throw AssetError(std::string("not a cage the patches serve: ") + e.what());
  }
  c.jointNames = {"placement"};
  const glm::mat4 placement = options.placement * glm::translate(glm::mat4(1.0f), glm::vec3(centre));
  c.skinMatrices = [placement](double) { return std::vector<glm::mat4>{placement}; };
  return out;
}

ObjImportResult importObjFile(const std::string& path, const ObjImportOptions& options) {
  const std::vector<std::uint8_t> bytes = readRegularFile(path, kMaxObjFileBytes);
  return importObjCage(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), options);
}

}  // namespace shadowfit
