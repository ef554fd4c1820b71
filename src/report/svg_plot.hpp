// A small self-contained SVG line chart: one line per series over shared x positions (drawn
// evenly spaced, labelled with the given names), a y axis in the series' unit.
#pragma once

#include <string>
#include <vector>

namespace shadowfit {

struct PlotSeries {
  std::string name;
  std::vector<double> values;  // one per x label; negative values are left out
};

void writeLinePlot(const std::string& path, const std::string& title, const std::string& xLabel,
                   const std::string& yLabel, const std::vector<std::string>& xLabels,
                   const std::vector<PlotSeries>& series);

}  // namespace shadowfit
