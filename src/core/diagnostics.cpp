#include "moorspec/core/diagnostics.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace moorspec {

const char* to_string(Severity severity) {
  switch (severity) {
    case Severity::info: return "info";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "warning";
}

const char* to_string(ModelErrorCode code) {
  switch (code) {
    case ModelErrorCode::unspecified: return "model_error";
    case ModelErrorCode::not_converged: return "not_converged";
    case ModelErrorCode::singular_system: return "singular_system";
    case ModelErrorCode::unrestrained: return "unrestrained";
    case ModelErrorCode::outside_database: return "outside_database";
    case ModelErrorCode::no_energy: return "no_energy";
    case ModelErrorCode::missing_data: return "missing_data";
    case ModelErrorCode::database_mismatch: return "database_mismatch";
  }
  return "model_error";
}

Diagnostic warning(std::string code, std::string subject, std::string message, double value, double limit,
                   std::string unit) {
  Diagnostic d;
  d.severity = Severity::warning;
  d.code = std::move(code);
  d.subject = std::move(subject);
  d.message = std::move(message);
  d.value = value;
  d.limit = limit;
  d.unit = std::move(unit);
  return d;
}

Diagnostic note(std::string code, std::string subject, std::string message) {
  Diagnostic d = warning(std::move(code), std::move(subject), std::move(message));
  d.severity = Severity::info;
  return d;
}

std::vector<std::string> messages(const Diagnostics& diagnostics) {
  std::vector<std::string> out;
  out.reserve(diagnostics.size());
  for (const auto& d : diagnostics) out.push_back(d.message);
  return out;
}

void append(Diagnostics& to, const Diagnostics& from, const std::string& prefix) {
  for (Diagnostic d : from) {
    if (!prefix.empty()) d.message = prefix + d.message;
    to.push_back(std::move(d));
  }
}

bool has_code(const Diagnostics& diagnostics, std::string_view code) {
  for (const auto& d : diagnostics)
    if (d.code == code) return true;
  return false;
}

nlohmann::json to_json(const Diagnostic& d) {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"severity", to_string(d.severity)}, {"code", d.code},     {"subject", d.subject}, {"value", number(d.value)},
          {"limit", number(d.limit)},          {"unit", d.unit},     {"message", d.message}};
}

nlohmann::json diagnostics_json(const Diagnostics& diagnostics) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& d : diagnostics) a.push_back(to_json(d));
  return a;
}

Diagnostic failure_from_exception(const std::exception& error, const std::string& subject) {
  Diagnostic d;
  d.severity = Severity::error;
  d.subject = subject;
  d.message = subject.empty() ? std::string(error.what()) : subject + ": " + error.what();
  if (const auto* m = dynamic_cast<const ModelError*>(&error)) d.code = to_string(m->code());
  else if (dynamic_cast<const InputError*>(&error)) d.code = "bad_input";
  else d.code = "failed";
  return d;
}

}  // namespace moorspec
