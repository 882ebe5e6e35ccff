// A small SVG writer for report plots (issue 12; why not gnuplot: docs/report.md): line plots
// with labelled axes, units and a legend, bar charts, a polar downtime rose, and the colour scale
// of the berth plan. Output is plain SVG text to be inlined in HTML (no scripts, no fonts, no
// network). Sizes are in CSS px; the defaults print at about 17 cm wide on A4 with 12-13 px text.
#pragma once

#include <string>
#include <vector>

namespace moorspec::report {

/// Text escaped for XML (& < > " ').
std::string xml_escape(const std::string& text);

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string colour;   ///< CSS colour; empty: taken from the palette
  bool markers = false; ///< dots at the points (scatter) instead of a line
};

struct PlotOptions {
  std::string title;
  std::string x_label;  ///< with the unit, e.g. "wave frequency ω [rad/s]"
  std::string y_label;
  bool log_y = false;
  double width_px = 660;
  double height_px = 340;
};

/// Line (or scatter) plot with ticks, grid, axis titles and a legend (class "legend").
std::string line_plot(const std::vector<Series>& series, const PlotOptions& options);

/// Vertical bars, one per label.
std::string bar_chart(const std::vector<std::string>& labels, const std::vector<double>& values, const PlotOptions& options);

/// Polar rose: one wedge per direction sector [deg, 0 = up], radius = value [%], with rings
/// labelled in % and the convention in the caption.
std::string downtime_rose(const std::vector<double>& centre_deg, const std::vector<double>& value_pct, double width_deg,
                          const std::string& title);

/// Colour of a utilisation (0..1 and beyond: green, yellow at 0.5, red at 1, dark red above).
std::string utilisation_colour(double fraction);

/// "Nice" tick values covering [lo, hi] (about `count` of them).
std::vector<double> nice_ticks(double lo, double hi, int count = 6);

}  // namespace moorspec::report
