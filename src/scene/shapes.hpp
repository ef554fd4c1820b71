// Procedural shapes for the built-in scenes, appended to a StaticMesh with a transform and an
// albedo. Segment counts are parameters so scenes can choose their triangle budget.
#pragma once

#include "scene/mesh.hpp"

#include <glm/glm.hpp>

namespace shadowfit::shapes {

// A quad a-b-c-d (counter-clockwise seen from the side its normal points to), its texture
// coordinates uv = (u0, v0, u1, v1) at d (u0, v0), c (u1, v0), b (u1, v1) and a (u0, v1): a at the
// bottom left of an upright quad, images' rows top first.
void addQuad(StaticMesh& mesh, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
             const glm::vec3& albedo, const glm::vec4& uv = glm::vec4(0.0f));

// A box of the given full size centred at the origin of `transform`.
void addBox(StaticMesh& mesh, const glm::mat4& transform, const glm::vec3& size, const glm::vec3& albedo);

// A capped tube from `from` to `to` whose radius goes from r0 to r1.
void addTube(StaticMesh& mesh, const glm::vec3& from, const glm::vec3& to, float r0, float r1,
             int segments, int rings, const glm::vec3& albedo);

void addSphere(StaticMesh& mesh, const glm::vec3& center, float radius, int segments, int rings,
               const glm::vec3& albedo);

// A semicircular arch in the local xy plane (spanning x in [-span/2, span/2], standing on y = 0,
// `depth` thick along z) on two piers of height pierHeight.
void addArch(StaticMesh& mesh, const glm::mat4& transform, float span, float pierHeight, float thickness,
             float depth, int segments, const glm::vec3& albedo);

// A horizontal grid of quads on y = 0 covering [min.x, max.x] x [min.z, max.z]; tiles alternate
// between two albedos so motion and magnification are easy to see.
void addTiledGround(StaticMesh& mesh, const glm::vec2& min, const glm::vec2& max, int tilesX, int tilesZ,
                    const glm::vec3& albedoA, const glm::vec3& albedoB);

}  // namespace shadowfit::shapes
