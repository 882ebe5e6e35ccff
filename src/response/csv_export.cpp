// CSV of moored RAOs and response spectra (see the header for the columns and units).
#include "moorspec/response/csv_export.hpp"

#include <cmath>
#include <sstream>

#include "core/format.hpp"

namespace moorspec::response {

namespace {

// Column stem of a quantity: "line 1" -> line_1, "manifold.x" -> manifold_x.
std::string column_stem(const std::string& name) {
  std::string s = name;
  for (char& ch : s)
    if (ch == ' ' || ch == '.' || ch == ',' || ch == '-') ch = '_';
  return s;
}

std::string number(double v) { return std::isfinite(v) ? format::significant(v, 9) : std::string(); }

bool is_rotation(const Quantity& q) { return q.unit == "rad"; }
bool is_force(const Quantity& q) { return q.unit == "N"; }

}  // namespace

std::string rao_csv(const BerthCase& c, const MooredRaos& r) {
  std::ostringstream o;
  o << "# moorspec moored RAOs at " << c.condition_summary() << "\n";
  o << "# amplitude per metre of wave amplitude; phase relative to the incident elevation at the database origin "
       "(positive = lead), e^{+i w t}; direction waves travel to, head-on 180 deg\n";
  o << "direction_deg,omega_rad_s,period_s";
  for (const auto& q : r.quantities) {
    const std::string unit = is_rotation(q) ? "deg_per_m" : is_force(q) ? "kN_per_m" : "m_per_m";
    o << "," << column_stem(q.name) << "_amplitude_" << unit << "," << column_stem(q.name) << "_phase_deg";
  }
  o << "\n";
  for (std::size_t h = 0; h < r.headings_deg.size(); ++h)
    for (Eigen::Index f = 0; f < r.omega_rad_s.size(); ++f) {
      const double w = r.omega_rad_s[f];
      o << number(r.headings_deg[h]) << "," << number(w) << "," << number(2 * units::pi / w);
      for (std::size_t q = 0; q < r.quantities.size(); ++q) {
        const Quantity& qq = r.quantities[q];
        const double scale = is_rotation(qq) ? 1.0 / units::deg : is_force(qq) ? 1.0 / units::kN : 1.0;
        const Complex v = r.value[h](static_cast<Eigen::Index>(q), f);
        o << "," << number(std::abs(v) * scale) << "," << number(units::to_deg(std::arg(v)));
      }
      o << "\n";
    }
  return o.str();
}

std::string spectra_csv(const BerthCase& c, const ResponseResult& r) {
  std::ostringstream o;
  o << "# moorspec response spectra (one-sided, per rad/s) at " << c.condition_summary() << "\n";
  o << "# band wave_frequency: first-order response on the integration grid; band low_frequency: slow drift"
       " (and wind gusts) on the difference-frequency grid\n";
  o << "band,omega_rad_s";
  auto unit_of = [](const Quantity& q) {
    return is_rotation(q) ? "_rad2_s_per_rad" : is_force(q) ? "_N2_s_per_rad" : "_m2_s_per_rad";
  };
  for (const auto& qr : r.quantities) o << "," << column_stem(qr.quantity.name) << unit_of(qr.quantity);
  // Per wave system (several systems only): its own wave-frequency spectra, same grid.
  std::vector<const SystemContribution*> systems;
  if (r.systems.size() > 1)
    for (const auto& s : r.systems)
      if (s.wave_frequency_spectra.rows() == r.wave_spectra.rows() && s.wave_frequency_spectra.cols() == r.wave_spectra.cols())
        systems.push_back(&s);
  for (const SystemContribution* s : systems)
    for (const auto& qr : r.quantities)
      o << "," << column_stem(qr.quantity.name) << "_" << column_stem(s->label) << unit_of(qr.quantity);
  o << "\n";
  auto rows = [&](const char* band, const Eigen::VectorXd& w, const Eigen::MatrixXd& s, bool with_systems) {
    for (Eigen::Index f = 0; f < w.size(); ++f) {
      o << band << "," << number(w[f]);
      for (Eigen::Index q = 0; q < s.rows(); ++q) o << "," << number(s(q, f));
      for (const SystemContribution* sys : systems)
        for (Eigen::Index q = 0; q < s.rows(); ++q) {
          o << ",";
          if (with_systems) o << number(sys->wave_frequency_spectra(q, f));
        }
      o << "\n";
    }
  };
  rows("wave_frequency", r.omega_rad_s, r.wave_spectra, true);
  if (r.mu_rad_s.size() > 0 && r.low_frequency_spectra.cols() == r.mu_rad_s.size())
    rows("low_frequency", r.mu_rad_s, r.low_frequency_spectra, false);
  return o.str();
}

}  // namespace moorspec::response
