// HTML reports of moorspec results (issue 12): one self-contained file (inline SVG and CSS, no
// scripts, no network) per result document, chosen by the document's "kind".
//
// Kinds: "response", "static", "tide", "batch", "operability", "validate", "sweep", "optimise",
// "rao". Files written before the kind key existed are recognised by their keys (response:
// motions + natural_periods_s; static: mooring_stiffness + equilibrium; tide: table + line_ids;
// validate: diagnosis + periods + errors_baseline; sweep: vary + points; optimise: baseline +
// optimised + variables; rao: headings + omega_rad_s + equation). Adding a kind is one renderer
// function in its own src/report/report_<kind>.cpp and one line in the table of
// src/report/report.cpp (docs/report.md).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/batch/batch.hpp"
#include "moorspec/criteria/criteria.hpp"
#include "moorspec/response/berth_case.hpp"

namespace moorspec::report {

struct ReportOptions {
  std::string criteria_file;  ///< optional: manifold motions and lines against these criteria
  std::string title;          ///< optional page title
  /// Where to look for the design a result names when its path is relative and not found from the
  /// working directory: the result file's directory first, then these (e.g. the repository).
  std::vector<std::string> design_search_dirs;
  std::string design_file;    ///< optional: use this design instead of the one the result names
  /// optional: a `moorspec rao --json` file shown as the RAO section of a response report
  std::string raos_file;
};

/// What a renderer gets: the result, where it came from, and the design it names (loaded with its
/// line lengths set from the pretension targets) when that file can be read.
struct ReportContext {
  std::string source;
  ReportOptions options;
  std::optional<Design> design;
  std::string design_note;  ///< why the design is missing, for the page
  std::optional<criteria::CriteriaSet> criteria;
};

/// The result's kind (see above). InputError naming `source` and the known kinds otherwise.
std::string result_kind(const nlohmann::json& result, const std::string& source);

/// The kinds a report can be made for.
std::vector<std::string> report_kinds();

/// The HTML page.
std::string render_report(const nlohmann::json& result, const std::string& source, const ReportOptions& options = {});

/// Writes DIR/report.html (creating DIR); returns the file's path. InputError when it cannot.
std::string write_report(const nlohmann::json& result, const std::string& source, const std::string& out_dir,
                         const ReportOptions& options = {});

/// The document `moorspec report --design` renders (kind "response"): the case's response through
/// the case layer (response::run_response_case, response::to_json with the spectra) and the moored
/// RAOs at the mean direction of each of the sea's wave systems under "raos" (response::run_rao_case
/// with the same system options).
nlohmann::json response_document(const response::BerthCase& c, const waves::DirectionalSeaState& sea,
                                 const response::ResponseOptions& options = {});

// --- building blocks (used by the renderers; public for the tests) ------------------------------

/// Plan view of the berth (earth X1 along the jetty, X2 off it): dolphins, fenders, the ship's
/// outline and the lines from fairlead to hook coloured by utilisation (fraction of WLL, one per
/// line; NaN grey), each labelled with its id (class "line-label"), with a colour legend.
std::string berth_plan_svg(const Design& design, const Equilibrium& equilibrium,
                           const std::vector<double>& utilisation_of_wll, const std::string& title);

/// An HTML table (class "data"): header cells and rows of already formatted cells (escaped here).
std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

/// Fixed-point text of a number ("–" for non-finite).
std::string fmt(double value, int decimals);

}  // namespace moorspec::report
