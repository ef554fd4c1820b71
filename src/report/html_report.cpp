// report.html for `shadowfit compare`: one self-contained page (inline CSS and SVG, images by
// relative path) that opens from disk.
#include "report/compare_report.hpp"
#include "report/image.hpp"
#include "util/atomic_file.hpp"
#include "report/svg_plot.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace shadowfit {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

std::string percent(double fraction) { return fixed(100.0 * fraction, 3) + "%"; }

// One panel of horizontal bars, one per technique, with its own scale.
void barPanel(std::ostringstream& svg, const CompareResults& r, double x0, const std::string& title,
              double (*value)(const ShadowMetrics&), const char* color) {
  const double width = 330.0, labelWidth = 120.0, barHeight = 22.0, top = 30.0;
  double maximum = 0.0;
  for (const TechniqueResult& t : r.techniques) maximum = std::max(maximum, value(t.average));
  if (maximum <= 0.0) maximum = 1e-9;
  svg << "<text x=\"" << x0 << "\" y=\"18\" font-weight=\"bold\">" << escape(title) << "</text>\n";
  for (std::size_t i = 0; i < r.techniques.size(); ++i) {
    const double v = value(r.techniques[i].average);
    const double y = top + static_cast<double>(i) * (barHeight + 8.0);
    const double w = (width - labelWidth - 70.0) * v / maximum;
    svg << "<text x=\"" << x0 << "\" y=\"" << y + 16 << "\">" << escape(r.techniques[i].spec.name) << "</text>\n";
    svg << "<rect x=\"" << x0 + labelWidth << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << barHeight
        << "\" fill=\"" << color << "\"/>\n";
    svg << "<text x=\"" << x0 + labelWidth + w + 4 << "\" y=\"" << y + 16 << "\">" << percent(v) << "</text>\n";
  }
}

// One line per technique over the frames, in percent.
std::string perFramePlot(const CompareResults& r, const std::string& title, double (*value)(const ShadowMetrics&)) {
  LinePlot plot{title, "time (s)", "percent", {}, {}};
  for (double t : r.frameTimes) plot.xLabels.push_back(fixed(t, 2));
  for (const TechniqueResult& t : r.techniques) {
    PlotSeries series{t.spec.name, {}};
    for (const ShadowMetrics& m : t.perFrame) series.values.push_back(100.0 * value(m));
    plot.series.push_back(std::move(series));
  }
  return linePlotSvg(plot);
}

}  // namespace

