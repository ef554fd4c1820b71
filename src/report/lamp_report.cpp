#include "report/lamp_report.hpp"

#include "report/compare_report.hpp"
#include "util/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

namespace shadowfit {
namespace {

double percent(double share) { return 100.0 * share; }

std::string megaTexels(long long texels) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1fM", static_cast<double>(texels) / 1e6);
  return text;
}

std::string lampName(const LampCompareResults& r, std::size_t k) {
  return "lamp " + std::to_string(k) + " (" + toString(r.lamps[k].type) + ")";
}

nlohmann::ordered_json metricsJson(const LampMetrics& m) {
  nlohmann::ordered_json j;
  j["receivers"] = m.receivers;
  j["mismatch"] = m.mismatch();
  j["false_lit"] = m.falseLitShare();
  j["false_shadow"] = m.falseShadowShare();
  j["truth_shadowed"] = m.receivers > 0 ? static_cast<double>(m.truthShadowed) / static_cast<double>(m.receivers) : 0.0;
  j["served"] = m.servedShare();
  j["undersampled"] = m.undersampledShare();
  j["texels_per_pixel_p05"] = m.texelsPerPixelP05;
  j["texels_per_pixel_p50"] = m.texelsPerPixelP50;
  j["grazing_share"] = m.grazingShare();  // N.L < 0.2 toward the lamp
  j["grazing_mismatch"] = m.grazingMismatch();
  j["steep_mismatch"] = m.steepMismatch();
  return j;
}

}  // namespace

double LampTechniqueResult::worstFrameMismatch() const {
  double worst = 0.0;
  for (const LampFrameMetrics& f : perFrame) worst = std::max(worst, f.total.mismatch());
  return worst;
}

void printLampCompareTable(std::FILE* out, const LampCompareResults& r, const std::string& reportPath) {
  int points = 0;
  for (const Light& l : r.lamps) points += l.type == LightType::Point ? 1 : 0;
  std::fprintf(out, "%s, %zu lamps (%d point, %zu spot), %dx%d, %zu frame%s; truth %.0f ms/frame; over all (pixel, lamp) pairs:\n",
               r.scene.c_str(), r.lamps.size(), points, r.lamps.size() - static_cast<std::size_t>(points), r.width, r.height,
               r.frameTimes.size(), r.frameTimes.size() == 1 ? "" : "s", r.truthMsPerFrame);
  int width = 18;  // the technique column: the longest name
  for (const LampTechniqueResult& t : r.techniques) width = std::max(width, static_cast<int>(t.name.size()));
  std::fprintf(out, "%-*s %9s %10s %10s %10s %10s %12s %7s %7s %8s %12s %9s\n", width, "technique", "texels", "mismatch", "worst",
               "false-lit", "false-shad", "undersampled", "r p05", "r p50", "served", "no slot/view", "N.L<0.2");
  for (const LampTechniqueResult& t : r.techniques) {
    const LampMetrics& m = t.average.total;
    std::fprintf(out, "%-*s %9s %9.3f%% %9.3f%% %9.3f%% %9.3f%% %11.1f%% %7.2f %7.2f %7.1f%% %5.1f/%-6.1f %8.3f%%\n", width, t.name.c_str(),
                 megaTexels(t.texels).c_str(), percent(m.mismatch()), percent(t.worstFrameMismatch()), percent(m.falseLitShare()),
                 percent(m.falseShadowShare()), percent(m.undersampledShare()), m.texelsPerPixelP05, m.texelsPerPixelP50,
                 percent(m.servedShare()), t.unshadowedInViewMean, t.inViewMean, percent(m.grazingMismatch()));
  }
  std::fprintf(out, "per lamp, mismatch (r p50):\n%-18s %10s", "lamp", "receivers");
  for (const LampTechniqueResult& t : r.techniques) std::fprintf(out, " %*s", std::max(width, 20), t.name.c_str());
  std::fprintf(out, "\n");
  for (std::size_t k = 0; k < r.lamps.size(); ++k) {
    const std::int64_t receivers = r.techniques.empty() ? 0 : r.techniques.front().average.perLamp[k].receivers;
    if (receivers == 0) continue;
    std::fprintf(out, "%-18s %10lld", lampName(r, k).c_str(), static_cast<long long>(receivers));
    for (const LampTechniqueResult& t : r.techniques) {
      const LampMetrics& m = t.average.perLamp[k];
      char cell[48];
      if (m.served == 0) std::snprintf(cell, sizeof(cell), "%.3f%% (no slot)", percent(m.mismatch()));
      else std::snprintf(cell, sizeof(cell), "%.3f%% (%.2f)", percent(m.mismatch()), m.texelsPerPixelP50);
      std::fprintf(out, " %*s", std::max(width, 20), cell);
    }
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "report: %s\n", reportPath.c_str());
}

