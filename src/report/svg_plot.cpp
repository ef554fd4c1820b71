#include "report/svg_plot.hpp"

#include "report/image.hpp"
#include "util/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace shadowfit {
namespace {

std::string escapeXml(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

std::string linePlotSvg(const LinePlot& plot) {
  const double width = 720, height = 420, left = 70, right = 170, top = 40, bottom = 60;
  const double plotW = width - left - right, plotH = height - top - bottom;
  double maximum = 0.0;
  for (const PlotSeries& s : plot.series)
    for (double v : s.values) maximum = std::max(maximum, v);
  if (maximum <= 0.0) maximum = 1.0;
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  const std::size_t n = plot.xLabels.size();
  // At most about 12 x labels, and dots only where they stay apart.
  const std::size_t labelStep = std::max<std::size_t>(1, (n + 11) / 12);
  const bool dots = n <= 40;
  auto x = [&](std::size_t i) { return left + (n > 1 ? plotW * static_cast<double>(i) / static_cast<double>(n - 1) : plotW / 2); };
  auto y = [&](double v) { return top + plotH * (1.0 - v / maximum); };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << left << "\" y=\"22\" font-size=\"15\" font-weight=\"bold\">" << escapeXml(plot.title) << "</text>\n";
  svg << "<line x1=\"" << left << "\" y1=\"" << top + plotH << "\" x2=\"" << left + plotW << "\" y2=\"" << top + plotH
      << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << top + plotH
      << "\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double v = maximum * k / 4.0;
    char label[32];
    std::snprintf(label, sizeof(label), "%.3g", v);
    svg << "<text x=\"" << left - 8 << "\" y=\"" << y(v) + 4 << "\" text-anchor=\"end\">" << label << "</text>\n";
    svg << "<line x1=\"" << left << "\" y1=\"" << y(v) << "\" x2=\"" << left + plotW << "\" y2=\"" << y(v)
        << "\" stroke=\"#ddd\"/>\n";
  }
  for (std::size_t i = 0; i < n; i += labelStep)
    svg << "<text x=\"" << x(i) << "\" y=\"" << top + plotH + 18 << "\" text-anchor=\"middle\">" << escapeXml(plot.xLabels[i])
        << "</text>\n";
  svg << "<text x=\"" << left + plotW / 2 << "\" y=\"" << height - 15 << "\" text-anchor=\"middle\">" << escapeXml(plot.xLabel)
      << "</text>\n";
  svg << "<text x=\"18\" y=\"" << top + plotH / 2 << "\" transform=\"rotate(-90 18 " << top + plotH / 2
      << ")\" text-anchor=\"middle\">" << escapeXml(plot.yLabel) << "</text>\n";
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const char* color = colors[s % 8];
    const std::vector<double>& values = plot.series[s].values;
    std::string points;
    for (std::size_t i = 0; i < n && i < values.size(); ++i) {
      if (!(values[i] >= 0.0)) continue;
      points += std::to_string(x(i)) + "," + std::to_string(y(values[i])) + " ";
      if (dots) svg << "<circle cx=\"" << x(i) << "\" cy=\"" << y(values[i]) << "\" r=\"3\" fill=\"" << color << "\"/>\n";
    }
    svg << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\" points=\"" << points << "\"/>\n";
    const double ly = top + 14.0 * static_cast<double>(s);
    svg << "<rect x=\"" << left + plotW + 15 << "\" y=\"" << ly << "\" width=\"12\" height=\"10\" fill=\"" << color << "\"/>\n";
    svg << "<text x=\"" << left + plotW + 32 << "\" y=\"" << ly + 9 << "\">" << escapeXml(plot.series[s].name) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

void writeLinePlot(const std::string& path, const LinePlot& plot) {
  writeFileAtomically(path, linePlotSvg(plot));
}

}  // namespace shadowfit
