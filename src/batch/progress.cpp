// Progress on stderr (see progress.hpp).
#include "moorspec/batch/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace moorspec::batch {

bool progress_enabled(bool quiet, bool forced) {
  if (quiet) return false;
  return forced || isatty(STDERR_FILENO) == 1;
}

ProgressReporter::ProgressReporter(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressReporter::~ProgressReporter() { finish(); }

void ProgressReporter::update(std::size_t done, std::size_t total) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0 && done < total) return;
  if (elapsed < 1.0 && !printed_) return;  // finished within a second: say nothing
  if (printed_ && done < total && std::chrono::duration<double>(now - last_).count() < 0.5) return;
  last_ = now;
  const double pct = total ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
  std::fprintf(stderr, "\r%s: %zu/%zu (%.0f %%), %.1f s elapsed, %.0f s left   ", label_.c_str(), done, total, pct,
               elapsed, eta);
  std::fflush(stderr);
  printed_ = true;
}

void ProgressReporter::finish() {
  if (enabled_ && printed_) std::fputc('\n', stderr);
  printed_ = false;
}

}  // namespace moorspec::batch
