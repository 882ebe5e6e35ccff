// Working load limits per line material (MEG4): the rule, the governing segment of a line and the
// design-file field.
#include <catch2/catch.hpp>

#include "moorspec/core/core.hpp"
#include "moorspec/mooring/design.hpp"
#include "small_design.hpp"

using namespace moorspec;

TEST_CASE("MEG4 working load limits: 55 % MBL steel wire, 50 % synthetic, unstated held to 50 %") {
  CHECK(working_load_limit(LineMaterial::steel_wire).fraction_of_mbl == 0.55);
  CHECK(working_load_limit(LineMaterial::synthetic).fraction_of_mbl == 0.50);
  const WorkingLoadLimit u = working_load_limit(LineMaterial::unspecified);
  CHECK(u.fraction_of_mbl == 0.50);
  CHECK_FALSE(u.note.empty());
  CHECK_FALSE(working_load_limit(LineMaterial::steel_wire).source.empty());
  LineMaterial m{};
  CHECK(parse_line_material("synthetic", &m));
  CHECK(m == LineMaterial::synthetic);
  CHECK_FALSE(parse_line_material("nylon", &m));
}

TEST_CASE("a line's working load limit is set by its weakest segment after the material rule") {
  nlohmann::json j = test::small_design_json();
  // wire 1000 kN steel (WLL 550 kN), tail 1300 kN synthetic (WLL 650 kN): the wire governs.
  j["line_types"]["wire"]["material"] = "steel_wire";
  j["line_types"]["tail"]["material"] = "synthetic";
  Design d = design_from_json(j, "small");
  const LineSegment* governing = nullptr;
  CHECK(d.lines[0].working_load_limit_N(&governing) == Approx(550e3));
  REQUIRE(governing != nullptr);
  CHECK(governing->type->name == "wire");
  // A synthetic tail of 1050 kN (WLL 525 kN) now governs although its MBL is above the wire's.
  j["line_types"]["tail"]["mbl_kN"] = 1050;
  Design d2 = design_from_json(j, "small");
  CHECK(d2.lines[0].working_load_limit_N(&governing) == Approx(525e3));
  CHECK(governing->type->name == "tail");
}

TEST_CASE("an unknown line material is bad input naming the JSON path") {
  nlohmann::json j = test::small_design_json();
  j["line_types"]["wire"]["material"] = "unobtainium";
  try {
    design_from_json(j, "small");
    FAIL("accepted an unknown material");
  } catch (const InputError& e) {
    CHECK(e.json_path() == "/line_types/wire/material");
  }
}
