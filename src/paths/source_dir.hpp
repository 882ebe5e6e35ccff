// Where the source tree was configured: the fallback for the default hydro/ directory, the designs
// and the test data. Kept in one translation unit so that no other object file carries the path
// (a build cache then shares objects between checkouts). Not part of the library.
#pragma once

namespace moorspec {
/// Absolute path of the source tree at configure time (CMake's PROJECT_SOURCE_DIR).
const char* configured_source_dir();
}  // namespace moorspec
