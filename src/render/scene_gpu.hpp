// A Scene's geometry on the GPU: vertex and index buffers per mesh, instance matrices for static
// meshes (storage buffer binding 2) and bone matrices for skinned characters (binding 1), the
// latter re-uploaded once per frame, the pose of the frame before kept beside them (binding 11,
// for the metrics pass's temporal comparison); and each material's base colour (factor and mipmapped sRGB
// texture), bound per draw in the passes that shade. Smooth characters (Character::cageQuads) are
// drawn as their flat cage with the skinned draws, or, with `patches`, as ACC patches
// (SmoothPatchesGpu) by drawSmooth().
#pragma once

#include "gl/gl_handles.hpp"
#include "render/smooth_patches_gpu.hpp"
#include "scene/scene.hpp"

#include <memory>
#include <span>

#include <vector>

namespace shadowfit {

class SceneGpu {
 public:
  explicit SceneGpu(const Scene& scene, bool patches = false);

  // The frame's bone matrices; the ones uploaded last become the previous pose. With patches, the
  // smooth characters' patch points follow (two compute dispatches each).
  void uploadSkinning(const SceneFrame& frame);
  // Draw calls for the currently bound program: built from mesh.vert without SKINNED for
  // drawStatic(), with SKINNED for drawSkinned(). Each draw first sets its material: the
  // base-colour factor (uniform location 10), texture (unit 7) and alpha cutoff (location 11)
  // that shaders/common/alpha_cutout.glsl declares (every pass cuts out MASK and BLEND surfaces).
  // `copies` draws every instance (and every character) that many times over, instance IDs
  // copy-minor: the layered shadow pass's one draw for all layers.
  void drawStatic(int copies = 1) const;
  void drawSkinned(int copies = 1) const;
  // The smooth characters' patches with `program` (current, built from the smooth_patch stages;
  // nothing without patches).
  void drawSmooth(GLuint program, int copies = 1) const;
  bool hasPatches() const { return !smooth_.empty(); }
  // Whether the draws cut out MASK and BLEND surfaces (default); off, every surface is opaque
  // (RenderSettings::opaqueCasters' light passes).
  void setCutouts(bool on) const { cutouts_ = on; }
  // Whether the draws cull the back faces of single-sided materials (Material::doubleSided false):
  // on for the camera passes (default), off for the light passes, which cast from both sides.
  void setCullSingleSided(bool on) const { cullSingleSided_ = on; }
  // Patches drawn per copy (the cage quads of every smooth character).
  int patchCount() const;
  // The static draws of one layer as CasterCulling listed them, with `program` (current, built
  // from mesh.vert with SHADOW_CASTER and CULLED_CASTERS).
  void drawStaticCulled(const class CasterCulling& culling, int layer, GLuint program) const;
  // The static draws of listed instances, with `program` (current, built from mesh.vert with
  // CULLED_CASTERS): for static draw d, lists[d] = (first, count) into `visible`'s indices.
  void drawStaticListed(GLuint program, GLuint visible, std::span<const glm::ivec2> lists) const;

 private:
  struct MaterialGpu {
    glm::vec4 baseColorFactor{1.0f};
    GLuint texture = 0;
    float alphaCutoff = 0.0f;  // Material::cutoutBelow (0: opaque)
    bool singleSided = false;  // !Material::doubleSided
  };
  struct StaticDraw {
    gl::VertexArray vertexArray;
    gl::Buffer vertices, indices, instances;
    GLsizei indexCount = 0;
    GLsizei instanceCount = 0;
    MaterialGpu material;
  };
  struct SkinnedDraw {
    gl::VertexArray vertexArray;
    gl::Buffer vertices, indices, skinMatrices, previousSkinMatrices;
    GLsizei indexCount = 0;
    GLsizeiptr jointCount = 0;
    MaterialGpu material;
    std::unique_ptr<SmoothPatchesGpu> patches;  // a smooth character drawn as patches
  };
  MaterialGpu material(const Scene& scene, int index) const;
  void bindMaterial(const MaterialGpu& material) const;

  mutable bool cutouts_ = true;
  mutable bool cullSingleSided_ = true;
  std::vector<gl::Texture> textures_;
  gl::Texture white_;  // for materials without a texture
  gl::Sampler textureSampler_;
  std::vector<StaticDraw> static_;
  std::vector<SkinnedDraw> skinned_;
  std::vector<std::size_t> smooth_;         // the skinned draws with patches
  gl::Program skinCage_, patchPoints_;      // their compute passes
  gl::VertexArray noVertices_;              // the patch draws read storage buffers only
  bool uploaded_ = false;  // uploadSkinning() has run: the previous pose is a real one
};

}  // namespace shadowfit
