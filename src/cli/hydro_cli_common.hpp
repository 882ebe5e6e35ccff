// Options shared by the `moorspec hydro info` and `moorspec hydro rao` commands: how to read a
// WAMIT file stem (ULEN, rho, g, depth, producer quirks).
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "moorspec/hydro/wamit.hpp"
#include "registry.hpp"

namespace moorspec::cli::hydro {

struct ReadArgs {
  std::string stem;
  double ulen_m = 1.0;
  double rho_kg_m3 = units::rho_seawater_kg_m3;
  double g_m_s2 = units::gravity_m_s2;
  std::string depth = "";  // metres, "inf", or empty (from the files)
  std::string producer = "wamit";
  std::string hams_rao = "reject";
  std::string first_column = "period";
  std::string symmetry = "detect";
};

inline void add_read_options(CLI::App* sub, const std::shared_ptr<ReadArgs>& a) {
  sub->add_option("file_stem", a->stem, "WAMIT file stem: STEM.1 required; .3 .2 .4 .8 .9 .hst .frc .json .pot when present")
      ->required();
  sub->add_option("--ulen", a->ulen_m, "WAMIT length scale ULEN [m] (default 1)");
  sub->add_option("--rho", a->rho_kg_m3, "water density used to dimensionalise [kg/m^3] (default 1025)");
  sub->add_option("--g", a->g_m_s2, "gravity used to dimensionalise [m/s^2] (default 9.80665)");
  allow_infinite(sub->add_option("--depth", a->depth, "water depth [m] or 'inf' when the files do not state it"));
  sub->add_option("--producer", a->producer, "wamit | hams (HAMS .4 is not a WAMIT .4)");
  sub->add_option("--hams-rao", a->hams_rao, "with --producer hams: reject | convert | ignore the .4");
  sub->add_option("--first-column", a->first_column, "period (WAMIT) | omega (HAMS Output_frequency_type 3)");
  sub->add_option("--symmetry", a->symmetry, "detect | symmetric | none (port/starboard)");
}

[[noreturn]] inline void bad_option(const std::string& option, const std::string& rule) {
  throw InputError("<command line>", option, rule);
}

inline wamit::ReadOptions read_options(const ReadArgs& a) {
  wamit::ReadOptions o;
  o.ulen_m = a.ulen_m;
  o.rho_kg_m3 = a.rho_kg_m3;
  o.g_m_s2 = a.g_m_s2;
  if (!a.depth.empty()) {
    if (a.depth == "inf" || a.depth == "infinite") {
      o.water_depth_m = std::numeric_limits<double>::infinity();
    } else {
      std::size_t used = 0;
      double d = 0;
      try {
        d = std::stod(a.depth, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != a.depth.size() || !(d > 0) || !std::isfinite(d))
        bad_option("--depth", "expected a water depth > 0 [m] or 'inf', got '" + a.depth + "'");
      o.water_depth_m = d;
    }
  }
  if (a.producer == "wamit") o.producer = wamit::Producer::wamit;
  else if (a.producer == "hams") o.producer = wamit::Producer::hams;
  else bad_option("--producer", "expected wamit or hams, got '" + a.producer + "'");
  if (a.hams_rao == "reject") o.hams_rao = wamit::HamsRao::reject;
  else if (a.hams_rao == "convert") o.hams_rao = wamit::HamsRao::convert;
  else if (a.hams_rao == "ignore") o.hams_rao = wamit::HamsRao::ignore;
  else bad_option("--hams-rao", "expected reject, convert or ignore, got '" + a.hams_rao + "'");
  if (a.first_column == "period") o.first_column = wamit::FirstColumn::period_s;
  else if (a.first_column == "omega") o.first_column = wamit::FirstColumn::omega_rad_s;
  else bad_option("--first-column", "expected period or omega, got '" + a.first_column + "'");
  if (a.symmetry == "detect") o.symmetry = wamit::Symmetry::detect;
  else if (a.symmetry == "symmetric") o.symmetry = wamit::Symmetry::symmetric;
  else if (a.symmetry == "none") o.symmetry = wamit::Symmetry::not_symmetric;
  else bad_option("--symmetry", "expected detect, symmetric or none, got '" + a.symmetry + "'");
  return o;
}

/// "k1,...,k6" -> diagonal matrix [SI: N/m, N m/rad].
inline Mat6 parse_diagonal(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(x))
      bad_option(option, "expected 6 comma-separated numbers k11..k66 [N/m, N m/rad], got '" + item + "'");
    v.push_back(x);
  }
  if (v.size() != 6) bad_option(option, "expected 6 values k11..k66 [N/m, N m/rad], got " + std::to_string(v.size()));
  Mat6 k = Mat6::Zero();
  for (int i = 0; i < 6; ++i) k(i, i) = v[i];
  return k;
}

inline nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace moorspec::cli::hydro
