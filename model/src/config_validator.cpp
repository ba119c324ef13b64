#include "lauv/model/config_validator.hpp"

#include <cmath>
#include <sstream>

#include "lauv/model/yaml_reader.hpp"
#include "lauv/platform/tick_rate.hpp"

namespace lauv::model {

std::string config_number(double v) {
  if (v == kInfinity)
    return ".inf";
  if (v == -kInfinity)
    return "-.inf";
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::string describe_range(const Range& r) {
  const bool lo = r.min > -kInfinity, hi = r.max < kInfinity;
  if (lo && hi) {
    return std::string("must be in ") + (r.min_open ? "(" : "[") + config_number(r.min) + ", " +
           config_number(r.max) + (r.max_open ? ")" : "]");
  }
  if (lo)
    return std::string("must be ") + (r.min_open ? "> " : ">= ") + config_number(r.min);
  if (hi)
    return std::string("must be ") + (r.max_open ? "< " : "<= ") + config_number(r.max);
  return "";
}

void ConfigValidator::fail(const char* key, const std::string& problem) const {
  const std::string dotted = child(key);
  const auto o = origin_.overrides.find(dotted);
  if (o != origin_.overrides.end())
    throw ConfigFileError(ConfigFileError::kCommandLine, 0, o->second, problem);
  int line = origin_.line(dotted);
  // Not in the file: the section that lacks it (the top: line 1). A struct
  // that was never read (parameters edited in memory) has no lines at all.
  if (line == 0 && !origin_.lines.empty())
    line = path_.empty() ? 1 : origin_.line(path_);
  throw ConfigFileError(origin_.file, line, dotted, problem);
}

void ConfigValidator::number(const char* key, double written, const Field& f) {
  // Values set in memory may be anything; a file's numbers are finite already.
  if (std::isnan(written) || (std::isinf(written) && !f.infinity))
    fail(key, "must be a finite number, got " + config_number(written));
  // A subnormal number is no physical quantity, and arithmetic on it loses
  // precision (and on some CPUs takes a hundred times longer).
  if (std::fpclassify(written) == FP_SUBNORMAL)
    fail(key,
         "must be zero or a normal floating-point number (at least 2.2e-308 in "
         "magnitude), got " +
             config_number(written));
  if (!f.range.contains(written)) {
    const std::string unit = f.unit[0] != '\0' ? std::string(" ") + f.unit : "";
    const std::string why = f.why[0] != '\0' ? std::string(": ") + f.why : "";
    fail(key, describe_range(f.range) + unit + ", got " + config_number(written) + why);
  }
}

void ConfigValidator::number_field(const char* key, double v, const Field& f) {
  number(key, f.reciprocal ? 1.0 / v : v / f.scale, f);
  // The written number may be normal and the stored one (× scale) not.
  if (std::fpclassify(v) == FP_SUBNORMAL)
    fail(key, "is too small: stored as " + config_number(v) +
                  ", a subnormal floating-point number; use zero or a larger value");
  if (f.whole_ticks) {
    const platform::TickRate r =
        platform::tick_rate(v, platform::Duration{context_.tick_period_ns});
    if (!r.ok())
      fail(key, r.problem);
  }
}

void ConfigValidator::field(const char* key, const platform::Duration& v, const Field& f) {
  number(key, static_cast<double>(v.count()) * 1e-9 / f.scale, f);
}

}  // namespace lauv::model
