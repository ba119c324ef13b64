#include "lauv/model/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

namespace lauv::model {
namespace {

std::string format_error(const std::string& file, int line, const std::string& key,
                         const std::string& problem) {
  std::string out = file;
  if (line > 0)
    out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty())
    out += key + ": ";
  return out + problem;
}

// yaml-cpp 0.7 (Debian 12's) loops for ever, allocating as it goes, in
// YAML::LoadAll on some malformed input, a file of only "," for one
// (jbeder/yaml-cpp#1040; fixed upstream by #1319, after 0.8): its parser
// reports a null document without consuming the token it stopped at, and
// LoadAll asks again. So the documents are counted here with yaml-cpp's own
// parser, stopping at a document that is a lone null (as upstream's fix
// does), and the first one is loaded with YAML::Load, which reads one.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override {
    lone_null = events == 0;
    seen(m);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { seen(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    seen(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    seen(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    seen(m);
  }
  void OnMapEnd() override {}

  int events = 0;
  bool lone_null = false;
  YAML::Mark first = YAML::Mark::null_mark();

 private:
  void seen(const YAML::Mark& m) {
    if (events++ == 0)
      first = m;
    else
      lone_null = false;
  }
};

struct DocumentCount {
  int count = 0;  // 0, 1, or 2 for "more than one"
  YAML::Mark second_at = YAML::Mark::null_mark();
};

DocumentCount count_documents(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCount d;
  while (d.count < 2) {
    DocumentCounter c;
    if (!parser.HandleNextDocument(c))
      break;
    ++d.count;
    if (d.count == 2)
      d.second_at = c.first;
    if (c.lone_null)
      break;  // asked again, yaml-cpp 0.7 could return this document for ever
  }
  return d;
}

int line_of(const YAML::Node& node) {
  return node.Mark().is_null() ? 0 : node.Mark().line + 1;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "an undefined value";
  }
}

bool is_plain_or_tagged(const YAML::Node& node, const char* type_tag) {
  const std::string& tag = node.Tag();
  return tag == "?" || tag == type_tag;
}

template <class Items>
std::string list(const Items& items) {
  std::string out;
  for (const char* c : items) {
    out += out.empty() ? "" : ", ";
    out += c;
  }
  return out;
}

}  // namespace

ConfigFileError::ConfigFileError(std::string file, int line, std::string key, std::string problem)
    : std::runtime_error(format_error(file, line, key, problem)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

std::string read_config_file(const std::filesystem::path& path, const std::string& what) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const std::string why =
        ec ? ec.message()
           : (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
    throw ConfigFileError(name, 0, "", "cannot read the " + what + ": " + why);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open())
    throw ConfigFileError(name, 0, "", "cannot read the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw ConfigFileError(name, 0, "", "cannot read the " + what);
  return text.str();
}

struct YamlSection::File {
  std::string source;
  std::map<std::string, int> lines;  // dotted key -> 1-based line of its value
};

YamlSection::KeyList YamlSection::key_list(Keys required, Keys optional) {
  KeyList keys;
  for (const char* k : required)
    keys.push_back({k, true});
  for (const char* k : optional)
    keys.push_back({k, false});
  return keys;
}

YamlSection YamlSection::parse(std::string_view text, const std::string& source, Keys required,
                               Keys optional) {
  return parse(text, source, key_list(required, optional));
}

YamlSection YamlSection::parse(std::string_view text, const std::string& source,
                               const KeyList& keys) {
  auto file = std::make_shared<File>();
  file->source = source;
  YAML::Node root;
  DocumentCount docs;
  try {
    const std::string copy(text);
    docs = count_documents(copy);
    if (docs.count == 1)
      root = YAML::Load(copy);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const std::string column =
        e.mark.is_null() ? "" : " (column " + std::to_string(e.mark.column + 1) + ")";
    throw ConfigFileError(source, line, "", "malformed YAML: " + e.msg + column);
  }
  if (docs.count == 0) {
    std::vector<const char*> required;
    for (const KeySpec& k : keys)
      if (k.required)
        required.push_back(k.key);
    throw ConfigFileError(source, 0, "",
                          "the file is empty; expected a mapping of keys (" + list(required) + ")");
  }
  if (docs.count > 1) {
    throw ConfigFileError(source, docs.second_at.is_null() ? 0 : docs.second_at.line + 1, "",
                          "expected one YAML document, got more");
  }
  return YamlSection(std::move(file), root, "", 1, keys);
}

YamlSection::YamlSection(std::shared_ptr<File> file, const YAML::Node& node, std::string path,
                         int line, const KeyList& keys)
    : file_(std::move(file)), path_(std::move(path)), line_(line) {
  // Required keys first, as the error that lists them has always shown them.
  for (const KeySpec& k : keys)
    if (k.required)
      entries_.push_back(Entry{k.key, YAML::Node(), 0, false, true});
  for (const KeySpec& k : keys)
    if (!k.required)
      entries_.push_back(Entry{k.key, YAML::Node(), 0, false, false});
  auto all_keys = [&] {
    std::string out;
    for (const Entry& e : entries_) {
      out += out.empty() ? "" : ", ";
      out += e.key;
    }
    return out;
  };
  const std::string where = path_.empty() ? std::string("the top level") : path_;
  if (!node.IsMap()) {
    throw ConfigFileError(file_->source, line_, path_,
                          "expected a mapping of keys (" + all_keys() + "), got " + describe(node));
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node k = it->first;  // a copy: it-> returns a temporary proxy
    const int key_line = line_of(k);
    if (!k.IsScalar()) {
      throw ConfigFileError(file_->source, key_line, path_,
                            "keys must be plain names, got " + describe(k));
    }
    const std::string name = k.Scalar();
    auto* e = const_cast<Entry*>(find(name));
    if (e == nullptr) {
      throw ConfigFileError(
          file_->source, key_line, child(name.c_str()),
          "unknown key (a typo?); the keys allowed in " + where + " are " + all_keys());
    }
    if (e->present) {
      throw ConfigFileError(file_->source, key_line, child(name.c_str()),
                            "duplicate key (first given on line " + std::to_string(e->line) + ")");
    }
    e->value = YAML::Node(it->second);
    e->line = key_line;
    e->present = true;
  }
}

const std::string& YamlSection::source() const {
  return file_->source;
}

std::string YamlSection::child(const char* key) const {
  return path_.empty() ? std::string(key) : path_ + "." + key;
}

void YamlSection::fail(const char* key, const std::string& problem) const {
  throw ConfigFileError(file_->source, line(key), child(key), problem);
}

int YamlSection::line(const char* key) const {
  const Entry* e = find(key);
  return e && e->present ? e->line : line_;
}

int YamlSection::line_of_path(const std::string& dotted) const {
  const auto it = file_->lines.find(dotted);
  return it == file_->lines.end() ? 0 : it->second;
}

const YamlSection::Entry* YamlSection::find(std::string_view name) const {
  for (const Entry& e : entries_) {
    if (name == e.key)
      return &e;
  }
  return nullptr;
}

const YamlSection::Entry& YamlSection::get(const char* key) const {
  const Entry* e = find(key);
  if (e == nullptr) {
    throw std::logic_error("YamlSection: key '" + child(key) + "' is not in the schema");
  }
  if (!e->present) {
    throw ConfigFileError(file_->source, line_, child(key),
                          "missing key" + (path_.empty() ? std::string() : " in " + path_));
  }
  file_->lines[child(key)] = e->line;
  return *e;
}

bool YamlSection::has(const char* key) const {
  const Entry* e = find(key);
  if (e == nullptr) {
    throw std::logic_error("YamlSection: key '" + child(key) + "' is not in the schema");
  }
  return e->present;
}

double YamlSection::parse_number(const YAML::Node& node, const std::string& path, int line,
                                 bool allow_infinity) const {
  const std::string& src = file_->source;
  if (!node.IsScalar()) {
    throw ConfigFileError(src, line, path, "expected a number, got " + describe(node));
  }
  const std::string& text = node.Scalar();
  const std::string& tag = node.Tag();
  if (tag == "!" || tag == "tag:yaml.org,2002:str") {
    throw ConfigFileError(src, line, path,
                          "expected a number, got the string '" + text + "' (remove the quotes)");
  }
  if (tag != "?" && tag != "tag:yaml.org,2002:float" && tag != "tag:yaml.org,2002:int") {
    throw ConfigFileError(src, line, path, "expected a number, got a value tagged " + tag);
  }
  // YAML's spellings of the non-finite floats.
  for (const char* s : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"}) {
    if (text == s) {
      if (allow_infinity)
        return std::numeric_limits<double>::infinity();
      throw ConfigFileError(src, line, path, "expected a finite number, got '" + text + "'");
    }
  }
  for (const char* s : {".nan", ".NaN", ".NAN", "-.inf", "-.Inf", "-.INF"}) {
    if (text == s) {
      throw ConfigFileError(src, line, path, "expected a finite number, got '" + text + "'");
    }
  }
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+')
    digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {
    throw ConfigFileError(src, line, path,
                          "expected a finite number, got '" + text + "' (out of range)");
  }
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
    throw ConfigFileError(src, line, path, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(value)) {
    throw ConfigFileError(src, line, path, "expected a finite number, got '" + text + "'");
  }
  return value;
}

double YamlSection::number(const char* key) const {
  const Entry& e = get(key);
  return parse_number(e.value, child(key), e.line, false);
}

double YamlSection::number_or(const char* key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlSection::number_or_infinity(const char* key, double fallback) const {
  if (!has(key))
    return fallback;
  const Entry& e = get(key);
  return parse_number(e.value, child(key), e.line, true);
}

std::int64_t YamlSection::integer(const char* key) const {
  const Entry& e = get(key);
  const double v = parse_number(e.value, child(key), e.line, false);
  if (v != std::floor(v) || std::abs(v) > 9.0e15) {
    fail(key, "expected a whole number, got '" + e.value.Scalar() + "'");
  }
  return static_cast<std::int64_t>(v);
}

std::int64_t YamlSection::integer_or(const char* key, std::int64_t fallback) const {
  return has(key) ? integer(key) : fallback;
}

bool YamlSection::boolean(const char* key) const {
  const Entry& e = get(key);
  if (e.value.IsScalar() && is_plain_or_tagged(e.value, "tag:yaml.org,2002:bool")) {
    const std::string& t = e.value.Scalar();
    if (t == "true" || t == "True" || t == "TRUE")
      return true;
    if (t == "false" || t == "False" || t == "FALSE")
      return false;
  }
  fail(key, "expected true or false, got " + describe(e.value));
}

bool YamlSection::boolean_or(const char* key, bool fallback) const {
  return has(key) ? boolean(key) : fallback;
}

std::string YamlSection::text(const char* key) const {
  const Entry& e = get(key);
  if (!e.value.IsScalar())
    fail(key, "expected a text value, got " + describe(e.value));
  return e.value.Scalar();
}

std::string YamlSection::text_or(const char* key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::vector<std::string> YamlSection::texts(const char* key) const {
  const Entry& e = get(key);
  if (!e.value.IsSequence())
    fail(key, "expected a sequence of text values, got " + describe(e.value));
  std::vector<std::string> out;
  for (const YAML::Node& item : e.value) {
    if (!item.IsScalar())
      fail(key, "expected a sequence of text values, got an item that is " + describe(item));
    out.push_back(item.Scalar());
  }
  return out;
}

std::string YamlSection::choice(const char* key, std::initializer_list<const char*> choices) const {
  return choice(key, std::vector<const char*>(choices));
}

std::string YamlSection::choice(const char* key, const std::vector<const char*>& choices) const {
  const std::string value = text(key);
  for (const char* c : choices) {
    if (value == c)
      return value;
  }
  fail(key, "expected one of " + list(choices) + ", got '" + value + "'");
}

std::string YamlSection::choice_or(const char* key, std::initializer_list<const char*> choices,
                                   const std::string& fallback) const {
  return has(key) ? choice(key, choices) : fallback;
}

std::vector<double> YamlSection::numbers(const char* key, std::size_t size) const {
  const Entry& e = get(key);
  if (!e.value.IsSequence() || e.value.size() != size) {
    const std::string got = e.value.IsSequence() ? "a sequence of " + std::to_string(e.value.size())
                                                 : describe(e.value);
    fail(key, "expected a sequence of " + std::to_string(size) + " numbers, got " + got);
  }
  std::vector<double> out(size);
  for (std::size_t i = 0; i < size; ++i) {
    const YAML::Node item = e.value[i];
    const int item_line = line_of(item) > 0 ? line_of(item) : e.line;
    out[i] = parse_number(item, child(key) + "[" + std::to_string(i) + "]", item_line, false);
  }
  return out;
}

std::vector<double> YamlSection::number_list(const char* key) const {
  const Entry& e = get(key);
  if (!e.value.IsSequence())
    fail(key, "expected a sequence of numbers, got " + describe(e.value));
  return numbers(key, e.value.size());
}

Vector3 YamlSection::vector3(const char* key) const {
  const std::vector<double> v = numbers(key, 3);
  return {v[0], v[1], v[2]};
}

YamlSection YamlSection::section(const char* key, Keys required, Keys optional) const {
  return section(key, key_list(required, optional));
}

YamlSection YamlSection::section(const char* key, const KeyList& keys) const {
  const Entry& e = get(key);
  return YamlSection(file_, e.value, child(key), e.line, keys);
}

std::size_t YamlSection::sequence_size(const char* key) const {
  const Entry& e = get(key);
  if (!e.value.IsSequence())
    fail(key, "expected a sequence, got " + describe(e.value));
  return e.value.size();
}

std::vector<YamlSection> YamlSection::sections(const char* key, Keys required, Keys optional,
                                               std::size_t min_items) const {
  return sections(key, key_list(required, optional), min_items);
}

std::vector<YamlSection> YamlSection::sections(const char* key, const KeyList& keys,
                                               std::size_t min_items) const {
  const Entry& e = get(key);
  if (!e.value.IsSequence())
    fail(key, "expected a sequence (- items), got " + describe(e.value));
  if (e.value.size() < min_items) {
    fail(key, "expected at least " + std::to_string(min_items) + " item(s), got " +
                  std::to_string(e.value.size()));
  }
  std::vector<YamlSection> out;
  for (std::size_t i = 0; i < e.value.size(); ++i) {
    const YAML::Node item = e.value[i];
    const int item_line = line_of(item) > 0 ? line_of(item) : e.line;
    out.push_back(
        YamlSection(file_, item, child(key) + "[" + std::to_string(i) + "]", item_line, keys));
  }
  return out;
}

}  // namespace lauv::model
