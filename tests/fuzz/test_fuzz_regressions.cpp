// Replays the fuzz corpus and every crash input the fuzzers found (tests/fuzz/corpus/<target>/,
// tests/fuzz/crashes/<target>/) through the fuzz targets' bodies in the normal build: each input
// must give a value or an InputError / ModelError (fuzz/targets.hpp), never anything else. The
// libFuzzer executables themselves are built by scripts/fuzz (docs/reliability.md).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../../fuzz/targets.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

using Target = void (*)(const uint8_t*, size_t);

std::size_t replay(const std::string& target, Target body) {
  std::size_t count = 0;
  for (const char* kind : {"corpus", "crashes"}) {
    const fs::path dir = moorspec::test::source_path("tests/fuzz/" + std::string(kind) + "/" + target);
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream s;
      s << in.rdbuf();
      const std::string bytes = s.str();
      INFO(entry.path().string());
      CHECK_NOTHROW(body(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
      ++count;
    }
  }
  return count;
}

}  // namespace

TEST_CASE("fuzz corpus and crash inputs replay cleanly", "[fuzz]") {
  CHECK(replay("fuzz_design_json", moorspec::fuzz::fuzz_design_json) >= 3);
  CHECK(replay("fuzz_sea_state_json", moorspec::fuzz::fuzz_sea_state_json) >= 3);
  CHECK(replay("fuzz_wamit", moorspec::fuzz::fuzz_wamit) >= 5);
  CHECK(replay("fuzz_mesh", moorspec::fuzz::fuzz_mesh) >= 2);
}
