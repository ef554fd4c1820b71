// A scene the testbed renders: static meshes drawn as instances, skinned characters, a camera
// path and two lights. Everything that moves is a function of the time t, so a frame is fully
// determined by t.
#pragma once

#include "scene/camera_path.hpp"
#include "scene/mesh.hpp"
#include "scene/skeleton.hpp"
#include "subdiv/quad_cage.hpp"

#include <shadowfit/bounds.hpp>
#include <shadowfit/light.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace shadowfit {

// One mesh, drawn once per world transform.
struct StaticMeshSet {
  std::string name;
  StaticMesh mesh;
  std::vector<glm::mat4> worldFromModel;  // rotation, translation and uniform scale only
  int material = -1;                      // index into Scene::materials, -1 for plain albedo

  Aabb bounds() const;
  std::size_t triangleCount() const { return mesh.triangleCount() * worldFromModel.size(); }
};

// A mesh that moves: linear-blend skinned by up to four joints per vertex. Rigidly animated
// meshes are characters with one joint.
struct Character {
  std::string name;
  SkinnedMesh mesh;  // bind pose, model space
  int material = -1;
  std::vector<std::string> jointNames;  // one per skin matrix
  // world-from-bind-pose-model for each joint at t: what the skinning shader multiplies by.
  std::function<std::vector<glm::mat4>(double t)> skinMatrices;
  std::vector<Aabb> influenceBounds;  // filled by Scene::finalize()
  // A smooth character (a Catmull-Clark subdivision surface): the quads of its control cage, over
  // mesh.vertices (the control points, skinned like any vertex), counter-clockwise seen from
  // outside. mesh.indices then hold the flat cage (two triangles per quad), which whatever does not
  // draw patches (the flat-cage mode, bounds, export) uses. Empty for a triangle mesh.
  std::vector<std::array<std::uint32_t, 4>> cageQuads;

  std::size_t jointCount() const { return jointNames.size(); }
  bool smooth() const { return !cageQuads.empty(); }
  int findJoint(const std::string& jointName) const;  // -1 when absent
};

// Makes c smooth: its cage quads over c.mesh.vertices, c.mesh.indices the flat cage (two triangles
// per quad), every control point's normal the area-weighted mean of its faces' (what the flat-cage
// mode lights).
void setControlCage(Character& c, std::vector<std::array<std::uint32_t, 4>> quads);
// A smooth character's cage in the bind pose, as the patches read it.
subdiv::QuadCage controlCage(const Character& c);

// What changes with t, evaluated once per frame.
struct SceneFrame {
  double time = 0.0;
  CameraPose camera;
  std::vector<std::vector<glm::mat4>> skinMatrices;  // one array per character
  Aabb wsBounds;                                     // all geometry at t
};

struct Scene {
  std::string name;
  std::vector<StaticMeshSet> staticMeshes;
  std::vector<Character> characters;
  // Every light the scene carries besides sun, spot and point below: the default scene's lamps
  // (--lights N), a scene JSON's "lights", a glTF file's KHR_lights_punctual lights (world space,
  // render coordinates). Loaded and described (`info`); the many-lights passes come next.
  std::vector<Light> lights;
  std::vector<Material> materials;
  std::vector<TextureImage> textures;
  CameraPath cameraPath;
  Light sun;
  Light spot;
  Light point;
  // Where render space's origin sits in the scene's own coordinates: scene files far from the
  // origin are re-based on their centre in double before anything becomes a float (render and
  // trace precision is then that of a scene at the origin); 0 for the built-in scenes.
  glm::dvec3 worldOrigin{0.0};

  // Call once after building: precomputes what evaluate() needs.
  void finalize();

  SceneFrame evaluate(double t) const;
  const Light& light(LightType type) const {
    return type == LightType::Sun ? sun : type == LightType::Spot ? spot : point;
  }
  const Aabb& staticBounds() const { return wsStaticBounds_; }
  std::size_t triangleCount() const;
  // Cage quads of the smooth characters, all together (what their patches and Embree's grids cost).
  std::size_t cageQuadCount() const;
  // Whether `set`'s material is a cut-out (Material::cutsOut), and whether any static set's is.
  bool cutsOut(const StaticMeshSet& set) const {
    return set.material >= 0 && static_cast<std::size_t>(set.material) < materials.size() &&
           materials[static_cast<std::size_t>(set.material)].cutsOut();
  }
  bool hasCutouts() const;

 private:
  Aabb wsStaticBounds_;  // cached by finalize(): static geometry never moves
};

}  // namespace shadowfit
