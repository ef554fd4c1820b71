// fit-atlas's cache on the GPU (+cache): into the cleared map, the slots lamp_allocate.comp marked
// as holding last frame's view at last frame's place (state.y of their record) get the cache's
// copy of their static depth; after the static casters the slots that missed are stored into the
// cache. Both are one draw of a quad per record (shaders/shadowfit/lamp_cache_copy.vert/.frag): the CPU
// never learns which slots hit.
#pragma once

#include "gl/gl_handles.hpp"
#include "gl/shader_library.hpp"

#include <shadowfit/light_fit_settings.hpp>

namespace shadowfit {

class LampSlotCache {
 public:
  // Needs a current context; `cache` the cache's DEPTH_COMPONENT32F array (one layer used).
  LampSlotCache(const gl::ShaderLibrary& shaders, const GpuBindings& bindings, GLuint cache);
  // Into the map (`mapFramebuffer`, its layer 0 attached and cleared, viewport on the layer): the
  // hits among the `records` records of the slot buffer (bound), from the cache.
  void restore(GLuint mapFramebuffer, int records) const;
  // Into the cache: the slots that missed, from `map` (the map's depth array); leaves the cache's
  // framebuffer bound.
  void store(GLuint map, int records) const;

 private:
  void draw(GLuint source, int storing, int records) const;
  GLuint cache_ = 0;
  GLuint sourceUnit_ = 0;  // GpuBindings::lampCacheUnit
  gl::Program program_;
  gl::Framebuffer cacheFramebuffer_;
  gl::VertexArray noAttributes_;
};

}  // namespace shadowfit
