// `moorspec batch`, `batch-merge` and `operability` on the command line: bad rows kept, bad
// options and files exit 2 with one clear line, shards merge to the serial file.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

using namespace moorspec;

namespace {

/// batch --full runs response::analyse on the same case as `response`: the same numbers, printed
/// with 17 significant digits, summed and divided again here: round-off only. No derivation of 1e-9.
constexpr double kSameAnalysisThroughJsonRel = 1e-9;

const std::string kDesign = test::source_path("designs/withnell-bay/design.json");
const std::string kCriteria = test::source_path("designs/withnell-bay/criteria.json");

std::string write(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/moorspec_batchcli_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string cases_csv() {
  std::string s = "id,hs_m,tp_s,gamma,direction_deg,spreading,water_level_m,loading_pct,time\n";
  for (int i = 0; i < 12; ++i)
    s += "h" + std::to_string(i) + "," + std::to_string(0.3 + 0.2 * i) + "," + std::to_string(11 + i % 6) + ",3.3," +
         std::to_string(160 + 5 * i) + ",none,0,50,2024-" + (i < 6 ? "01" : "07") + "-01T" + std::to_string(10 + i) + ":00\n";
  s += "bad,1.0,12,3.3,,none,0,50,2024-02-01T00:00\n";  // line 14: empty direction
  return s;
}

}  // namespace

TEST_CASE("batch CLI: a bad row is reported by row number and kept as failed; exit 0") {
  const std::string cases = write("cases.csv", cases_csv());
  std::string out, err;
  const int status = test::run_cli("batch " + kDesign + " --cases " + cases + " --criteria " + kCriteria +
                                       " --out /tmp/moorspec_batchcli_out.csv", &out, &err);
  CHECK(status == 0);
  CHECK(out.find("13 cases") != std::string::npos);
  CHECK(out.find("1 failed") != std::string::npos);
  CHECK(err.find("line 14") != std::string::npos);
  const std::string csv = test::slurp("/tmp/moorspec_batchcli_out.csv");
  CHECK(csv.find("14,bad,failed,") != std::string::npos);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 14);  // header + 13 rows
}

