// The console table of `shadowfit compare`.
#include "report/compare_report.hpp"

namespace shadowfit {

void printCompareTable(std::FILE* out, const CompareResults& results, const std::string& reportPath) {
  std::fprintf(out, "%-26s %6s %10s %9s %9s %6s %9s %9s %8s %8s %8s %8s %8s %8s %8s %9s\n", "technique", "texels",
               "receivers", "mismatch", "worst", ">0.1%", "false-lit", "false-shd", "r p5", "r p50", "r<1", "served",
               "fac-mae", "edge-mae", "flips", "N.L<0.2");
  for (const TechniqueResult& t : results.techniques) {
    const ShadowMetrics& m = t.average;
    std::fprintf(out,
                 "%-26s %5lldM %10lld %8.4f%% %8.4f%% %6d %8.4f%% %8.4f%% %8.3f %8.3f %7.2f%% %7.2f%% %8.5f %8.4f "
                 "%7.4f%% %8.4f%%\n",
                 t.spec.name.c_str(), t.spec.texelBudget() / (1024 * 1024), static_cast<long long>(m.receivers),
                 100.0 * m.mismatch, 100.0 * t.worstFrameMismatch(), t.framesAbove(kBadFrameMismatch), 100.0 * m.falseLit,
                 100.0 * m.falseShadow, m.texelsPerPixelP05, m.texelsPerPixelP50, 100.0 * m.undersampled,
                 100.0 * m.served, m.factorMae, m.edgeMae, 100.0 * m.temporalFlips, 100.0 * m.grazingMismatch);
  }
  if (results.soft()) {
    std::fprintf(out, "against the area light's truth (%d rays a receiver):\n%-26s %9s %9s %9s %9s %9s\n", results.truthRays,
                 "technique", "vis-mae", "vis-rmse", "pen-mae", "pen-width", "leak");
    for (const TechniqueResult& t : results.techniques) {
      const SoftShadowMetrics& s = t.average.soft;
      auto measured = [](bool enough, double value, int digits) {  // "-": too few receivers to say
        char text[32] = "-";
        if (enough) std::snprintf(text, sizeof(text), "%.*f", digits, value);
        return std::string(text);
      };
      std::fprintf(out, "%-26s %9.5f %9.5f %9s %9s %9s\n", t.spec.name.c_str(), s.visibilityMae, s.visibilityRmse,
                   measured(s.penumbraMeasured(), s.penumbraMae, 5).c_str(),
                   measured(s.penumbraMeasured(), s.penumbraWidthRatio(), 3).c_str(),
                   measured(s.umbraMeasured(), s.umbraLeak, 5).c_str());
    }
  }
  const std::size_t techniques = results.techniques.size(), frames = results.frameTimes.size();
  std::fprintf(out, "compared %zu technique%s over %zu frame%s of '%s' (%s light, %dx%d); truth %.1f ms/frame; report: %s\n",
               techniques, techniques == 1 ? "" : "s", frames, frames == 1 ? "" : "s", results.scene.c_str(),
               results.light.c_str(), results.width, results.height, results.truthMsPerFrame, reportPath.c_str());
}

}  // namespace shadowfit
