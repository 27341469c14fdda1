#pragma once
// Line plots as SVG text, for benchmark curves and convergence logs that people look at.

#include <string>
#include <vector>

namespace nidplan::util {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  bool dashed = false;
  /// A band around the line (e.g. a confidence interval): drawn shaded where both have a value
  /// per point of x; empty for none.
  std::vector<double> low = {}, high = {};
};

struct PlotOptions {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  int width = 720, height = 440;
};

/// A complete SVG document: axes with ticks, one polyline (with markers and its band, if any) per
/// series, a legend.
/// Points that cannot be drawn (non-finite, or <= 0 on a log axis) are left out.
std::string renderLinePlot(const std::vector<PlotSeries>& series, const PlotOptions& options);

}  // namespace nidplan::util
