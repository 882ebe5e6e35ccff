// libFuzzer target: sea-state files (JSON text -> DirectionalSeaState, then its Hs).
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  moorspec::fuzz::fuzz_sea_state_json(data, size);
  return 0;
}
