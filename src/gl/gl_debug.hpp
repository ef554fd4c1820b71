// KHR_debug output routed to the library log (Debug builds ask for a debug context), and the
// driver's free-memory report.
#pragma once

#include <cstdint>

namespace shadowfit::gl {

// Enables synchronous debug output on the current context and sends every message to the log.
void installDebugOutput();

// Free GPU memory in bytes as the driver reports it (GL_NVX_gpu_memory_info on NVIDIA,
// GL_ATI_meminfo on AMD), or 0 when it reports none (Mesa's llvmpipe, whose textures live in host
// memory). Needs a current context.
std::uint64_t availableGpuMemoryBytes();

}  // namespace shadowfit::gl
