#include "lauv/model/config_reader.hpp"

#include <algorithm>
#include <cstring>

namespace lauv::model {

bool ConfigReader::present(const char* key, const Field& f) {
  const bool here = s_.has(key);
  if (f.either != nullptr) {
    const bool first = std::none_of(visited_.begin(), visited_.end(),
                                    [&](const char* k) { return std::strcmp(k, f.either) == 0; });
    visited_.push_back(key);
    if (first) {
      const bool other = s_.has(f.either);
      const std::string pair = std::string(key) + " and " + f.either;
      if (here && other)
        s_.fail(f.required ? key : f.either,
                f.required ? "give exactly one of " + pair
                           : "give " + std::string(key) + " or " + f.either + ", not both");
      if (!here && !other && f.required)
        s_.fail(key, "give exactly one of " + pair);
    }
    return here;
  }
  return here || f.required;  // a required key that is absent: the read reports it missing
}

std::vector<double> ConfigReader::numbers(const char* key, const Field& f) {
  return f.items > 0 ? s_.numbers(key, f.items) : s_.number_list(key);
}

void ConfigReader::field(const char* key, double& v, const Field& f) {
  if (!present(key, f))
    return;
  const double written = f.infinity ? s_.number_or_infinity(key, 0.0) : s_.number(key);
  v = f.reciprocal ? 1.0 / written : written * f.scale;
  noted(key);
}

void ConfigReader::field(const char* key, std::optional<double>& v, const Field& f) {
  if (!present(key, f))
    return;
  double x = 0.0;
  field(key, x, f);
  v = x;
}

void ConfigReader::field(const char* key, bool& v, const Field& f) {
  if (!present(key, f))
    return;
  v = s_.boolean(key);
  noted(key);
}

void ConfigReader::field(const char* key, std::string& v, const Field& f) {
  if (!present(key, f))
    return;
  v = s_.text(key);
  noted(key);
}

void ConfigReader::field(const char* key, std::filesystem::path& v, const Field& f) {
  if (!present(key, f))
    return;
  const std::filesystem::path p = s_.text(key);
  noted(key);
  v = p.empty() || p.is_absolute() ? p : origin_.base_dir / p;
  if (f.must_exist && !v.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(v, ec))
      s_.fail(key, "cannot read the " + std::string(f.what) + " '" + v.string() + "'");
  }
}

void ConfigReader::field(const char* key, platform::Duration& v, const Field& f) {
  if (!present(key, f))
    return;
  const double seconds = s_.number(key) * f.scale;
  if (!(std::abs(seconds) < 9.0e9))  // 285 years: beyond int64 nanoseconds
    s_.fail(key, "is beyond any duration lauvsim can count");
  v = platform::Duration{std::llround(seconds * 1e9)};
  noted(key);
}

void ConfigReader::field(const char* key, std::vector<double>& v, const Field& f) {
  if (!present(key, f))
    return;
  v = numbers(key, f);
  for (double& x : v)
    x *= f.scale;
  noted(key);
}

void ConfigReader::field(const char* key, std::vector<std::string>& v, const Field& f) {
  if (!present(key, f))
    return;
  v = s_.texts(key);
  noted(key);
}

}  // namespace lauv::model
