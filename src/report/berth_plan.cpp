// Plan view of the berth for reports (see report.hpp).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "moorspec/report/report.hpp"
#include "moorspec/report/svg.hpp"

namespace moorspec::report {

std::string berth_plan_svg(const Design& d, const Equilibrium& eq, const std::vector<double>& util, const std::string& title) {
  // Bounding box of everything drawn (earth X1, X2 [m]).
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const auto& dol : d.jetty.dolphins) grow(dol.hook_position_m.x(), dol.hook_position_m.y());
  for (const auto& f : d.jetty.fenders) grow(f.face_position_m.x(), f.face_position_m.y());
  const double xm = d.berth.midship_X1_m + eq.displacement[0], yc = d.berth.centreline_X2_m + eq.displacement[1];
  const double half_l = 0.5 * d.ship.lpp_m, half_b = 0.5 * d.ship.beam_m, yaw = eq.displacement[5];
  // Hull outline in ship axes (x fwd, y port), a parallel body with a pointed bow and a flat stern.
  const double hull[][2] = {{-half_l, -half_b}, {0.7 * half_l, -half_b}, {half_l, 0.0}, {0.7 * half_l, half_b}, {-half_l, half_b}};
  std::vector<std::pair<double, double>> outline;
  for (const auto& p : hull) {
    const double x = xm + p[0] * std::cos(yaw) - p[1] * std::sin(yaw), y = yc + p[0] * std::sin(yaw) + p[1] * std::cos(yaw);
    outline.emplace_back(x, y);
    grow(x, y);
  }
  for (const auto& l : eq.lines) {
    grow(l.fairlead_m.x(), l.fairlead_m.y());
    grow(l.hook_m.x(), l.hook_m.y());
  }
  const double width = 660, height = 420, margin = 30, legend = 70;
  const double scale = std::min((width - 2 * margin) / (x1 - x0), (height - 2 * margin - legend) / (y1 - y0));
  auto px = [&](double x) { return margin + (x - x0) * scale; };
  const double spare = (height - 2 * margin - legend) - (y1 - y0) * scale;  // centre the plan vertically
  auto py = [&](double y) { return height - legend - margin - 0.5 * spare - (y - y0) * scale; };
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot berth-plan\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text class=\"plot-title\" x=\"" << width / 2 << "\" y=\"16\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">"
    << xml_escape(title) << "</text>\n";
  s << "<polygon class=\"ship\" points=\"";
  for (const auto& [x, y] : outline) s << px(x) << "," << py(y) << " ";
  s << "\" fill=\"#dde6f0\" stroke=\"#345\" stroke-width=\"1.2\"/>\n";
  for (std::size_t i = 0; i < eq.lines.size(); ++i) {
    const auto& l = eq.lines[i];
    const double u = i < util.size() ? util[i] : std::nan("");
    s << "<line class=\"mooring-line\" x1=\"" << px(l.fairlead_m.x()) << "\" y1=\"" << py(l.fairlead_m.y()) << "\" x2=\""
      << px(l.hook_m.x()) << "\" y2=\"" << py(l.hook_m.y()) << "\" stroke=\"" << utilisation_colour(u)
      << "\" stroke-width=\"2.4\"/>\n";
    // label at 25 % or 60 % of the way from the hook (alternating, so lines that share a dolphin
    // do not print their numbers on top of each other)
    const double at = i % 2 ? 0.6 : 0.25;
    const double lx = px(l.hook_m.x() + at * (l.fairlead_m.x() - l.hook_m.x()));
    const double ly = py(l.hook_m.y() + at * (l.fairlead_m.y() - l.hook_m.y()));
    s << "<text class=\"line-label\" x=\"" << lx + 3 << "\" y=\"" << ly - 3 << "\" font-weight=\"bold\">" << l.id << "</text>\n";
  }
  for (const auto& dol : d.jetty.dolphins) {
    const double x = px(dol.hook_position_m.x()), y = py(dol.hook_position_m.y());
    s << "<rect class=\"dolphin\" x=\"" << x - 6 << "\" y=\"" << y - 6 << "\" width=\"12\" height=\"12\" fill=\""
      << (dol.breasting ? "#555" : "#999") << "\"/><text x=\"" << x << "\" y=\"" << y + 18 << "\" text-anchor=\"middle\">"
      << xml_escape(dol.id) << "</text>\n";
  }
  for (std::size_t i = 0; i < d.jetty.fenders.size(); ++i) {
    const auto& f = d.jetty.fenders[i];
    const bool contact = i < eq.fenders.size() && eq.fenders[i].in_contact;
    s << "<circle class=\"fender\" cx=\"" << px(f.face_position_m.x()) << "\" cy=\"" << py(f.face_position_m.y())
      << "\" r=\"4\" fill=\"" << (contact ? "#000" : "white") << "\" stroke=\"#000\"/>\n";
  }
  // Legend: utilisation colour bar and symbols.
  s << "<g class=\"legend\">";
  const double ly = height - legend + 10;
  for (int k = 0; k <= 10; ++k)
    s << "<rect x=\"" << margin + 22.0 * k << "\" y=\"" << ly << "\" width=\"22\" height=\"10\" fill=\"" << utilisation_colour(0.1 * k) << "\"/>";
  s << "<rect x=\"" << margin + 270 << "\" y=\"" << ly << "\" width=\"22\" height=\"10\" fill=\"" << utilisation_colour(1.5) << "\"/>";
  for (int k = 0; k <= 10; k += 5)
    s << "<text x=\"" << margin + 22.0 * k << "\" y=\"" << ly + 24 << "\">" << 10 * k << " %</text>";
  s << "<text x=\"" << margin + 270 << "\" y=\"" << ly + 24 << "\">&gt; 100 %</text>";
  s << "<text x=\"" << margin + 320 << "\" y=\"" << ly + 9 << "\">line load / working load limit (MEG4)</text>";
  s << "<text x=\"" << margin << "\" y=\"" << ly + 42 << "\">■ dolphin (dark: breasting), ● fender in contact, ○ out of contact; "
    << "earth axes, scale " << std::setprecision(0) << 100.0 / scale << " m per 100 px</text>";
  s << "</g>\n</svg>\n";
  return s.str();
}

}  // namespace moorspec::report
