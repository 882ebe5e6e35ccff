// The report's SVG writer (see svg.hpp).
#include "moorspec/report/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace moorspec::report {

namespace {

const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string f1(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string tick_text(double v) {
  char b[32];
  if (v != 0 && (std::abs(v) < 1e-3 || std::abs(v) >= 1e5)) std::snprintf(b, sizeof b, "%.0e", v);
  else std::snprintf(b, sizeof b, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return b;
}

struct Frame {
  double left = 70, right = 20, top = 34, bottom = 52;
  double w, h;
  double x0, x1, y0, y1;
  bool log_y = false;
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (w - left - right); }
  double py(double y) const {
    const double v = log_y ? std::log10(y) : y;
    return h - bottom - (v - y0) / (y1 - y0) * (h - top - bottom);
  }
};

std::string header(const PlotOptions& o) {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" << o.width_px << "\" height=\"" << o.height_px
    << "\" viewBox=\"0 0 " << o.width_px << " " << o.height_px << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!o.title.empty())
    s << "<text class=\"plot-title\" x=\"" << o.width_px / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">"
      << xml_escape(o.title) << "</text>\n";
  return s.str();
}

void axes(std::ostringstream& s, const Frame& f, const PlotOptions& o, const std::vector<double>& xt, const std::vector<double>& yt) {
  s << "<g class=\"axes\" stroke=\"#000\" stroke-width=\"1\">";
  s << "<line x1=\"" << f.left << "\" y1=\"" << f.h - f.bottom << "\" x2=\"" << f.w - f.right << "\" y2=\"" << f.h - f.bottom << "\"/>";
  s << "<line x1=\"" << f.left << "\" y1=\"" << f.top << "\" x2=\"" << f.left << "\" y2=\"" << f.h - f.bottom << "\"/></g>\n";
  for (double t : xt) {
    const double x = f.px(t);
    s << "<line x1=\"" << f1(x) << "\" y1=\"" << f.top << "\" x2=\"" << f1(x) << "\" y2=\"" << f.h - f.bottom
      << "\" stroke=\"#ddd\"/><text x=\"" << f1(x) << "\" y=\"" << f.h - f.bottom + 16 << "\" text-anchor=\"middle\">"
      << tick_text(t) << "</text>\n";
  }
  for (double t : yt) {
    const double y = f.log_y ? f.py(std::pow(10.0, t)) : f.py(t);
    s << "<line x1=\"" << f.left << "\" y1=\"" << f1(y) << "\" x2=\"" << f.w - f.right << "\" y2=\"" << f1(y)
      << "\" stroke=\"#ddd\"/><text x=\"" << f.left - 6 << "\" y=\"" << f1(y + 4) << "\" text-anchor=\"end\">"
      << (f.log_y ? tick_text(std::pow(10.0, t)) : tick_text(t)) << "</text>\n";
  }
  s << "<text class=\"axis-title\" x=\"" << f.left + (f.w - f.left - f.right) / 2 << "\" y=\"" << f.h - 12
    << "\" text-anchor=\"middle\" font-size=\"13\">" << xml_escape(o.x_label) << "</text>\n";
  s << "<text class=\"axis-title\" transform=\"translate(16," << f.top + (f.h - f.top - f.bottom) / 2
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\">" << xml_escape(o.y_label) << "</text>\n";
}

}  // namespace

std::string xml_escape(const std::string& t) {
  std::string o;
  for (char c : t) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / std::max(1, count - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) t.push_back(v);
  return t;
}

std::string line_plot(const std::vector<Series>& series, const PlotOptions& o) {
  Frame f;
  f.w = o.width_px;
  f.h = o.height_px;
  f.log_y = o.log_y;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (o.log_y && !(s.y[i] > 0))) continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      const double y = o.log_y ? std::log10(s.y[i]) : s.y[i];
      ymin = std::min(ymin, y);
      ymax = std::max(ymax, y);
    }
  if (!std::isfinite(xmin)) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  if (o.log_y) ymin = std::max(ymin, ymax - 6);  // six decades are enough to read
  else ymin = std::min(ymin, 0.0);
  if (xmax == xmin) xmax = xmin + 1;
  if (ymax == ymin) ymax = ymin + 1;
  const auto xt = nice_ticks(xmin, xmax);
  std::vector<double> yt;
  if (o.log_y) {
    for (double d = std::floor(ymin); d <= std::ceil(ymax); d += 1) yt.push_back(d);
    ymin = std::floor(ymin);
    ymax = std::ceil(ymax);
  } else {
    yt = nice_ticks(ymin, ymax);
    ymin = std::min(ymin, yt.front());
    ymax = std::max(ymax, yt.back());
  }
  f.x0 = std::min(xmin, xt.front());
  f.x1 = std::max(xmax, xt.back());
  f.y0 = ymin;
  f.y1 = ymax;
  std::ostringstream s;
  s << header(o);
  axes(s, f, o, xt, yt);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& se = series[k];
    const std::string col = se.colour.empty() ? kPalette[k % 10] : se.colour;
    std::ostringstream path;
    bool pen = false;
    for (std::size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
      if (!std::isfinite(se.x[i]) || !std::isfinite(se.y[i]) || (o.log_y && !(se.y[i] > std::pow(10.0, f.y0)))) {
        pen = false;
        continue;
      }
      const double x = f.px(se.x[i]), y = f.py(se.y[i]);
      if (se.markers) {
        s << "<circle cx=\"" << f1(x) << "\" cy=\"" << f1(y) << "\" r=\"2.5\" fill=\"" << col << "\"/>";
        continue;
      }
      path << (pen ? " L" : " M") << f1(x) << " " << f1(y);
      pen = true;
    }
    if (!se.markers) s << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << col << "\" stroke-width=\"1.6\"/>\n";
  }
  // Legend, top right inside the frame.
  s << "<g class=\"legend\">";
  const double lx = f.w - f.right - 190, ly = f.top + 8;
  const std::size_t shown = std::min<std::size_t>(series.size(), 12);
  s << "<rect x=\"" << lx - 6 << "\" y=\"" << ly - 6 << "\" width=\"192\" height=\"" << 16 * shown + 8
    << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999\"/>";
  for (std::size_t k = 0; k < shown; ++k) {
    const std::string col = series[k].colour.empty() ? kPalette[k % 10] : series[k].colour;
    s << "<rect x=\"" << lx << "\" y=\"" << ly + 16 * k << "\" width=\"14\" height=\"8\" fill=\"" << col << "\"/>"
      << "<text x=\"" << lx + 20 << "\" y=\"" << ly + 16 * k + 8 << "\">" << xml_escape(series[k].label) << "</text>";
  }
  s << "</g>\n</svg>\n";
  return s.str();
}

