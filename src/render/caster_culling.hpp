// GPU culling of the static casters per layer of a shadow-map set (shaders/cull_casters.comp):
// each frame, after the fit, one dispatch tests every instance's world box against every layer's
// fitted rectangle and writes, per layer and mesh, an indirect draw command and the list of the
// instances that can cast into that layer. The shadow pass then draws each layer with
// glDrawElementsIndirect: the CPU never learns the counts, so nothing waits in the frame loop.
// Characters (skinned) are few and move; they are drawn into every layer uncullled.
#pragma once

#include "gl/gl_handles.hpp"
#include "scene/scene.hpp"

#include <shadowfit/light_fitter.hpp>

#include <vector>

namespace shadowfit {

class CasterCulling {
 public:
  // For the scene's static mesh sets (in SceneGpu's draw order: those with triangles and
  // instances) and the fitter's layers and bindings. Needs a current OpenGL 4.5 context.
  CasterCulling(const Scene& scene, const LightFitter& fitter);

  // Resets the commands and culls against the crops in `lightBuffer` (LightFitter::lightBuffer()).
  void cull(GLuint lightBuffer);

  // For SceneGpu::drawStaticCulled: the commands buffer (bind as GL_DRAW_INDIRECT_BUFFER), the
  // byte offset of (layer, draw)'s command, the visible-instance buffer (storage binding 10 in
  // shaders/mesh.vert) and where (layer, draw)'s list starts in it.
  GLuint commands() const { return commands_.id(); }
  GLuint visible() const { return visible_.id(); }
  GLintptr commandOffset(int layer, int draw) const;
  GLint visibleBase(int layer, int draw) const;

 private:
  struct Command {
    GLuint count, instanceCount, firstIndex;
    GLint baseVertex;
    GLuint baseInstance;
  };
  int layers_ = 1;
  GLuint lightBinding_ = 0;
  int instanceCount_ = 0;
  std::vector<Command> reset_;     // every command with instanceCount 0, uploaded per frame
  std::vector<GLuint> firsts_;     // the first instance of each draw in the flat list
  gl::Buffer instances_, commands_, visible_, firstsBuffer_;
  gl::Program program_;
};

}  // namespace shadowfit
