// Report pages: the kind table (dispatch), the page frame (CSS for screen and A4 print), tables.
#include "moorspec/report/report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "moorspec/batch/session.hpp"
#include "moorspec/core/json_input.hpp"
#include "moorspec/report/svg.hpp"
#include "report_kinds.hpp"

namespace moorspec::report {

namespace {

// The kinds a report knows. Add a kind here and its renderer in src/report/report_<kind>.cpp.
struct KindRenderer {
  const char* kind;
  Renderer render;
};
const KindRenderer kRenderers[] = {
    {"response", render_response},
    {"static", render_static},
    {"tide", render_tide},
    {"batch", render_batch},
    {"operability", render_operability},
    {"validate", render_validate},
    {"sweep", render_sweep},
    {"optimise", render_optimise},
    {"rao", render_rao},
};

const char* kStyle = R"CSS(
body { font-family: sans-serif; font-size: 11pt; margin: 1.5em; color: #111; max-width: 180mm; }
h1 { font-size: 17pt; } h2 { font-size: 14pt; border-bottom: 1px solid #999; margin-top: 1.4em; }
table.data { border-collapse: collapse; margin: 0.5em 0; font-size: 9.5pt; }
table.data th, table.data td { border: 1px solid #bbb; padding: 2px 6px; text-align: right; }
table.data th { background: #eef; } table.data td:first-child { text-align: left; }
.note { color: #444; font-size: 9.5pt; } .fail { color: #a00; font-weight: bold; } .pass { color: #070; }
svg.plot { display: block; margin: 0.6em 0; page-break-inside: avoid; }
@page { size: A4; margin: 15mm; }
)CSS";

}  // namespace

std::string fmt(double v, int decimals) {
  if (!std::isfinite(v)) return "–";
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string s = "<table class=\"data\"><tr>";
  for (const auto& h : header) s += "<th>" + xml_escape(h) + "</th>";
  s += "</tr>\n";
  for (const auto& r : rows) {
    s += "<tr>";
    for (const auto& c : r) s += "<td>" + xml_escape(c) + "</td>";
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

std::vector<std::string> report_kinds() {
  std::vector<std::string> k;
  for (const auto& r : kRenderers) k.push_back(r.kind);
  return k;
}

std::string result_kind(const nlohmann::json& j, const std::string& source) {
  std::string known;
  for (const auto& k : report_kinds()) known += (known.empty() ? "" : ", ") + k;
  if (!j.is_object()) throw InputError(source, "", "a result file must be a JSON object with a \"kind\" (one of " + known + ")");
  if (j.contains("kind")) {
    if (!j["kind"].is_string()) throw InputError(source, "kind", "expected a string (one of " + known + ")");
    const std::string kind = j["kind"];
    for (const auto& k : report_kinds())
      if (k == kind) return kind;
    throw InputError(source, "kind", "no report for results of kind \"" + kind + "\"; known kinds: " + known);
  }
  // Files written before the kind key existed.
  if (j.contains("motions") && j.contains("natural_periods_s") && j.contains("lines")) return "response";
  if (j.contains("mooring_stiffness") && j.contains("equilibrium")) return "static";
  if (j.contains("table") && j.contains("line_ids")) return "tide";
  if (j.contains("diagnosis") && j.contains("periods") && j.contains("errors_baseline")) return "validate";
  if (j.contains("vary") && j.contains("points")) return "sweep";
  if (j.contains("baseline") && j.contains("optimised") && j.contains("variables")) return "optimise";
  if (j.contains("headings") && j.contains("omega_rad_s") && j.contains("equation")) return "rao";
  throw InputError(source, "kind", "not a moorspec result of a known kind (no \"kind\" key and not a response, static, tide, "
                                   "validate, sweep, optimise or rao result); known kinds: " + known);
}

std::string render_report(const nlohmann::json& result, const std::string& source, const ReportOptions& options) {
  const std::string kind = result_kind(result, source);
  nlohmann::json with_raos;  // a response result with a `rao --json` file attached (--raos)
  if (!options.raos_file.empty()) {
    if (kind != "response")
      throw InputError(options.raos_file, "", "--raos goes with a response result; " + source + " is of kind " + kind);
    with_raos = result;
    with_raos["raos"] = parse_json_file(options.raos_file);
    if (result_kind(with_raos["raos"], options.raos_file) != "rao")
      throw InputError(options.raos_file, "", "not a `moorspec rao --json` result (expected kind rao)");
  }
  const nlohmann::json& j = options.raos_file.empty() ? result : with_raos;
  ReportContext ctx;
  ctx.source = source;
  ctx.options = options;
  if (!options.criteria_file.empty()) ctx.criteria = criteria::read_criteria_file(options.criteria_file);
  std::string design_path = options.design_file;
  if (design_path.empty() && j.contains("design") && j["design"].is_string()) {
    // A relative path in a result is relative to where the command ran: try the working directory,
    // the result's directory, then the search directories.
    const std::filesystem::path named = j["design"].get<std::string>();
    std::vector<std::filesystem::path> candidates = {named};
    if (named.is_relative()) {
      candidates.push_back(std::filesystem::path(source).parent_path() / named);
      for (const auto& d : options.design_search_dirs) candidates.push_back(std::filesystem::path(d) / named);
    }
    design_path = named.string();
    for (const auto& c : candidates)
      if (std::filesystem::exists(c)) {
        design_path = c.string();
        break;
      }
  }
  if (!design_path.empty()) {
    try {
      ctx.design = batch::load_prepared_design(design_path);
    } catch (const std::exception& e) {
      ctx.design_note = std::string("design file not readable from here (berth plan and WLL omitted): ") + e.what();
    }
  } else {
    ctx.design_note = "the result names no design file (berth plan and WLL omitted)";
  }
  // A point criterion on a point the design does not have is bad input, not a silent "no such point".
  if (ctx.criteria && ctx.design) criteria::check_points(*ctx.criteria, *ctx.design);
  std::string body;
  for (const auto& r : kRenderers)
    if (kind == r.kind) body = r.render(j, ctx);
  const std::string title = options.title.empty() ? "moorspec " + kind + " report" : options.title;
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + xml_escape(title) +
                     "</title>\n<style>" + kStyle + "</style></head>\n<body>\n<h1>" + xml_escape(title) + "</h1>\n";
  html += "<p class=\"note\">result file: " + xml_escape(source) + " (kind " + kind + ")";
  if (j.contains("design") && j["design"].is_string()) html += "; design: " + xml_escape(j["design"].get<std::string>());
  if (!ctx.design_note.empty()) html += "; " + xml_escape(ctx.design_note);
  html += "</p>\n" + body + "</body></html>\n";
  return html;
}

std::string write_report(const nlohmann::json& j, const std::string& source, const std::string& out_dir,
                         const ReportOptions& options) {
  const std::string html = render_report(j, source, options);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir, "", "cannot create the report directory: " + ec.message());
  const std::string path = (std::filesystem::path(out_dir) / "report.html").string();
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "", "cannot write the report");
  out << html;
  return path;
}

}  // namespace moorspec::report
