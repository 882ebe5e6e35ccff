#include <catch2/catch.hpp>

#include "moorspec/core/core.hpp"
#include "moorspec/core/json_input.hpp"

using namespace moorspec;

namespace {
// Central differences with h = 1e-6 rad on O(1) entries: truncation h^2/6 ~ 2e-13, round-off
// eps/h ~ 2e-10 (measured <= 1e-10, -s on 2026-12-18): x50 over the round-off estimate.
constexpr double kRotationFiniteDifferenceAbs = 1e-8;
// R^T R - I of a product of three rotations: round-off, 1e-14 = 45 eps (-s prints 0 to 10 decimals).
constexpr double kOrthogonalityRoundOffAbs = 1e-14;
}  // namespace

TEST_CASE("rotation derivatives match central differences", "[core]") {
  const double r = 0.03, p = -0.02, y = 0.05, h = 1e-6;
  Mat3 dr, dp, dy;
  rotation_matrix_derivatives(r, p, y, dr, dp, dy);
  const Mat3 fr = (rotation_matrix(r + h, p, y) - rotation_matrix(r - h, p, y)) / (2 * h);
  const Mat3 fp = (rotation_matrix(r, p + h, y) - rotation_matrix(r, p - h, y)) / (2 * h);
  const Mat3 fy = (rotation_matrix(r, p, y + h) - rotation_matrix(r, p, y - h)) / (2 * h);
  CHECK((dr - fr).norm() < kRotationFiniteDifferenceAbs);
  CHECK((dp - fp).norm() < kRotationFiniteDifferenceAbs);
  CHECK((dy - fy).norm() < kRotationFiniteDifferenceAbs);
  const Mat3 R = rotation_matrix(r, p, y);
  CHECK((R.transpose() * R - Mat3::Identity()).norm() < kOrthogonalityRoundOffAbs);
}

TEST_CASE("tonne-force conversion", "[core]") {
  CHECK(units::tonnef_to_N(1.0) == Approx(9806.65));
  CHECK(units::N_to_tonnef(9.80665e3) == Approx(1.0));
}

TEST_CASE("JSON errors name file, path, unit and line", "[core][bad-input]") {
  try {
    parse_json_text("{\n  \"a\": 1,\n  \"b\": [1, 2,,]\n}", "demo.json");
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string w = e.what();
    CHECK(w.find("demo.json") != std::string::npos);
    CHECK(w.find("line 3") != std::string::npos);
  }
  const auto j = parse_json_text(R"({"ship": {"draft_m": -3, "color": "red"}})", "d.json");
  JsonView root(j, "d.json");
  try {
    root.at("ship").number("draft_m", "m", 0.1, 40);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.json_path() == "/ship/draft_m");
    CHECK(std::string(e.what()).find("[m]") != std::string::npos);
  }
  CHECK_THROWS_AS(root.at("ship").allow_only({"draft_m"}), InputError);
  CHECK_THROWS_AS(root.at("ship").number("lpp_m", "m", 1, 500), InputError);
}
