#include "report/metric_images.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadowfit {
namespace {

glm::u8vec4 toColor(const glm::vec3& c) {
  const glm::vec3 v = glm::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f;
  return {static_cast<std::uint8_t>(v.x), static_cast<std::uint8_t>(v.y), static_cast<std::uint8_t>(v.z), 255};
}

void put(Image& image, std::size_t i, glm::u8vec4 c) {
  image.rgba[4 * i] = c.x;
  image.rgba[4 * i + 1] = c.y;
  image.rgba[4 * i + 2] = c.z;
  image.rgba[4 * i + 3] = c.w;
}

}  // namespace

Image errorMap(const PixelSamples& samples, const std::vector<Truth>& truth, const std::vector<TemporalState>& temporal) {
  Image image = makeImage(samples.width, samples.height, {0, 0, 0, 255});
  const std::vector<ShadowError> errors = classifyErrors(samples, truth);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    glm::u8vec4 c{0, 0, 0, 255};
    if (!samples.isGeometry(i)) c = {0, 0, 0, 255};
    else if (truth[i] == Truth::NotReceiver) c = {40, 40, 40, 255};
    else if (errors[i] == ShadowError::FalseLit) c = {230, 30, 30, 255};
    else if (errors[i] == ShadowError::FalseShadow) c = {40, 80, 240, 255};
    else c = truth[i] == Truth::Lit ? glm::u8vec4{190, 190, 190, 255} : glm::u8vec4{110, 110, 110, 255};
    if (i < temporal.size() && temporal[i] == TemporalState::Flipped) c = kFlippedColor;
    put(image, i, c);
  }
  return image;
}

Image visibilityMap(const PixelSamples& samples, const std::vector<Truth>& truth, const std::vector<float>& visibility) {
  Image image = makeImage(samples.width, samples.height, {0, 0, 0, 255});
  for (std::size_t i = 0; i < truth.size() && i < visibility.size(); ++i) {
    if (!samples.isGeometry(i)) continue;
    const auto grey = static_cast<std::uint8_t>(std::lround(20.0f + 225.0f * std::clamp(visibility[i], 0.0f, 1.0f)));
    put(image, i, truth[i] == Truth::NotReceiver ? glm::u8vec4{40, 40, 40, 255} : glm::u8vec4{grey, grey, grey, 255});
  }
  return image;
}

Image visibilityErrorMap(const PixelSamples& samples, const std::vector<Truth>& truth, const std::vector<float>& visibility) {
  Image image = makeImage(samples.width, samples.height, {0, 0, 0, 255});
  for (std::size_t i = 0; i < truth.size() && i < visibility.size(); ++i) {
    if (!samples.isGeometry(i)) continue;
    if (truth[i] == Truth::NotReceiver || !samples.isReceiver(i)) {
      put(image, i, {40, 40, 40, 255});
      continue;
    }
    const float error = samples.shadow[i].x - visibility[i];
    const float grey = 110.0f + 80.0f * std::clamp(visibility[i], 0.0f, 1.0f);
    const glm::vec3 toward = error > 0.0f ? glm::vec3(230, 30, 30) : glm::vec3(40, 80, 240);
    const glm::vec3 c = glm::mix(glm::vec3(grey), toward, std::min(2.0f * std::abs(error), 1.0f));
    put(image, i, glm::u8vec4(glm::round(c), 255));
  }
  return image;
}

Image lampErrorMap(const LampSamples& samples, std::span<const std::uint64_t> truthLit, int lamp) {
  Image image = makeImage(samples.width, samples.height, {0, 0, 0, 255});
  for (std::size_t i = 0; i < samples.receives.size(); ++i) {
    glm::u8vec4 c{0, 0, 0, 255};
    const bool receiver = (samples.receives[i] >> lamp & 1u) != 0;
    const bool testLit = (samples.lit[i] >> lamp & 1u) != 0, truth = (truthLit[i] >> lamp & 1u) != 0;
    if (!samples.isGeometry(i)) c = {0, 0, 0, 255};
    else if (!receiver) c = {40, 40, 40, 255};
    else if (testLit && !truth) c = {230, 30, 30, 255};
    else if (!testLit && truth) c = {40, 80, 240, 255};
    else c = truth ? glm::u8vec4{190, 190, 190, 255} : glm::u8vec4{110, 110, 110, 255};
    put(image, i, c);
  }
  return image;
}

glm::u8vec4 texelDensityColor(float texelsPerPixel) {
  const float r = std::isfinite(texelsPerPixel) ? std::max(texelsPerPixel, 1e-6f) : 1e-6f;
  const float t = std::clamp(std::log2(r) / 4.0f, -1.0f, 1.0f);  // -1 at 1/16, 0 at 1, 1 at 16
  const glm::vec3 white(1.0f), red(0.85f, 0.1f, 0.1f), blue(0.1f, 0.25f, 0.85f);
  return toColor(t < 0.0f ? glm::mix(white, red, -t) : glm::mix(white, blue, t));
}

