#pragma once
// Line plots as SVG text, for benchmark curves and convergence logs that people look at.

#include <string>
#include <vector>

namespace nidplan::util {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  bool dashed = false;
};

struct PlotOptions {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  int width = 720, height = 440;
};

/// A complete SVG document: axes with ticks, one polyline (with markers) per series, a legend.
/// Points that cannot be drawn (non-finite, or <= 0 on a log axis) are left out.
std::string renderLinePlot(const std::vector<PlotSeries>& series, const PlotOptions& options);

}  // namespace nidplan::util
