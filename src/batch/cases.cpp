// Case files: CSV (hindcast) and JSON (scatter table) rows to SeaCase, bad rows kept with their
// row number and reason.
#include "moorspec/batch/cases.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "moorspec/core/core.hpp"
#include "moorspec/waves/sea_state.hpp"

namespace moorspec::batch {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the case file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// Range checks of one case (the same ranges as waves::sea_state_from_parameters) and the
// spreading text; returns the reason or "".
std::string check_case(const SeaCase& c) {
  auto bad = [](double v, double lo, double hi) { return !std::isfinite(v) || v < lo || v > hi; };
  if (bad(c.hs_m, 0.0, 100.0) || !(c.hs_m > 0.0)) return "hs_m must be in (0, 100] m";
  if (bad(c.tp_s, 0.5, 100.0)) return "tp_s must be in [0.5, 100] s";
  if (bad(c.gamma, 1.0, 20.0)) return "gamma must be in [1, 20]";
  if (bad(c.direction_deg, -360.0, 360.0)) return "direction_deg must be in [-360, 360] deg (direction waves travel to)";
  if (c.water_level_m && bad(*c.water_level_m, -50.0, 50.0)) return "water_level_m must be in [-50, 50] m (chart datum)";
  if (c.loading_pct && bad(*c.loading_pct, 0.0, 100.0)) return "loading_pct must be in [0, 100] %";
  if (bad(c.weight, 0.0, 1e12)) return "weight must be finite and >= 0";
  if (c.month < 0 || c.month > 12) return "month must be 1..12";
  try {
    waves::parse_spreading_text(c.spreading, "spreading");
  } catch (const std::exception& e) {
    return std::string("spreading: ") + e.what();
  }
  return "";
}

// Month from an ISO date "YYYY-MM-DD..." (0 when it is not one).
int month_of_iso(const std::string& t) {
  if (t.size() < 7 || t[4] != '-') return -1;
  try {
    const int m = std::stoi(t.substr(5, 2));
    return m >= 1 && m <= 12 ? m : -1;
  } catch (const std::exception&) {
    return -1;
  }
}

const char* kColumns[] = {"id", "hs_m", "tp_s", "gamma", "direction_deg", "spreading", "water_level_m",
                          "loading_pct", "weight", "month", "time"};

void set_field(SeaCase& c, const std::string& key, const std::string& cell) {
  if (key == "id") {
    c.id = cell;
    return;
  }
  if (key == "spreading") {
    c.spreading = cell.empty() ? "none" : cell;
    return;
  }
  if (key == "time") {
    const int m = month_of_iso(cell);
    if (m < 0) throw std::invalid_argument("time \"" + cell + "\" is not an ISO date YYYY-MM-DD[Thh:mm]");
    c.month = m;
    return;
  }
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (cell.empty() || used != cell.size() || !std::isfinite(v))
    throw std::invalid_argument(key + " \"" + cell + "\" is not a finite number");
  if (key == "hs_m") c.hs_m = v;
  else if (key == "tp_s") c.tp_s = v;
  else if (key == "gamma") c.gamma = v;
  else if (key == "direction_deg") c.direction_deg = v;
  else if (key == "water_level_m") c.water_level_m = v;
  else if (key == "loading_pct") c.loading_pct = v;
  else if (key == "weight") c.weight = v;
  else if (key == "month") {
    if (v != std::floor(v)) throw std::invalid_argument("month must be an integer 1..12");
    c.month = static_cast<int>(v);
  }
}

std::string allowed_columns() {
  std::string s;
  for (const char* k : kColumns) s += std::string(s.empty() ? "" : ", ") + k;
  return s;
}

bool known_column(const std::string& k) {
  for (const char* c : kColumns)
    if (k == c) return true;
  return false;
}

void finish(SeaCase& c) {
  if (c.id.empty()) c.id = std::to_string(c.row);
  if (c.error.empty()) c.error = check_case(c);
}

}  // namespace

