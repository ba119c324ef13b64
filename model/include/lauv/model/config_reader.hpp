// ConfigReader: the archive that reads a YAML file into a configuration
// struct through the struct's serialize() (config_field.hpp). It is strict:
// every mapping may hold exactly the keys its struct declares, so an unknown
// key (a typo), a duplicate or missing key, a wrong type, a quoted or
// non-finite number is a ConfigFileError "file:line: key: problem" (the
// checks of model::YamlSection). Values are stored as they are read; their
// ranges and the rules across fields are the validator's (config_validator.hpp),
// so a command-line override is checked by the same rules as the file.
// Every key's line is kept in the ConfigOrigin for the validator's errors.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <concepts>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lauv/model/config_field.hpp"
#include "lauv/model/yaml_reader.hpp"
#include "lauv/platform/clock.hpp"

namespace lauv::model {

/// The keys a struct declares (visits serialize() without reading anything).
class ConfigKeyCollector {
 public:
  YamlSection::KeyList keys;

  template <class T>
  void field(const char* key, T&, const Field& f) {
    add(key, f);
  }
  template <class E>
  void choice(const char* key, E&, std::initializer_list<std::pair<const char*, E>>,
              const Field& f) {
    add(key, f);
  }
  template <class T>
  void section(const char* key, T&, const Field& f = {}) {
    add(key, f);
  }
  template <class T>
  void sections(const char* key, std::vector<T>&, const Field& f = {}) {
    add(key, f);
  }
  template <class Fn>
  void group(const char* key, Fn&&, const Field& f = {}) {
    add(key, f);
  }
  template <class T>
  void file(const char* key, std::filesystem::path&, T&, const NestedFile<T>&, const Field& f) {
    add(key, f);
  }
  template <class Fn>
  void rule(const char*, Fn&&) {}
  bool given(const char*) const { return false; }

 private:
  void add(const char* key, const Field& f) { keys.push_back({key, f.required && !f.either}); }
};

template <class T>
YamlSection::KeyList keys_of() {
  ConfigKeyCollector c;
  T dummy{};
  serialize(c, dummy);
  return c.keys;
}

class ConfigReader {
 public:
  /// Reads `text` (one YAML document; `origin.file` names it in errors,
  /// `origin.base_dir` resolves relative paths) into `value`, whose members
  /// keep their defaults where the file says nothing.
  template <class T>
  static void read(std::string_view text, T& value, ConfigOrigin& origin) {
    const YamlSection top = YamlSection::parse(text, origin.file, keys_of<T>());
    ConfigReader r(top, origin);
    serialize(r, value);
  }
  /// Reads the file `path` (`what` names it in "cannot read the <what>").
  template <class T>
  static void read_file(const std::filesystem::path& path, const std::string& what, T& value,
                        ConfigOrigin& origin) {
    origin.file = path.string();
    origin.base_dir = path.parent_path();
    read(read_config_file(path, what), value, origin);
  }

  ConfigReader(const YamlSection& section, ConfigOrigin& origin) : s_(section), origin_(origin) {}

  void field(const char* key, double& v, const Field& f);
  void field(const char* key, std::optional<double>& v, const Field& f);
  void field(const char* key, bool& v, const Field& f);
  void field(const char* key, std::string& v, const Field& f);
  void field(const char* key, std::filesystem::path& v, const Field& f);
  void field(const char* key, platform::Duration& v, const Field& f);
  void field(const char* key, std::vector<double>& v, const Field& f);
  void field(const char* key, std::vector<std::string>& v, const Field& f);
  template <std::integral I>
  void field(const char* key, I& v, const Field& f) {
    if (!present(key, f))
      return;
    const std::int64_t n = s_.integer(key);
    // (n > 0 first: a negative n cast to unsigned would read as huge.)
    if (n < static_cast<std::int64_t>(std::numeric_limits<I>::min()) ||
        (n > 0 &&
         static_cast<std::uint64_t>(n) > static_cast<std::uint64_t>(std::numeric_limits<I>::max())))
      s_.fail(key, "expected a whole number in [" + std::to_string(std::numeric_limits<I>::min()) +
                       ", " + std::to_string(std::numeric_limits<I>::max()) + "], got " +
                       std::to_string(n));
    if (f.scale != 1.0) {
      const double scaled = static_cast<double>(n) * f.scale;
      if (!(std::abs(scaled) <= static_cast<double>(std::numeric_limits<I>::max())))
        s_.fail(key, "is too large");
      v = static_cast<I>(scaled);
    } else {
      v = static_cast<I>(n);
    }
    noted(key);
  }
  template <std::integral I>
  void field(const char* key, std::vector<I>& v, const Field& f) {
    if (!present(key, f))
      return;
    v.clear();
    for (double x : numbers(key, f)) {
      if (x != std::floor(x) || std::abs(x) > 9.0e15)
        s_.fail(key, "expected whole numbers, got " + std::to_string(x));
      v.push_back(static_cast<I>(x));
    }
    noted(key);
  }
  template <int N>
  void field(const char* key, Eigen::Matrix<double, N, 1>& v, const Field& f) {
    if (!present(key, f))
      return;
    const std::vector<double> x = s_.numbers(key, N);
    for (int i = 0; i < N; ++i)
      v(i) = x[static_cast<std::size_t>(i)] * f.scale;
    noted(key);
  }
  template <std::size_t N>
  void field(const char* key, std::array<double, N>& v, const Field& f) {
    if (!present(key, f))
      return;
    const std::vector<double> x = s_.numbers(key, N);
    for (std::size_t i = 0; i < N; ++i)
      v[i] = x[i] * f.scale;
    noted(key);
  }

