// SPDX-License-Identifier: BSD-3-Clause
#include "glidetrack/io/config_reader.h"

#include "glidetrack/io/decimal.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "glidetrack/io/input_files.h"
#include "glidetrack/io/spelling.h"
#include "glidetrack/util/format.h"

namespace glidetrack {

namespace {

std::string compose_message(const std::string& file, int line, const std::string& key_path,
                            const std::string& what) {
  std::string m = file;
  if (line > 0) m += ":" + std::to_string(line);
  m += ": ";
  m += key_path.empty() ? std::string("(top level)") : key_path;
  m += ": " + what;
  return m;
}

std::string join_key(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string join_words(const std::vector<std::string>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) s += ", ";
    s += words[i];
  }
  return s;
}

bool is_yaml_non_finite(const std::string& s) {
  static const std::set<std::string> forms = {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF",
                                              "+.inf", "+.Inf", "+.INF", "-.inf", "-.Inf", "-.INF"};
  if (forms.count(s)) return true;
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  return lower == "nan" || lower == "inf" || lower == "infinity";
}


// [-+]? digits
bool is_decimal_integer(const std::string& s) {
  std::size_t i = s.size() > 0 && (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

}  // namespace

bool is_decimal_number(const std::string& s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  auto digits = [&]() {
    const std::size_t from = i;
    while (i < n && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i - from;
  };
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t whole = digits();
  std::size_t fraction = 0;
  if (i < n && s[i] == '.') {
    ++i;
    fraction = digits();
  }
  if (whole == 0 && fraction == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == n;
}

ConfigError::ConfigError(std::string file, int line, std::string key_path, std::string what)
    : std::runtime_error(compose_message(file, line, key_path, what)),
      file_(std::move(file)),
      line_(line),
      key_path_(std::move(key_path)),
      expectation_(std::move(what)) {}

ConfigError::ConfigError(std::string message, std::string file, int line, std::string key_path, std::string what)
    : std::runtime_error(message),
      file_(std::move(file)),
      line_(line),
      key_path_(std::move(key_path)),
      expectation_(std::move(what)) {}

struct ConfigNode::Impl {
  explicit Impl(const YAML::Node& n) : node(n) {}  // copy-construct: Node assignment rebinds trees
  YAML::Node node;
  std::shared_ptr<const std::string> file;
  std::string path;
  int line = 0;

  // Map bookkeeping: keys in file order with their lines, keys read, keys asked about.
  bool keys_indexed = false;
  std::vector<std::pair<std::string, int>> key_lines;
  std::set<std::string> used;
  std::vector<std::string> known;  // in the order readers asked for them
  bool schema_declared = false;    // allow_keys() was called: `known` is the full key set
  std::map<std::string, std::shared_ptr<Impl>> children;

  // Sequence bookkeeping.
  bool elements_read = false;
  std::vector<std::shared_ptr<Impl>> element_impls;

  [[noreturn]] void fail(const std::string& what) const { throw ConfigError(*file, line, path, what); }
  [[noreturn]] void fail_at(int at_line, const std::string& at_path, const std::string& what) const {
    throw ConfigError(*file, at_line, at_path, what);
  }

  void note_known(const std::string& key) {
    for (const auto& k : known)
      if (k == key) return;
    known.push_back(key);
  }

  // Indexes the keys of a map once, rejecting non-scalar and duplicate keys.
  void index_keys() {
    if (keys_indexed) return;
    keys_indexed = true;
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const int key_line = it->first.Mark().line >= 0 ? it->first.Mark().line + 1 : line;
      if (!it->first.IsScalar())
        fail_at(key_line, path, "expected plain text keys, got a key that is a map or sequence");
      const std::string key = it->first.Scalar();
      if (!seen.insert(key).second)
        fail_at(key_line, join_key(path, key), "expected each key once, got a duplicate of '" + key + "'");
      key_lines.emplace_back(key, key_line);
    }
  }

  std::shared_ptr<Impl> child(const std::string& key) {
    index_keys();
    if (auto found = children.find(key); found != children.end()) return found->second;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.Scalar() != key) continue;
      auto c = std::make_shared<Impl>(it->second);
      c->file = file;
      c->path = join_key(path, key);
      c->line = it->first.Mark().line >= 0 ? it->first.Mark().line + 1 : line;
      children.emplace(key, c);
      return c;
    }
    return nullptr;
  }
};

ConfigNode::ConfigNode(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
ConfigNode::ConfigNode(const ConfigNode&) = default;
ConfigNode& ConfigNode::operator=(const ConfigNode&) = default;
ConfigNode::~ConfigNode() = default;

std::string read_input_file(const std::string& path, std::size_t max_bytes, const char* what) {
  std::string text, got;
  switch (read_regular_file(path, max_bytes, text, got)) {
    case InputRead::kOk: return text;
    case InputRead::kTooLarge:
      throw ConfigError(path, 0, "",
                        std::string("expected ") + what + " of at most " + std::to_string(max_bytes) +
                            " bytes (docs/reliability.md, \"Limits\"), got a larger file");
    case InputRead::kRefused: break;
  }
  throw ConfigError(path, 0, "", std::string("expected ") + what + ", got " + got);
}

ConfigNode ConfigNode::load_file(const std::string& path) {
  const std::string text = read_input_file(path, kMaxConfigFileBytes, "a readable YAML file");
  record_input_file(path, text);
  return parse(text, path);
}

namespace {

// Counts the nodes of a parsed document, an alias counted once per use, and stops at the
// limit: a document of nested aliases ("billion laughs") would otherwise expand without end.
// Iterative, so deep nesting cannot exhaust the stack.
bool within_node_limit(const YAML::Node& root, std::size_t limit) {
  std::vector<YAML::Node> stack{root};
  std::size_t count = 0;
  while (!stack.empty()) {
    const YAML::Node n = stack.back();
    stack.pop_back();
    if (++count > limit) return false;
    if (n.IsSequence()) {
      for (auto it = n.begin(); it != n.end(); ++it) stack.push_back(*it);
    } else if (n.IsMap()) {
      for (auto it = n.begin(); it != n.end(); ++it) {
        stack.push_back(it->first);
        stack.push_back(it->second);
      }
    }
    if (stack.size() > limit) return false;
  }
  return true;
}

}  // namespace

namespace {

// Counts the nodes of the first document from the parser's events, before any tree is built
// (a tree costs several hundred bytes per node), and stops at the limit.
class NodeCounter final : public YAML::EventHandler {
 public:
  struct TooMany {};
  explicit NodeCounter(std::size_t limit) : limit_(limit) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { add(); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { add(); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override { add(); }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    add();
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { add(); }
  void OnMapEnd() override {}

 private:
  void add() {
    if (++count_ > limit_) throw TooMany{};
  }
  std::size_t limit_;
  std::size_t count_ = 0;
};

// Stops at the start of a document: the handler of the document after the first.
class SecondDocument final : public YAML::EventHandler {
 public:
  struct Found {
    int line;
  };
  void OnDocumentStart(const YAML::Mark& mark) override { throw Found{mark.line >= 0 ? mark.line + 1 : 0}; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

ConfigNode ConfigNode::parse(const std::string& text, const std::string& name) {
  const std::string too_many = "expected at most " + std::to_string(kMaxConfigNodes) +
                               " YAML nodes (keys, values and collections, an alias counted at each use; "
                               "docs/reliability.md, \"Limits\"), got more";
  std::shared_ptr<Impl> impl;
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      NodeCounter counter(kMaxConfigNodes);
      parser.HandleNextDocument(counter);
      // Only the first document would be read: a second one (after ---) is refused at its
      // start, before its text is parsed, so it cannot be silently ignored.
      SecondDocument second;
      parser.HandleNextDocument(second);
    }
    impl = std::make_shared<Impl>(YAML::Load(text));
  } catch (const NodeCounter::TooMany&) {
    throw ConfigError(name, 0, "", too_many);
  } catch (const SecondDocument::Found& f) {
    throw ConfigError(name, f.line, "",
                      "expected one YAML document, got a second one starting here (remove the '---' and what follows, "
                      "or put it in a file of its own)");
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
    throw ConfigError(name, line, "", "expected valid YAML, got a syntax error: " + e.msg);
  }
  // Aliases share one node in the tree, but every use is read: count them as the reader will.
  if (!within_node_limit(impl->node, kMaxConfigNodes)) throw ConfigError(name, 0, "", too_many);
  const YAML::Node& root = impl->node;
  impl->file = std::make_shared<const std::string>(name);
  impl->line = root.Mark().line >= 0 ? root.Mark().line + 1 : 1;
  ConfigNode n(impl);
  if (!n.is_map()) n.fail("expected a map of keys, got " + n.describe());
  return n;
}

const std::string& ConfigNode::file() const { return *impl_->file; }
const std::string& ConfigNode::path() const { return impl_->path; }
int ConfigNode::line() const { return impl_->line; }

std::string ConfigNode::directory() const {
  const std::filesystem::path p(*impl_->file);
  const std::filesystem::path dir = p.parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

std::string ConfigNode::resolve_path(const std::string& relative) const {
  const std::filesystem::path r(relative);
  if (r.is_absolute()) return relative;
  return (std::filesystem::path(directory()) / r).lexically_normal().string();
}

bool ConfigNode::is_map() const { return impl_->node.IsMap(); }
bool ConfigNode::is_sequence() const { return impl_->node.IsSequence(); }
bool ConfigNode::is_scalar() const { return impl_->node.IsScalar(); }
bool ConfigNode::is_null() const { return impl_->node.IsNull(); }

std::string ConfigNode::describe() const {
  const YAML::Node& n = impl_->node;
  if (n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a sequence of " + std::to_string(n.size());
  if (n.IsScalar()) {
    if (n.Tag() == "!") return "the quoted text '" + n.Scalar() + "'";
    return "'" + n.Scalar() + "'";
  }
  return "an undefined value";
}

bool ConfigNode::has(const std::string& key) const {
  if (!is_map()) return false;
  impl_->note_known(key);
  return impl_->child(key) != nullptr;
}

ConfigNode ConfigNode::required_child(const std::string& key, const char* expectation) const {
  if (!is_map()) fail("expected a map with the key '" + key + "', got " + describe());
  impl_->note_known(key);
  auto c = impl_->child(key);
  if (!c) {
    const std::string what = std::string("expected ") + expectation + " (required key), got no such key";
    // Once the reader has declared every key of this map, a key outside that set one or two
    // edits away is most likely this key misspelt.
    for (const auto& [other, other_line] : impl_->key_lines) {
      if (!impl_->schema_declared) break;
      bool is_known = false;
      for (const auto& k : impl_->known) is_known = is_known || k == other;
      if (!is_known && edit_distance(other, key) <= 2)
        impl_->fail_at(other_line, join_key(impl_->path, key),
                       what + " (is the key '" + other + "' on this line misspelt?)");
    }
    impl_->fail_at(impl_->line, join_key(impl_->path, key), what);
  }
  impl_->used.insert(key);
  return ConfigNode(c);
}

void ConfigNode::allow_keys(const std::vector<std::string>& keys) const {
  if (!is_map()) fail("expected a map, got " + describe());
  impl_->index_keys();
  for (const auto& k : keys) impl_->note_known(k);
  impl_->schema_declared = true;
}

ConfigNode ConfigNode::at(const std::string& key) const { return required_child(key, "a value"); }
ConfigNode ConfigNode::at(const std::string& key, const std::string& expectation) const {
  return required_child(key, expectation.c_str());
}

std::vector<ConfigNode> ConfigNode::elements() const {
  if (!is_sequence()) fail("expected a sequence, got " + describe());
  if (!impl_->elements_read) {
    impl_->elements_read = true;
    std::size_t i = 0;
    for (auto it = impl_->node.begin(); it != impl_->node.end(); ++it, ++i) {
      auto c = std::make_shared<Impl>(static_cast<const YAML::Node&>(*it));
      c->file = impl_->file;
      c->path = impl_->path + "[" + std::to_string(i) + "]";
      c->line = it->Mark().line >= 0 ? it->Mark().line + 1 : impl_->line;
      impl_->element_impls.push_back(c);
    }
  }
  std::vector<ConfigNode> out;
  out.reserve(impl_->element_impls.size());
  for (const auto& c : impl_->element_impls) out.push_back(ConfigNode(c));
  return out;
}

std::vector<std::string> ConfigNode::keys() const {
  if (!is_map()) fail("expected a map, got " + describe());
  impl_->index_keys();
  std::vector<std::string> out;
  for (const auto& [key, key_line] : impl_->key_lines) {
    (void)key_line;
    impl_->note_known(key);
    impl_->used.insert(key);
    impl_->child(key);
    out.push_back(key);
  }
  return out;
}

double ConfigNode::as_double() const {
  const YAML::Node& n = impl_->node;
  if (!n.IsScalar() || n.Tag() == "!") fail("expected a number, got " + describe());
  const std::string& s = n.Scalar();
  if (is_yaml_non_finite(s)) fail("expected a finite number, got '" + s + "'");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) fail("expected a number, got '" + s + "'");
  // strtod also reads hexadecimal ("0xA", "0x1p3"); a config number is decimal only.
  if (!is_decimal_number(s)) fail("expected a decimal number, got '" + s + "'");
  if (!std::isfinite(v) || (errno == ERANGE && std::abs(v) > 1.0))
    fail("expected a finite number, got '" + s + "'");
  return v;
}

long ConfigNode::as_int() const {
  const YAML::Node& n = impl_->node;
  if (!n.IsScalar() || n.Tag() == "!") fail("expected an integer, got " + describe());
  const std::string& s = n.Scalar();
  if (!is_decimal_integer(s)) fail("expected an integer, got '" + s + "'");
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size()) fail("expected an integer, got '" + s + "'");
  if (errno == ERANGE) fail("expected an integer that fits in a long, got '" + s + "'");
  return v;
}

bool ConfigNode::as_bool() const {
  const YAML::Node& n = impl_->node;
  if (n.IsScalar() && n.Tag() != "!") {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail("expected true or false, got " + describe());
}

std::string ConfigNode::as_string() const {
  const YAML::Node& n = impl_->node;
  if (!n.IsScalar()) fail("expected text, got " + describe());
  return n.Scalar();
}

double ConfigNode::get_double(const std::string& key) const {
  return required_child(key, "a number").as_double();
}

double ConfigNode::get_double(const std::string& key, double lo, double hi) const {
  const ConfigNode c = required_child(key, "a number");
  const double v = c.as_double();
  if (!(v >= lo && v <= hi))
    c.fail("expected a number in [" + shortest_decimal(lo) + ", " + shortest_decimal(hi) + "], got " + c.describe());
  return v;
}

double ConfigNode::get_positive(const std::string& key) const {
  const ConfigNode c = required_child(key, "a positive number");
  const double v = c.as_double();
  if (!(v > 0.0)) c.fail("expected a positive number, got " + c.describe());
  return v;
}

double ConfigNode::get_non_negative(const std::string& key) const {
  const ConfigNode c = required_child(key, "a number >= 0");
  const double v = c.as_double();
  if (!(v >= 0.0)) c.fail("expected a number >= 0, got " + c.describe());
  return v;
}

long ConfigNode::get_int(const std::string& key) const { return required_child(key, "an integer").as_int(); }

long ConfigNode::get_int(const std::string& key, long lo, long hi) const {
  const std::string expectation = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const ConfigNode c = required_child(key, expectation.c_str());
  const YAML::Node& n = c.impl_->node;
  // Range-checked on the long (an out-of-range text is reported as such, never truncated).
  if (n.IsScalar() && n.Tag() != "!" && is_decimal_integer(n.Scalar())) {
    errno = 0;
    const long v = std::strtol(n.Scalar().c_str(), nullptr, 10);
    if (errno != ERANGE && v >= lo && v <= hi) return v;
    c.fail("expected " + expectation + ", got " + c.describe());
  }
  c.fail("expected " + expectation + ", got " + c.describe());
}

long ConfigNode::get_int_or(const std::string& key, long fallback, long lo, long hi) const {
  return has(key) ? get_int(key, lo, hi) : fallback;
}

std::string ConfigNode::get_file(const std::string& key) const {
  const ConfigNode c = required_child(key, "the path of a readable file");
  const std::string written = c.as_string();
  if (written.empty()) c.fail("expected the path of a readable file, got an empty path");
  const std::string resolved = resolve_path(written);
  const std::string shown = resolved == written ? std::string() : " (" + resolved + ")";
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(resolved, ec);
  if (!std::filesystem::exists(st))
    c.fail("expected the path of a readable file, got '" + written + "'" + shown + ", which does not exist");
  if (std::filesystem::is_directory(st))
    c.fail("expected the path of a readable file, got '" + written + "'" + shown + ", which is a directory");
  if (!std::filesystem::is_regular_file(st))
    c.fail("expected the path of a readable file, got '" + written + "'" + shown +
           ", which is not a regular file (a device or a pipe)");
  if (!std::ifstream(resolved, std::ios::binary))
    c.fail("expected the path of a readable file, got '" + written + "'" + shown + ", which cannot be opened");
  return resolved;
}

bool ConfigNode::get_bool(const std::string& key) const {
  return required_child(key, "true or false").as_bool();
}

std::string ConfigNode::get_string(const std::string& key) const {
  return required_child(key, "text").as_string();
}

std::string ConfigNode::get_choice(const std::string& key, const std::vector<std::string>& allowed) const {
  const ConfigNode c = required_child(key, ("one of " + join_words(allowed)).c_str());
  const YAML::Node& n = c.impl_->node;
  if (n.IsScalar()) {
    for (const auto& a : allowed)
      if (n.Scalar() == a) return a;
  }
  c.fail("expected one of " + join_words(allowed) + ", got " + c.describe());
}

std::vector<double> ConfigNode::get_vector(const std::string& key, std::size_t n) const {
  const std::string expectation = "a sequence of " + std::to_string(n) + " numbers";
  const ConfigNode c = required_child(key, expectation.c_str());
  if (!c.is_sequence() || c.impl_->node.size() != n) c.fail("expected " + expectation + ", got " + c.describe());
  std::vector<double> out;
  out.reserve(n);
  for (const ConfigNode& e : c.elements()) out.push_back(e.as_double());
  return out;
}

Eigen::Vector3d ConfigNode::get_vector3(const std::string& key) const {
  const std::vector<double> v = get_vector(key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

namespace {
std::string within(double max_abs, const char* unit) {
  return "of magnitude at most " + shortest_decimal(max_abs) + " " + unit;
}
}  // namespace

std::vector<double> ConfigNode::get_vector(const std::string& key, std::size_t n, double max_abs,
                                           const char* unit) const {
  const std::vector<double> v = get_vector(key, n);
  const std::vector<ConfigNode> e = at(key).elements();
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::abs(v[i]) <= max_abs)) e[i].fail("expected a number " + within(max_abs, unit) + ", got " + e[i].describe());
  return v;
}

Eigen::Vector3d ConfigNode::get_vector3(const std::string& key, double max_abs, const char* unit) const {
  const std::vector<double> v = get_vector(key, 3, max_abs, unit);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

double ConfigNode::get_bounded(const std::string& key, double max_abs, const char* unit) const {
  const ConfigNode c = required_child(key, "a number");
  const double v = c.as_double();
  if (!(std::abs(v) <= max_abs)) c.fail("expected a number " + within(max_abs, unit) + ", got " + c.describe());
  return v;
}

double ConfigNode::get_bounded_or(const std::string& key, double fallback, double max_abs, const char* unit) const {
  return has(key) ? get_bounded(key, max_abs, unit) : fallback;
}

double ConfigNode::get_double_or(const std::string& key, double fallback) const {
  return has(key) ? get_double(key) : fallback;
}
long ConfigNode::get_int_or(const std::string& key, long fallback) const {
  return has(key) ? get_int(key) : fallback;
}
bool ConfigNode::get_bool_or(const std::string& key, bool fallback) const {
  return has(key) ? get_bool(key) : fallback;
}
std::string ConfigNode::get_string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? get_string(key) : fallback;
}

void ConfigNode::finish() const {
  Impl& m = *impl_;
  if (is_map()) {
    m.index_keys();
    for (const auto& [key, key_line] : m.key_lines) {
      if (m.used.count(key)) continue;
      std::string expectation = m.known.empty() ? std::string("expected no keys here")
                                                : "expected one of the keys " + join_words(m.known);
      m.fail_at(key_line, join_key(m.path, key), expectation + ", got the unknown key '" + key + "'");
    }
    for (const auto& [key, key_line] : m.key_lines) {
      (void)key_line;
      if (auto c = m.children.find(key); c != m.children.end() && m.used.count(key)) ConfigNode(c->second).finish();
    }
  } else if (is_sequence()) {
    for (const auto& e : m.element_impls) ConfigNode(e).finish();
  }
}

void ConfigNode::fail(const std::string& what) const { impl_->fail(what); }

}  // namespace glidetrack
