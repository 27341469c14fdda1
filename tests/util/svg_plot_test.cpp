#include "nidplan/util/svg_plot.h"

#include <gtest/gtest.h>

#include <regex>

using namespace nidplan::util;

TEST(SvgPlot, PointsLandWhereTheAxesSay) {
  PlotOptions o;
  o.width = 720;
  o.height = 440;
  // x from 0 to 10, y from 0 to 100 (the y axis pads 5% above, starts at 0)
  const std::string svg = renderLinePlot({{"a<b", {0, 10}, {0, 100}, false}}, o);
  EXPECT_NE(svg.find("a&lt;b"), std::string::npos);  // names are escaped
  // left = 78, right = 720 - 190 = 530, bottom = 384, top = 40; y max = 105
  EXPECT_NE(svg.find("points=\"78.0,384.0 530.0,"), std::string::npos) << svg;
  const double y100 = 384.0 + (100.0 / 105.0) * (40.0 - 384.0);
  char want[64];
  std::snprintf(want, sizeof want, "530.0,%.1f", y100);
  EXPECT_NE(svg.find(want), std::string::npos);
}

TEST(SvgPlot, LogAxesDropNonPositivePoints) {
  PlotOptions o;
  o.log_x = o.log_y = true;
  const std::string svg = renderLinePlot({{"s", {0, 10, 100, 1000}, {1, 0.1, 0.01, -1}, true}}, o);
  const std::regex circle("<circle");
  const auto n =
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), circle), std::sregex_iterator());
  EXPECT_EQ(n, 2);  // x = 0 and y = -1 cannot be drawn on log axes
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(svg.find(">100<"), std::string::npos);  // a decade tick
}

TEST(SvgPlot, ABandRunsAlongItsUpperEdgeAndBackAlongItsLower) {
  PlotOptions o;
  PlotSeries s{"rate", {0, 10}, {50, 50}, false};
  s.low = {0, 25};
  s.high = {100, 75};
  const std::string svg = renderLinePlot({s}, o);
  // as above: x 0 -> 78, 10 -> 530; y 0 -> 384 and 105 at the top (40)
  auto y = [](double v) { return 384.0 + (v / 105.0) * (40.0 - 384.0); };
  char want[128];
  EXPECT_NE(svg.find("<polygon fill=\"#"), std::string::npos) << svg;
  std::snprintf(want, sizeof want, "points=\"78.0,%.1f 530.0,%.1f 530.0,%.1f 78.0,%.1f \"", y(100),
                y(75), y(25), y(0));
  EXPECT_NE(svg.find(want), std::string::npos) << svg;
  // a band of the wrong length is not drawn
  s.low = {0};
  EXPECT_EQ(renderLinePlot({s}, o).find("<polygon"), std::string::npos);
}
