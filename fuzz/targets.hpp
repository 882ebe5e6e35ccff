// The fuzz targets' bodies, shared by the libFuzzer executables (fuzz_*.cpp) and the normal test
// that replays the kept corpus and crash inputs (tests/fuzz/test_fuzz_regressions.cpp).
#pragma once

#include "fuzz_common.hpp"
#include "moorspec/bem/gdf.hpp"
#include "moorspec/bem/mesh_checks.hpp"
#include "moorspec/bem/mesh_hydrostatics.hpp"
#include "moorspec/core/json_input.hpp"
#include "moorspec/hydro/wamit.hpp"
#include "moorspec/mooring/design.hpp"
#include "moorspec/waves/sea_state.hpp"

namespace moorspec::fuzz {

inline void fuzz_design_json(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  expect_value_or_input_error([&] {
    const nlohmann::json j = parse_json_text(text, "fuzz.json");
    design_from_json(j, "fuzz.json");
  });
}

inline void fuzz_sea_state_json(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  expect_value_or_input_error([&] {
    const nlohmann::json j = parse_json_text(text, "fuzz.json");
    const waves::DirectionalSeaState sea = waves::read_sea_state(JsonView(j, "fuzz.json"));
    (void)sea.significant_wave_height_m();
  });
}

inline void fuzz_wamit(const uint8_t* data, size_t size) {
  if (size < 1) return;
  const int which = data[0] % 13;
  static const char* ext[13] = {".1", ".2", ".3", ".4", ".7", ".8", ".9", ".hst", ".frc", ".mmx", ".12d", ".12s", ".json"};
  const std::string path = write_input(data + 1, size - 1, ext[which]);
  expect_value_or_input_error([&] {
    switch (which) {
      case 0: wamit::read_radiation(path); break;
      case 1: wamit::read_mode_grid(path, wamit::ModeFile::haskind_2); break;
      case 2: wamit::read_mode_grid(path, wamit::ModeFile::diffraction_3); break;
      case 3: wamit::read_mode_grid(path, wamit::ModeFile::rao_4); break;
      case 4: wamit::read_mode_grid(path, wamit::ModeFile::drift_control_surface_7); break;
      case 5: wamit::read_mode_grid(path, wamit::ModeFile::drift_momentum_8); break;
      case 6: wamit::read_mode_grid(path, wamit::ModeFile::drift_pressure_9); break;
      case 7: wamit::read_hydrostatics(path); break;
      case 8: wamit::read_force_control(path, 1e8); break;
      case 9: wamit::read_mass_matrix_file(path); break;
      case 10: wamit::read_qtf(path, QtfKind::difference); break;
      case 11: wamit::read_qtf(path, QtfKind::sum); break;
      case 12: wamit::read_sidecar(path); break;
    }
  });
}

inline void fuzz_mesh(const uint8_t* data, size_t size) {
  if (size < 1) return;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  expect_value_or_input_error([&] {
    const bem::Mesh mesh = data[0] % 2 ? bem::parse_hams_pnl(text, "fuzz.pnl") : bem::parse_gdf(text, "fuzz.gdf");
    if (mesh.panels.size() > 5000) return;  // the checks are O(n log n); keep each run short
    const bem::MeshCheckReport report = bem::check_mesh(mesh);
    if (!report.has_errors()) bem::compute_mesh_hydrostatics(mesh);
  });
}

}  // namespace moorspec::fuzz
