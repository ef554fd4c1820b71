// A small self-contained SVG line chart: one line per series over shared x positions (drawn
// evenly spaced, labelled with the given names, thinned out when there are many), a y axis in
// the series' unit.
#pragma once

#include <string>
#include <vector>

namespace shadowfit {

struct PlotSeries {
  std::string name;
  std::vector<double> values;  // one per x label; negative values are left out
};

struct LinePlot {
  std::string title, xLabel, yLabel;
  std::vector<std::string> xLabels;
  std::vector<PlotSeries> series;
};

// The chart as an <svg> element (for a file of its own or inline in HTML).
std::string linePlotSvg(const LinePlot& plot);
void writeLinePlot(const std::string& path, const LinePlot& plot);

}  // namespace shadowfit
