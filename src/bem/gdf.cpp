// WAMIT low-order .gdf and HAMS .pnl mesh files (see gdf.hpp for the formats).
#include "moorspec/bem/gdf.hpp"
#include "moorspec/core/option_check.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace moorspec::bem {

namespace {

std::string line_ref(std::size_t line_number) { return "line " + std::to_string(line_number); }
std::string panel_ref(std::size_t panel_index) { return "panel " + std::to_string(panel_index + 1); }

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open mesh file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string current;
  for (char c : text) {
    if (c == '\n') {
      lines.push_back(current);
      current.clear();
    } else if (c != '\r') {
      current.push_back(c);
    }
  }
  if (!current.empty()) lines.push_back(current);
  return lines;
}

std::vector<std::string> split_tokens(const std::string& line) {
  std::vector<std::string> tokens;
  std::istringstream in(line);
  std::string token;
  while (in >> token) tokens.push_back(token);
  return tokens;
}

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

/// A Fortran-style free-format number (accepts D exponents); nullopt if the token is not one.
std::optional<double> parse_number(std::string token) {
  for (char& c : token)
    if (c == 'd' || c == 'D') c = 'E';
  const char* begin = token.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

/// Leading numbers of a header line (stops at the first non-numeric token, e.g. "ULEN GRAV").
std::vector<double> leading_numbers(const std::string& line) {
  std::vector<double> values;
  for (const std::string& token : split_tokens(line)) {
    const auto value = parse_number(token);
    if (!value) break;
    values.push_back(*value);
  }
  return values;
}

/// A node id for messages: integral values without decimals.
std::string leading_token(double id) {
  std::ostringstream out;
  out << id;
  return out.str();
}

int symmetry_flag(double value, const std::string& file, std::size_t line, const char* name) {
  if (value != 0.0 && value != 1.0)
    throw InputError(file, line_ref(line),
                     std::string(name) + " must be 0 or 1 (found " + std::to_string(value) + ")");
  return static_cast<int>(value);
}

/// Brings a freshly read mesh to the moorspec normal form (see gdf.hpp): y-symmetric meshes hold
/// the y <= 0 half, x-symmetric files are expanded.
void normalise_symmetry(Mesh& mesh, bool isx, bool isy, const std::string& file, MeshFileInfo& info) {
  double extent_m = 0.0;
  for (const Panel& p : mesh.panels)
    for (const Vec3& v : p.vertices) extent_m = std::max(extent_m, v.cwiseAbs().maxCoeff());
  const double tolerance_m = 1e-6 * std::max(extent_m, 1.0);

  auto one_side = [&](int axis, const char* flag, const char* plane) -> int {
    // Returns -1 if all vertices have coordinate <= tol, +1 if all >= -tol.
    std::size_t first_negative = mesh.panels.size(), first_positive = mesh.panels.size();
    for (std::size_t i = 0; i < mesh.panels.size(); ++i)
      for (const Vec3& v : mesh.panels[i].vertices) {
        if (v[axis] < -tolerance_m && first_negative == mesh.panels.size()) first_negative = i;
        if (v[axis] > tolerance_m && first_positive == mesh.panels.size()) first_positive = i;
      }
    if (first_negative < mesh.panels.size() && first_positive < mesh.panels.size())
      throw InputError(file, panel_ref(std::max(first_negative, first_positive)),
                       std::string(flag) + " = 1 (symmetry about " + plane +
                           ") but the stored panels lie on both sides of it (" +
                           panel_ref(first_negative) + " on the negative side, " +
                           panel_ref(first_positive) + " on the positive side)");
    return first_positive < mesh.panels.size() ? +1 : -1;
  };

  if (isy) {
    if (one_side(1, "ISY", "y = 0") > 0) {
      for (Panel& p : mesh.panels) p = mirror_panel_y(p);
      info.mirrored_from_positive_y = true;
    }
    mesh.symmetric_y = true;
  }
  if (isx) {
    one_side(0, "ISX", "x = 0");
    const std::size_t n = mesh.panels.size();
    mesh.panels.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) mesh.panels.push_back(mirror_panel_x(mesh.panels[i]));
  }
  mesh.update_geometry();
}

