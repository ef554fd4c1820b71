#include "scene/shapes.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace shadowfit::shapes {
namespace {

std::uint32_t addVertex(StaticMesh& mesh, const glm::vec3& p, const glm::vec3& n, const glm::vec3& albedo) {
  mesh.vertices.push_back({p, n, albedo});
  return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
}

void addTriangle(StaticMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// Any unit vector perpendicular to `axis`.
glm::vec3 perpendicular(const glm::vec3& axis) {
  const glm::vec3 helper = std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  return glm::normalize(glm::cross(axis, helper));
}

void addDisk(StaticMesh& mesh, const glm::vec3& center, const glm::vec3& normal, const glm::vec3& u,
             const glm::vec3& v, float radius, int segments, const glm::vec3& albedo) {
  const std::uint32_t c = addVertex(mesh, center, normal, albedo);
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int s = 0; s < segments; ++s) {
    const float a = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(segments);
    addVertex(mesh, center + radius * (std::cos(a) * u + std::sin(a) * v), normal, albedo);
  }
  const bool flip = glm::dot(glm::cross(u, v), normal) < 0.0f;
  for (int s = 0; s < segments; ++s) {
    const std::uint32_t a = first + static_cast<std::uint32_t>(s);
    const std::uint32_t b = first + static_cast<std::uint32_t>((s + 1) % segments);
    flip ? addTriangle(mesh, c, b, a) : addTriangle(mesh, c, a, b);
  }
}

}  // namespace

void addQuad(StaticMesh& mesh, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
             const glm::vec3& albedo, const glm::vec4& uv) {
  const glm::vec3 n = glm::normalize(glm::cross(b - a, d - a));
  const std::uint32_t i0 = addVertex(mesh, a, n, albedo), i1 = addVertex(mesh, b, n, albedo);
  const std::uint32_t i2 = addVertex(mesh, c, n, albedo), i3 = addVertex(mesh, d, n, albedo);
  // a, b, c, d at (u0, v1), (u1, v1), (u1, v0), (u0, v0): v grows downward, as images' rows do.
  mesh.vertices[i0].texcoord = {uv.x, uv.w};
  mesh.vertices[i1].texcoord = {uv.z, uv.w};
  mesh.vertices[i2].texcoord = {uv.z, uv.y};
  mesh.vertices[i3].texcoord = {uv.x, uv.y};
  addTriangle(mesh, i0, i1, i2);
  addTriangle(mesh, i0, i2, i3);
}

void addBox(StaticMesh& mesh, const glm::mat4& transform, const glm::vec3& size, const glm::vec3& albedo) {
  const glm::vec3 h = 0.5f * size;
  auto p = [&](float x, float y, float z) { return glm::vec3(transform * glm::vec4(x * h.x, y * h.y, z * h.z, 1.0f)); };
  addQuad(mesh, p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1), albedo);      // +z
  addQuad(mesh, p(1, -1, -1), p(-1, -1, -1), p(-1, 1, -1), p(1, 1, -1), albedo);  // -z
  addQuad(mesh, p(1, -1, 1), p(1, -1, -1), p(1, 1, -1), p(1, 1, 1), albedo);      // +x
  addQuad(mesh, p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1), p(-1, 1, -1), albedo);  // -x
  addQuad(mesh, p(-1, 1, 1), p(1, 1, 1), p(1, 1, -1), p(-1, 1, -1), albedo);      // +y
  addQuad(mesh, p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1), albedo);  // -y
}

void addTube(StaticMesh& mesh, const glm::vec3& from, const glm::vec3& to, float r0, float r1, int segments,
             int rings, const glm::vec3& albedo) {
  const glm::vec3 axis = glm::normalize(to - from);
  const float length = glm::length(to - from);
  const glm::vec3 u = perpendicular(axis);
  const glm::vec3 v = glm::cross(axis, u);
  const float slope = (r0 - r1) / length;  // tilts the normals of a tapered tube
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int r = 0; r <= rings; ++r) {
    const float f = static_cast<float>(r) / static_cast<float>(rings);
    const float radius = glm::mix(r0, r1, f);
    const glm::vec3 center = glm::mix(from, to, f);
    for (int s = 0; s < segments; ++s) {
      const float a = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 radial = std::cos(a) * u + std::sin(a) * v;
      addVertex(mesh, center + radius * radial, glm::normalize(radial + slope * axis), albedo);
    }
  }
  const auto seg = static_cast<std::uint32_t>(segments);
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r) {
    for (std::uint32_t s = 0; s < seg; ++s) {
      const std::uint32_t a = first + r * seg + s, b = first + r * seg + (s + 1) % seg;
      const std::uint32_t c = a + seg, d = b + seg;
      addTriangle(mesh, a, b, d);
      addTriangle(mesh, a, d, c);
    }
  }
  addDisk(mesh, from, -axis, u, v, r0, segments, albedo);
  addDisk(mesh, to, axis, u, v, r1, segments, albedo);
}

