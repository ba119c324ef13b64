// Configuration fields declared once. Every configuration struct (vehicle
// file, device profiles, daemon configuration, scenario, mission, bridge)
// has, beside it, one function in the style of Drake's Serialize(Archive*):
//
//   template <class Archive>
//   void serialize(Archive& a, NoiseProfile& n) {
//     a.field("white_sigma", n.white_sigma, {.range = at_least(0), .doc = "σ of the white noise"});
//     ...
//   }
//
// It names each key with its unit, range and meaning; the struct's member
// initialisers are the defaults, written nowhere else. The same declaration
// is visited by three archives:
//   ConfigReader     (config_reader.hpp)     YAML → struct, strictly: unknown,
//                                            duplicate and missing keys, wrong
//                                            types, strict numbers, file:line: key;
//   ConfigValidator  (config_validator.hpp)  ranges, whole loop ticks and the
//                                            cross-field rules, once, after any
//                                            command-line override;
//   ConfigKeyTable   (config_key_table.hpp)  the key tables of docs/.
//
// What an archive offers (each one implements all of it):
//   field(key, value, Field)         double, bool, integers, std::string, paths,
//                                    Duration, Vector3/Vector6, fixed arrays,
//                                    lists of numbers and of text, optional<double>
//   choice(key, value, {{"name", E::k}...}, Field)    an enum, by name
//   section(key, struct | optional<struct>, Field)    a nested mapping
//   group(key, [&](auto& a) { ... }, Field)           a nested mapping declared inline
//   sections(key, vector<struct>, Field)              a sequence of mappings
//   file(key, path, value, NestedFile<T>, Field)      another file, named by path
//   rule(key, [&](const ValidationContext&) { return "" or the problem; })
//                                    a rule across fields, checked by the validator only
//   given(key)                       whether the file gave the key (the validator's answer;
//                                    for a rule that refuses a key given in vain)
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <string>

namespace lauv::model {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kDegree =
    std::numbers::pi / 180.0;  // a Field scale: deg in the file, rad stored

/// The values a number may take, in the unit written in the file.
struct Range {
  double min = -kInfinity;
  double max = kInfinity;
  bool min_open = false;  // min itself is not allowed
  bool max_open = false;
  bool bounded() const noexcept { return min > -kInfinity || max < kInfinity; }
  bool contains(double v) const noexcept {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
};
constexpr Range at_least(double v) {
  return {v, kInfinity, false, false};
}
constexpr Range above(double v) {
  return {v, kInfinity, true, false};
}
constexpr Range at_most(double v) {
  return {-kInfinity, v, false, false};
}
constexpr Range between(double lo, double hi) {
  return {lo, hi, false, false};
}
/// (lo, hi]
constexpr Range above_up_to(double lo, double hi) {
  return {lo, hi, true, false};
}
inline constexpr Range kProbability = between(0.0, 1.0);

/// "must be >= 0", "must be in [0.1, 1000]", ... for a range (the validator's words).
std::string describe_range(const Range& r);
/// A number as the errors and the key tables write it (".inf" for infinity).
std::string config_number(double v);

/// One key of a configuration struct. Designated initialisers name what
/// applies: {.unit = "m", .range = at_least(0), .doc = "..."}.
struct Field {
  const char* unit = "";     // as written in the file ("deg", "ms", "Hz")
  Range range{};             // in the file's unit; each element of a vector or list
  double scale = 1.0;        // stored = written × scale (kDegree; 1e-3 for ms → s)
  bool reciprocal = false;   // stored = 1 / written (a period given for a rate)
  bool required = false;     // absent is an error (otherwise the default stays)
  bool infinity = false;     // .inf may be written (e.g. "no seabed")
  bool whole_ticks = false;  // the stored value is a rate (Hz) that must be a whole number of ticks
  const char* either = nullptr;  // the other key of a pair: not both (and one if required)
  std::size_t items = 0;         // a list of numbers: exactly this many (0: any)
  std::size_t min_items = 0;     // a sequence: at least this many
  bool must_exist = false;       // a path: must name an existing file when given
  const char* what = "file";     // a path: what it names, for "cannot read the <what>"
  const char* why = "";          // appended to an out-of-range error: why the range is what it is
  const char* doc = "";          // what it means, for docs/
};

/// Where each value of a configuration came from: the file, the line of
/// every key read (dotted, as in errors: "loop.priority", "vehicles[0].name"),
/// the files it names (vehicle and device files, by the key that names them)
/// and the keys a command-line option replaced. Kept beside the struct, not
/// in it, so runtime types carry no file positions.
struct ConfigOrigin {
  std::string file;
  std::filesystem::path base_dir;  // relative paths in the file are relative to this
  std::map<std::string, int> lines;
  std::map<std::string, std::shared_ptr<ConfigOrigin>> files;
  std::map<std::string, std::string> overrides;  // dotted key → "--option"

  int line(const std::string& dotted) const {
    const auto it = lines.find(dotted);
    return it == lines.end() ? 0 : it->second;
  }
  /// The value of `dotted` now comes from the command-line option `option`.
  void override_key(const std::string& dotted, const std::string& option) {
    overrides[dotted] = option;
  }
};

/// What the cross-field rules and the whole-ticks check may need besides
/// the struct itself.
struct ValidationContext {
  std::int64_t tick_period_ns = 10'000'000;  // the daemon loop's period
};

/// A key naming another file that is read with its own reader and checked
/// with its own rules (a vehicle file, a device file).
template <class T>
struct NestedFile {
  T (*read)(const std::filesystem::path& path, ConfigOrigin& origin);
  void (*validate)(const T& value, const ConfigOrigin& origin, const ValidationContext& context);
};

}  // namespace lauv::model
