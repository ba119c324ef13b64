// ConfigKeyTable: the archive that turns a struct's field declarations
// (config_field.hpp) into the key table of its documentation: key, unit,
// default (from the struct's member initialisers), allowed values and
// meaning. docs/ holds these tables between markers, and a test checks they
// are what the declarations say, so the documentation cannot drift.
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

struct ConfigKeyRow {
  std::string key;  // dotted; "[]" marks the items of a sequence
  std::string unit;
  std::string default_value;
  std::string allowed;
  std::string doc;
};

class ConfigKeyTable {
 public:
  /// The rows of T's declaration, with T's defaults.
  template <class T>
  static std::vector<ConfigKeyRow> rows_of(const std::string& prefix = {}) {
    ConfigKeyTable t(prefix);
    T defaults{};
    serialize(t, defaults);
    return t.rows_;
  }
  /// A Markdown table of the rows.
  static std::string markdown(const std::vector<ConfigKeyRow>& rows);

  explicit ConfigKeyTable(std::string prefix = {}) : prefix_(std::move(prefix)) {}

  void field(const char* key, const double& v, const Field& f);
  void field(const char* key, const std::optional<double>& v, const Field& f);
  void field(const char* key, const bool& v, const Field& f);
  void field(const char* key, const std::string& v, const Field& f);
  void field(const char* key, const std::filesystem::path& v, const Field& f);
  void field(const char* key, const platform::Duration& v, const Field& f);
  void field(const char* key, const std::vector<double>& v, const Field& f);
  void field(const char* key, const std::vector<std::string>& v, const Field& f);
  template <std::integral I>
  void field(const char* key, const I& v, const Field& f) {
    add(key, f, config_number(static_cast<double>(v) / f.scale), allowed(f));
  }
  template <std::integral I>
  void field(const char* key, const std::vector<I>& v, const Field& f) {
    std::vector<double> d(v.begin(), v.end());
    add(key, f, list(d, 1.0), allowed(f));
  }
  template <int N>
  void field(const char* key, const Eigen::Matrix<double, N, 1>& v, const Field& f) {
    std::vector<double> d(v.data(), v.data() + N);
    add(key, f, list(d, f.scale), allowed(f));
  }
  template <std::size_t N>
  void field(const char* key, const std::array<double, N>& v, const Field& f) {
    add(key, f, list(std::vector<double>(v.begin(), v.end()), f.scale), allowed(f));
  }
  template <class E>
  void choice(const char* key, const E& v, std::initializer_list<std::pair<const char*, E>> names,
              const Field& f) {
    std::string current, all;
    for (const auto& [name, value] : names) {
      if (value == v && current.empty())
        current = name;
      all += (all.empty() ? "" : ", ") + std::string(name);
    }
    add(key, f, current, all);
  }
  template <class T>
  void section(const char* key, T& v, const Field& f = {}) {
    // A struct used in many places (a device's timing, a noise channel) has
    // its own table (static constexpr const char* key_table = "timing"): one
    // row that points at it, not its keys again under every parent.
    if constexpr (requires { T::key_table; }) {
      add(key, f, "", std::string(T::key_table) + " keys");
      return;
    }
    if (f.doc[0] != '\0')
      add(key, f, "", "");
    ConfigKeyTable sub(child(key));
    serialize(sub, v);
    rows_.insert(rows_.end(), sub.rows_.begin(), sub.rows_.end());
  }
  template <class T>
  void section(const char* key, std::optional<T>& v, const Field& f = {}) {
    T defaults = v ? *v : T{};
    section(key, defaults, f);
  }
  template <class Fn>
  void group(const char* key, Fn&& declare, const Field& f = {}) {
    if (f.doc[0] != '\0')
      add(key, f, "", "");
    ConfigKeyTable sub(child(key));
    declare(sub);
    rows_.insert(rows_.end(), sub.rows_.begin(), sub.rows_.end());
  }
  template <class T>
  void sections(const char* key, std::vector<T>& v, const Field& f = {}) {
    Field described = f;
    if (f.min_items > 0 && described.doc[0] == '\0')
      described.doc = "a sequence";
    add(key, described, v.empty() ? "" : std::to_string(v.size()) + " items",
        f.min_items > 0 ? "at least " + std::to_string(f.min_items) : "");
    std::vector<ConfigKeyRow> items = rows_of<T>(child(key) + "[]");
    rows_.insert(rows_.end(), items.begin(), items.end());
  }
  template <class T>
  void file(const char* key, std::filesystem::path& path, T&, const NestedFile<T>&,
            const Field& f) {
    field(key, path, f);
  }
  template <class Fn>
  void rule(const char*, Fn&&) {}
  bool given(const char*) const { return false; }

 private:
  std::string child(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  void add(const char* key, const Field& f, std::string default_value, std::string allowed_values);
  static std::string allowed(const Field& f);
  static std::string list(const std::vector<double>& v, double scale);

  std::string prefix_;
  std::vector<ConfigKeyRow> rows_;
};

}  // namespace lauv::model
