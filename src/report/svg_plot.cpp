#include "report/svg_plot.hpp"

#include "report/image.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace shadowfit {

void writeLinePlot(const std::string& path, const std::string& title, const std::string& xLabel,
                   const std::string& yLabel, const std::vector<std::string>& xLabels,
                   const std::vector<PlotSeries>& series) {
  const double width = 720, height = 420, left = 70, right = 170, top = 40, bottom = 60;
  const double plotW = width - left - right, plotH = height - top - bottom;
  double maximum = 0.0;
  for (const PlotSeries& s : series)
    for (double v : s.values) maximum = std::max(maximum, v);
  if (maximum <= 0.0) maximum = 1.0;
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  const std::size_t n = xLabels.size();
  auto x = [&](std::size_t i) { return left + (n > 1 ? plotW * static_cast<double>(i) / static_cast<double>(n - 1) : plotW / 2); };
  auto y = [&](double v) { return top + plotH * (1.0 - v / maximum); };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << left << "\" y=\"22\" font-size=\"15\" font-weight=\"bold\">" << title << "</text>\n";
  svg << "<line x1=\"" << left << "\" y1=\"" << top + plotH << "\" x2=\"" << left + plotW << "\" y2=\"" << top + plotH
      << "\" stroke=\"black\"/>\n<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << top + plotH
      << "\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double v = maximum * k / 4.0;
    char label[32];
    std::snprintf(label, sizeof(label), "%.1f", v);
    svg << "<text x=\"" << left - 8 << "\" y=\"" << y(v) + 4 << "\" text-anchor=\"end\">" << label << "</text>\n";
    svg << "<line x1=\"" << left << "\" y1=\"" << y(v) << "\" x2=\"" << left + plotW << "\" y2=\"" << y(v)
        << "\" stroke=\"#ddd\"/>\n";
  }
  for (std::size_t i = 0; i < n; ++i)
    svg << "<text x=\"" << x(i) << "\" y=\"" << top + plotH + 18 << "\" text-anchor=\"middle\">" << xLabels[i] << "</text>\n";
  svg << "<text x=\"" << left + plotW / 2 << "\" y=\"" << height - 15 << "\" text-anchor=\"middle\">" << xLabel << "</text>\n";
  svg << "<text x=\"18\" y=\"" << top + plotH / 2 << "\" transform=\"rotate(-90 18 " << top + plotH / 2
      << ")\" text-anchor=\"middle\">" << yLabel << "</text>\n";
  for (std::size_t s = 0; s < series.size(); ++s) {
    const char* color = colors[s % 8];
    std::string points;
    for (std::size_t i = 0; i < n && i < series[s].values.size(); ++i) {
      if (series[s].values[i] < 0.0) continue;
      points += std::to_string(x(i)) + "," + std::to_string(y(series[s].values[i])) + " ";
      svg << "<circle cx=\"" << x(i) << "\" cy=\"" << y(series[s].values[i]) << "\" r=\"3\" fill=\"" << color << "\"/>\n";
    }
    svg << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\" points=\"" << points << "\"/>\n";
    const double ly = top + 14.0 * static_cast<double>(s);
    svg << "<rect x=\"" << left + plotW + 15 << "\" y=\"" << ly << "\" width=\"12\" height=\"10\" fill=\"" << color << "\"/>\n";
    svg << "<text x=\"" << left + plotW + 32 << "\" y=\"" << ly + 9 << "\">" << series[s].name << "</text>\n";
  }
  svg << "</svg>\n";
  std::ofstream out(path);
  out << svg.str();
  if (!out) throw IoError("cannot write " + path);
}

}  // namespace shadowfit