std::string bar_chart(const std::vector<std::string>& labels, const std::vector<double>& values, const PlotOptions& o) {
  Frame f;
  f.w = o.width_px;
  f.h = o.height_px;
  double ymax = 0;
  for (double v : values) ymax = std::max(ymax, std::isfinite(v) ? v : 0.0);
  if (ymax == 0) ymax = 1;
  const auto yt = nice_ticks(0, ymax);
  f.x0 = 0;
  f.x1 = static_cast<double>(std::max<std::size_t>(1, labels.size()));
  f.y0 = 0;
  f.y1 = std::max(ymax, yt.back());
  std::ostringstream s;
  s << header(o);
  axes(s, f, o, {}, yt);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double x = f.px(static_cast<double>(i) + 0.15), x2 = f.px(static_cast<double>(i) + 0.85);
    const double v = i < values.size() && std::isfinite(values[i]) ? values[i] : 0.0;
    s << "<rect x=\"" << f1(x) << "\" y=\"" << f1(f.py(v)) << "\" width=\"" << f1(x2 - x) << "\" height=\"" << f1(f.py(0) - f.py(v))
      << "\" fill=\"#1f77b4\"/><text x=\"" << f1((x + x2) / 2) << "\" y=\"" << f.h - f.bottom + 16
      << "\" text-anchor=\"middle\">" << xml_escape(labels[i]) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::string downtime_rose(const std::vector<double>& centre, const std::vector<double>& value, double width,
                          const std::string& title) {
  const double size = 380, cx = size / 2, cy = size / 2 + 12, r_max = 140;
  double vmax = 0;
  for (double v : value) vmax = std::max(vmax, v);
  const auto rings = nice_ticks(0, std::max(vmax, 1.0), 4);
  const double top = rings.back() > 0 ? rings.back() : 1.0;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot rose\" width=\"" << size << "\" height=\"" << size + 30
    << "\" viewBox=\"0 0 " << size << " " << size + 30 << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text class=\"plot-title\" x=\"" << cx << "\" y=\"16\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">"
    << xml_escape(title) << "</text>\n";
  auto pt = [&](double deg, double r) {
    const double a = deg * 3.14159265358979323846 / 180.0;
    return std::make_pair(cx + r * std::sin(a), cy - r * std::cos(a));
  };
  for (std::size_t i = 0; i < centre.size() && i < value.size(); ++i) {
    if (!(value[i] > 0)) continue;
    const double r = r_max * value[i] / top;
    const auto a = pt(centre[i] - width / 2, r), b = pt(centre[i] + width / 2, r);
    s << "<path d=\"M" << f1(cx) << " " << f1(cy) << " L" << f1(a.first) << " " << f1(a.second) << " A" << f1(r) << " " << f1(r)
      << " 0 0 1 " << f1(b.first) << " " << f1(b.second) << " Z\" fill=\"#d62728\" fill-opacity=\"0.7\" stroke=\"#800\"/>\n";
  }
  for (double ring : rings) {
    if (ring <= 0) continue;
    const double r = r_max * ring / top;
    s << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << f1(r) << "\" fill=\"none\" stroke=\"#999\" stroke-dasharray=\"3,3\"/>"
      << "<text x=\"" << f1(cx + 3) << "\" y=\"" << f1(cy - r - 2) << "\" fill=\"#555\">" << tick_text(ring) << " %</text>\n";
  }
  for (int d = 0; d < 360; d += 90) {
    const auto p = pt(d, r_max + 16);
    s << "<text class=\"axis-title\" x=\"" << f1(p.first) << "\" y=\"" << f1(p.second + 4) << "\" text-anchor=\"middle\">" << d
      << "°</text>\n";
  }
  s << "<text x=\"" << cx << "\" y=\"" << size + 24
    << "\" text-anchor=\"middle\" font-size=\"11\">downtime [%] per sector of wave direction (travelling to; 180° head-on, 0° stern-on)</text>\n";
  s << "</svg>\n";
  return s.str();
}

std::string utilisation_colour(double u) {
  if (!std::isfinite(u)) return "#888888";
  u = std::max(0.0, u);
  if (u > 1.0) return "#7f0000";
  // green (0) -> yellow (0.5) -> red (1)
  const double r = u < 0.5 ? 2 * u : 1.0, g = u < 0.5 ? 1.0 : 2 * (1 - u);
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x00", static_cast<int>(std::lround(230 * r)), static_cast<int>(std::lround(190 * g)));
  return b;
}

}  // namespace moorspec::report
