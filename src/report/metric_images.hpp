// The report's per-technique figures: an error map against truth, a texels-per-pixel heat map
// with its legend, the layer that served each pixel, and the window with the most errors (for the magnified crop, thesis Fig. 3-2 D).
#pragma once

#include "reference/lamp_samples.hpp"
#include "reference/shadow_metrics.hpp"
#include "report/drawing.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shadowfit {

// False-lit red, false-shadow blue, correct in grey (lighter where truth is lit), non-receivers
// dark, sky black; with `temporal` (classifyTemporal against the previous frame), receivers whose
// shadow test flipped since then in yellow, over the rest.
inline constexpr glm::u8vec4 kFlippedColor{255, 210, 0, 255};
Image errorMap(const PixelSamples& samples, const std::vector<Truth>& truth,
               const std::vector<TemporalState>& temporal = {});

// An area light's truth (RayScene::traceVisibility) over the receivers, white lit to black
// shadowed; non-receivers dark, sky black.
Image visibilityMap(const PixelSamples& samples, const std::vector<Truth>& truth, const std::vector<float>& visibility);
// A technique's factor against it, as errorMap's colours: red where it is too light (factor above
// the visibility), blue too dark, saturated at an error of 1/2, over the truth's grey.
Image visibilityErrorMap(const PixelSamples& samples, const std::vector<Truth>& truth, const std::vector<float>& visibility);

// The same for one lamp over the pixels it reaches (`truthLit`: RayScene::traceLampShadows's bits).
Image lampErrorMap(const LampSamples& samples, std::span<const std::uint64_t> truthLit, int lamp);

// r = texels per pixel on a log scale, 1/16 (red, undersampled) through 1 (white) to 16 (blue),
// over receivers; other geometry dark grey; a legend bar with labels along the bottom.
Image texelDensityMap(const PixelSamples& samples);

// The layer that served each receiver (partitions and cascades, as MJP's cascade view): one colour
// per layer (kLayerColors), darker where the receiver is in shadow; receivers no layer served in
// grey, other geometry dark grey; a legend along the bottom.
Image partitionMap(const PixelSamples& samples, int layers);
extern const glm::u8vec4 kLayerColors[8];
glm::u8vec4 texelDensityColor(float texelsPerPixel);

// The window of the given size with the most error pixels (summed over all `errorMaps`), clamped
// to the image; the image centre when there are no errors.
PixelRect worstWindow(const std::vector<std::vector<ShadowError>>& errorMaps, int width, int height, int windowWidth,
                      int windowHeight);

}  // namespace shadowfit
