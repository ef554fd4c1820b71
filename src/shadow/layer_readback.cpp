#include "shadow/layer_readback.hpp"

#include "shadow/light_block.hpp"

#include <cstring>

namespace shadowfit {

LayerReadback::LayerReadback() : copies_(sizeof(FittedLightGpu)) {}

std::optional<std::vector<LightLayer>> LayerReadback::next(GLuint lightBuffer) {
  copies_.takeFinished([this](const std::vector<std::uint8_t>& data, int) {
    FittedLightGpu g{};
    std::memcpy(&g, data.data(), sizeof(g));
    latest_ = layersOf(g);
  });
  copies_.queue(lightBuffer, 0, 0);  // skipped while the ring's next slot is in flight
  return latest_;
}

}  // namespace shadowfit
