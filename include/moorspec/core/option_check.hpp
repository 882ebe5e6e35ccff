// Options structs that check themselves: every `XxxOptions::is_valid(std::string* why)` is built
// from one OptionCheck, so that every message reads the same way (Ceres style):
//
//   DriftOptions::omega_step_rad_s = 0: must be > 0
//
// i.e. the struct and field, the value found and the rule broken. Non-finite numbers are rejected
// by every numeric rule (a range check written as `v < lo` is true for NaN; these are not).
// Library entry points call require_valid(), which throws InputError with that message; the CLI
// maps the field name to its own option name (src/cli/registry.hpp, map_option_to_field).
#pragma once

#include <Eigen/Core>
#include <string>

#include "moorspec/core/core.hpp"

namespace moorspec {

/// A value for a message: at most 6 significant digits ("1e+300", not 301 digits), "nan", "inf".
std::string format_option_value(double value);

/// Collects the first failed rule of an options struct into *why (which may be null).
class OptionCheck {
 public:
  OptionCheck(const char* struct_name, std::string* why) : struct_name_(struct_name), why_(why) {}

  /// v is finite.
  OptionCheck& finite(const char* field, double v);
  /// v > limit (and finite).
  OptionCheck& greater(const char* field, double v, double limit);
  /// v >= limit (and finite).
  OptionCheck& at_least(const char* field, double v, double limit);
  /// lo <= v <= hi (and finite).
  OptionCheck& in_range(const char* field, double v, double lo, double hi);
  /// Integer fields.
  OptionCheck& at_least(const char* field, int v, int limit);
  OptionCheck& in_range(const char* field, int v, int lo, int hi);
  /// Every coefficient of a vector or matrix is finite.
  template <typename Derived>
  OptionCheck& finite(const char* field, const Eigen::DenseBase<Derived>& m) {
    if (ok_ && !m.derived().allFinite()) fail(field, "(non-finite entry)", "every entry must be finite");
    return *this;
  }
  /// Any other rule: `ok` false records "Struct::field = value_text: rule".
  OptionCheck& rule(bool ok, const char* field, const std::string& value_text, const std::string& rule);
  /// A nested options struct: `nested_ok` is its is_valid(why) result (its own message is kept).
  OptionCheck& nested(bool nested_ok) {
    if (ok_ && !nested_ok) ok_ = false;
    return *this;
  }
  /// The why pointer for a nested struct's is_valid (null once a rule has failed, so that the
  /// first failure's message is kept).
  std::string* why_for_nested() const { return ok_ ? why_ : nullptr; }

  bool ok() const { return ok_; }
  operator bool() const { return ok_; }

 private:
  void fail(const char* field, const std::string& value_text, const std::string& rule);

  const char* struct_name_;
  std::string* why_;
  bool ok_ = true;
};

/// Throws InputError("<where>", "", why) when !options.is_valid(&why); `where` names the entry
/// point, e.g. "response::analyse options".
template <typename Options>
void require_valid(const Options& options, const char* where) {
  std::string why;
  if (!options.is_valid(&why)) throw InputError(where, "", why);
}

}  // namespace moorspec
