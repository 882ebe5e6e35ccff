// Stiffness and pretension sweeps (sweep.hpp).
#include "moorspec/optimise/sweep.hpp"

#include <cmath>

#include "moorspec/optimise/optimisation_spec.hpp"

namespace moorspec::optimise {

namespace {

/// A sweep point from the statistics of the first sea state (SpectralEvaluator::sea_statistics).
void fill_point(SweepPoint& p, const MooringEvaluation& e, const std::vector<QuantitySeaStatistics>& stats) {
  const std::size_t nq = e.quantities.size();
  auto stat = [&](std::size_t q) -> const QuantitySeaStatistics& { return stats[q]; };
  p.yaw_significant_deg = units::to_deg(stat(5).significant);
  p.yaw_max_3h_deg = units::to_deg(stat(5).max_3h);
  p.sway_significant_m = stat(1).significant;
  p.sway_max_3h_m = stat(1).max_3h;
  p.manifold_surge_max_3h_m = stat(static_cast<std::size_t>(e.manifold_x)).max_3h;
  p.manifold_sway_max_3h_m = stat(static_cast<std::size_t>(e.manifold_y)).max_3h;
  for (std::size_t q = 0; q < nq; ++q) {
    if (e.quantities[q].kind != response::QuantityKind::line) continue;
    const auto s = stat(q);
    p.line_max_3h_t.push_back(units::N_to_tonnef(s.max_3h));
    p.line_total_max_3h_t.push_back(units::N_to_tonnef(s.mean + s.max_3h));
    if (e.equilibrium.lines[static_cast<std::size_t>(e.quantities[q].index)].group.find("breast") != std::string::npos)
      p.breast_max_3h_t = std::max(p.breast_max_3h_t, units::N_to_tonnef(s.max_3h));
  }
}

}  // namespace

SweepResult run_sweep(const response::BerthCase& berth, const SpectralEvaluator& ev, const std::string& vary_in, double from,
                      double to, int steps) {
  if (steps < 2 || steps > 10000) throw InputError("<command line>", "--steps", "expected 2 to 10000 steps");
  if (!std::isfinite(from) || !std::isfinite(to) || from == to)
    throw InputError("<command line>", "--from/--to", "expected two different finite values");
  SweepResult r;
  r.vary = vary_in;
  r.maxima = ev.options().linearisation.maxima;
  r.linearisation = ev.options().linearisation.method;
  r.sea_peak_period_s = 2.0 * units::pi / ev.sea_states().front().sea.components.front().spectrum->peak_frequency_rad_s();
  const bool k66 = vary_in == "k66";
  std::string vary = vary_in;
  if (vary.size() > 11 && vary.compare(vary.size() - 11, 11, ".pretension") == 0) vary += "_t";
  OptimisationSpec spec;
  if (k66) {
    if (from <= 0 || to <= 0) throw InputError("<command line>", "--from/--to", "k66 [GN m/rad] must be positive");
    // k66 is set directly in the condensed stiffness; the equivalent linearisation derives the
    // stiffness from the element laws, so the two do not combine.
    if (r.linearisation == response::MooringLinearisation::equivalent)
      throw InputError("<command line>", "--linearisation",
                       "--vary k66 sets the condensed yaw stiffness directly and needs --linearisation tangent; the "
                       "equivalent linearisation derives the stiffness from the line and fender laws (vary "
                       "lines.stiffness_scale or a group's stiffness_scale instead)");
    r.unit = "GN m/rad";
    r.notes.push_back("k66 varied alone in the condensed mooring stiffness of the design's equilibrium; the other "
                      "stiffness terms, static tensions and tension Jacobians are the design's");
  } else {
    DesignVariable v = parse_variable_name(vary, berth.design_json, "<command line>", "--vary");
    if (v.discrete) throw InputError("<command line>", "--vary", "\"" + vary + "\" is discrete: sweep a continuous variable");
    if (v.kind == VariableKind::dolphin_x || v.kind == VariableKind::dolphin_y)
      r.notes.push_back("dolphin hook position swept; fairleads unchanged");
    r.unit = v.unit;
    v.lower = std::min(from, to);
    v.upper = std::max(from, to);
    spec.variables.push_back(v);
  }
  const MooringEvaluation base = ev.evaluate(berth.design);
  for (const auto& l : base.equilibrium.lines) {
    r.line_ids.push_back(l.id);
    r.line_groups.push_back(l.group);
  }
  const Eigen::MatrixXd rows = ev.evaluation_rows(base);
  std::vector<statistics::SpectralMoments> moments;
  for (int i = 0; i < steps; ++i) {
    SweepPoint p;
    p.value = from + (to - from) * i / (steps - 1);
    if (k66) {
      Mat6 k = base.equilibrium.mooring_stiffness;
      k(5, 5) = p.value * 1e9;
      ev.solve_moments(k, rows, moments);
      const response::NaturalModes modes = ev.natural_modes(k);
      p.k66_GN_m_rad = p.value;
      p.natural_periods_s = modes.period_s;
      p.damping_ratio = modes.damping_ratio;
      fill_point(p, base, ev.sea_statistics(berth.design, base, moments, 0));
    } else {
      try {
        Design d = design_from_json(apply_design_point(berth.design_json, spec, {p.value}), berth.design.file + " (sweep)");
        response::set_lengths_from_pretension_checked(d);
        const MooringEvaluation e = ev.evaluate(d);
        p.k66_GN_m_rad = e.equilibrium.mooring_stiffness(5, 5) / 1e9;
        p.natural_periods_s = e.modes.period_s;
        p.damping_ratio = e.modes.damping_ratio;
        fill_point(p, e, e.stats[0]);
        if (!e.linearisation.front().converged) ++r.linearisation_not_converged;
      } catch (const InputError& err) {
        p.failure = err.rule();
      } catch (const ModelError& err) {
        p.failure = err.what();
      }
    }
    r.points.push_back(p);
  }
  auto argmax = [&](auto get) {
    int best = -1;
    for (int i = 0; i < steps; ++i) {
      const SweepPoint& p = r.points[static_cast<std::size_t>(i)];
      if (p.failure.empty() && (best < 0 || get(p) > get(r.points[static_cast<std::size_t>(best)]))) best = i;
    }
    return best;
  };
  int failed = 0;
  for (const auto& p : r.points) failed += p.failure.empty() ? 0 : 1;
  if (failed == steps) throw ModelError("sweep: no value of " + vary_in + " gives a solvable design (first: " + r.points.front().failure + ")");
  if (r.linearisation_not_converged > 0)
    r.notes.push_back("the equivalent linearisation did not converge at " + std::to_string(r.linearisation_not_converged) +
                      " of " + std::to_string(steps) + " values (their last iterate is used; docs/linearisation.md §7)");
  if (failed > 0) r.notes.push_back(std::to_string(failed) + " of " + std::to_string(steps) + " values gave no solvable design (see their \"failure\")");
  r.yaw_peak = argmax([](const SweepPoint& p) { return p.yaw_max_3h_deg; });
  r.sway_peak = argmax([](const SweepPoint& p) { return p.sway_max_3h_m; });
  r.breast_peak = argmax([](const SweepPoint& p) { return p.breast_max_3h_t; });
  return r;
}

nlohmann::json to_json(const SweepResult& r, const response::BerthCase& berth, const waves::DirectionalSeaState& sea) {
  nlohmann::json out;
  out["kind"] = "sweep";  // for `moorspec report`
  out["design"] = berth.design.file;
  out["hydro"] = berth.database->description;
  out["vary"] = r.vary;
  out["unit"] = r.unit;
  out["sea"] = waves::sea_state_summary_json(sea);
  out["sea_peak_period_s"] = r.sea_peak_period_s;
  out["maxima"] = r.maxima == response::ElementMaxima::element_law ? "element_law" : "gaussian_force";
  out["linearisation"] = r.linearisation == response::MooringLinearisation::equivalent ? "equivalent" : "tangent";
  out["water_level_m"] = berth.condition.water_level_m;
  out["loading_pct"] = berth.condition.loading_pct;
  out["line_tending"] = response::to_string(berth.tending);
  out["line_ids"] = r.line_ids;
  out["line_groups"] = r.line_groups;
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : r.points)
    if (!p.failure.empty())
      pts.push_back({{"value", p.value}, {"failure", p.failure}});
    else
    pts.push_back({{"value", p.value}, {"k66_GN_m_rad", p.k66_GN_m_rad}, {"natural_periods_s", response::natural_periods_json(p.natural_periods_s)},
                   {"damping_ratio", response::natural_periods_json(p.damping_ratio)},
                   {"yaw_significant_deg", p.yaw_significant_deg}, {"yaw_max_3h_deg", p.yaw_max_3h_deg},
                   {"sway_significant_m", p.sway_significant_m}, {"sway_max_3h_m", p.sway_max_3h_m},
                   {"manifold_surge_max_3h_m", p.manifold_surge_max_3h_m}, {"manifold_sway_max_3h_m", p.manifold_sway_max_3h_m},
                   {"breast_max_3h_t", p.breast_max_3h_t}, {"line_max_3h_t", p.line_max_3h_t},
                   {"line_total_max_3h_t", p.line_total_max_3h_t}});
  out["points"] = pts;
  auto peak = [&](int i) {
    const auto& p = r.points[static_cast<std::size_t>(i)];
    return nlohmann::json{{"value", p.value}, {"yaw_period_s", p.natural_periods_s[5]}, {"sway_period_s", p.natural_periods_s[1]}};
  };
  out["yaw_peak"] = peak(r.yaw_peak);
  out["sway_peak"] = peak(r.sway_peak);
  out["breast_peak"] = peak(r.breast_peak);
  out["notes"] = r.notes;
  response::add_diagnostics(out, response::case_warnings(berth));
  out["first_order_only"] = "wave-frequency response (no slow drift)";
  return out;
}

}  // namespace moorspec::optimise
