#include "lamps/lamp_slot_cache.hpp"

#include "gl/depth_framebuffer.hpp"
#include "shadow/glsl_defines.hpp"

namespace shadowfit {

LampSlotCache::LampSlotCache(const gl::ShaderLibrary& shaders, const GpuBindings& bindings, GLuint cache)
    : cache_(cache), sourceUnit_(bindings.lampCacheUnit) {
  program_ = shaders.build({{GL_VERTEX_SHADER, "shadowfit/lamp_cache_copy.vert"}, {GL_FRAGMENT_SHADER, "shadowfit/lamp_cache_copy.frag"}},
                           bindingDefines(bindings));
  cacheFramebuffer_ = gl::createDepthFramebuffer(cache, 0, "lamp cache");
  noAttributes_ = gl::createVertexArray();
}

void LampSlotCache::draw(GLuint source, int storing, int records) const {
  // Every fragment takes the copied depth: no test (the slots' passes draw with no offset).
  glDepthFunc(GL_ALWAYS);
  glUseProgram(program_.id());
  glProgramUniform1i(program_.id(), SHADOWFIT_LOC_LAMP_CACHE_STORING, storing);
  glBindTextureUnit(sourceUnit_, source);
  glBindSampler(sourceUnit_, 0);
  glBindVertexArray(noAttributes_.id());
  glDrawArrays(GL_TRIANGLES, 0, 6 * records);
  glDepthFunc(GL_LESS);
}

void LampSlotCache::restore(GLuint mapFramebuffer, int records) const {
  glBindFramebuffer(GL_FRAMEBUFFER, mapFramebuffer);
  draw(cache_, 0, records);
}

void LampSlotCache::store(GLuint map, int records) const {
  glBindFramebuffer(GL_FRAMEBUFFER, cacheFramebuffer_.id());
  draw(map, 1, records);
}

}  // namespace shadowfit
