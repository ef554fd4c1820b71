// Memory a run will need, estimated before it starts, against what the machine has: a run that
// cannot fit is refused with a message naming both, instead of ending minutes later in
// std::bad_alloc or an incomplete framebuffer. Everything is counted against MemAvailable
// (/proc/meminfo): on llvmpipe the GPU's textures live in host memory too. Where the driver reports
// free GPU memory (NVIDIA, AMD), the textures are also held against that once the context exists.
#pragma once

#include "render/renderer.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shadowfit::cli {

// Bytes one renderer holds: the shadow-map set, S' and its keep maps, the camera targets (all GPU
// textures), and the host's read-back of a frame.
std::uint64_t rendererBytes(const RenderSettings& settings);
// The part of rendererBytes that is GPU textures.
std::uint64_t rendererTextureBytes(const RenderSettings& settings);
// Bytes compare adds per technique: its metrics pass (targets and the kept previous frame) and
// the host copies of samples and images it keeps (this frame, the previous, the worst, the
// animated stretch of `stretchFrames` frames at 1/`shrink` size).
std::uint64_t compareBytesPerTechnique(const RenderSettings& settings, int stretchFrames, int shrink);
// The part of compareBytesPerTechnique that is GPU textures.
std::uint64_t compareTextureBytesPerTechnique(const RenderSettings& settings);

// Bytes the scene still takes once loaded: per renderer its vertex, index and patch buffers (GPU
// memory, host memory on llvmpipe), the patches' stencils while one is built, and with `traced`
// the truth's Embree scene (reference/ray_scene.hpp).
// The scene's lamps' shadow map under settings.lamps, and its cache (0 without lamps).
std::uint64_t lampShadowBytes(const Scene& scene, const RenderSettings& settings);
std::uint64_t sceneBytes(const Scene& scene, int renderers, bool traced);
// "SCENE: N triangles" (and ", M cage quads" where it has smooth characters), for the messages.
std::string sceneWhat(const Scene& scene);
// ", lamps per-light@1024 (0.6 GiB)" for a scene with lamps under settings.lamps, else empty.
std::string lampWhat(const Scene& scene, const RenderSettings& settings);

// MemAvailable in bytes, or 0 when it cannot be read (then nothing is refused).
std::uint64_t availableMemoryBytes();
// The process's peak resident memory so far (VmHWM), or 0 when it cannot be read.
std::uint64_t peakResidentBytes();

// Throws CommandError "COMMAND needs about X GiB of memory (WHAT), but Y GiB is available; ..."
// when `bytes` exceeds what is available. With SHADOWFIT_LOG=info it logs the estimate and what
// the process holds already; the command line logs the peak at exit, to check one against the other.
void requireMemory(const std::string& command, std::uint64_t bytes, const std::string& what);

// The same for the GPU, with the context current: textureBytes against the free GPU memory the
// driver reports ("... of GPU memory ..."); nothing is refused where it reports none.
void requireGpuMemory(const std::string& command, std::uint64_t textureBytes, const std::string& what);
// The message requireGpuMemory throws for `textureBytes` against `availableBytes` (0: none known),
// empty when it fits.
std::string gpuMemoryProblem(const std::string& command, std::uint64_t textureBytes, std::uint64_t availableBytes,
                             const std::string& what);

}  // namespace shadowfit::cli
