#include "moorspec/core/json_input.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace moorspec {

namespace {

std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// A short description of a bad value. Objects and arrays are not serialised (a deeply nested
// value would recurse once per level), strings are cut before they are escaped.
std::string describe(const nlohmann::json& v) {
  if (v.is_object()) return "an object of " + std::to_string(v.size()) + " keys";
  if (v.is_array()) return "an array of " + std::to_string(v.size()) + " entries";
  if (v.is_string()) {
    const std::string& text = v.get_ref<const std::string&>();
    std::string s = nlohmann::json(text.size() > 57 ? text.substr(0, 57) : text).dump(-1, ' ', true,
                                                                                      nlohmann::json::error_handler_t::replace);
    if (text.size() > 57) s += "...";
    return s;
  }
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

// Line and column (1-based) of byte offset `offset` of `text`.
std::string line_and_column(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// Deeper nesting than any moorspec input needs is rejected while parsing (an adversarial file
/// of 60,000 levels must not reach recursive code).
constexpr int kMaxJsonDepth = 64;

/// Rejects, while parsing, nesting deeper than kMaxJsonDepth and a key given twice in one object
/// (nlohmann::json would keep the last silently). Tracks the JSON pointer of the current value.
class StrictJsonChecks {
 public:
  explicit StrictJsonChecks(std::string source) : source_(std::move(source)) {}

  bool operator()(int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (depth > kMaxJsonDepth)
      throw InputError(source_, pointer(), "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    switch (event) {
      case E::object_start:
      case E::array_start:
        count_element();
        frames_.push_back({event == E::array_start, 0, "", {}});
        break;
      case E::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw InputError(source_, pointer(), "duplicate key \"" + f.key + "\" (each key may appear once per object)");
        break;
      }
      case E::value: count_element(); break;
      case E::object_end:
      case E::array_end: frames_.pop_back(); break;
    }
    return true;
  }

 private:
  struct Frame {
    bool is_array;
    std::size_t count;
    std::string key;
    std::set<std::string> keys;
  };
  void count_element() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().count;
  }
  std::string pointer() const {
    std::string p;
    for (const Frame& f : frames_) p += "/" + (f.is_array ? std::to_string(f.count == 0 ? 0 : f.count - 1) : escape_pointer_token(f.key));
    return p;
  }
  std::string source_;
  std::vector<Frame> frames_;
};

std::string format_range(const std::string& unit, double min, double max) {
  std::ostringstream o;
  o << "a number";
  if (!unit.empty()) o << " [" << unit << "]";
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) o << " in [" << min << ", " << max << "]";
  else if (has_min) o << " >= " << min;
  else if (has_max) o << " <= " << max;
  return o.str();
}

nlohmann::json parse_with_position(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text, StrictJsonChecks(source));
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw InputError(source, "", "malformed JSON at " + line_and_column(text, e.byte == 0 ? 0 : e.byte - 1) + ": " + what);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number that overflows a double (1e400): nlohmann names the token but not its place.
    std::string what = e.what();
    const auto pos = what.find("number overflow");
    if (pos != std::string::npos) what = what.substr(pos);
    std::string place;
    const auto q0 = what.find('\''), q1 = what.rfind('\'');
    if (q0 != std::string::npos && q1 > q0) {
      const auto at = text.find(what.substr(q0 + 1, q1 - q0 - 1));
      if (at != std::string::npos) place = " at " + line_and_column(text, at);
    }
    throw InputError(source, "", "malformed JSON" + place + ": " + what + " (numbers must be finite doubles)");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, "", std::string("malformed JSON: ") + e.what());
  }
}

}  // namespace

nlohmann::json parse_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_with_position(buffer.str(), path);
}

nlohmann::json parse_json_text(const std::string& text, const std::string& source_name) {
  return parse_with_position(text, source_name);
}

JsonView::JsonView(const nlohmann::json& value, std::string file, std::string path)
    : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

void JsonView::fail(const std::string& rule) const { throw InputError(file_, path_.empty() ? "/" : path_, rule); }

