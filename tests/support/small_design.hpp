// A small synthetic berth (box-like ship, 6 lines, 2 fenders) for statics and bad-input tests.
#pragma once

#include <nlohmann/json.hpp>

namespace moorspec::test {

inline nlohmann::json small_design_json() {
  return nlohmann::json::parse(R"({
  "name": "small test berth",
  "ship": {"lpp_m": 200, "beam_m": 32, "depth_m": 20, "block_coefficient": 0.8, "waterplane_coefficient": 0.9,
           "ballast": {"displacement_t": 40000, "draft_m": 7.5, "kg_m": 10, "gm_m": 4, "kxx_m": 12, "kyy_m": 50, "kzz_m": 50},
           "laden":   {"displacement_t": 60000, "draft_m": 10.5, "kg_m": 11, "gm_m": 3, "kxx_m": 12, "kyy_m": 50, "kzz_m": 50}},
  "berth": {"midship_X1_m": 0, "side": "starboard"},
  "jetty": {"bottom_level_m": -15,
    "dolphins": [
      {"id": "M1", "type": "mooring", "position_m": [130, -30], "hook_level_m": 5, "stiffness_kN_per_m": 20000},
      {"id": "M2", "type": "mooring", "position_m": [-130, -30], "hook_level_m": 5, "stiffness_kN_per_m": 20000},
      {"id": "B1", "type": "breasting", "position_m": [40, -3], "hook_level_m": 5, "stiffness_kN_per_m": 50000},
      {"id": "B2", "type": "breasting", "position_m": [-40, -3], "hook_level_m": 5, "stiffness_kN_per_m": 50000}],
    "fenders": [
      {"id": "B1", "dolphin": "B1", "type": "cell", "units": 1, "face_position_m": [40, 0, 2]},
      {"id": "B2", "dolphin": "B2", "type": "cell", "units": 1, "face_position_m": [-40, 0, 2]}]},
  "line_types": {"wire": {"mbl_kN": 1000, "strain_pct": [0, 0.3, 0.6, 1.0], "load_pct_mbl": [0, 20, 50, 100]},
                 "tail": {"mbl_kN": 1300, "strain_pct": [0, 4, 8, 14], "load_pct_mbl": [0, 15, 45, 100]}},
  "fender_types": {"cell": {"deflection_m": [0, 0.1, 0.3, 0.6], "reaction_kN": [0, 300, 1200, 3000], "friction": 0.3}},
  "fairleads": {"bow": {"x_from_midship_m": 95, "y_m": -10, "z_above_keel_m": 21},
                "fwd":  {"x_from_midship_m": 60, "y_m": -16, "z_above_keel_m": 20},
                "fsp":  {"x_from_midship_m": 20, "y_m": -16, "z_above_keel_m": 20},
                "asp":  {"x_from_midship_m": -20, "y_m": -16, "z_above_keel_m": 20},
                "aft":  {"x_from_midship_m": -60, "y_m": -16, "z_above_keel_m": 20},
                "stern": {"x_from_midship_m": -95, "y_m": -10, "z_above_keel_m": 21}},
  "lines": [
    {"id": 1, "group": "head", "fairlead": "bow", "dolphin": "M1", "segments": [{"type": "wire"}, {"type": "tail", "length_m": 11}], "pretension_kN": 150},
    {"id": 2, "group": "breast fwd", "fairlead": "fwd", "dolphin": "M1", "segments": [{"type": "wire"}, {"type": "tail", "length_m": 11}], "pretension_kN": 150},
    {"id": 3, "group": "spring fwd", "fairlead": "fsp", "dolphin": "B2", "segments": [{"type": "wire"}, {"type": "tail", "length_m": 11}], "pretension_kN": 120},
    {"id": 4, "group": "spring aft", "fairlead": "asp", "dolphin": "B1", "segments": [{"type": "wire"}, {"type": "tail", "length_m": 11}], "pretension_kN": 120},
    {"id": 5, "group": "breast aft", "fairlead": "aft", "dolphin": "M2", "segments": [{"type": "wire"}, {"type": "tail", "length_m": 11}], "pretension_kN": 150},
    {"id": 6, "group": "stern", "fairlead": "stern", "dolphin": "M2", "segments": [{"type": "wire"}, {"type": "tail", "length_m": 11}], "pretension_kN": 150}],
  "pretension_reference": {"water_level_m": 0, "loading_pct": 50},
  "added_mass_factors": {"surge": 0.1, "sway": 1.0, "heave": 1.5, "roll": 0.2, "pitch": 1.5, "yaw": 0.8}
})");
}

}  // namespace moorspec::test
