// The renderers of the report kinds (internal to the report domain): each returns the HTML body
// sections for one kind of result document. One file per kind: report_<kind>.cpp.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "moorspec/report/report.hpp"

namespace moorspec::report {

using Renderer = std::string (*)(const nlohmann::json& result, const ReportContext& context);

std::string render_response(const nlohmann::json& result, const ReportContext& context);
std::string render_static(const nlohmann::json& result, const ReportContext& context);
std::string render_tide(const nlohmann::json& result, const ReportContext& context);
std::string render_batch(const nlohmann::json& result, const ReportContext& context);
std::string render_operability(const nlohmann::json& result, const ReportContext& context);
std::string render_validate(const nlohmann::json& result, const ReportContext& context);
std::string render_sweep(const nlohmann::json& result, const ReportContext& context);
std::string render_optimise(const nlohmann::json& result, const ReportContext& context);
std::string render_rao(const nlohmann::json& result, const ReportContext& context);

/// Helpers shared by the renderers.
/// The static equilibrium of the design at the result's water level and loading (for the plan).
Equilibrium equilibrium_at(const Design& design, const nlohmann::json& result);
/// WLL [N] of each line and the text of its rule and source (MEG4).
std::vector<std::pair<double, std::string>> line_wll(const Design& design);
/// A criteria table (id, measure, statistic, limit, source and clause).
std::string criteria_table(const nlohmann::json& criteria_array);
/// Number from a JSON value (NaN when absent or not a number).
double number(const nlohmann::json& j, const char* key);
/// Text of a JSON value: the string, "" when absent or null, else its JSON text.
std::string text(const nlohmann::json& j, const char* key);
/// The linearisation of the lines and fenders and the kind of their maxima that a sweep or an
/// optimise result records ("linearisation": tangent | equivalent, "maxima": element_law |
/// gaussian_force; optionally "linearisation_not_converged_evaluations") as one paragraph; ""
/// when the result records neither (results written before they were recorded).
std::string linearisation_paragraph(const nlohmann::json& result);
/// The result's "warnings" (strings or diagnostics with a "message") as a list; "" when none.
std::string warnings_section(const nlohmann::json& result);
/// Plots of moored RAO amplitudes (a `rao --json` object): CoG translations, rotations, manifold and
/// line tensions against the wave frequency, for up to `max_headings` of its headings.
std::string rao_plots(const nlohmann::json& rao, std::size_t max_headings = 4);

}  // namespace moorspec::report
