// libFuzzer target: every WAMIT reader; the first byte chooses the reader, the rest is the file.
#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  moorspec::fuzz::fuzz_wamit(data, size);
  return 0;
}
