// metrics.json for `shadowfit compare` (nlohmann-json).
#include "report/compare_report.hpp"
#include "report/image.hpp"
#include "util/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>


namespace shadowfit {
namespace {

nlohmann::ordered_json metricsFields(const TechniqueSpec& spec, const ShadowMetrics& m) {
  nlohmann::ordered_json j;
  j["name"] = spec.name;
  j["technique"] = toString(spec.technique);
  j["shadow_res"] = spec.shadowResolution;
  j["partitions"] = spec.partitions;  // a point light's per cube face
  j["layers"] = spec.layers();
  j["warp"] = spec.warp;
  j["texel_budget"] = spec.texelBudget();
  j["filter"] = spec.filter.name();
  j["receivers"] = m.receivers;
  j["mismatch"] = m.mismatch;
  j["false_lit"] = m.falseLit;
  j["false_shadow"] = m.falseShadow;
  j["texels_per_pixel_p05"] = m.texelsPerPixelP05;
  j["texels_per_pixel_p50"] = m.texelsPerPixelP50;
  j["undersampled"] = m.undersampled;
  j["served"] = m.served;
  j["factor_mae"] = m.factorMae;
  j["edge_mae"] = m.edgeMae;
  j["temporal_flips"] = m.temporalFlips;
  j["temporal_comparable"] = m.temporalComparableShare;
  // Split by the receiver's N.L (below kGrazingNdotL: grazed by the light).
  j["grazing_share"] = m.receivers > 0 ? static_cast<double>(m.grazingReceivers) / static_cast<double>(m.receivers) : 0.0;
  j["grazing_mismatch"] = m.grazingMismatch;
  j["steep_mismatch"] = steepMismatch(m);
  if (m.soft.receivers > 0) {  // against an area light's truth
    j["visibility_mae"] = m.soft.visibilityMae;
    j["visibility_rmse"] = m.soft.visibilityRmse;
    // null where too few receivers to measure (SoftShadowMetrics::penumbraMeasured)
    const bool penumbra = m.soft.penumbraMeasured();
    j["penumbra_mae"] = penumbra ? nlohmann::ordered_json(m.soft.penumbraMae) : nlohmann::ordered_json();
    j["penumbra_receivers"] = m.soft.penumbraReceivers;
    j["penumbra_width_ratio"] = penumbra ? nlohmann::ordered_json(m.soft.penumbraWidthRatio()) : nlohmann::ordered_json();
    j["umbra_leak"] = m.soft.umbraMeasured() ? nlohmann::ordered_json(m.soft.umbraLeak) : nlohmann::ordered_json();
    j["umbra_receivers"] = m.soft.umbraReceivers;
  }
  return j;
}

}  // namespace

std::int64_t CompareResults::minimumReceivers() const {
  const double pixels = static_cast<double>(width) * static_cast<double>(height) * static_cast<double>(frameTimes.size());
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(kMinReceiverShare * pixels)));
}

bool CompareResults::tooFewReceivers() const {
  return !techniques.empty() && techniques.front().average.receivers < minimumReceivers();
}

void writeMetricsJson(const std::string& path, const CompareResults& results) {
  nlohmann::ordered_json root;
  root["scene"] = results.scene;
  root["light"] = results.light;
  root["size"] = {results.width, results.height};
  root["frames"] = results.frameTimes.size();
  if (results.partial) root["partial"] = true;
  root["min_receivers"] = results.minimumReceivers();
  if (results.tooFewReceivers()) root["too_few_receivers"] = true;
  root["frame_times"] = results.frameTimes;
  root["report_frame"] = results.reportFrame;
  root["stretch_frames"] = {results.stretchFirst, results.stretchLast};
  root["truth_ms_per_frame"] = results.truthMsPerFrame;
  if (results.cutoutRegion) root["region"] = "cutout-shadow";
  if (results.soft()) {
    root["light_size"] = results.lightSize;
    root["truth_rays"] = results.truthRays;
    root["truth_visibility"] = kTruthVisibilityPng;
  }
  root["techniques"] = nlohmann::ordered_json::array();
  for (const TechniqueResult& t : results.techniques) {
    nlohmann::ordered_json j = metricsFields(t.spec, t.average);
    j["worst_frame_mismatch"] = t.worstFrameMismatch();
    j["frames_above_0.1pct"] = t.framesAbove(kBadFrameMismatch);
    j["images"] = {{"frame", t.imageFolder + "/" + kFramePng},
                   {"crop", t.imageFolder + "/" + kCropPng},
                   {"error", t.imageFolder + "/" + kErrorPng},
                   {"texels_per_pixel", t.imageFolder + "/" + kTexelsPng},
                   {"layers", t.imageFolder + "/" + kLayersPng},
                   {"stretch", t.imageFolder + "/" + kAnimationWebp}};
    if (results.soft()) j["images"]["visibility_error"] = t.imageFolder + "/" + kVisibilityErrorPng;
    j["per_frame"] = nlohmann::ordered_json::array();
    for (std::size_t f = 0; f < t.perFrame.size(); ++f) {
      nlohmann::ordered_json frame = metricsFields(t.spec, t.perFrame[f]);
      frame["time"] = results.frameTimes[f];
      if (f < t.tilesPerFrame.size()) frame["layout"] = t.tilesPerFrame[f] ? "tiles" : "depth";
      j["per_frame"].push_back(std::move(frame));
    }
    root["techniques"].push_back(std::move(j));
  }
  writeFileAtomically(path, root.dump(2) + "\n");
}

}  // namespace shadowfit
