// moorspec tide DESIGN --levels ... --loadings ...: the method of the report's Table B.1.
#include <iostream>

#include "common.hpp"
#include "moorspec/mooring/statics.hpp"
#include "registry.hpp"

namespace moorspec::cli {
namespace {

struct TideArgs {
  std::string design;
  std::string levels = "-1.89,-0.52,0,0.45,1.78";
  std::string loadings = "0,50,100";
  std::string compare;
  bool json = false;
};

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<TideArgs>();
  CLI::App* sub = app.add_subcommand("tide", "Line-force changes for water-level and loading changes (Table B.1 method)");
  sub->add_option("design", args->design, "berth design file (JSON)")->required();
  sub->add_option("--levels", args->levels, "water levels relative to datum [m], comma separated");
  sub->add_option("--loadings", args->loadings, "loading conditions [%], comma separated");
  sub->add_option("--compare", args->compare, "reference table (JSON, e.g. designs/withnell-bay/report-table-b1.json): run its cases and compare per leg");
  sub->add_flag("--json", args->json, "print one JSON object (SI units plus tonnes-force)");
  sub->callback([args] {
    Design design = load_design(args->design);
    const PretensionResult pre = set_lengths_from_pretension(design);
    if (!args->compare.empty()) {
      const TideReferenceTable table = load_tide_reference(args->compare);
      const TideComparison cmp = compare_tide_table(design, table);
      if (args->json) {
        nlohmann::json rows = nlohmann::json::array();
        for (std::size_t r = 0; r < cmp.model.size(); ++r) {
          nlohmann::json ref = nlohmann::json::array(), mod = nlohmann::json::array();
          for (std::size_t i = 0; i < cmp.model[r].delta_tension_N.size(); ++i) {
            ref.push_back(units::N_to_tonnef(cmp.reference[r].delta_tension_N[i]));
            mod.push_back(units::N_to_tonnef(cmp.model[r].delta_tension_N[i]));
          }
          rows.push_back({{"case", cmp.model[r].name}, {"water_level_m", cmp.model[r].water_level_m},
                          {"loading_pct", cmp.model[r].loading_pct}, {"reference_delta_tension_t", ref},
                          {"model_delta_tension_t", mod}});
        }
        print_json({{"design", design.file}, {"reference_table", args->compare}, {"source", table.source},
                    {"rows", rows}, {"rms_error_t", cmp.rms_error_t}, {"max_abs_error_t", cmp.max_abs_error_t},
                    {"k66_N_m_per_rad", cmp.reference_k66_N_m_rad}, {"warnings", cmp.warnings}});
        return;
      }
      std::cout << "Comparison with " << args->compare << " (model / reference [t])\n leg";
      for (const auto& r : cmp.model) std::cout << std::setw(18) << r.name.substr(0, 16);
      std::cout << "\n";
      for (std::size_t i = 0; i < design.lines.size(); ++i) {
        std::cout << std::setw(4) << design.lines[i].id;
        for (std::size_t r = 0; r < cmp.model.size(); ++r)
          std::cout << std::setw(9) << fixed(units::N_to_tonnef(cmp.model[r].delta_tension_N[i]), 2) << " /"
                    << std::setw(7) << fixed(units::N_to_tonnef(cmp.reference[r].delta_tension_N[i]), 2);
        std::cout << "\n";
      }
      std::cout << "rms error " << fixed(cmp.rms_error_t, 2) << " t, largest " << fixed(cmp.max_abs_error_t, 2)
                << " t; k66 at the reference state " << fixed(cmp.reference_k66_N_m_rad / 1e9, 1) << " GN m/rad\n";
      return;
    }
    const auto levels = parse_number_list(args->levels, "--levels");
    const auto loadings = parse_number_list(args->loadings, "--loadings");
    const auto rows = tide_study(design, levels, loadings);
    if (args->json) {
      nlohmann::json table = nlohmann::json::array();
      for (const auto& r : rows) {
        nlohmann::json t = nlohmann::json::array(), kn = nlohmann::json::array();
        for (double d : r.delta_tension_N) {
          t.push_back(units::N_to_tonnef(d));
          kn.push_back(d / units::kN);
        }
        table.push_back({{"water_level_m", r.water_level_m}, {"loading_pct", r.loading_pct},
                         {"delta_tension_t", t}, {"delta_tension_kN", kn},
                         {"displacement", vector_json(r.displacement)}, {"warnings", r.warnings}});
      }
      nlohmann::json ids = nlohmann::json::array();
      for (const auto& l : design.lines) ids.push_back(l.id);
      print_json({{"design", design.file},
                  {"reference", {{"water_level_m", design.pretension_reference.water_level_m},
                                 {"loading_pct", design.pretension_reference.loading_pct}}},
                  {"line_ids", ids}, {"table", table}, {"warnings", pre.warnings}});
      return;
    }
    std::cout << "Line-force changes [t] relative to water level " << fixed(design.pretension_reference.water_level_m, 2)
              << " m, loading " << fixed(design.pretension_reference.loading_pct, 0) << " %\n";
    std::cout << " level_m  load_%";
    for (const auto& l : design.lines) std::cout << std::setw(7) << l.id;
    std::cout << "\n";
    for (const auto& r : rows) {
      std::cout << std::setw(8) << fixed(r.water_level_m, 2) << std::setw(8) << fixed(r.loading_pct, 0);
      for (double d : r.delta_tension_N) std::cout << std::setw(7) << fixed(units::N_to_tonnef(d), 2);
      std::cout << "\n";
    }
    for (const auto& w : pre.warnings) std::cout << " warning: " << w << "\n";
  });
});

}  // namespace
}  // namespace moorspec::cli