std::vector<SeaCase> read_cases_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    header = split_csv(line);
  }
  if (header.empty()) throw InputError(source, "line 1", "no header line (expected columns " + allowed_columns() + ")");
  for (const auto& h : header)
    if (!known_column(h))
      throw InputError(source, "line " + std::to_string(line_no), "unknown column \"" + h + "\"; allowed: " + allowed_columns());
  for (const char* required : {"hs_m", "tp_s", "direction_deg"}) {
    bool found = false;
    for (const auto& h : header) found = found || h == required;
    if (!found) throw InputError(source, "line " + std::to_string(line_no), std::string("missing required column \"") + required + "\"");
  }
  std::vector<SeaCase> cases;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    SeaCase c;
    c.row = line_no;
    const auto cells = split_csv(line);
    if (cells.size() != header.size()) {
      c.error = "expected " + std::to_string(header.size()) + " cells, found " + std::to_string(cells.size());
    } else {
      for (std::size_t i = 0; i < cells.size() && c.error.empty(); ++i) {
        try {
          set_field(c, header[i], cells[i]);
        } catch (const std::exception& e) {
          c.error = e.what();
        }
      }
    }
    finish(c);
    if (!c.error.empty()) c.error = source + " line " + std::to_string(c.row) + ": " + c.error;
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<SeaCase> read_cases_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, "", std::string("not valid JSON: ") + e.what());
  }
  const nlohmann::json* list = &j;
  if (j.is_object()) {
    if (j.contains("kind") && j["kind"] != "cases" && j["kind"] != "scatter")
      throw InputError(source, "kind", "expected \"cases\" or \"scatter\"");
    if (!j.contains("cases")) throw InputError(source, "cases", "missing the array of cases");
    list = &j["cases"];
  }
  if (!list->is_array()) throw InputError(source, "cases", "expected an array of case objects");
  std::vector<SeaCase> cases;
  for (std::size_t i = 0; i < list->size(); ++i) {
    SeaCase c;
    c.row = static_cast<int>(i) + 1;
    const nlohmann::json& o = (*list)[i];
    bool has[3] = {false, false, false};
    if (!o.is_object()) {
      c.error = "expected an object";
    } else {
      for (auto it = o.begin(); it != o.end() && c.error.empty(); ++it) {
        if (!known_column(it.key())) {
          c.error = "unknown key \"" + it.key() + "\"; allowed: " + allowed_columns();
          break;
        }
        if (it.key() == "hs_m") has[0] = true;
        if (it.key() == "tp_s") has[1] = true;
        if (it.key() == "direction_deg") has[2] = true;
        try {
          const bool text_key = it.key() == "id" || it.key() == "spreading" || it.key() == "time";
          if (text_key && !it->is_string()) throw std::invalid_argument(it.key() + " must be a string");
          if (!text_key && !it->is_number()) throw std::invalid_argument(it.key() + " must be a number");
          std::ostringstream cell;
          if (text_key) cell << it->get<std::string>();
          else cell << std::setprecision(17) << it->get<double>();
          set_field(c, it.key(), cell.str());
        } catch (const std::exception& e) {
          c.error = e.what();
        }
      }
      if (c.error.empty() && !(has[0] && has[1] && has[2])) c.error = "hs_m, tp_s and direction_deg are required";
    }
    finish(c);
    if (!c.error.empty()) c.error = source + " cases[" + std::to_string(i) + "] (row " + std::to_string(c.row) + "): " + c.error;
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<SeaCase> read_cases_file(const std::string& path) {
  const auto ends = [&](const char* e) {
    const std::string s(e);
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (ends(".csv")) return read_cases_csv(read_text(path), path);
  if (ends(".json")) return read_cases_json(read_text(path), path);
  throw InputError(path, "", "case file must end in .csv or .json");
}

Shard parse_shard(const std::string& text, const std::string& option) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t u1 = 0, u2 = 0;
    const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    s.index = std::stoi(a, &u1);
    s.count = std::stoi(b, &u2);
    if (u1 != a.size() || u2 != b.size()) throw std::invalid_argument("trailing characters");
  } catch (const std::exception&) {
    throw InputError("<command line>", option, "expected k/N with integers 1 <= k <= N, got \"" + text + "\"");
  }
  if (s.count < 1 || s.count > 100000 || s.index < 1 || s.index > s.count)
    throw InputError("<command line>", option,
                     "shard " + text + " is out of range: expected 1 <= k <= N <= 100000 (k is 1-based)");
  return s;
}

}  // namespace moorspec::batch
