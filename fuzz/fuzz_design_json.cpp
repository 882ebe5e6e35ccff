// libFuzzer target: design files (JSON text -> validated Design).
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  moorspec::fuzz::fuzz_design_json(data, size);
  return 0;
}
