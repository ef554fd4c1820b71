/// @file
/// Probes into a LightFitter for tests, tools and the thesis' research variants: what the
/// reduction and the fit left on the GPU, read back (each waits for the GPU: never in a frame
/// loop), the internal textures, a fit of bounds computed elsewhere, and the keep test's binding
/// for an engine that writes the thesis' control texture itself. Not needed to ship shadows.
#pragma once

#include <shadowfit/light_fitter.hpp>

#include <cstddef>
#include <vector>

namespace shadowfit::probe {

/// The reduction's box of the kept pixels of layer `layer` (one map: layer 0).
LightBounds readBounds(const LightFitter& fitter, int layer = 0);
/// Sets of K > 1 (a face): the box of every kept pixel (of cube face `face`; sun and spot 0).
LightBounds readKeptBounds(const LightFitter& fitter, int face = 0);
/// Sets of K > 1 (a face): the kept pixels' view-depth range, in min.x and max.x.
LightBounds readDepthRange(const LightFitter& fitter, int face = 0);
/// The box of light-space tile `tile` (sets of K > 1 with tiles).
LightBounds readTileBounds(const LightFitter& fitter, int tile);
/// Whether this frame's layers are the light-space tiles (else the depth partitions).
bool readUsesTiles(const LightFitter& fitter);
/// The crop T of one layer.
LightCrop readCrop(const LightFitter& fitter, int layer = 0);
/// Every layer of the set.
std::vector<LightLayer> readLayers(const LightFitter& fitter);

/// Runs only the fit pass on bounds computed elsewhere (an engine's own reduction, or tests),
/// into layer 0; restores the GL state as fit() does.
void fitBounds(LightFitter& fitter, const LightBounds& bounds);

/// Camera-depth source: keep (or stop keeping) the per-pixel control texels the reduction
/// computes, as an RGBA32F texture (xyz light coordinates, w the view depth if kept, else 0; as
/// control.frag writes), from the next fit() on.
void setKeepReconstructedControl(LightFitter& fitter, bool keep);
/// That texture (0 until kept).
unsigned reconstructedControl(const LightFitter& fitter);
/// fit-counted: the caster grid of the last fit() (GL_R32UI, 2 coarseResolution() x
/// coarseResolution()): per cell the float bits of the nearest light depth of the visible pixels
/// in it (left half; 0xFFFFFFFF where none) and of the farthest (right half; 0 where none); 0
/// for the other techniques.
unsigned casterGrid(const LightFitter& fitter);
/// S''s depth texture (GL_TEXTURE_2D, DEPTH_COMPONENT32F; a point light's six faces 3 across and
/// 2 down, face k at column k % 3, row k / 3); 0 unless fit-shadowed.
unsigned coarseMap(const LightFitter& fitter);
/// S''s side in texels (per face for a point light; also fit-counted's grid's).
int coarseResolution(const LightFitSettings& settings);
/// fit-counted: how many grid cells a pair cell's nearest depth reaches (coarseResolution() / 32,
/// a square of that radius: the camera sees about half of each caster's light-space footprint).
int casterSpreadCells(const LightFitSettings& settings);
/// The light buffer's size in bytes (both light buffers have it), e.g. to copy it aside.
std::size_t lightBufferSize();

/// Research (ControlSource::ControlTexture): prepares and binds what an engine's control pass
/// (shadowfit/keep_pixel.glsl) reads: the light buffer at bindings.lightBlock and, for
/// fit-shadowed, S' raw (or, with KeepTest::MinMap, its 3 x 3 minimum, computed once per frame
/// after S' is drawn) on coarseDepthUnit. Those bindings stay (the min pass also leaves its
/// program and image unit bound).
void bindKeepTest(LightFitter& fitter);

}  // namespace shadowfit::probe