Image texelDensityMap(const PixelSamples& samples) {
  const int legendHeight = std::max(36, samples.height / 10);
  Image image = makeImage(samples.width, samples.height + legendHeight, {0, 0, 0, 255});
  for (std::size_t i = 0; i < samples.position.size(); ++i) {
    glm::u8vec4 c{0, 0, 0, 255};
    if (samples.isReceiver(i)) c = texelDensityColor(samples.shadow[i].y);
    else if (samples.isGeometry(i)) c = {50, 50, 50, 255};
    put(image, i, c);
  }
  // Legend: caption on the left, then a colour bar with ticks at 1/16, 1/4, 1, 4, 16.
  const int scale = std::max(1, legendHeight / 26);
  const std::string caption = "texels per pixel (red: undersampled)";
  const int captionX = 8, barY = samples.height + 4, barHeight = legendHeight / 2 - 4;
  drawText(image, captionX, barY, caption, {255, 255, 255, 255}, scale);
  const int barX = captionX + textWidth(caption, scale) + 12 * scale;
  const int barWidth = std::max(16, samples.width - barX - 24 * scale);
  for (int x = 0; x < barWidth; ++x) {
    const float t = static_cast<float>(x) / static_cast<float>(std::max(barWidth - 1, 1)) * 2.0f - 1.0f;
    fillRect(image, {barX + x, barY, 1, barHeight}, texelDensityColor(std::exp2(4.0f * t)));
  }
  const char* labels[] = {"1/16", "1/4", "1", "4", "16"};
  for (int k = 0; k < 5; ++k) {
    const int x = barX + k * (barWidth - 1) / 4;
    fillRect(image, {x, barY + barHeight, 1, 3}, {255, 255, 255, 255});
    drawText(image, x - textWidth(labels[k], scale) / 2, barY + barHeight + 5, labels[k], {255, 255, 255, 255}, scale);
  }
  return image;
}

const glm::u8vec4 kLayerColors[8] = {{230, 60, 60, 255},  {70, 190, 70, 255},  {70, 110, 235, 255},
                                     {235, 200, 50, 255}, {200, 80, 220, 255}, {60, 200, 210, 255},
                                     {240, 140, 40, 255}, {160, 160, 240, 255}};

Image partitionMap(const PixelSamples& samples, int layers) {
  const int legendHeight = std::max(36, samples.height / 10);
  Image image = makeImage(samples.width, samples.height + legendHeight, {0, 0, 0, 255});
  for (std::size_t i = 0; i < samples.position.size(); ++i) {
    glm::u8vec4 c{0, 0, 0, 255};
    const int layer = samples.layer(i);
    if (samples.isReceiver(i) && layer >= 0 && layer < 8) {
      c = kLayerColors[layer];
      if (samples.shadow[i].x < 0.5f) c = glm::u8vec4(glm::vec4(c) * glm::vec4(0.55f, 0.55f, 0.55f, 1.0f));
    } else if (samples.isReceiver(i)) {
      c = {120, 120, 120, 255};
    } else if (samples.isGeometry(i)) {
      c = {50, 50, 50, 255};
    }
    put(image, i, c);
  }
  const int scale = std::max(1, legendHeight / 26);
  int x = 8;
  const int y = samples.height + legendHeight / 3;
  drawText(image, x, y, "layer:", {255, 255, 255, 255}, scale);
  x += textWidth("layer:", scale) + 8 * scale;
  for (int k = 0; k < std::clamp(layers, 0, 8); ++k) {
    fillRect(image, {x, y, 10 * scale, 8 * scale}, kLayerColors[k]);
    x += 16 * scale;
    const std::string label = std::to_string(k);
    drawText(image, x, y, label, {255, 255, 255, 255}, scale);
    x += textWidth(label, scale) + 10 * scale;
  }
  drawText(image, x, y, "grey: no layer", {255, 255, 255, 255}, scale);
  return image;
}

PixelRect worstWindow(const std::vector<std::vector<ShadowError>>& errorMaps, int width, int height, int ww, int wh) {
  ww = std::clamp(ww, 1, width);
  wh = std::clamp(wh, 1, height);
  // Summed-area table of error counts.
  std::vector<std::int64_t> sat(static_cast<std::size_t>(width + 1) * static_cast<std::size_t>(height + 1), 0);
  auto at = [&](int x, int y) -> std::int64_t& { return sat[static_cast<std::size_t>(y) * static_cast<std::size_t>(width + 1) + static_cast<std::size_t>(x)]; };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::int64_t e = 0;
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
      for (const std::vector<ShadowError>& map : errorMaps) e += map[i] != ShadowError::None ? 1 : 0;
      at(x + 1, y + 1) = e + at(x, y + 1) + at(x + 1, y) - at(x, y);
    }
  PixelRect best{(width - ww) / 2, (height - wh) / 2, ww, wh};
  std::int64_t bestCount = 0;
  const int step = std::max(1, std::min(ww, wh) / 8);
  for (int y = 0; y + wh <= height; y += step)
    for (int x = 0; x + ww <= width; x += step) {
      const std::int64_t count = at(x + ww, y + wh) - at(x, y + wh) - at(x + ww, y) + at(x, y);
      if (count > bestCount) {
        bestCount = count;
        best = {x, y, ww, wh};
      }
    }
  return best;
}

}  // namespace shadowfit