TEST_CASE("batch CLI: shards 1/2 and 2/2 merge to the serial file; a shard out of range exits 2") {
  const std::string cases = write("cases.csv", cases_csv());
  for (const char* ext : {".csv", ".json"}) {
    const std::string serial = std::string("/tmp/moorspec_batchcli_serial") + ext;
    REQUIRE(test::run_cli("batch " + kDesign + " --cases " + cases + " --criteria " + kCriteria + " --quiet --out " + serial) == 0);
    std::string shards;
    for (int k = 1; k <= 2; ++k) {
      const std::string f = "/tmp/moorspec_batchcli_shard" + std::to_string(k) + ext;
      REQUIRE(test::run_cli("batch " + kDesign + " --cases " + cases + " --criteria " + kCriteria + " --quiet --shard " +
                            std::to_string(k) + "/2 --out " + f) == 0);
      shards += " " + f;
    }
    const std::string merged = std::string("/tmp/moorspec_batchcli_merged") + ext;
    REQUIRE(test::run_cli("batch-merge" + shards + " --out " + merged) == 0);
    CHECK(test::slurp(merged) == test::slurp(serial));
  }
  std::string out, err;
  CHECK(test::run_cli("batch " + kDesign + " --cases " + cases + " --shard 3/2 --out /tmp/x.csv", &out, &err) == 2);
  CHECK(err.find("--shard") != std::string::npos);
  CHECK(err.find("out of range") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
}

TEST_CASE("batch CLI: criteria without a source, an unreadable case file, a wrong extension: exit 2") {
  const std::string cases = write("cases.csv", cases_csv());
  const std::string crit = write("crit.json", R"J({"criteria": [{"id": "a", "measure": "yaw_peak_to_peak_deg", "limit": 2, "unit": "deg", "clause": "x"}]})J");
  std::string out, err;
  CHECK(test::run_cli("batch " + kDesign + " --cases " + cases + " --criteria " + crit + " --out /tmp/x.csv", &out, &err) == 2);
  CHECK(err.find("crit.json") != std::string::npos);
  CHECK(err.find("source") != std::string::npos);
  CHECK(test::run_cli("batch " + kDesign + " --cases /tmp/does_not_exist.csv --out /tmp/x.csv", &out, &err) == 2);
  CHECK(err.find("does_not_exist") != std::string::npos);
  CHECK(test::run_cli("batch " + kDesign + " --cases " + cases + " --out /tmp/x.txt", &out, &err) == 2);
  CHECK(err.find("--out") != std::string::npos);
  const std::string unknown = write("unknown.csv", "hs_m,tp_s,direction_deg,colour\n1,12,180,red\n");
  CHECK(test::run_cli("batch " + kDesign + " --cases " + unknown + " --out /tmp/x.csv", &out, &err) == 2);
  CHECK(err.find("colour") != std::string::npos);
}

TEST_CASE("operability CLI: downtime per criterion, sector and month from a hindcast") {
  const std::string cases = write("cases.csv", cases_csv());
  std::string out, err;
  REQUIRE(test::run_cli("operability " + kDesign + " --hindcast " + cases + " --criteria " + kCriteria + " --json", &out, &err) == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["kind"] == "operability");
  CHECK(j["failed"]["cases"] == 1);
  CHECK(j["total"]["cases"] == 12);
  CHECK(j["months"].size() == 12);
  CHECK(j["months"][0]["cases"] == 6);
  CHECK(j["months"][6]["cases"] == 6);
  CHECK(j["direction_sectors"].size() == 12);
  double overall = j["total"]["overall_downtime_pct"];
  CHECK(overall >= 0.0);
  CHECK(overall <= 100.0);
  // The overall downtime is at least every single criterion's.
  for (auto& [id, v] : j["total"]["downtime_pct"].items()) CHECK(v.get<double>() <= overall + 1e-12);
  // Hs grows along the rows: the larger seas fail the line criterion, so downtime is not 0 or 100.
  CHECK(j["total"]["downtime_pct"]["lines-meg4-wll"].get<double>() > 0.0);
  CHECK(j["total"]["downtime_pct"]["lines-meg4-wll"].get<double>() < 100.0);
  for (const auto& c : j["criteria"]) CHECK(!c["source"].get<std::string>().empty());
  CHECK(test::run_cli("operability " + kDesign + " --criteria " + kCriteria, &out, &err) == 2);
}

TEST_CASE("batch --full equals moorspec response (slow drift included) for the same case") {
  const std::string cases = write("one.csv", "id,hs_m,tp_s,gamma,direction_deg,spreading,water_level_m,loading_pct\n"
                                             "one,0.6,13,3.3,195,cos2s:15:5,0.5,50\n");
  std::string out, err;
  REQUIRE(test::run_cli("batch " + kDesign + " --cases " + cases + " --full --quiet --out /tmp/moorspec_batchcli_full.json", &out, &err) == 0);
  REQUIRE(test::run_cli("response " + kDesign + " --hs 0.6 --tp 13 --gamma 3.3 --direction 195 --spreading cos2s:15:5 "
                        "--water-level 0.5 --loading 50 --json", &out, &err) == 0);
  const auto resp = nlohmann::json::parse(out);
  const auto batch = nlohmann::json::parse(test::slurp("/tmp/moorspec_batchcli_full.json"));
  REQUIRE(batch["cases"][0]["status"] == "ok");
  CHECK(batch["model"].get<std::string>().find("full response") != std::string::npos);
  const auto pct = batch["cases"][0]["lines_pct_wll"];
  REQUIRE(pct.size() == resp["lines"].size());
  for (std::size_t i = 0; i < pct.size(); ++i) {
    const double wll_kN = batch["lines"][i]["wll_kN"];
    const double total_kN = resp["lines"][i]["mean_kN"].get<double>() + resp["lines"][i]["max_3h_kN"].get<double>();
    CHECK(pct[i].get<double>() == Approx(100.0 * total_kN / wll_kN).epsilon(kSameAnalysisThroughJsonRel));
  }
}

TEST_CASE("progress on stderr only when asked (stderr is not a terminal here), never with --quiet") {
  std::string csv = "hs_m,tp_s,direction_deg\n";
  for (int i = 0; i < 40; ++i) csv += std::to_string(0.3 + 0.01 * i) + ",13,180\n";
  const std::string cases = write("progress.csv", csv);
  std::string out, err;
  // --full makes each case ~0.1 s, so the run lasts over a second.
  REQUIRE(test::run_cli("batch " + kDesign + " --cases " + cases + " --full --out /tmp/moorspec_batchcli_p.csv", &out, &err) == 0);
  CHECK(err.find("batch: ") == std::string::npos);
  REQUIRE(test::run_cli("batch " + kDesign + " --cases " + cases + " --full --progress --out /tmp/moorspec_batchcli_p.csv", &out, &err) == 0);
  CHECK(err.find("batch: 40/40") != std::string::npos);
  REQUIRE(test::run_cli("batch " + kDesign + " --cases " + cases + " --full --progress --quiet --out /tmp/moorspec_batchcli_p.csv", &out, &err) == 0);
  CHECK(err.find("batch: ") == std::string::npos);
}