std::string stem_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

}  // namespace

Mesh parse_gdf(const std::string& text, const std::string& file, MeshFileInfo* info_out) {
  const std::vector<std::string> lines = split_lines(text);
  MeshFileInfo info;
  if (lines.size() < 4)
    throw InputError(file, "", "a .gdf file needs a title line, ULEN GRAV, ISX ISY and NPAN lines (found " +
                                   std::to_string(lines.size()) + " lines)");
  info.title = trim(lines[0]);

  const auto ulen_grav = leading_numbers(lines[1]);
  if (ulen_grav.size() < 2) throw InputError(file, line_ref(2), "expected ULEN and GRAV (two numbers)");
  if (!(ulen_grav[0] > 0.0)) throw InputError(file, line_ref(2), "ULEN must be > 0 m");
  if (!(ulen_grav[1] > 0.0)) throw InputError(file, line_ref(2), "GRAV must be > 0 m/s^2");
  info.ulen_m = ulen_grav[0];
  info.gravity_m_s2 = ulen_grav[1];

  const auto symmetry = leading_numbers(lines[2]);
  if (symmetry.size() < 2) throw InputError(file, line_ref(3), "expected ISX and ISY (two integers)");
  const bool isx = symmetry_flag(symmetry[0], file, 3, "ISX") == 1;
  const bool isy = symmetry_flag(symmetry[1], file, 3, "ISY") == 1;
  info.x_symmetry_in_file = isx;
  info.y_symmetry_in_file = isy;

  const auto npan_line = leading_numbers(lines[3]);
  if (npan_line.empty() || npan_line[0] < 1 || npan_line[0] != std::floor(npan_line[0]) ||
      npan_line[0] > 1e8)
    throw InputError(file, line_ref(4), "expected NPAN, a positive integer number of panels");
  const auto npan = static_cast<std::size_t>(npan_line[0]);
  info.panels_in_file = npan;

  // Free-format vertex data: 12 numbers per panel, line breaks anywhere.
  Mesh mesh;
  mesh.name = stem_of(file);
  // Grow as the data arrive: a wrong, huge NPAN must not allocate before the data are seen.
  mesh.panels.reserve(std::min<std::size_t>(npan, text.size() / 24 + 1));
  const std::size_t needed = 12 * npan;
  std::size_t count = 0;
  std::size_t extra_line = 0, extra_count = 0;
  bool trailing_text = false;
  for (std::size_t li = 4; li < lines.size() && !trailing_text; ++li) {
    for (const std::string& token : split_tokens(lines[li])) {
      const auto value = parse_number(token);
      if (count >= needed) {
        if (value) {
          if (extra_count == 0) extra_line = li + 1;
          ++extra_count;
          continue;
        }
        // Text after the panel data (some writers append comments): stop reading.
        trailing_text = true;
        break;
      }
      if (!value)
        throw InputError(file, line_ref(li + 1),
                         "'" + token + "' is not a number (" + panel_ref(count / 12) + ", vertex " +
                             std::to_string(count % 12 / 3 + 1) + ")");
      if (count % 12 == 0) mesh.panels.emplace_back();
      mesh.panels.back().vertices[count % 12 / 3][static_cast<int>(count % 3)] = *value;
      ++count;
    }
  }
  if (count < needed)
    throw InputError(file, line_ref(lines.size()),
                     "file ends after " + std::to_string(count) + " of the " + std::to_string(needed) +
                         " vertex coordinates of NPAN = " + std::to_string(npan) + " panels (" +
                         panel_ref(count / 12) + " incomplete)");
  if (extra_count > 0)
    throw InputError(file, line_ref(extra_line),
                     std::to_string(extra_count) + " numbers follow the " + std::to_string(npan) +
                         " panels declared by NPAN: NPAN does not match the panel data");

  normalise_symmetry(mesh, isx, isy, file, info);
  if (info_out) *info_out = info;
  return mesh;
}

