// Reading JSON inputs with precise errors: every failure names the file, the JSON path, the
// expected unit or range, and what was found. Unknown keys are errors (a typo must not silently
// fall back to a default).
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "moorspec/core/core.hpp"

namespace moorspec {

/// Parses a JSON file; a syntax error becomes an InputError with line and column.
nlohmann::json parse_json_file(const std::string& path);

/// Parses JSON text (for tests and embedded inputs); `source_name` is used in error messages.
nlohmann::json parse_json_text(const std::string& text, const std::string& source_name);

/// A read-only view of one JSON value with its file and path, for validated reading.
class JsonView {
 public:
  JsonView(const nlohmann::json& value, std::string file, std::string path = "");

  const nlohmann::json& value() const { return *value_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  bool has(const std::string& key) const;
  JsonView at(const std::string& key) const;  // required member (object expected)
  JsonView at(std::size_t index) const;       // array element
  std::size_t size() const;                   // array length (array expected)

  void expect_object() const;
  void expect_array(std::size_t min_size = 0) const;
  /// Rejects keys not in `allowed` (naming the unknown key and listing the allowed ones).
  void allow_only(std::initializer_list<const char*> allowed) const;

  /// Number with range check; `unit` is printed in messages, e.g. "m", "kN", "deg".
  double number(const std::string& key, const std::string& unit, double min, double max) const;
  double number_or(const std::string& key, double fallback, const std::string& unit, double min,
                   double max) const;
  std::optional<double> optional_number(const std::string& key, const std::string& unit,
                                        double min, double max) const;
  /// This value itself as a number.
  double as_number(const std::string& unit, double min, double max) const;
  /// Whole number in [min, max] (a count or an id: 1.5 is an error, not truncated to 1).
  int integer(const std::string& key, int min, int max) const;
  int integer_or(const std::string& key, int fallback, int min, int max) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  /// Fixed-length numeric array, e.g. a 3-vector [m].
  std::vector<double> numbers(const std::string& key, std::size_t count, const std::string& unit,
                              double min, double max) const;
  /// Any-length numeric array (at least `min_count`).
  std::vector<double> number_list(const std::string& key, std::size_t min_count,
                                  const std::string& unit, double min, double max) const;

  [[noreturn]] void fail(const std::string& rule) const;
  [[noreturn]] void fail_at(const std::string& key, const std::string& rule) const;

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace moorspec
