// Strict reading of the project's YAML files (vehicle files, the daemon
// configuration, scenarios). Each mapping is read as a Section whose exact set
// of keys is known: an unknown key (a typo), a missing or duplicate key, a
// wrong type or a non-finite number is a ConfigFileError naming the file, the
// line and the dotted key, so a user can fix the file without reading code.
// Every key's line is remembered, so a check made after parsing (a mass
// matrix that is not positive definite) can still point at the line to fix.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lauv/model/types.hpp"

namespace lauv::model {

/// An error in a file a user writes: "file:line: key: problem".
class ConfigFileError : public std::runtime_error {
 public:
  ConfigFileError(std::string file, int line, std::string key, std::string problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }               // 1-based; 0 when not known
  const std::string& key() const { return key_; }  // dotted path, e.g. "loop.priority"
  const std::string& problem() const { return problem_; }
  /// The value came from a command-line option (key() names it), not a file:
  /// a usage error, not a configuration error.
  bool from_command_line() const { return file_ == kCommandLine; }
  static constexpr const char* kCommandLine = "command line";

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string problem_;
};

/// The contents of `path`; a ConfigFileError ("cannot read the <what>: why") if
/// it is missing, not a regular file or unreadable.
std::string read_config_file(const std::filesystem::path& path, const std::string& what);

/// One YAML mapping with a known set of keys.
class YamlSection {
 public:
  using Keys = std::initializer_list<const char*>;
  /// A key of a section whose keys are listed at run time (the field
  /// declarations of config_archive.hpp).
  struct KeySpec {
    const char* key;
    bool required;
  };
  using KeyList = std::vector<KeySpec>;

  /// The root mapping of `text`, which must be exactly one YAML document.
  /// `source` names the file in errors. Malformed YAML is a ConfigFileError
  /// with the parser's line and column.
  static YamlSection parse(std::string_view text, const std::string& source, Keys required,
                           Keys optional = {});
  static YamlSection parse(std::string_view text, const std::string& source, const KeyList& keys);

  bool has(const char* key) const;
  /// Reading a key marks it used; a missing required key is an error.
  double number(const char* key) const;
  double number_or(const char* key, double fallback) const;
  /// A number that may also be written .inf (e.g. "no seabed").
  double number_or_infinity(const char* key, double fallback) const;
  std::int64_t integer(const char* key) const;
  std::int64_t integer_or(const char* key, std::int64_t fallback) const;
  bool boolean(const char* key) const;
  bool boolean_or(const char* key, bool fallback) const;
  std::string text(const char* key) const;
  std::string text_or(const char* key, const std::string& fallback) const;
  /// A sequence of text values ([a, b] or - items).
  std::vector<std::string> texts(const char* key) const;
  /// One of `choices`; anything else is an error that lists them.
  std::string choice(const char* key, std::initializer_list<const char*> choices) const;
  std::string choice_or(const char* key, std::initializer_list<const char*> choices,
                        const std::string& fallback) const;
  std::string choice(const char* key, const std::vector<const char*>& choices) const;
  /// A sequence of exactly `size` finite numbers.
  std::vector<double> numbers(const char* key, std::size_t size) const;
  /// A sequence of any length of finite numbers.
  std::vector<double> number_list(const char* key) const;
  Vector3 vector3(const char* key) const;
  YamlSection section(const char* key, Keys required, Keys optional = {}) const;
  YamlSection section(const char* key, const KeyList& keys) const;
  /// A sequence of mappings (at least `min_items`).
  std::vector<YamlSection> sections(const char* key, Keys required, Keys optional = {},
                                    std::size_t min_items = 1) const;
  std::vector<YamlSection> sections(const char* key, const KeyList& keys,
                                    std::size_t min_items) const;
  /// Number of items of the sequence at `key` (an error if it is not one).
  std::size_t sequence_size(const char* key) const;

  /// Line of `key` (of this section itself when not present).
  int line(const char* key) const;
  /// Line of this section (of its key, or of the item of a sequence).
  int own_line() const { return line_; }
  const std::string& path() const { return path_; }
  const std::string& source() const;
  /// Dotted path of a child key.
  std::string child(const char* key) const;
  /// Throws a ConfigFileError at `key`'s line.
  [[noreturn]] void fail(const char* key, const std::string& problem) const;
  /// Line remembered for any dotted key read so far in this file (0 if none):
  /// for checks made after parsing.
  int line_of_path(const std::string& dotted) const;

 private:
  struct File;
  struct Entry {
    const char* key;
    YAML::Node value;
    int line;
    bool present;
    bool required;
  };
  YamlSection(std::shared_ptr<File> file, const YAML::Node& node, std::string path, int line,
              const KeyList& keys);
  static KeyList key_list(Keys required, Keys optional);
  const Entry* find(std::string_view name) const;
  const Entry& get(const char* key) const;  // required presence
  double parse_number(const YAML::Node& node, const std::string& path, int line,
                      bool allow_infinity) const;

  std::shared_ptr<File> file_;
  std::string path_;
  int line_;
  std::vector<Entry> entries_;
};

}  // namespace lauv::model
