// moorspec hull mesh ...: parametric hull -> .gdf mesh with hydrostatics;
// moorspec mesh check FILE ...: mesh checks of a .gdf / .pnl file.
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/hull_generator.hpp"
#include "moorspec/bem/mesh_checks.hpp"
#include "moorspec/bem/mesh_hydrostatics.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

std::string fmt(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

nlohmann::json issues_json(const bem::MeshCheckReport& report) {
  nlohmann::json issues = nlohmann::json::array();
  for (const auto& i : report.issues) {
    nlohmann::json j = {{"severity", i.severity == bem::MeshIssueSeverity::error ? "error" : "warning"},
                        {"code", i.code},
                        {"count", i.panel_count},
                        {"message", i.message}};
    j["panel"] = i.panel_index ? nlohmann::json(*i.panel_index + 1) : nlohmann::json(nullptr);  // 1-based
    issues.push_back(j);
  }
  return issues;
}

nlohmann::json report_stats_json(const bem::MeshCheckReport& r) {
  nlohmann::json j = {{"panels", r.panel_count},
                      {"min_z_m", r.min_z_m},
                      {"max_z_m", r.max_z_m},
                      {"largest_panel_m", r.largest_panel_size_m},
                      {"median_panel_m", r.median_panel_size_m},
                      {"max_warp_ratio", r.max_warp_ratio},
                      {"open_edges_waterline", r.open_edges_waterline},
                      {"open_edges_symmetry_plane", r.open_edges_symmetry},
                      {"open_edges_hole", r.open_edges_hole},
                      {"open_edges_sliver", r.open_edges_sliver},
                      {"signed_volume_m3", r.signed_volume_m3},
                      {"errors", r.error_count()},
                      {"warnings", r.warning_count()}};
  if (r.shortest_wavelength_m) j["shortest_wavelength_m"] = *r.shortest_wavelength_m;
  if (r.panels_per_wavelength) j["panels_per_wavelength"] = *r.panels_per_wavelength;
  return j;
}

void print_issues(const bem::MeshCheckReport& report) {
  for (const auto& i : report.issues)
    std::cout << "  " << (i.severity == bem::MeshIssueSeverity::error ? "ERROR   " : "warning ") << i.code << ": "
              << i.message << "\n";
}

/// After printing: bad meshes are bad input (exit 2), naming the file and the first error.
void fail_on_errors(const bem::MeshCheckReport& report, const std::string& file) {
  for (const auto& i : report.issues)
    if (i.severity == bem::MeshIssueSeverity::error)
      throw InputError(file, i.panel_index ? "panel " + std::to_string(*i.panel_index + 1) : "",
                       i.code + ": " + i.message + (report.error_count() > 1
                                                        ? " (and " + std::to_string(report.error_count() - 1) + " more error(s))"
                                                        : ""));
}

struct HullMeshArgs {
  std::string hull_file, out_file;
  double draft_m = 0.0;
  int panels_length = 60, panels_girth = 20;
  std::optional<double> kg_m, depth_m, min_period_s;
  bool json = false;
};

void run_hull_mesh(const HullMeshArgs& a) {
  const bem::HullParticulars particulars = bem::read_hull_particulars(a.hull_file);
  const bem::HullFitResult fit = bem::fit_hull(particulars);
  bem::HullMeshOptions mo;
  mo.draft_m = a.draft_m;
  mo.panels_length = a.panels_length;
  mo.panels_girth = a.panels_girth;
  if (a.draft_m > particulars.depth_m)
    throw InputError("<command line>", "--draft",
                     "draft " + fmt(a.draft_m, 3) + " m exceeds the hull depth_m " + fmt(particulars.depth_m, 3) + " m");
  const bem::Mesh mesh = bem::mesh_hull(fit.hull, mo);
  bem::MeshCheckOptions co;
  co.water_depth_m = a.depth_m;
  co.min_wave_period_s = a.min_period_s;
  const bem::MeshCheckReport report = bem::check_mesh(mesh, co);
  // Exact flat-panel integration: the hydrostatics of the mesh as written (see mesh_hydrostatics.hpp).
  const bem::MeshHydrostatics h = bem::compute_mesh_hydrostatics(mesh, {bem::PanelQuadrature::exact_flat});
  const bem::HullSurfaceHydrostatics s = fit.hull.surface_hydrostatics(a.draft_m);
  bem::GdfWriteOptions wo;
  wo.title = particulars.name + ", draft " + fmt(a.draft_m, 3) + " m, moorspec parametric hull";
  if (!report.has_errors()) bem::write_gdf(mesh, a.out_file, wo);

  const double rho_t_m3 = units::rho_seawater_kg_m3 / 1000.0;
  const double T = a.draft_m;
  const double km_t = h.kb_m + h.bm_transverse_m;
  if (a.json) {
    nlohmann::json j = {
        {"hull", a.hull_file},
        {"name", particulars.name},
        {"out", report.has_errors() ? nlohmann::json(nullptr) : nlohmann::json(a.out_file)},
        {"draft_m", T},
        {"fit", {{"converged", fit.converged}, {"message", fit.message},
                 {"entrance_length_m", fit.hull.shape().entrance_length_m},
                 {"run_length_m", fit.hull.shape().run_length_m},
                 {"waterline_exponent", fit.hull.shape().waterline_exponent},
                 {"bilge_radius_m", fit.hull.shape().bilge_radius_m},
                 {"bow_keel_fullness", fit.hull.particulars().bow.keel_fullness},
                 {"stern_keel_fullness", fit.hull.particulars().stern.keel_fullness}}},
        {"hydrostatics",
         {{"volume_m3", h.volume_m3}, {"displacement_t", h.volume_m3 * rho_t_m3},
          {"lcb_m", h.centre_of_buoyancy_m.x()}, {"kb_m", h.kb_m}, {"waterplane_area_m2", h.waterplane_area_m2},
          {"lcf_m", h.waterplane_centroid_m.x()}, {"bm_transverse_m", h.bm_transverse_m},
          {"bm_longitudinal_m", h.bm_longitudinal_m}, {"km_transverse_m", km_t},
          {"block_coefficient", h.volume_m3 / (particulars.lpp_m * particulars.beam_m * T)},
          {"waterplane_coefficient", h.waterplane_area_m2 / (particulars.lpp_m * particulars.beam_m)},
          {"wetted_area_m2", h.wetted_area_m2}}},
        {"surface_hydrostatics", {{"volume_m3", s.volume_m3}, {"lcb_m", s.lcb_m}, {"kb_m", s.kb_m},
                                  {"waterplane_area_m2", s.waterplane_area_m2}, {"km_transverse_m", s.km_transverse_m}}},
        {"mesh", report_stats_json(report)},
        {"issues", issues_json(report)}};
    if (a.kg_m) j["hydrostatics"]["gm_transverse_m"] = km_t - *a.kg_m;
    print_json(j);
  } else {
    std::cout << particulars.name << " at draft " << fmt(T, 3) << " m (" << fit.message << ")\n";
    std::cout << "  mesh: " << mesh.size() << " panels on the half hull (" << a.panels_length << " x "
              << a.panels_girth << "), largest panel " << fmt(report.largest_panel_size_m, 2) << " m";
    if (report.panels_per_wavelength) std::cout << ", " << fmt(*report.panels_per_wavelength, 1) << " panels per wavelength";
    std::cout << "\n";
    std::cout << "  quantity                 mesh        smooth surface\n";
    auto row = [](const char* name, double mesh_value, double surface_value, int d) {
      std::cout << "  " << std::left << std::setw(20) << name << std::right << std::setw(12) << fmt(mesh_value, d)
                << std::setw(14) << fmt(surface_value, d) << "\n";
    };
    row("volume [m3]", h.volume_m3, s.volume_m3, 1);
    row("displacement [t]", h.volume_m3 * rho_t_m3, s.volume_m3 * rho_t_m3, 1);
    row("LCB fwd midship [m]", h.centre_of_buoyancy_m.x(), s.lcb_m, 3);
    row("KB [m]", h.kb_m, s.kb_m, 3);
    row("Aw [m2]", h.waterplane_area_m2, s.waterplane_area_m2, 1);
    row("LCF fwd midship [m]", h.waterplane_centroid_m.x(), s.lcf_m, 3);
    row("BM_T [m]", h.bm_transverse_m, s.bm_transverse_m, 3);
    row("BM_L [m]", h.bm_longitudinal_m, s.i_longitudinal_m4 / s.volume_m3, 2);
    row("KM_T [m]", km_t, s.km_transverse_m, 3);
    if (a.kg_m) row("GM_T [m]", km_t - *a.kg_m, s.km_transverse_m - *a.kg_m, 3);
    print_issues(report);
    if (!report.has_errors()) std::cout << "  written " << a.out_file << "\n";
  }
  fail_on_errors(report, a.out_file);
}

struct MeshCheckArgs {
  std::string file;
  std::optional<double> depth_m, min_period_s;
  bool json = false;
};

void run_mesh_check(const MeshCheckArgs& a) {
  bem::MeshFileInfo info;
  const bem::Mesh mesh = bem::read_mesh_file(a.file, &info);
  bem::MeshCheckOptions co;
  co.water_depth_m = a.depth_m;
  co.min_wave_period_s = a.min_period_s;
  const bem::MeshCheckReport report = bem::check_mesh(mesh, co);
  std::optional<bem::MeshHydrostatics> h;
  if (!report.has_errors()) h = bem::compute_mesh_hydrostatics(mesh);
  if (a.json) {
    nlohmann::json j = {{"file", a.file}, {"symmetric_y", mesh.symmetric_y}, {"ok", !report.has_errors()},
                        {"mesh", report_stats_json(report)}, {"issues", issues_json(report)}};
    if (h)
      j["hydrostatics"] = {{"volume_x_m3", h->volume_x_m3}, {"volume_y_m3", h->volume_y_m3},
                           {"volume_z_m3", h->volume_z_m3},
                           {"centre_of_buoyancy_m", {h->centre_of_buoyancy_m.x(), h->centre_of_buoyancy_m.y(),
                                                     h->centre_of_buoyancy_m.z()}},
                           {"waterplane_area_m2", h->waterplane_area_m2}, {"lcf_m", h->waterplane_centroid_m.x()},
                           {"bm_transverse_m", h->bm_transverse_m}, {"bm_longitudinal_m", h->bm_longitudinal_m}};
    print_json(j);
  } else {
    std::cout << a.file << ": " << mesh.size() << " panels" << (mesh.symmetric_y ? " (half body, y-symmetric)" : "")
              << ", z from " << fmt(report.min_z_m, 3) << " to " << fmt(report.max_z_m, 3) << " m, largest panel "
              << fmt(report.largest_panel_size_m, 3) << " m, max warp ratio " << fmt(report.max_warp_ratio, 4) << "\n";
    std::cout << "  open edges: " << report.open_edges_waterline << " on the waterline, " << report.open_edges_symmetry
              << " on y = 0, " << report.open_edges_hole << " bounding holes, " << report.open_edges_sliver
              << " bounding sliver gaps\n";
    if (report.panels_per_wavelength)
      std::cout << "  shortest wavelength " << fmt(*report.shortest_wavelength_m, 2) << " m: "
                << fmt(*report.panels_per_wavelength, 1) << " panels per wavelength (largest panel)\n";
    if (h)
      std::cout << "  volume (x, y, z forms) " << fmt(h->volume_x_m3, 2) << " " << fmt(h->volume_y_m3, 2) << " "
                << fmt(h->volume_z_m3, 2) << " m3, CoB (" << fmt(h->centre_of_buoyancy_m.x(), 4) << ", "
                << fmt(h->centre_of_buoyancy_m.y(), 4) << ", " << fmt(h->centre_of_buoyancy_m.z(), 4) << ") m, Aw "
                << fmt(h->waterplane_area_m2, 2) << " m2\n";
    print_issues(report);
    std::cout << "  " << report.error_count() << " error(s), " << report.warning_count() << " warning(s)\n";
  }
  fail_on_errors(report, a.file);
}

CommandRegistration reg([](CLI::App& app) {
  {
    auto args = std::make_shared<HullMeshArgs>();
    CLI::App* hull = subcommand(app, "hull", "Parametric ship hulls");
    CLI::App* sub = hull->add_subcommand("mesh", "Fit a hull to its particulars, write a .gdf mesh at a draft, print hydrostatics");
    sub->add_option("--hull", args->hull_file, "hull particulars (JSON, e.g. designs/withnell-bay/hull-northwest.json)")->required();
    sub->add_option("--draft", args->draft_m, "draft [m]")->required();
    sub->add_option("--panels-length", args->panels_length, "panels along the length (>= 4)");
    sub->add_option("--panels-girth", args->panels_girth, "panels around the half girth (>= 3)");
    sub->add_option("--out", args->out_file, "output .gdf file (WAMIT low order, ISY = 1)")->required();
    sub->add_option("--kg", args->kg_m, "centre of gravity above keel [m], to print GM_T");
    sub->add_option("--depth", args->depth_m, "water depth [m] for the mesh checks");
    sub->add_option("--min-period", args->min_period_s, "shortest wave period [s] for the resolution check");
    sub->add_flag("--json", args->json, "print one JSON object");
    for (const auto& [option, field] : std::initializer_list<std::pair<const char*, const char*>>{
             {"--draft", "HullMeshOptions::draft_m"}, {"--panels-length", "HullMeshOptions::panels_length"},
             {"--panels-girth", "HullMeshOptions::panels_girth"}, {"--depth", "MeshCheckOptions::water_depth_m"},
             {"--min-period", "MeshCheckOptions::min_wave_period_s"}})
      map_option_to_field(sub, option, field);
    sub->callback([args] { run_hull_mesh(*args); });
  }
  {
    auto args = std::make_shared<MeshCheckArgs>();
    CLI::App* mesh = subcommand(app, "mesh", "Panel-mesh tools");
    CLI::App* sub = mesh->add_subcommand("check", "Check a .gdf / .pnl wetted-hull mesh (exit 2 on errors)");
    sub->add_option("file", args->file, "mesh file (.gdf WAMIT low order, .pnl HAMS)")->required();
    sub->add_option("--depth", args->depth_m, "water depth [m]");
    sub->add_option("--min-period", args->min_period_s, "shortest wave period [s] for the resolution check");
    sub->add_flag("--json", args->json, "print one JSON object");
    map_option_to_field(sub, "--depth", "MeshCheckOptions::water_depth_m");
    map_option_to_field(sub, "--min-period", "MeshCheckOptions::min_wave_period_s");
    sub->callback([args] { run_mesh_check(*args); });
  }
});

}  // namespace
}  // namespace moorspec::cli
