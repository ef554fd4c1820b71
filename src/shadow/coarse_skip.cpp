#include "shadow/coarse_skip.hpp"

#include "shadow/light_block.hpp"

#include <cstddef>
#include <cstring>

namespace shadowfit {

CoarseSkip::CoarseSkip(const LightFitSettings& settings)
    : enabled_(settings.technique == FitTechnique::ShadowedPixels && settings.research.coarsePass == CoarsePass::Auto &&
               settings.research.source == ControlSource::CameraDepth && settings.research.outside == OutsideFit::Lit),
      copies_(sizeof(float)) {}

bool CoarseSkip::beginFrame() {
  skipThisFrame_ = false;
  if (!enabled_) return false;
  copies_.takeFinished([this](const std::vector<std::uint8_t>& data, int measured) {
    if (!measured) return;  // a frame without S' kept everything: no share to learn from
    std::memcpy(&share_, data.data(), sizeof(share_));
    if (share_ < 0.0f) return;  // nothing visible
    if (!skipping_ && share_ >= kSkipAbove) skipping_ = true, sinceProbe_ = 0;
    else if (skipping_ && share_ < kResumeBelow) skipping_ = false;
  });
  if (skipping_) skipThisFrame_ = ++sinceProbe_ % kProbeEvery != 0;
  return skipThisFrame_;
}

void CoarseSkip::record(GLuint lightBuffer) {
  if (enabled_) copies_.queue(lightBuffer, offsetof(FittedLightGpu, keepShare), skipThisFrame_ ? 0 : 1);
}

}  // namespace shadowfit