  template <class E>
  void choice(const char* key, E& v, std::initializer_list<std::pair<const char*, E>> names,
              const Field& f) {
    if (!present(key, f))
      return;
    std::vector<const char*> list;
    for (const auto& [name, value] : names)
      list.push_back(name);
    const std::string got = s_.choice(key, list);
    for (const auto& [name, value] : names)
      if (got == name)
        v = value;
    noted(key);
  }

  template <class T>
  void section(const char* key, T& v, const Field& f = {}) {
    if (!present(key, f))
      return;
    const YamlSection sub = s_.section(key, keys_of<T>());
    noted(key);
    ConfigReader r(sub, origin_);
    serialize(r, v);
  }
  template <class T>
  void section(const char* key, std::optional<T>& v, const Field& f = {}) {
    if (!present(key, f))
      return;
    v.emplace();
    section(key, *v, f);
  }
  /// A mapping whose fields `declare(archive)` visits (a generic lambda):
  /// for a file section that is not a struct of its own.
  template <class Fn>
  void group(const char* key, Fn&& declare, const Field& f = {}) {
    if (!present(key, f))
      return;
    ConfigKeyCollector keys;
    declare(keys);
    const YamlSection sub = s_.section(key, keys.keys);
    noted(key);
    ConfigReader r(sub, origin_);
    declare(r);
  }
  template <class T>
  void sections(const char* key, std::vector<T>& v, const Field& f = {}) {
    if (!present(key, f))
      return;
    const std::vector<YamlSection> items = s_.sections(key, keys_of<T>(), f.min_items);
    noted(key);
    v.clear();
    for (const YamlSection& item : items) {
      origin_.lines[item.path()] = item.own_line();
      T value{};
      ConfigReader r(item, origin_);
      serialize(r, value);
      v.push_back(std::move(value));
    }
  }
  /// Another file: `path` is set to where it is (relative to this file's
  /// folder) and `value` read from it with `nested.read`, with an origin of
  /// its own. A file that cannot be read at all is an error at this key; a
  /// bad file is an error in that file, at its own line and key.
  template <class T>
  void file(const char* key, std::filesystem::path& path, T& value, const NestedFile<T>& nested,
            const Field& f) {
    field(key, path, f);
    if (path.empty())
      return;
    auto child = std::make_shared<ConfigOrigin>();
    try {
      value = nested.read(path, *child);
    } catch (const ConfigFileError& e) {
      if (e.line() != 0 || !e.key().empty())
        throw;
      s_.fail(key, e.what());
    }
    origin_.files[s_.child(key)] = std::move(child);
  }

  /// Rules are the validator's.
  template <class Fn>
  void rule(const char*, Fn&&) {}
  /// Whether the file gives `key` (for a rule that refuses a key given in vain).
  bool given(const char* key) const { return s_.has(key); }

 private:
  /// Whether `key` is given; checks a pair of alternatives (Field::either).
  bool present(const char* key, const Field& f);
  std::vector<double> numbers(const char* key, const Field& f);
  void noted(const char* key) { origin_.lines[s_.child(key)] = s_.line(key); }

  const YamlSection& s_;
  ConfigOrigin& origin_;
  std::vector<const char*> visited_;
};

}  // namespace lauv::model
