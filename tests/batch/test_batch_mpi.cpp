// The MPI driver with mpirun -n 2 gives the same result file, byte for byte, as the serial batch.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>

#include "run_cli.hpp"

using namespace moorspec;

TEST_CASE("moorspec-mpi on 2 ranks equals the serial moorspec batch byte for byte") {
  const char* driver = std::getenv("MOORSPEC_MPI_DRIVER");
  if (!driver) {
    WARN("MOORSPEC_MPI_DRIVER not set: moorspec-mpi was not built (MPI not found); nothing tested");
    return;
  }
  const std::string design = test::source_path("designs/withnell-bay/design.json");
  const std::string crit = test::source_path("designs/withnell-bay/criteria.json");
  std::string csv = "id,hs_m,tp_s,gamma,direction_deg,spreading,water_level_m,loading_pct\n";
  for (int i = 0; i < 41; ++i)
    csv += "m" + std::to_string(i) + "," + std::to_string(0.2 + 0.05 * i) + "," + std::to_string(11 + i % 7) + "," +
           std::to_string(1 + i % 4) + "," + std::to_string(150 + 3 * i) + "," + (i % 2 ? "cos2s:15:9" : "none") + "," +
           (i % 3 ? "0" : "1.2") + ",50\n";
  csv += "bad,1,12,3.3,180,none,0,150\n";
  const std::string cases = "/tmp/moorspec_mpi_cases.csv";
  std::ofstream(cases) << csv;
  for (const char* ext : {".csv", ".json"}) {
    const std::string serial = std::string("/tmp/moorspec_mpi_serial") + ext, ranks = std::string("/tmp/moorspec_mpi_ranks") + ext;
    REQUIRE(test::run_cli("batch " + design + " --cases " + cases + " --criteria " + crit + " --quiet --out " + serial) == 0);
    const std::string cmd = "mpirun --allow-run-as-root --oversubscribe -n 2 " + std::string(driver) + " " + design +
                            " --cases " + cases + " --criteria " + crit + " --out " + ranks + " > /tmp/moorspec_mpi_log 2>&1";
    const int status = std::system(cmd.c_str());
    INFO(test::slurp("/tmp/moorspec_mpi_log"));
    REQUIRE(status == 0);
    CHECK(test::slurp("/tmp/moorspec_mpi_log").find("on 2 ranks") != std::string::npos);
    const std::string a = test::slurp(serial), b = test::slurp(ranks);
    CHECK(a.size() > 1000);
    CHECK(a == b);
  }
}
