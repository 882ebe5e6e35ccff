// berth.side: a port-side berth is the mirror image of a starboard-side one. Mirroring the jetty's
// X2 and the fairleads' y and setting side "port" must reproduce every tension, fender force and
// natural period of the starboard design (sway, roll and yaw change sign, magnitudes do not); a
// side flip without the mirror is bad input that names the misplaced dolphin.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "moorspec/mooring/statics.hpp"
#include "test_paths.hpp"

using namespace moorspec;

namespace {

nlohmann::json withnell_json() {
  std::ifstream in(test::source_path("designs/withnell-bay/design.json"));
  return nlohmann::json::parse(in);
}

nlohmann::json mirrored_to_port(nlohmann::json j) {
  j["berth"]["side"] = "port";
  for (auto& [name, f] : j["fairleads"].items()) f["y_m"] = -f["y_m"].get<double>();
  for (auto& dol : j["jetty"]["dolphins"]) dol["position_m"][1] = -dol["position_m"][1].get<double>();
  for (auto& f : j["jetty"]["fenders"]) f["face_position_m"][1] = -f["face_position_m"][1].get<double>();
  if (j["berth"].contains("centreline_X2_m")) j["berth"]["centreline_X2_m"] = -j["berth"]["centreline_X2_m"].get<double>();
  return j;
}

Equilibrium solve(const nlohmann::json& j, double level_m, double loading_pct) {
  Design d = design_from_json(j, "withnell");
  set_lengths_from_pretension(d);
  const MooringModel model(d, BerthCondition{level_m, loading_pct, Vec6::Zero()});
  return solve_equilibrium(model);
}

// Round-off of two Newton solutions of mirrored problems: both converge to the solver's tolerance,
// far below a newton of tension or a micro-metre of offset.
constexpr double kMirrorRelativeTolerance = 1e-6;
/// Absolute floors of the same comparison where the value itself is ~0 (a fender out of contact, a
/// displacement that vanishes by symmetry): 1 mN and 1 nm, far below any meaningful force or
/// offset; measured: every difference is exactly 0 (build/test_berth_side -s, 2026-12-25).
constexpr double kMirrorForceFloor_N = 1e-3;
constexpr double kMirrorDisplacementFloor = 1e-9;  // m or rad

}  // namespace

TEST_CASE("a mirrored port-side berth reproduces the starboard-side statics", "[statics][berth]") {
  const nlohmann::json stbd = withnell_json();
  const nlohmann::json port = mirrored_to_port(stbd);
  for (const double level : {-1.5, 0.0, 1.5}) {
    const Equilibrium a = solve(stbd, level, 100.0);
    const Equilibrium b = solve(port, level, 100.0);
    INFO("water level " << level << " m");
    REQUIRE(a.lines.size() == b.lines.size());
    for (std::size_t i = 0; i < a.lines.size(); ++i)
      CHECK(b.lines[i].tension_N == Approx(a.lines[i].tension_N).epsilon(kMirrorRelativeTolerance));
    for (std::size_t i = 0; i < a.fenders.size(); ++i)
      CHECK(b.fenders[i].force_N == Approx(a.fenders[i].force_N).epsilon(kMirrorRelativeTolerance).margin(kMirrorForceFloor_N));
    // surge, heave, pitch keep their sign; sway, roll, yaw change it.
    const double sign[6] = {1, -1, 1, -1, 1, -1};
    for (int k = 0; k < 6; ++k)
      CHECK(b.displacement[k] == Approx(sign[k] * a.displacement[k]).epsilon(kMirrorRelativeTolerance).margin(kMirrorDisplacementFloor));
    const Vec6 ta = natural_periods_s(a.mass + a.added_mass_estimate, a.mooring_stiffness + a.hydrostatic_stiffness);
    const Vec6 tb = natural_periods_s(b.mass + b.added_mass_estimate, b.mooring_stiffness + b.hydrostatic_stiffness);
    for (int k = 0; k < 6; ++k) CHECK(tb[k] == Approx(ta[k]).epsilon(kMirrorRelativeTolerance));
  }
}

TEST_CASE("changing berth.side without mirroring the jetty names the misplaced dolphin", "[statics][berth][bad-input]") {
  nlohmann::json j = withnell_json();
  j["berth"]["side"] = "port";
  try {
    design_from_json(j, "withnell");
    FAIL("a port-side berth with the jetty on the starboard side was accepted");
  } catch (const InputError& e) {
    CHECK(e.json_path().rfind("/jetty/dolphins/", 0) == 0);
    CHECK(std::string(e.what()).find("mirror") != std::string::npos);
  }
}