void writeLampMetricsJson(const std::string& path, const LampCompareResults& r) {
  nlohmann::ordered_json root;
  root["scene"] = r.scene;
  root["light"] = "lamps";
  root["size"] = {r.width, r.height};
  root["frames"] = r.frameTimes.size();
  if (r.partial) root["partial"] = true;
  root["frame_times"] = r.frameTimes;
  root["report_frame"] = r.reportFrame;
  root["truth_ms_per_frame"] = r.truthMsPerFrame;
  nlohmann::ordered_json lamps = nlohmann::ordered_json::array();
  for (const Light& l : r.lamps)
    lamps.push_back({{"type", toString(l.type)}, {"position", {l.wsPosition.x, l.wsPosition.y, l.wsPosition.z}}, {"range", l.range}});
  root["lamps"] = lamps;
  nlohmann::ordered_json techniques = nlohmann::ordered_json::array();
  for (const LampTechniqueResult& t : r.techniques) {
    nlohmann::ordered_json j;
    j["name"] = t.name;
    j["texels"] = t.texels;
    j["total"] = metricsJson(t.average.total);
    j["worst_frame_mismatch"] = t.worstFrameMismatch();
    j["lamps_in_view"] = t.inViewMean;
    j["lamps_in_view_without_slot"] = t.unshadowedInViewMean;
    j["worst_lamp"] = t.worstLamp;
    nlohmann::ordered_json perLamp = nlohmann::ordered_json::array();
    for (const LampMetrics& m : t.average.perLamp) perLamp.push_back(metricsJson(m));
    j["per_lamp"] = perLamp;
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();
    for (const LampFrameMetrics& f : t.perFrame) frames.push_back(f.total.mismatch());
    j["per_frame_mismatch"] = frames;
    techniques.push_back(j);
  }
  root["techniques"] = techniques;
  writeFileAtomically(path, root.dump(2) + "\n");
}

void writeLampHtmlReport(const std::string& path, const LampCompareResults& r) {
  std::ostringstream html;
  char cell[160];
  html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>shadowfit lamps: " << r.scene
       << "</title><style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid "
          "#ccc;padding:3px 8px;text-align:right}img{max-width:48%;margin:4px}</style></head><body>\n";
  html << "<h1>Lamps against ray-traced truth</h1><p>" << r.scene << ", " << r.lamps.size() << " lamps, " << r.width << "x"
       << r.height << ", " << r.frameTimes.size() << " frames. Over all (pixel, lamp) pairs; r = texels per pixel "
       << "in the slot that served the pair. The images show frame " << r.reportFrame << " (the most errors).</p>\n";
  html << "<table><tr><th>technique</th><th>texels</th><th>mismatch</th><th>worst frame</th><th>false-lit</th><th>false-shadow</th>"
          "<th>undersampled</th><th>r p05</th><th>r p50</th><th>served</th><th>in view without a slot</th></tr>\n";
  for (const LampTechniqueResult& t : r.techniques) {
    const LampMetrics& m = t.average.total;
    std::snprintf(cell, sizeof(cell), "<td>%.3f%%</td><td>%.3f%%</td><td>%.3f%%</td><td>%.3f%%</td><td>%.1f%%</td>",
                  percent(m.mismatch()), percent(t.worstFrameMismatch()), percent(m.falseLitShare()), percent(m.falseShadowShare()),
                  percent(m.undersampledShare()));
    html << "<tr><th>" << t.name << "</th><td>" << megaTexels(t.texels) << "</td>" << cell;
    std::snprintf(cell, sizeof(cell), "<td>%.2f</td><td>%.2f</td><td>%.1f%%</td><td>%.1f of %.1f</td></tr>\n", m.texelsPerPixelP05,
                  m.texelsPerPixelP50, percent(m.servedShare()), t.unshadowedInViewMean, t.inViewMean);
    html << cell;
  }
  html << "</table><h2>Per lamp: mismatch (r p50)</h2><table><tr><th>lamp</th><th>receivers</th>";
  for (const LampTechniqueResult& t : r.techniques) html << "<th>" << t.name << "</th>";
  html << "</tr>\n";
  for (std::size_t k = 0; k < r.lamps.size(); ++k) {
    const std::int64_t receivers = r.techniques.empty() ? 0 : r.techniques.front().average.perLamp[k].receivers;
    if (receivers == 0) continue;
    html << "<tr><th>" << lampName(r, k) << "</th><td>" << receivers << "</td>";
    for (const LampTechniqueResult& t : r.techniques) {
      const LampMetrics& m = t.average.perLamp[k];
      if (m.served == 0) std::snprintf(cell, sizeof(cell), "<td>%.3f%% (no slot)</td>", percent(m.mismatch()));
      else std::snprintf(cell, sizeof(cell), "<td>%.3f%% (%.2f)</td>", percent(m.mismatch()), m.texelsPerPixelP50);
      html << cell;
    }
    html << "</tr>\n";
  }
  html << "</table><h2>Images</h2>\n";
  for (const LampTechniqueResult& t : r.techniques) {
    html << "<h3>" << t.name << "</h3><p>The frame, and the error map of its worst lamp"
         << (t.worstLamp >= 0 ? " (" + lampName(r, static_cast<std::size_t>(t.worstLamp)) + ")" : std::string())
         << ": false-lit red, false-shadow blue.</p><img src=\"" << t.imageFolder << "/" << kFramePng << "\"><img src=\""
         << t.imageFolder << "/" << kErrorPng << "\">\n";
  }
  html << "</body></html>\n";
  writeFileAtomically(path, html.str());
}

}  // namespace shadowfit
