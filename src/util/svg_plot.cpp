#include "nidplan/util/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "nidplan/util/markup.h"

namespace nidplan::util {

namespace {

const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                         "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string escape(const std::string& s) {
  return escapeMarkup(s);
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string tickLabel(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

struct Axis {
  double lo, hi;
  bool log;
  double map(double v, double a, double b) const {
    const double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                         : (v - lo) / (hi - lo);
    return a + t * (b - a);
  }
  std::vector<double> ticks() const {
    std::vector<double> t;
    if (log) {
      for (double p = std::floor(std::log10(lo)); p <= std::ceil(std::log10(hi)); ++p) {
        const double v = std::pow(10.0, p);
        if (v >= lo * 0.999 && v <= hi * 1.001)
          t.push_back(v);
      }
      if (t.size() < 2)
        t = {lo, hi};
      return t;
    }
    const double span = hi - lo;
    const double step0 = std::pow(10.0, std::floor(std::log10(span / 5)));
    double step = step0;
    for (double m : {1.0, 2.0, 5.0, 10.0})
      if (span / (step0 * m) <= 6) {
        step = step0 * m;
        break;
      }
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step)
      t.push_back(v);
    return t;
  }
};

Axis makeAxis(const std::vector<PlotSeries>& series, bool use_x, bool log) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PlotSeries& s : series)
    for (const std::vector<double>* values :
         {use_x ? &s.x : &s.y, use_x ? &s.x : &s.low, use_x ? &s.x : &s.high})
      for (double v : *values) {
        if (!std::isfinite(v) || (log && v <= 0))
          continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (!std::isfinite(lo))
    lo = log ? 1 : 0, hi = log ? 10 : 1;
  if (hi <= lo) {
    hi = log ? lo * 10 : lo + 1;
    if (!log)
      lo -= 1;
  }
  if (log) {
    lo = std::pow(10.0, std::floor(std::log10(lo) * 4) / 4);
    hi = std::pow(10.0, std::ceil(std::log10(hi) * 4) / 4);
  } else if (!use_x) {
    const double pad = 0.05 * (hi - lo);
    lo = lo >= 0 && lo - pad < 0 ? 0 : lo - pad;
    hi += pad;
  }
  return {lo, hi, log};
}

}  // namespace

std::string renderLinePlot(const std::vector<PlotSeries>& series, const PlotOptions& o) {
  const double left = 78, right = o.width - 190.0, top = 40, bottom = o.height - 56.0;
  const Axis ax = makeAxis(series, true, o.log_x), ay = makeAxis(series, false, o.log_y);
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(o.width) +
                  "\" height=\"" + std::to_string(o.height) +
                  "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + num((left + right) / 2) +
       "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" + escape(o.title) + "</text>\n";
  for (double t : ax.ticks()) {
    const double x = ax.map(t, left, right);
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(top) + "\" x2=\"" + num(x) + "\" y2=\"" +
         num(bottom) + "\" stroke=\"#e5e5e5\"/>\n";
    s += "<text x=\"" + num(x) + "\" y=\"" + num(bottom + 16) + "\" text-anchor=\"middle\">" +
         tickLabel(t) + "</text>\n";
  }
  for (double t : ay.ticks()) {
    const double y = ay.map(t, bottom, top);
    s += "<line x1=\"" + num(left) + "\" y1=\"" + num(y) + "\" x2=\"" + num(right) + "\" y2=\"" +
         num(y) + "\" stroke=\"#e5e5e5\"/>\n";
    s += "<text x=\"" + num(left - 6) + "\" y=\"" + num(y + 4) + "\" text-anchor=\"end\">" +
         tickLabel(t) + "</text>\n";
  }
  s += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(right - left) +
       "\" height=\"" + num(bottom - top) + "\" fill=\"none\" stroke=\"black\"/>\n";
  s += "<text x=\"" + num((left + right) / 2) + "\" y=\"" + num(o.height - 14.0) +
       "\" text-anchor=\"middle\">" + escape(o.x_label) + "</text>\n";
  s += "<text transform=\"translate(18," + num((top + bottom) / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">" + escape(o.y_label) + "</text>\n";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const PlotSeries& ps = series[i];
    const std::string color = kColors[i % (sizeof kColors / sizeof *kColors)];
    if (ps.low.size() == ps.x.size() && ps.high.size() == ps.x.size() && !ps.x.empty()) {
      // the band: along the upper edge, back along the lower one
      std::string band;
      auto corner = [&](std::size_t k, double y) {
        if (std::isfinite(ps.x[k]) && std::isfinite(y) && !(o.log_x && ps.x[k] <= 0) &&
            !(o.log_y && y <= 0))
          band += num(ax.map(ps.x[k], left, right)) + "," + num(ay.map(y, bottom, top)) + " ";
      };
      for (std::size_t k = 0; k < ps.x.size(); ++k)
        corner(k, ps.high[k]);
      for (std::size_t k = ps.x.size(); k-- > 0;)
        corner(k, ps.low[k]);
      s += "<polygon fill=\"" + color + "\" fill-opacity=\"0.15\" stroke=\"none\" points=\"" +
           band + "\"/>\n";
    }
    std::string points, marks;
    for (std::size_t k = 0; k < std::min(ps.x.size(), ps.y.size()); ++k) {
      const double x = ps.x[k], y = ps.y[k];
      if (!std::isfinite(x) || !std::isfinite(y) || (o.log_x && x <= 0) || (o.log_y && y <= 0))
        continue;
      const double px = ax.map(x, left, right), py = ay.map(y, bottom, top);
      points += num(px) + "," + num(py) + " ";
      marks += "<circle cx=\"" + num(px) + "\" cy=\"" + num(py) + "\" r=\"3\" fill=\"" + color +
               "\"/>\n";
    }
    s += "<polyline fill=\"none\" stroke=\"" + color + "\" stroke-width=\"2\"" +
         (ps.dashed ? std::string(" stroke-dasharray=\"6,4\"") : std::string()) + " points=\"" +
         points + "\"/>\n" + marks;
    const double ly = top + 14 + 18.0 * static_cast<double>(i);
    s += "<line x1=\"" + num(right + 12) + "\" y1=\"" + num(ly - 4) + "\" x2=\"" + num(right + 36) +
         "\" y2=\"" + num(ly - 4) + "\" stroke=\"" + color + "\" stroke-width=\"2\"" +
         (ps.dashed ? std::string(" stroke-dasharray=\"6,4\"") : std::string()) + "/>\n";
    s += "<text x=\"" + num(right + 42) + "\" y=\"" + num(ly) + "\">" + escape(ps.name) +
         "</text>\n";
  }
  s += "</svg>\n";
  return s;
}

}  // namespace nidplan::util
