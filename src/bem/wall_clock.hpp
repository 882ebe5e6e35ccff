// Wall-clock timing of the bem module's solves and builds (internal header).
#pragma once

#include <chrono>

namespace moorspec::bem::detail {

using Clock = std::chrono::steady_clock;

/// Seconds elapsed since t0 [s].
inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace moorspec::bem::detail
