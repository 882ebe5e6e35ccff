// Progress of long runs on stderr (issue 12): shown for anything that runs over a second, only
// when stderr is a terminal (or when asked), never with --quiet. Thread-compatible: call from one
// thread (BatchRunner::run reports from its calling thread).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace moorspec::batch {

/// Whether to show progress: never when `quiet`; always when `forced`; else when stderr is a terminal.
bool progress_enabled(bool quiet, bool forced);

class ProgressReporter {
 public:
  /// `label` e.g. "batch"; nothing is printed when `enabled` is false.
  ProgressReporter(std::string label, bool enabled);
  ~ProgressReporter();
  /// Reports `done` of `total`; prints after the first second, at most every 0.5 s.
  void update(std::size_t done, std::size_t total);
  /// Ends the line (called by the destructor).
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace moorspec::batch
