#include "source_dir.hpp"

namespace moorspec {
const char* configured_source_dir() { return MOORSPEC_SOURCE_DIR; }
}  // namespace moorspec
