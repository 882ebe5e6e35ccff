// CSV time series with units in the column names, and mapping files for other tools' records.
#include "moorspec/timedomain/time_series.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "moorspec/core/json_input.hpp"

namespace moorspec::timedomain {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    std::size_t b = 0;
    while (b < cell.size() && cell[b] == ' ') ++b;
    cell = cell.substr(b);
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// "line_3" -> "line 3", "fender_F2" -> "fender F2", others unchanged.
std::string quantity_from_base(const std::string& base) {
  for (const char* prefix : {"line_", "fender_"}) {
    const std::string p(prefix);
    if (base.rfind(p, 0) == 0) return p.substr(0, p.size() - 1) + " " + base.substr(p.size());
  }
  return base;
}

const char* dimension_name(Dimension d) {
  switch (d) {
    case Dimension::length: return "a length (m, cm, mm)";
    case Dimension::angle: return "an angle (deg, rad)";
    case Dimension::force: return "a force (N, kN, MN, t)";
    case Dimension::time: return "a time (s)";
    default: return "unknown";
  }
}

}  // namespace

Dimension quantity_dimension(const std::string& q) {
  if (q == "surge" || q == "sway" || q == "heave") return Dimension::length;
  if (q == "roll" || q == "pitch" || q == "yaw") return Dimension::angle;
  if (q.rfind("line ", 0) == 0 || q.rfind("fender ", 0) == 0) return Dimension::force;
  if (q.size() > 2 && q[q.size() - 2] == '.' && (q.back() == 'x' || q.back() == 'y' || q.back() == 'z'))
    return Dimension::length;
  return Dimension::unknown;
}

double unit_factor_to_si(const std::string& unit, Dimension d, const std::string& file, const std::string& where) {
  static const std::map<std::string, std::pair<Dimension, double>> units_table = {
      {"m", {Dimension::length, 1.0}},   {"cm", {Dimension::length, 0.01}}, {"mm", {Dimension::length, 0.001}},
      {"rad", {Dimension::angle, 1.0}},  {"deg", {Dimension::angle, units::pi / 180.0}},
      {"N", {Dimension::force, 1.0}},    {"kN", {Dimension::force, 1e3}},   {"MN", {Dimension::force, 1e6}},
      {"t", {Dimension::force, 9.80665e3}}, {"s", {Dimension::time, 1.0}}};
  const auto it = units_table.find(unit);
  if (it == units_table.end() || it->second.first != d)
    throw InputError(file, where, std::string("unit \"") + unit + "\" does not match: expected " + dimension_name(d));
  return it->second.second;
}

std::string column_name(const std::string& quantity, const std::string& unit) {
  std::string base = quantity;
  for (char& c : base)
    if (c == ' ') c = '_';
  return base + "_" + unit;
}

const SeriesColumn* TimeSeriesTable::find(const std::string& q) const {
  for (const auto& c : columns)
    if (c.quantity == q) return &c;
  return nullptr;
}