Mesh read_gdf(const std::string& path, MeshFileInfo* info) { return parse_gdf(read_text_file(path), path, info); }

std::string format_gdf(const Mesh& mesh, const GdfWriteOptions& options) {
  require_valid(options, "bem::format_gdf options");
  std::ostringstream out;
  std::string title = !options.title.empty() ? options.title : (mesh.name.empty() ? "moorspec mesh" : mesh.name);
  std::replace(title.begin(), title.end(), '\n', ' ');
  out << title << "\n";
  out << std::setprecision(10) << options.ulen_m << " " << options.gravity_m_s2 << "   ULEN GRAV\n";
  out << "0 " << (mesh.symmetric_y ? 1 : 0) << "   ISX ISY\n";
  out << mesh.panels.size() << "\n";
  out << std::scientific << std::setprecision(9);
  const bool mirror = mesh.symmetric_y && options.write_positive_y_half;
  for (const Panel& stored : mesh.panels) {
    const Panel panel = mirror ? mirror_panel_y(stored) : stored;
    for (const Vec3& v : panel.vertices)
      out << std::setw(17) << v.x() << " " << std::setw(17) << v.y() << " " << std::setw(17) << v.z() << "\n";
  }
  return out.str();
}

void write_gdf(const Mesh& mesh, const std::string& path, const GdfWriteOptions& options) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "", "cannot open the .gdf file for writing");
  out << format_gdf(mesh, options);
  if (!out) throw InputError(path, "", "error while writing the .gdf file");
}