void JsonView::fail_at(const std::string& key, const std::string& rule) const {
  throw InputError(file_, path_ + "/" + escape_pointer_token(key), rule);
}

void JsonView::expect_object() const {
  if (!value_->is_object()) fail("expected an object, got " + describe(*value_));
}

void JsonView::expect_array(std::size_t min_size) const {
  if (!value_->is_array()) fail("expected an array, got " + describe(*value_));
  if (value_->size() < min_size)
    fail("expected an array of at least " + std::to_string(min_size) + " entries, got " +
         std::to_string(value_->size()));
}

bool JsonView::has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonView JsonView::at(const std::string& key) const {
  expect_object();
  if (!value_->contains(key)) fail("missing required field \"" + key + "\"");
  return JsonView((*value_)[key], file_, path_ + "/" + escape_pointer_token(key));
}

JsonView JsonView::at(std::size_t index) const {
  expect_array();
  if (index >= value_->size()) fail("index " + std::to_string(index) + " out of range");
  return JsonView((*value_)[index], file_, path_ + "/" + std::to_string(index));
}

std::size_t JsonView::size() const {
  expect_array();
  return value_->size();
}

void JsonView::allow_only(std::initializer_list<const char*> allowed) const {
  expect_object();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool ok = false;
    for (const char* a : allowed)
      if (it.key() == a) ok = true;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail_at(it.key(), "unknown key \"" + it.key() + "\" (allowed here: " + list + ")");
    }
  }
}

double JsonView::as_number(const std::string& unit, double min, double max) const {
  if (!value_->is_number()) fail("expected " + format_range(unit, min, max) + ", got " + describe(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v) || v < min || v > max)
    fail("expected " + format_range(unit, min, max) + ", got " + describe(*value_));
  return v;
}

double JsonView::number(const std::string& key, const std::string& unit, double min, double max) const {
  return at(key).as_number(unit, min, max);
}

double JsonView::number_or(const std::string& key, double fallback, const std::string& unit,
                           double min, double max) const {
  if (!has(key)) return fallback;
  return number(key, unit, min, max);
}

std::optional<double> JsonView::optional_number(const std::string& key, const std::string& unit,
                                                double min, double max) const {
  if (!has(key)) return std::nullopt;
  return number(key, unit, min, max);
}

int JsonView::integer(const std::string& key, int min, int max) const {
  JsonView v = at(key);
  const std::string range = "a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (!v.value().is_number()) v.fail("expected " + range + ", got " + describe(v.value()));
  const double x = v.value().get<double>();
  if (!std::isfinite(x) || x != std::floor(x) || x < min || x > max)
    v.fail("expected " + range + ", got " + describe(v.value()));
  return static_cast<int>(x);
}

int JsonView::integer_or(const std::string& key, int fallback, int min, int max) const {
  return has(key) ? integer(key, min, max) : fallback;
}

std::string JsonView::string(const std::string& key) const {
  JsonView v = at(key);
  if (!v.value().is_string()) v.fail("expected a string, got " + describe(v.value()));
  return v.value().get<std::string>();
}

std::string JsonView::string_or(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  return string(key);
}

bool JsonView::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  JsonView v = at(key);
  if (!v.value().is_boolean()) v.fail("expected true or false, got " + describe(v.value()));
  return v.value().get<bool>();
}

std::vector<double> JsonView::numbers(const std::string& key, std::size_t count,
                                      const std::string& unit, double min, double max) const {
  JsonView v = at(key);
  if (!v.value().is_array() || v.value().size() != count)
    v.fail("expected an array of " + std::to_string(count) + " numbers [" + unit + "], got " +
           describe(v.value()));
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(v.at(i).as_number(unit, min, max));
  return out;
}

std::vector<double> JsonView::number_list(const std::string& key, std::size_t min_count,
                                          const std::string& unit, double min, double max) const {
  JsonView v = at(key);
  v.expect_array(min_count);
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(v.at(i).as_number(unit, min, max));
  return out;
}

}  // namespace moorspec