TimeSeriesTable read_time_series_csv(const std::string& path, const std::string& map_path,
                                     std::vector<std::string>* ignored) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the time-series file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "row 1", "empty file: expected a header row of column names");
  const std::vector<std::string> header = split_csv(line);
  auto column_index = [&](const std::string& name, const std::string& where) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw InputError(path, where, "column \"" + name + "\" is missing from the header");
  };
  struct Wanted {
    std::string quantity, column, unit;
    int index;
    double factor;
  };
  std::vector<Wanted> wanted;
  int time_index = -1;
  double time_factor = 1.0;
  if (!map_path.empty()) {
    const nlohmann::json doc = parse_json_file(map_path);
    const JsonView root(doc, map_path);
    root.expect_object();
    root.allow_only({"time", "quantities"});
    const JsonView t = root.at("time");
    t.allow_only({"column", "unit"});
    time_index = column_index(t.string("column"), "time.column (from " + map_path + ")");
    time_factor = unit_factor_to_si(t.string("unit"), Dimension::time, map_path, "time.unit");
    const JsonView qs = root.at("quantities");
    qs.expect_object();
    for (auto it = qs.value().begin(); it != qs.value().end(); ++it) {
      const JsonView q = qs.at(it.key());
      q.allow_only({"column", "unit"});
      const Dimension d = quantity_dimension(it.key());
      if (d == Dimension::unknown)
        q.fail("unknown quantity \"" + it.key() + "\": expected surge..yaw, NAME.x/y/z, \"line N\" or \"fender ID\"");
      const std::string unit = q.string("unit");
      wanted.push_back({it.key(), q.string("column"), unit,
                        column_index(q.string("column"), "quantities." + it.key() + ".column (from " + map_path + ")"),
                        unit_factor_to_si(unit, d, map_path, "quantities." + it.key() + ".unit")});
    }
  } else {
    time_index = column_index("time_s", "header");
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (static_cast<int>(i) == time_index) continue;
      const std::size_t us = header[i].rfind('_');
      const std::string base = us == std::string::npos ? header[i] : header[i].substr(0, us);
      const std::string unit = us == std::string::npos ? "" : header[i].substr(us + 1);
      const std::string q = quantity_from_base(base);
      const Dimension d = quantity_dimension(q);
      if (d == Dimension::unknown) {
        if (ignored) ignored->push_back(header[i]);
        continue;
      }
      wanted.push_back({q, header[i], unit, static_cast<int>(i),
                        unit_factor_to_si(unit, d, path, "column \"" + header[i] + "\"")});
    }
  }
  if (wanted.empty()) throw InputError(path, "header", "no quantity columns (expected e.g. surge_m, yaw_deg, line_3_kN)");
  std::vector<double> time;
  std::vector<std::vector<double>> values(wanted.size());
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split_csv(line);
    auto value = [&](int index, const std::string& col) {
      const std::string where = "row " + std::to_string(row) + ", column \"" + col + "\"";
      if (index >= static_cast<int>(cells.size())) throw InputError(path, where, "missing value");
      try {
        std::size_t used = 0;
        const double v = std::stod(cells[static_cast<std::size_t>(index)], &used);
        if (used != cells[static_cast<std::size_t>(index)].size()) throw std::invalid_argument("trailing");
        if (!std::isfinite(v)) throw InputError(path, where, "value is not finite (NaN or inf)");
        return v;
      } catch (const InputError&) {
        throw;
      } catch (const std::exception&) {
        throw InputError(path, where, "expected a finite number, got \"" + cells[static_cast<std::size_t>(index)] + "\"");
      }
    };
    time.push_back(time_factor * value(time_index, header[static_cast<std::size_t>(time_index)]));
    for (std::size_t k = 0; k < wanted.size(); ++k) values[k].push_back(wanted[k].factor * value(wanted[k].index, wanted[k].column));
  }
  if (time.size() < 2) throw InputError(path, "rows", "fewer than two samples");
  TimeSeriesTable t;
  t.file = path;
  t.time_s = Eigen::Map<Eigen::VectorXd>(time.data(), static_cast<Eigen::Index>(time.size()));
  t.time_step_s = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  if (!(t.time_step_s > 0)) throw InputError(path, "time", "time must increase");
  for (std::size_t i = 1; i < time.size(); ++i) {
    const double step = time[i] - time[i - 1];
    if (std::abs(step - t.time_step_s) > 1e-6 * t.time_step_s + 1e-9) {
      std::ostringstream m;
      m << std::setprecision(10) << "non-uniform time step: " << step << " s between rows " << i + 1 << " and " << i + 2
        << ", mean step " << t.time_step_s << " s (resample the record to a uniform step)";
      throw InputError(path, "time", m.str());
    }
  }
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    SeriesColumn c;
    c.quantity = wanted[k].quantity;
    c.file_column = wanted[k].column;
    c.unit = wanted[k].unit;
    c.values = Eigen::Map<Eigen::VectorXd>(values[k].data(), static_cast<Eigen::Index>(values[k].size()));
    t.columns.push_back(std::move(c));
  }
  return t;
}

void write_time_series_csv(const std::string& path, const std::vector<std::string>& names, const Eigen::MatrixXd& rows) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write the time-series file");
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i];
  out << "\n" << std::setprecision(9);
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    for (Eigen::Index c = 0; c < rows.cols(); ++c) out << (c ? "," : "") << rows(r, c);
    out << "\n";
  }
  if (!out) throw InputError(path, "", "write failed");
}

}  // namespace moorspec::timedomain
