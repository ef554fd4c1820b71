// fit-shadowed indoors (issue 43): where its keep test keeps nearly every visible pixel, S' costs a
// caster pass and the keep test's per-pixel work and crops almost nothing. CoarseSkip reads the fit
// pass's keep share (FittedLightGpu::keepShare: kept over visible pixels) a frame or two late,
// never waiting, and skips S' while the share stays high: from a measured share of kSkipAbove on,
// S' is drawn again one frame in kProbeEvery to measure it, and the skipping ends when a probe
// measures under kResumeBelow (hysteresis: a share near one threshold does not flicker).
#pragma once

#include "gl/fenced_readback.hpp"

#include <shadowfit/light_fit_settings.hpp>

namespace shadowfit {

class CoarseSkip {
 public:
  static constexpr float kSkipAbove = 0.85f, kResumeBelow = 0.75f;
  static constexpr int kProbeEvery = 8;

  // Enabled for fit-shadowed from camera depth with CoarsePass::Auto and lookups outside the map
  // lit (OutsideFit::CoarseMap reads S').
  explicit CoarseSkip(const LightFitSettings& settings);

  // This frame's choice from the shares measured so far: true skips S' (no coarse passes, the
  // reduction keeps every visible pixel the light reaches).
  bool beginFrame();
  bool skipping() const { return skipThisFrame_; }
  // After the fit pass: queues the copy of this frame's keep share (a measurement only where S' ran).
  void record(GLuint lightBuffer);
  // The last share a frame with S' measured (-1 before one arrives).
  float share() const { return share_; }

 private:
  bool enabled_;
  gl::FencedReadback copies_;
  bool skipping_ = false, skipThisFrame_ = false;
  int sinceProbe_ = 0;
  float share_ = -1.0f;
};

}  // namespace shadowfit
