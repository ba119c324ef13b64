#include "lauv/model/config_key_table.hpp"

#include "lauv/model/config_validator.hpp"

namespace lauv::model {
namespace {

std::string range_text(const Range& r) {
  const bool lo = r.min > -kInfinity, hi = r.max < kInfinity;
  if (lo && hi) {
    return std::string(r.min_open ? "(" : "[") + config_number(r.min) + ", " +
           config_number(r.max) + (r.max_open ? ")" : "]");
  }
  if (lo)
    return std::string(r.min_open ? "> " : "≥ ") + config_number(r.min);
  if (hi)
    return std::string(r.max_open ? "< " : "≤ ") + config_number(r.max);
  return "";
}

// A cell must not break the table.
std::string cell(std::string s) {
  for (std::size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2)
    s.replace(i, 1, "\\|");
  return s;
}

}  // namespace

std::string ConfigKeyTable::allowed(const Field& f) {
  std::string a = range_text(f.range);
  if (f.infinity)
    a += a.empty() ? "or .inf" : ", or .inf";
  if (f.whole_ticks)
    a += a.empty() ? "whole loop ticks" : ", whole loop ticks";
  if (f.items > 0)
    a = std::to_string(f.items) + " numbers" + (a.empty() ? "" : ", each " + a);
  return a;
}

std::string ConfigKeyTable::list(const std::vector<double>& v, double scale) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i ? ", " : "") + config_number(v[i] / scale);
  return out + "]";
}

void ConfigKeyTable::add(const char* key, const Field& f, std::string default_value,
                         std::string allowed_values) {
  if (f.required)
    default_value = "required";
  else if (f.either != nullptr)
    default_value = std::string("or ") + f.either;
  rows_.push_back({child(key), f.unit, std::move(default_value), std::move(allowed_values), f.doc});
}

void ConfigKeyTable::field(const char* key, const double& v, const Field& f) {
  add(key, f, config_number(f.reciprocal ? 1.0 / v : v / f.scale), allowed(f));
}
void ConfigKeyTable::field(const char* key, const std::optional<double>& v, const Field& f) {
  add(key, f, v ? config_number(*v / f.scale) : "none", allowed(f));
}
void ConfigKeyTable::field(const char* key, const bool& v, const Field& f) {
  add(key, f, v ? "true" : "false", "true, false");
}
void ConfigKeyTable::field(const char* key, const std::string& v, const Field& f) {
  add(key, f, v.empty() ? "\"\"" : v, "");
}
void ConfigKeyTable::field(const char* key, const std::filesystem::path& v, const Field& f) {
  add(key, f, v.empty() ? "none" : v.string(), f.must_exist ? "an existing file" : "a path");
}
void ConfigKeyTable::field(const char* key, const platform::Duration& v, const Field& f) {
  add(key, f, config_number(static_cast<double>(v.count()) * 1e-9 / f.scale), allowed(f));
}
void ConfigKeyTable::field(const char* key, const std::vector<double>& v, const Field& f) {
  add(key, f, list(v, f.scale), allowed(f));
}
void ConfigKeyTable::field(const char* key, const std::vector<std::string>& v, const Field& f) {
  std::string d = "[";
  for (std::size_t i = 0; i < v.size(); ++i)
    d += (i ? ", " : "") + v[i];
  add(key, f, d + "]", "");
}

std::string ConfigKeyTable::markdown(const std::vector<ConfigKeyRow>& rows) {
  std::string out = "| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const ConfigKeyRow& r : rows) {
    out += "| `" + r.key + "` | " + cell(r.unit) + " | " + cell(r.default_value) + " | " +
           cell(r.allowed) + " | " + cell(r.doc) + " |\n";
  }
  return out;
}

}  // namespace lauv::model
