// libFuzzer target: the mesh readers (.gdf, .pnl; first byte), then the mesh checks and hydrostatics.
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  moorspec::fuzz::fuzz_mesh(data, size);
  return 0;
}