namespace {

// The page head and the run's summary.
void writeHead(std::ostringstream& html, const CompareResults& r) {
  const double reportTime = r.frameTimes.empty() ? 0.0 : r.frameTimes[r.reportFrame];
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<title>shadowfit compare: " << escape(r.scene) << ", " << escape(r.light) << "</title>\n"
       << "<style>\n"
       << "body{font-family:sans-serif;margin:24px;color:#222;background:#fafafa}\n"
       << "table{border-collapse:collapse;margin:12px 0}td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}\n"
       << "th{background:#eee}td:first-child,th:first-child{text-align:left}\n"
       << ".grid{display:grid;gap:10px;grid-template-columns:repeat(" << std::max<std::size_t>(1, r.techniques.size())
       << ",minmax(0,1fr))}\n"
       << ".grid img{width:100%;image-rendering:pixelated;border:1px solid #999;background:#000}\n"
       << ".grid h3{margin:4px 0;font-size:15px}.kind{grid-column:1/-1;margin:14px 0 0;font-weight:bold}\n"
       << "</style>\n</head>\n<body>\n";
  html << "<h1>Shadow quality against ray-traced truth</h1>\n"
       << (r.partial ? "<p><b>Interrupted: these are the frames measured before the run was stopped.</b></p>\n" : "")
       << "<p>Scene <b>" << escape(r.scene) << "</b>, " << escape(r.light) << " light, " << r.width << "&times;"
       << r.height << ", " << r.frameTimes.size() << " frame(s). Truth: Embree occlusion rays from every receiver pixel ("
       << fixed(r.truthMsPerFrame, 1) << " ms per frame). Images show frame " << r.reportFrame << " (t = "
       << fixed(reportTime, 3) << " s), the frame with the most errors; the red rectangle marks the magnified area.</p>\n";
}

// The averaged metrics, a row per technique.
void writeMetricsTable(std::ostringstream& html, const CompareResults& r) {
  html << "<h2>Metrics (averaged over frames)</h2>\n<table>\n<tr><th>technique</th><th>texels (K &times; RES&sup2;)</th>"
       << "<th>receivers</th><th>mismatch</th><th>worst frame</th><th>frames &gt; 0.1%</th>"
       << "<th>false-lit</th><th>false-shadow</th><th>texels/pixel p5</th><th>texels/pixel p50</th>"
       << "<th>undersampled (r &lt; 1)</th><th>served</th><th>factor MAE</th><th>edge MAE</th><th>temporal flips</th>"
       << "<th>comparable</th></tr>\n";
  for (const TechniqueResult& t : r.techniques) {
    const ShadowMetrics& m = t.average;
    html << "<tr><td>" << escape(t.spec.name) << "</td><td>" << t.spec.layers() << " &times; " << t.spec.shadowResolution
         << "&sup2; = " << fixed(static_cast<double>(t.spec.texelBudget()) / (1024.0 * 1024.0), 0) << "M</td><td>"
         << m.receivers << "</td><td>" << percent(m.mismatch) << "</td><td>" << percent(t.worstFrameMismatch())
         << "</td><td>" << t.framesAbove(kBadFrameMismatch) << " / " << t.perFrame.size()
         << "</td><td>" << percent(m.falseLit) << "</td><td>" << percent(m.falseShadow) << "</td><td>"
         << fixed(m.texelsPerPixelP05, 3) << "</td><td>" << fixed(m.texelsPerPixelP50, 3) << "</td><td>"
         << percent(m.undersampled) << "</td><td>" << percent(m.served) << "</td><td>" << fixed(m.factorMae, 5)
         << "</td><td>" << fixed(m.edgeMae, 4) << "</td><td>" << percent(m.temporalFlips) << "</td><td>"
         << percent(m.temporalComparableShare) << "</td></tr>\n";
  }
  html << "</table>\n<p>Temporal flips: of the receivers whose surface point the previous frame also saw (at "
       << "its previous position, with unchanged truth: the <i>comparable</i> share), those whose shadow test changed "
       << "since then. Both frames' tests are taken at the very same point, so a shadow map that holds still flips "
       << "nothing however the camera moves: what is left is shimmering.</p>\n";
}

// An area light's metrics, a row per technique, the truth's visibility and each technique's error
// against it.
void writeSoftShadows(std::ostringstream& html, const CompareResults& r) {
  if (!r.soft()) return;
  html << "<h2>Soft shadows against the area light</h2>\n<p>Light size " << fixed(r.lightSize, 3)
       << (r.light == "sun" ? " degrees (angular diameter)" : " m (radius)") << "; the truth is the fraction of the light's disc "
       << "that " << r.truthRays << " stratified shadow rays from each receiver reach.</p>\n<table>\n<tr><th>technique</th>"
       << "<th>visibility MAE</th><th>visibility RMSE</th><th>penumbra MAE</th><th>penumbra width / truth's</th>"
       << "<th>umbra leak</th></tr>\n";
  for (const TechniqueResult& t : r.techniques) {
    const SoftShadowMetrics& s = t.average.soft;
    html << "<tr><td>" << escape(t.spec.name) << "</td><td>" << fixed(s.visibilityMae, 5) << "</td><td>"
         << fixed(s.visibilityRmse, 5) << "</td><td>" << (s.penumbraMeasured() ? fixed(s.penumbraMae, 5) : "-") << "</td><td>"
         << (s.penumbraMeasured() ? fixed(s.penumbraWidthRatio(), 3) : "-") << "</td><td>"
         << (s.umbraMeasured() ? fixed(s.umbraLeak, 5) : "-") << "</td></tr>\n";
  }
  html << "</table>\n<p>The truth's visibility (white lit, black in umbra):</p>\n<a href=\"" << kTruthVisibilityPng
       << "\"><img style=\"max-width:100%\" src=\"" << kTruthVisibilityPng << "\" alt=\"truth visibility\"></a>\n"
       << "<div class=\"grid\">\n";
  for (const TechniqueResult& t : r.techniques) html << "<h3>" << escape(t.spec.name) << "</h3>\n";
  html << "<div class=\"kind\">Factor against the truth's visibility: red too light, blue too dark (full at 1/2)</div>\n";
  for (const TechniqueResult& t : r.techniques) {
    const std::string src = escape(t.imageFolder + "/" + kVisibilityErrorPng);
    html << "<a href=\"" << src << "\"><img src=\"" << src << "\" alt=\"" << escape(t.spec.name) << " visibility error\"></a>\n";
  }
  html << "</div>\n";
}

// The bar chart of mismatch and undersampling.
void writeChart(std::ostringstream& html, const CompareResults& r) {
  std::ostringstream svg;
  const double chartHeight = 40.0 + 30.0 * static_cast<double>(r.techniques.size());
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"700\" height=\"" << chartHeight
      << "\" font-family=\"sans-serif\" font-size=\"13\">\n";
  barPanel(svg, r, 0.0, "mismatch", [](const ShadowMetrics& m) { return m.mismatch; }, "#d9534f");
  barPanel(svg, r, 360.0, "undersampled (r < 1)", [](const ShadowMetrics& m) { return m.undersampled; }, "#337ab7");
  svg << "</svg>\n";
  html << "<h2>Chart</h2>\n" << svg.str();
}

// The images of the reported frame, a column per technique.
void writeImages(std::ostringstream& html, const CompareResults& r) {
  html << "<h2>Images</h2>\n<div class=\"grid\">\n";
  for (const TechniqueResult& t : r.techniques) html << "<h3>" << escape(t.spec.name) << "</h3>\n";
  const std::pair<const char*, const char*> kinds[] = {
      {kFramePng, "Rendered frame"},
      {kCropPng, "Magnified crop (the marked area)"},
      {kErrorPng, "Error map: false-lit red, false-shadow blue, correct grey"},
      {kTexelsPng, "Texels per pixel"},
      {kLayersPng, "Layer that served each receiver (darker: shadowed; grey: none)"}};
  for (const auto& [file, caption] : kinds) {
    html << "<div class=\"kind\">" << caption << "</div>\n";
    for (const TechniqueResult& t : r.techniques) {
      const std::string src = escape(t.imageFolder + "/" + file);
      html << "<a href=\"" << src << "\"><img src=\"" << src << "\" alt=\"" << escape(t.spec.name) << " " << caption
           << "\"></a>\n";
    }
  }
  html << "</div>\n";
}

// The per-frame plots and the worst stretch's animations.
void writeOverTime(std::ostringstream& html, const CompareResults& r) {
  html << "<h2>Over time</h2>\n" << perFramePlot(r, "mismatch per frame", [](const ShadowMetrics& m) { return m.mismatch; })
       << perFramePlot(r, "temporal flips per frame", [](const ShadowMetrics& m) { return m.temporalFlips; });
  if (r.frameTimes.size() > 1) {
    html << "<h2>Worst stretch</h2>\n<p>Frames " << r.stretchFirst << "&ndash;" << r.stretchLast << " (t = "
         << fixed(r.frameTimes[r.stretchFirst], 3) << "&ndash;" << fixed(r.frameTimes[r.stretchLast], 3)
         << " s), the stretch whose frames flipped the most receivers, looping at the run's frame rate: error map "
         << "colours, receivers that flipped since the frame before in yellow.</p>\n<div class=\"grid\">\n";
    for (const TechniqueResult& t : r.techniques) html << "<h3>" << escape(t.spec.name) << "</h3>\n";
    for (const TechniqueResult& t : r.techniques) {
      const std::string src = escape(t.imageFolder + "/" + kAnimationWebp);
      html << "<a href=\"" << src << "\"><img src=\"" << src << "\" alt=\"" << escape(t.spec.name)
           << " error maps over the stretch\"></a>\n";
    }
    html << "</div>\n";
  }
}

// Every frame's metrics, and the closing lines.
void writePerFrameTable(std::ostringstream& html, const CompareResults& r) {
  html << "<h2>Per frame</h2>\n<table>\n<tr><th>technique</th><th>frame</th><th>t (s)</th><th>receivers</th>"
       << "<th>mismatch</th><th>false-lit</th><th>false-shadow</th><th>p5</th><th>p50</th><th>undersampled</th>"
       << "<th>flips</th><th>comparable</th></tr>\n";
  for (const TechniqueResult& t : r.techniques)
    for (std::size_t f = 0; f < t.perFrame.size(); ++f) {
      const ShadowMetrics& m = t.perFrame[f];
      html << "<tr><td>" << escape(t.spec.name) << "</td><td>" << f << "</td><td>" << fixed(r.frameTimes[f], 3)
           << "</td><td>" << m.receivers << "</td><td>" << percent(m.mismatch) << "</td><td>" << percent(m.falseLit)
           << "</td><td>" << percent(m.falseShadow) << "</td><td>" << fixed(m.texelsPerPixelP05, 3) << "</td><td>"
           << fixed(m.texelsPerPixelP50, 3) << "</td><td>" << percent(m.undersampled) << "</td><td>"
           << percent(m.temporalFlips) << "</td><td>" << percent(m.temporalComparableShare) << "</td></tr>\n";
    }
  html << "</table>\n<p>Written by <code>shadowfit compare</code>; the numbers are also in "
       << "<a href=\"metrics.json\">metrics.json</a>.</p>\n</body>\n</html>\n";
}

}  // namespace

void writeHtmlReport(const std::string& path, const CompareResults& r) {
  std::ostringstream html;
  writeHead(html, r);
  writeMetricsTable(html, r);
  writeSoftShadows(html, r);
  writeChart(html, r);
  writeImages(html, r);
  writeOverTime(html, r);
  writePerFrameTable(html, r);
  writeFileAtomically(path, html.str());
}

}  // namespace shadowfit
