// A Scene's geometry on the GPU: vertex and index buffers per mesh, instance matrices for static
// meshes (storage buffer binding 2) and bone matrices for skinned characters (binding 1), the
// latter re-uploaded once per frame.
#pragma once

#include "gl/gl_handles.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace shadowfit {

class SceneGpu {
 public:
  explicit SceneGpu(const Scene& scene);

  void uploadSkinning(const SceneFrame& frame);
  // Draw calls for the currently bound program: built from mesh.vert without SKINNED for
  // drawStatic(), with SKINNED for drawSkinned().
  void drawStatic() const;
  void drawSkinned() const;

 private:
  struct StaticDraw {
    gl::VertexArray vertexArray;
    gl::Buffer vertices, indices, instances;
    GLsizei indexCount = 0;
    GLsizei instanceCount = 0;
  };
  struct SkinnedDraw {
    gl::VertexArray vertexArray;
    gl::Buffer vertices, indices, skinMatrices;
    GLsizei indexCount = 0;
    GLsizeiptr jointCount = 0;
  };
  std::vector<StaticDraw> static_;
  std::vector<SkinnedDraw> skinned_;
};

}  // namespace shadowfit
