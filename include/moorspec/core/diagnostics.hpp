// One diagnostic type for every warning the library gives (statics, response, database checks,
// the database builder, the yaw estimate), generalising the mesh checks' MeshIssue, and the outcome
// of one case of a study (a value or the failure that stopped it).
//
// A diagnostic says what was found (`code`, stable snake_case for programs: batch/ groups by it),
// about what (`subject`: "line 3", "fender F2", "database", "heave"), the number that triggered it
// against its limit with the unit of both, and one readable line (`message`). Codes in use are
// listed in docs/diagnostics.md; a new check adds its code there.
#pragma once

#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace moorspec {

enum class Severity { info, warning, error };

/// "info", "warning", "error".
const char* to_string(Severity severity);

struct Diagnostic {
  Severity severity = Severity::warning;
  std::string code;      ///< stable identifier, e.g. "line_slack", "energy_clipped", "low_damping"
  std::string subject;   ///< what it is about, e.g. "line 3", "fender F2", "database", "surge"
  double value = std::numeric_limits<double>::quiet_NaN();  ///< the triggering number [unit]
  double limit = std::numeric_limits<double>::quiet_NaN();  ///< the limit it was held to [unit]
  std::string unit;      ///< unit of value and limit ("" when dimensionless or not numeric)
  std::string message;   ///< one readable line (names the subject, the value and the limit)
};

/// A warning (the common case): code, subject, message, and optionally value, limit and unit.
Diagnostic warning(std::string code, std::string subject, std::string message,
                   double value = std::numeric_limits<double>::quiet_NaN(),
                   double limit = std::numeric_limits<double>::quiet_NaN(), std::string unit = {});

/// An informational note (recorded, not a concern: e.g. which slow-drift method was used).
Diagnostic note(std::string code, std::string subject, std::string message);

using Diagnostics = std::vector<Diagnostic>;

/// The readable messages, one per diagnostic (for text output and for code that wants strings).
std::vector<std::string> messages(const Diagnostics& diagnostics);

/// Appends `from` to `to`; a non-empty `prefix` is put before each message ("statics: ...").
void append(Diagnostics& to, const Diagnostics& from, const std::string& prefix = {});

/// True when some diagnostic has this code.
bool has_code(const Diagnostics& diagnostics, std::string_view code);

/// {"severity", "code", "subject", "value", "limit", "unit", "message"} (value/limit null when NaN).
nlohmann::json to_json(const Diagnostic& diagnostic);
/// Array of to_json(d).
nlohmann::json diagnostics_json(const Diagnostics& diagnostics);

/// One case of a study: its value, or the failure (severity error, code from the ModelError or
/// "bad_input") that stopped it. Exactly one of the two is set.
template <typename T>
struct CaseOutcome {
  std::optional<T> value;
  std::optional<Diagnostic> failure;
  bool ok() const { return value.has_value(); }
};

/// The failure diagnostic of an exception caught while running a case: ModelError keeps its code,
/// InputError is "bad_input", anything else "failed". `subject` names the case ("level -3.00 m").
Diagnostic failure_from_exception(const std::exception& error, const std::string& subject);

/// Runs `run()` and stores its value, or the failure of a ModelError / InputError it throws
/// (other exceptions propagate: they are bugs, not case failures).
template <typename T, typename F>
CaseOutcome<T> run_case(const std::string& subject, F&& run);

}  // namespace moorspec

#include "moorspec/core/core.hpp"

namespace moorspec {

template <typename T, typename F>
CaseOutcome<T> run_case(const std::string& subject, F&& run) {
  CaseOutcome<T> out;
  try {
    out.value.emplace(std::forward<F>(run)());
  } catch (const ModelError& e) {
    out.failure = failure_from_exception(e, subject);
  } catch (const InputError& e) {
    out.failure = failure_from_exception(e, subject);
  }
  return out;
}

}  // namespace moorspec
