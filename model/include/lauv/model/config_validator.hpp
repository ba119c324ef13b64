// ConfigValidator: the archive that checks a configuration struct against
// its own field declarations (config_field.hpp): each number within its
// range, each rate a whole number of loop ticks, each rule across fields,
// each nested file by its own rules. It runs once, after the file has been
// read and the command line has replaced what it replaces, so every rule is
// written and checked in one place. The first problem is a ConfigFileError
// at the key's file and line, or at the command-line option that set it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <concepts>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lauv/model/config_field.hpp"
#include "lauv/platform/clock.hpp"

namespace lauv::model {

class ConfigValidator {
 public:
  /// Checks `value` (read with `origin`); throws ConfigFileError.
  template <class T>
  static void validate(const T& value, const ConfigOrigin& origin,
                       const ValidationContext& context = {}) {
    ConfigValidator v(origin, context);
    // serialize() visits non-const references for every archive; this one
    // only reads them.
    serialize(v, const_cast<T&>(value));
  }

  ConfigValidator(const ConfigOrigin& origin, const ValidationContext& context,
                  std::string path = {})
      : origin_(origin), context_(context), path_(std::move(path)) {}

  void field(const char* key, const double& v, const Field& f) {
    if (!skipped(key, f))
      number_field(key, v, f);
  }
  void field(const char* key, const std::optional<double>& v, const Field& f) {
    if (v)
      field(key, *v, f);
  }
  void field(const char*, const bool&, const Field&) {}
  void field(const char*, const std::string&, const Field&) {}
  void field(const char*, const std::filesystem::path&, const Field&) {}
  void field(const char* key, const platform::Duration& v, const Field& f);
  void field(const char* key, const std::vector<double>& v, const Field& f) {
    for (double x : v)
      number(key, x / f.scale, f);
  }
  void field(const char*, const std::vector<std::string>&, const Field&) {}
  template <std::integral I>
  void field(const char* key, const I& v, const Field& f) {
    number(key, static_cast<double>(v) / f.scale, f);
  }
  template <std::integral I>
  void field(const char* key, const std::vector<I>& v, const Field& f) {
    for (I x : v)
      number(key, static_cast<double>(x), f);
  }
  template <int N>
  void field(const char* key, const Eigen::Matrix<double, N, 1>& v, const Field& f) {
    for (int i = 0; i < N; ++i)
      number(key, v(i) / f.scale, f);
  }
  template <std::size_t N>
  void field(const char* key, const std::array<double, N>& v, const Field& f) {
    for (double x : v)
      number(key, x / f.scale, f);
  }
  template <class E>
  void choice(const char*, const E&, std::initializer_list<std::pair<const char*, E>>,
              const Field&) {}

  template <class T>
  void section(const char* key, T& v, const Field& = {}) {
    ConfigValidator sub(origin_, context_, child(key));
    serialize(sub, v);
  }
  template <class T>
  void section(const char* key, std::optional<T>& v, const Field& f = {}) {
    if (v)
      section(key, *v, f);
  }
  template <class Fn>
  void group(const char* key, Fn&& declare, const Field& = {}) {
    ConfigValidator sub(origin_, context_, child(key));
    declare(sub);
  }
  template <class T>
  void sections(const char* key, std::vector<T>& v, const Field& = {}) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      ConfigValidator sub(origin_, context_, child(key) + "[" + std::to_string(i) + "]");
      serialize(sub, v[i]);
    }
  }
  template <class T>
  void file(const char* key, std::filesystem::path& path, T& value, const NestedFile<T>& nested,
            const Field&) {
    if (path.empty())
      return;
    const auto it = origin_.files.find(child(key));
    if (it == origin_.files.end()) {
      fail(key, "'" + path.string() + "' was not read");
      return;
    }
    nested.validate(value, *it->second, context_);
  }

  /// `problem(context)` returns "" when the rule holds, else what is wrong.
  template <class Fn>
  void rule(const char* key, Fn&& problem) {
    const std::string p = problem(context_);
    if (!p.empty())
      fail(key, p);
  }

  /// Whether the file (or the command line) gave `key`.
  bool given(const char* key) const {
    return origin_.line(child(key)) != 0 || origin_.overrides.count(child(key)) != 0;
  }
  /// Throws the ConfigFileError for `key` of this section.
  [[noreturn]] void fail(const char* key, const std::string& problem) const;
  std::string child(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  const ValidationContext& context() const noexcept { return context_; }

 private:
  void number(const char* key, double written, const Field& f);
  void number_field(const char* key, double v, const Field& f);
  /// One key of a pair (Field::either) that the file did not use: the other
  /// one holds the value and is checked (a struct never read checks both).
  bool skipped(const char* key, const Field& f) const {
    return f.either != nullptr && !given(key) && (given(f.either) || !origin_.lines.empty());
  }

  const ConfigOrigin& origin_;
  const ValidationContext& context_;
  std::string path_;
};

}  // namespace lauv::model
