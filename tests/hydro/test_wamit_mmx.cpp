// WAMIT .mmx (FORCE output OPTN.MMX): reader on a fixture written in the layout of WAMIT's own
// files (docs/hydro-format.md §.mmx; layout from the WAMIT v7 files shipped with WEC-Sim's
// BEMIO examples, e.g. tutorials/BEMIO/WAMIT/Cylinder/cyl.mmx), round trip, precedence over
// the .frc, bad input, and `hydro info` reporting .mmx mass with .frc external damping.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "moorspec/hydro/wamit.hpp"
#include "run_cli.hpp"
#include "test_paths.hpp"

using namespace moorspec;
namespace fs = std::filesystem;

namespace {

std::string scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("moorspec_mmx_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// Rigid-body mass matrix of mass m, CoG c and inertia diag(i44, i55, i66) about the CoG,
// expressed about the origin: M = [m I, -m [c]x; m [c]x, I_G - m [c]x^2].
Mat6 rigid_mass(double m, const Vec3& c, const Vec3& inertia_cog) {
  Mat6 mm = Mat6::Zero();
  const Mat3 s = skew(c);
  mm.topLeftCorner<3, 3>() = m * Mat3::Identity();
  mm.topRightCorner<3, 3>() = -m * s;
  mm.bottomLeftCorner<3, 3>() = m * s;
  mm.bottomRightCorner<3, 3>() = Mat3(inertia_cog.asDiagonal()) - m * s * s;
  return mm;
}

// One body block in the layout of WAMIT's .mmx ("WAMIT  Ouputs for body N = ..." sic).
std::string body_block(int n, double volume, const Vec3& cb, const Vec3& cg, const Mat6& mass_over_rho) {
  char buf[200];
  std::string t;
  std::snprintf(buf, sizeof buf, " WAMIT  Ouputs for body N = %5d    IALTFRCN = 2\n", n);
  t += buf;
  std::snprintf(buf, sizeof buf, " Volumes (VOLX,VOLY,VOLZ):     %13.6f %13.6f %13.6f\n", volume, volume * 1.00001, volume);
  t += buf;
  std::snprintf(buf, sizeof buf, " Center of Buoyancy (Xb,Yb,Zb): %12.6f %12.6f %12.6f\n", cb.x(), cb.y(), cb.z());
  t += buf;
  std::snprintf(buf, sizeof buf, " Center of Gravity:  (Xg,Yg,Zg) %12.6f %12.6f %12.6f\n\n", cg.x(), cg.y(), cg.z());
  t += buf;
  t += " Normalized mass matrix: \n     I     J     MASS(I,J)/RHO\n";
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      std::snprintf(buf, sizeof buf, "%6d%6d     %13.6E\n", i + 1, j + 1, mass_over_rho(i, j));
      t += buf;
    }
  return t;
}

std::string header(int nbody) {
  return " WAMIT -- Force Output File -- box.mmx                    01-Jan-2024  00:00:00\n\n"
         " Gravity:     9.80665                Length scale:        1.00000\n\n"
         " NBODY =     " + std::to_string(nbody) + "       IALTFRC = 2\n \n";
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// A .1 on a small grid so read_database has a radiation file.
HydroDatabase small_database() {
  HydroDatabase db;
  db.omega_rad_s = {0.5, 1.0, 1.5};
  db.added_mass.assign(3, Mat6::Identity() * 1e3);
  db.radiation_damping.assign(3, Mat6::Identity() * 1e2);
  db.water_depth_m = INFINITY;
  return db;
}

const double kRho = units::rho_seawater_kg_m3;
// The fixture above prints MASS/RHO with %13.6E (7 significant digits, 5e-7 relative rounding of
// each entry): x2 (measured 0 to 10 decimals, -s on 2026-12-18).
constexpr double kFixtureSevenDigitsRel = 1e-6;
// write_mass_matrix_file prints %16.9E (wamit_write.cpp, 10 digits, 5e-10): measured 9.0e-11 of
// the largest entry after the round trip; x20 margin, no sharper derivation.
constexpr double kWriterTenDigitsRel = 1e-8;

}  // namespace

TEST_CASE(".mmx fixture in WAMIT's layout: two bodies, mass = rho MASS/RHO", "[wamit][mmx]") {
  const std::string dir = scratch("fixture");
  const Mat6 m1 = rigid_mass(2.5 * 1.0, Vec3(0.1, 0.0, -0.2), Vec3(0.3, 0.4, 0.5));     // normalised by rho
  const Mat6 m2 = rigid_mass(4.0 * 1.0, Vec3(-0.5, 0.25, 0.05), Vec3(0.9, 1.1, 1.3));
  write_text(dir + "/box.mmx", header(2) + body_block(1, 2.5, Vec3(0.1, 0, -0.3), Vec3(0.1, 0, -0.2), m1) + " \n" +
                                   body_block(2, 4.0, Vec3(-0.5, 0.25, -0.4), Vec3(-0.5, 0.25, 0.05), m2));
  const auto d = wamit::read_mass_matrix_file(dir + "/box.mmx");
  CHECK(d.gravity_m_s2 == 9.80665);
  CHECK(d.length_scale_m == 1.0);
  CHECK(d.body_count == 2);
  CHECK(d.ialtfrc == 2);
  REQUIRE(d.bodies.size() == 2);
  CHECK(d.bodies[1].number == 2);
  CHECK(d.bodies[1].ialtfrcn == 2);
  REQUIRE(d.bodies[1].normalised_mass);
  CHECK((*d.bodies[1].normalised_mass - m2).cwiseAbs().maxCoeff() < kFixtureSevenDigitsRel * m2.cwiseAbs().maxCoeff());
  CHECK(d.bodies[0].centre_of_gravity_m->isApprox(Vec3(0.1, 0, -0.2)));
  CHECK(d.bodies[1].centre_of_buoyancy_m->z() == Approx(-0.4));

  // read_database: body 2 of the stem, dimensional with rho; volume = median of VOLX/Y/Z.
  wamit::write_radiation(dir + "/box.1", small_database());
  wamit::ReadOptions o;
  o.body = 2;
  // .1 has only body-1 indices: give the .1 of a 2-body run instead (indices 7..12).
  {
    std::ofstream one(dir + "/box.1");
    for (double per : {4.0, 8.0})
      for (int i = 1; i <= 12; ++i) one << per << " " << i << " " << i << " 1.0 0.5\n";
  }
  const HydroDatabase db = wamit::read_database(dir + "/box", o);
  REQUIRE(db.mass_matrix);
  CHECK((*db.mass_matrix - kRho * m2).cwiseAbs().maxCoeff() < kFixtureSevenDigitsRel * kRho * m2.cwiseAbs().maxCoeff());
  CHECK(*db.displaced_volume_m3 == Approx(4.0));
  CHECK(db.centre_of_gravity_m->isApprox(Vec3(-0.5, 0.25, 0.05)));
  fs::remove_all(dir);
}

TEST_CASE(".mmx round trip and precedence over the .frc", "[wamit][mmx]") {
  const std::string dir = scratch("roundtrip");
  HydroDatabase db = wamit::read_database(test::shared_data("wamit/mss-tanker/tanker"));
  REQUIRE(db.mass_matrix);
  REQUIRE(db.external_damping);
  db.displaced_volume_m3 = 92313.2;
  db.centre_of_buoyancy_m = Vec3(3.926, 0, -4.816);
  wamit::WriteOptions w;
  w.write_mmx = true;
  wamit::write_database(dir + "/tk", db, w);
  const auto d = wamit::read_mass_matrix_file(dir + "/tk.mmx");
  REQUIRE(d.bodies.size() == 1);
  CHECK((kRho * *d.bodies[0].normalised_mass - *db.mass_matrix).cwiseAbs().maxCoeff() <
        kWriterTenDigitsRel * db.mass_matrix->cwiseAbs().maxCoeff());

  // Same mass in .frc and .mmx: no warning; external damping from the .frc.
  HydroDatabase back = wamit::read_database(dir + "/tk");
  auto has_warning = [](const HydroDatabase& x) {
    for (const auto& n : x.notes)
      if (n.find("WARNING: mass matrices") != std::string::npos) return true;
    return false;
  };
  CHECK_FALSE(has_warning(back));
  CHECK(back.external_damping->isApprox(*db.external_damping));
  CHECK(*back.displaced_volume_m3 == Approx(92313.2));

  // .mmx with a 2 % heavier body: the .mmx wins and the disagreement is noted.
  HydroDatabase heavier = db;
  *heavier.mass_matrix *= 1.02;
  wamit::write_mass_matrix_file(dir + "/tk.mmx", heavier);
  back = wamit::read_database(dir + "/tk");
  CHECK(has_warning(back));
  CHECK((*back.mass_matrix)(0, 0) == Approx(1.02 * (*db.mass_matrix)(0, 0)).epsilon(kWriterTenDigitsRel));

  // hydro info --json: mass from the .mmx, external damping from the .frc.
  std::string out, err;
  const int rc = test::run_cli("hydro info " + dir + "/tk --json", &out, &err);
  INFO(err);
  REQUIRE(rc == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["files"]["mmx"] == true);
  CHECK(j["files"]["frc"] == true);
  CHECK(j["mass_kg"].get<double>() == Approx(1.02 * (*db.mass_matrix)(0, 0)).epsilon(kWriterTenDigitsRel));
  CHECK(j["external_damping"][0][0].get<double>() == Approx((*db.external_damping)(0, 0)));
  fs::remove_all(dir);
}

TEST_CASE(".mmx 'External force matrices' block is read but not used; bad input", "[wamit][mmx]") {
  const std::string dir = scratch("bad");
  std::string ext = header(1) + " WAMIT  Ouputs for body N =     1    IALTFRCN = 2\n" +
                    " External force matrices:\n     I     J     Mass     Damping     Stiffness\n";
  for (int i = 1; i <= 6; ++i)
    for (int j = 1; j <= 6; ++j) ext += "  " + std::to_string(i) + "  " + std::to_string(j) + (i == j ? "  1.0  2.0  3.0\n" : "  0 0 0\n");
  write_text(dir + "/e.mmx", ext);
  const auto d = wamit::read_mass_matrix_file(dir + "/e.mmx");
  REQUIRE(d.bodies[0].external_matrices_as_written);
  CHECK((*d.bodies[0].external_matrices_as_written)[1](3, 3) == 2.0);
  CHECK_FALSE(d.bodies[0].normalised_mass);

  auto expect_error = [&](const std::string& text, const std::string& needle) {
    write_text(dir + "/b.mmx", text);
    try {
      (void)wamit::read_mass_matrix_file(dir + "/b.mmx");
      FAIL("no error for: " << needle);
    } catch (const InputError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find("b.mmx") != std::string::npos);
      CHECK(what.find(needle) != std::string::npos);
    }
  };
  const Mat6 m = rigid_mass(1.0, Vec3::Zero(), Vec3(1, 1, 1));
  const std::string good = header(1) + body_block(1, 1.0, Vec3::Zero(), Vec3::Zero(), m);
  // A row lost: 35 of 36 entries.
  expect_error(good.substr(0, good.rfind("     6     6")), "35 of the 36");
  // A row with 4 columns: the first matrix row, line 14 of the fixture.
  std::string four = good;
  four.insert(four.find("     1     1") + 30, " 7.0");
  expect_error(four, "line 14");
  expect_error(" 1 1 2.0\n", "outside a matrix block");
  expect_error(header(2) + body_block(1, 1.0, Vec3::Zero(), Vec3::Zero(), m), "NBODY = 2");
  expect_error(good + "     1     1     1.0E+00\n", "duplicate");
  fs::remove_all(dir);
}
