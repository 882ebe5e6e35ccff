#include "moorspec/core/option_check.hpp"

#include <cmath>
#include <cstdio>

namespace moorspec {

std::string format_option_value(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

void OptionCheck::fail(const char* field, const std::string& value_text, const std::string& rule) {
  ok_ = false;
  if (why_) *why_ = std::string(struct_name_) + "::" + field + " = " + value_text + ": " + rule;
}

OptionCheck& OptionCheck::finite(const char* field, double v) {
  if (ok_ && !std::isfinite(v)) fail(field, format_option_value(v), "must be finite");
  return *this;
}

OptionCheck& OptionCheck::greater(const char* field, double v, double limit) {
  if (ok_ && !(std::isfinite(v) && v > limit)) fail(field, format_option_value(v), "must be > " + format_option_value(limit));
  return *this;
}

OptionCheck& OptionCheck::at_least(const char* field, double v, double limit) {
  if (ok_ && !(std::isfinite(v) && v >= limit)) fail(field, format_option_value(v), "must be >= " + format_option_value(limit));
  return *this;
}

OptionCheck& OptionCheck::in_range(const char* field, double v, double lo, double hi) {
  if (ok_ && !(std::isfinite(v) && v >= lo && v <= hi))
    fail(field, format_option_value(v), "must be in [" + format_option_value(lo) + ", " + format_option_value(hi) + "]");
  return *this;
}

OptionCheck& OptionCheck::at_least(const char* field, int v, int limit) {
  if (ok_ && !(v >= limit)) fail(field, std::to_string(v), "must be >= " + std::to_string(limit));
  return *this;
}

OptionCheck& OptionCheck::in_range(const char* field, int v, int lo, int hi) {
  if (ok_ && !(v >= lo && v <= hi)) fail(field, std::to_string(v), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return *this;
}

OptionCheck& OptionCheck::rule(bool ok, const char* field, const std::string& value_text, const std::string& rule) {
  if (ok_ && !ok) fail(field, value_text, rule);
  return *this;
}

}  // namespace moorspec
