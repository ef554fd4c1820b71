#include "report/frame_report.hpp"

#include "util/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace shadowfit {

std::vector<FramePairing> pairFrames(const CompareResults& light, const LampCompareResults& lamps) {
  std::vector<FramePairing> out;
  for (const TechniqueResult& l : light.techniques)
    for (const LampTechniqueResult& p : lamps.techniques) {
      FramePairing f{l.spec.name, p.name, l.average.receivers, p.average.total.receivers, l.average.mismatch, p.average.total.mismatch()};
      const double errors = std::round(l.average.mismatch * static_cast<double>(l.average.receivers)) +
                            static_cast<double>(p.average.total.falseLit + p.average.total.falseShadow);
      const std::int64_t receivers = f.lightReceivers + f.lampPairs;
      f.frameMismatch = receivers > 0 ? errors / static_cast<double>(receivers) : 0.0;
      out.push_back(f);
    }
  return out;
}

void printFrameTable(std::FILE* out, const std::vector<FramePairing>& pairings, const std::string& light) {
  std::fprintf(out, "\nthe frame whole: the %s's receivers and the lamps' (pixel, lamp) pairs together\n", light.c_str());
  std::fprintf(out, "%-28s %-28s %10s %10s %10s\n", (light + " technique").c_str(), "lamps technique", light.c_str(), "lamps", "frame");
  for (const FramePairing& f : pairings)
    std::fprintf(out, "%-28s %-28s %9.3f%% %9.3f%% %9.3f%%\n", f.light.c_str(), f.lamps.c_str(), 100.0 * f.lightMismatch,
                 100.0 * f.lampsMismatch, 100.0 * f.frameMismatch);
}

void writeFrameJson(const std::string& path, const std::vector<FramePairing>& pairings, const std::string& light, std::size_t frames) {
  nlohmann::json root = {{"light", light}, {"frames", frames}, {"pairings", nlohmann::json::array()}};
  for (const FramePairing& f : pairings)
    root["pairings"].push_back({{"light", f.light},
                                {"lamps", f.lamps},
                                {"light_receivers", f.lightReceivers},
                                {"lamp_pairs", f.lampPairs},
                                {"light_mismatch", f.lightMismatch},
                                {"lamps_mismatch", f.lampsMismatch},
                                {"frame_mismatch", f.frameMismatch}});
  writeFileAtomically(path, root.dump(2) + "\n");
}

}  // namespace shadowfit