Mesh parse_hams_pnl(const std::string& text, const std::string& file, MeshFileInfo* info_out) {
  const std::vector<std::string> lines = split_lines(text);
  MeshFileInfo info;
  info.ulen_m = 1.0;
  for (const std::string& l : lines)
    if (!trim(l).empty()) {
      info.title = trim(l);
      break;
    }

  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  auto find_line = [&](const std::string& needle, std::size_t from) -> std::size_t {
    for (std::size_t i = from; i < lines.size(); ++i)
      if (lower(lines[i]).find(needle) != std::string::npos) return i;
    return lines.size();
  };

  // Header: the first all-numeric line after "# Number of Panels".
  std::size_t header = find_line("number of panels", 0);
  if (header == lines.size())
    throw InputError(file, "", "not a HAMS .pnl file: no '# Number of Panels, Nodes, X-Symmetry and Y-Symmetry' line");
  std::vector<double> counts;
  std::size_t counts_line = header + 1;
  for (; counts_line < lines.size(); ++counts_line) {
    if (trim(lines[counts_line]).empty()) continue;
    counts = leading_numbers(lines[counts_line]);
    break;
  }
  if (counts.size() < 4)
    throw InputError(file, line_ref(counts_line + 1), "expected 'NPAN NNODE ISX ISY' (four integers)");
  for (int k = 0; k < 2; ++k)
    if (!(counts[k] >= 1) || counts[k] != std::floor(counts[k]) || counts[k] > 1e8)
      throw InputError(file, line_ref(counts_line + 1),
                       std::string(k == 0 ? "NPAN" : "NNODE") + " must be a positive integer");
  const auto npan = static_cast<std::size_t>(counts[0]);
  const auto nnode = static_cast<std::size_t>(counts[1]);
  const bool isx = symmetry_flag(counts[2], file, counts_line + 1, "ISX") == 1;
  const bool isy = symmetry_flag(counts[3], file, counts_line + 1, "ISY") == 1;
  info.x_symmetry_in_file = isx;
  info.y_symmetry_in_file = isy;
  info.panels_in_file = npan;

  // Nodes: "id x y z" lines between the node block markers.
  const std::size_t node_start = find_line("#start definition of node coordinates", counts_line);
  if (node_start == lines.size()) throw InputError(file, "", "no '#Start Definition of Node Coordinates' block");
  std::vector<Vec3> nodes(nnode, Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
  std::vector<bool> node_defined(nnode, false);
  std::size_t li = node_start + 1;
  for (; li < lines.size(); ++li) {
    const std::string t = lower(trim(lines[li]));
    if (t.rfind("#end", 0) == 0) break;
    if (t.empty()) continue;
    const auto values = leading_numbers(lines[li]);
    if (values.size() < 4) throw InputError(file, line_ref(li + 1), "expected 'node_number x y z'");
    const double id = values[0];
    if (id < 1 || id > static_cast<double>(nnode) || id != std::floor(id))
      throw InputError(file, line_ref(li + 1),
                       "node number must be an integer in 1.." + std::to_string(nnode) + " (NNODE)");
    const auto k = static_cast<std::size_t>(id) - 1;
    if (node_defined[k]) throw InputError(file, line_ref(li + 1), "node " + std::to_string(k + 1) + " defined twice");
    nodes[k] = Vec3(values[1], values[2], values[3]);
    node_defined[k] = true;
  }
  if (li == lines.size()) throw InputError(file, "", "node block has no '#End Definition of Node Coordinates' line");

  const std::size_t panel_start = find_line("#start definition of node relations", li);
  if (panel_start == lines.size()) throw InputError(file, "", "no '#Start Definition of Node Relations' block");
  Mesh mesh;
  mesh.name = stem_of(file);
  mesh.panels.reserve(npan);
  for (li = panel_start + 1; li < lines.size(); ++li) {
    const std::string t = lower(trim(lines[li]));
    if (t.rfind("#end", 0) == 0) break;
    if (t.empty()) continue;
    const auto values = leading_numbers(lines[li]);
    if (values.size() < 2 || (values[1] != 3 && values[1] != 4) ||
        values.size() < 2 + static_cast<std::size_t>(values[1]))
      throw InputError(file, line_ref(li + 1),
                       "expected 'panel_number number_of_vertices(3 or 4) vertex_ids...'");
    const int nv = static_cast<int>(values[1]);
    Panel panel;
    for (int k = 0; k < nv; ++k) {
      const double id = values[2 + k];
      if (id < 1 || id > static_cast<double>(nnode) || id != std::floor(id) ||
          !node_defined[static_cast<std::size_t>(id) - 1])
        throw InputError(file, line_ref(li + 1),
                         "vertex " + std::to_string(k + 1) + " refers to node " + trim(leading_token(id)) +
                             ", which is not defined");
      panel.vertices[k] = nodes[static_cast<std::size_t>(id) - 1];
    }
    if (nv == 3) panel.vertices[3] = panel.vertices[2];
    mesh.panels.push_back(panel);
  }
  if (mesh.panels.size() != npan)
    throw InputError(file, line_ref(li + 1),
                     "found " + std::to_string(mesh.panels.size()) + " panels, header says NPAN = " +
                         std::to_string(npan));

  normalise_symmetry(mesh, isx, isy, file, info);
  if (info_out) *info_out = info;
  return mesh;
}

Mesh read_hams_pnl(const std::string& path, MeshFileInfo* info) {
  return parse_hams_pnl(read_text_file(path), path, info);
}

Mesh read_mesh_file(const std::string& path, MeshFileInfo* info) {
  std::string extension;
  const auto dot = path.find_last_of('.');
  if (dot != std::string::npos) extension = path.substr(dot + 1);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == "gdf") return read_gdf(path, info);
  if (extension == "pnl") return read_hams_pnl(path, info);
  throw InputError(path, "", "unknown mesh file type '." + extension + "' (expected .gdf or .pnl)");
}

}  // namespace moorspec::bem

namespace moorspec::bem {

bool GdfWriteOptions::is_valid(std::string* why) const {
  return OptionCheck("GdfWriteOptions", why)
      .greater("ulen_m", ulen_m, 0.0)
      .greater("gravity_m_s2", gravity_m_s2, 0.0);
}

}  // namespace moorspec::bem