void addSphere(StaticMesh& mesh, const glm::vec3& center, float radius, int segments, int rings,
               const glm::vec3& albedo) {
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int r = 0; r <= rings; ++r) {
    const float polar = glm::pi<float>() * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float a = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(polar) * std::cos(a), std::cos(polar), std::sin(polar) * std::sin(a));
      addVertex(mesh, center + radius * n, n, albedo);
    }
  }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r) {
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
      const std::uint32_t a = first + r * stride + s, b = a + 1, c = a + stride, d = c + 1;
      if (r != 0) addTriangle(mesh, a, b, c);
      if (r + 1 != static_cast<std::uint32_t>(rings)) addTriangle(mesh, b, d, c);
    }
  }
}

void addArch(StaticMesh& mesh, const glm::mat4& transform, float span, float pierHeight, float thickness,
             float depth, int segments, const glm::vec3& albedo) {
  const float inner = 0.5f * span;
  const float outer = inner + thickness;
  const float hz = 0.5f * depth;
  auto p = [&](float x, float y, float z) { return glm::vec3(transform * glm::vec4(x, y, z, 1.0f)); };
  // Piers.
  for (float side : {-1.0f, 1.0f}) {
    const float x = side * (inner + 0.5f * thickness);
    addBox(mesh, transform * glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.5f * pierHeight, 0.0f)),
           glm::vec3(thickness, pierHeight, depth), albedo);
  }
  // The vault: a ring of quads over [0, pi], front, back, intrados and extrados.
  for (int s = 0; s < segments; ++s) {
    const float a0 = glm::pi<float>() * static_cast<float>(s) / static_cast<float>(segments);
    const float a1 = glm::pi<float>() * static_cast<float>(s + 1) / static_cast<float>(segments);
    const glm::vec2 d0(std::cos(a0), std::sin(a0)), d1(std::cos(a1), std::sin(a1));
    const glm::vec2 i0 = inner * d0, i1 = inner * d1, o0 = outer * d0, o1 = outer * d1;
    const float y = pierHeight;
    addQuad(mesh, p(i0.x, y + i0.y, hz), p(o0.x, y + o0.y, hz), p(o1.x, y + o1.y, hz), p(i1.x, y + i1.y, hz), albedo);
    addQuad(mesh, p(o0.x, y + o0.y, -hz), p(i0.x, y + i0.y, -hz), p(i1.x, y + i1.y, -hz), p(o1.x, y + o1.y, -hz), albedo);
    addQuad(mesh, p(o0.x, y + o0.y, hz), p(o0.x, y + o0.y, -hz), p(o1.x, y + o1.y, -hz), p(o1.x, y + o1.y, hz), albedo);
    addQuad(mesh, p(i0.x, y + i0.y, -hz), p(i0.x, y + i0.y, hz), p(i1.x, y + i1.y, hz), p(i1.x, y + i1.y, -hz), albedo);
  }
}

void addTiledGround(StaticMesh& mesh, const glm::vec2& min, const glm::vec2& max, int tilesX, int tilesZ,
                    const glm::vec3& albedoA, const glm::vec3& albedoB) {
  const glm::vec2 step = (max - min) / glm::vec2(static_cast<float>(tilesX), static_cast<float>(tilesZ));
  for (int z = 0; z < tilesZ; ++z) {
    for (int x = 0; x < tilesX; ++x) {
      const float x0 = min.x + step.x * static_cast<float>(x), x1 = x0 + step.x;
      const float z0 = min.y + step.y * static_cast<float>(z), z1 = z0 + step.y;
      const glm::vec3& albedo = ((x + z) % 2 == 0) ? albedoA : albedoB;
      addQuad(mesh, {x0, 0, z1}, {x1, 0, z1}, {x1, 0, z0}, {x0, 0, z0}, albedo);
    }
  }
}

}  // namespace shadowfit::shapes
