// SPDX-License-Identifier: BSD-3-Clause
// Reading a struct from YAML through its parameter schema (io/param_schema.h).
//
// read_params(node, s) reads every field that the schema of S declares from the map `node`
// into s: a required key must be there, an optional one keeps the struct's default, a block is
// read from the map at its key (a block that applies only with some other setting is refused
// elsewhere), and each value must lie in its declared range. Then the schema's rules are
// checked. Every failure is a ConfigError at the offending key's line:
//   presets.yaml:9: controllers.r.turn_rate.tail_budget: expected a number in (0, 1], got '1.5'
// The keys of each map read are declared (ConfigNode::allow_keys), so a misspelt key is pointed
// at; the caller reads any other key of the map (`also_allowed`) and calls finish() on the file,
// which rejects every key no reader asked for.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/param_schema.h"

namespace glidetrack {

template <class S>
void read_params(const ConfigNode& node, S& s, const std::vector<std::string>& also_allowed = {});

namespace param_detail {

inline std::vector<std::string> split_key_path(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', from)) {
    parts.push_back(key.substr(from, dot - from));
    from = dot + 1;
  }
  parts.push_back(key.substr(from));
  return parts;
}

// The keys of every map that a struct's own fields are read from: "" is the struct's map,
// "process_noise" a map of keys below it.
template <class S>
struct KeyCollector : ParamVisitor<S> {
  std::vector<std::pair<std::string, std::vector<std::string>>> maps;

  std::vector<std::string>& keys_of(const std::string& map) {
    for (auto& m : maps)
      if (m.first == map) return m.second;
    maps.emplace_back(map, std::vector<std::string>{});
    return maps.back().second;
  }
  void add(const std::string& key) {
    std::string map;
    for (const std::string& part : split_key_path(key)) {
      std::vector<std::string>& keys = keys_of(map);
      bool known = false;
      for (const std::string& k : keys) known = known || k == part;
      if (!known) keys.push_back(part);
      map = join_key_path(map, part);
    }
  }
  template <class F>
  void field(const F& f) {
    add(f.info.key);
  }
  template <class E>
  void choice(const Choice<S, E>& c) {
    add(c.info.key);
  }
  template <class Sub>
  void block(const Block<S, Sub>& b) {
    add(b.key);
  }
};

template <class S>
class Reader : public ParamVisitor<S> {
 public:
  Reader(S& obj, const ConfigNode& node, const std::vector<std::string>& also_allowed) : obj_(obj), node_(node) {
    ParamSchema<S>::visit(keys_);
    std::vector<std::string> own = keys_.keys_of("");
    own.insert(own.end(), also_allowed.begin(), also_allowed.end());
    node_.allow_keys(own);
  }

  template <class F>
  void field(const F& f) {
    const std::optional<ConfigNode> map = map_of(f.info.key, f.info.need);
    if (!map) return;
    const std::string leaf = split_key_path(f.info.key).back();
    if (f.info.need == Need::kOptional && !map->has(leaf)) return;
    read_value(*map, leaf, f.info, f.of(obj_));
  }

  template <class E>
  void choice(const Choice<S, E>& c) {
    const std::optional<ConfigNode> map = map_of(c.info.key, c.info.need);
    if (!map) return;
    const std::string leaf = split_key_path(c.info.key).back();
    if (c.info.need == Need::kOptional && !map->has(leaf)) return;
    const std::string name = map->get_choice(leaf, c.allowed());
    for (const auto& n : c.names)
      if (n.first == name) obj_.*c.member = n.second;
  }

  template <class Sub>
  void block(const Block<S, Sub>& b) {
    if (!b.in_use(obj_)) {
      if (node_.has(b.key))
        node_.at(b.key).fail(std::string("expected no ") + b.key + " block (it is read only with " + b.condition + ")");
      return;
    }
    if (b.need == BlockNeed::kOptional && !node_.has(b.key)) return;
    read_params(node_.at(b.key, "a map"), obj_.*b.member);
  }

  void rule(const char* key, const char*, bool (*holds)(const S&), std::string (*expectation)(const S&)) {
    if (!holds(obj_)) locate(key).fail(expectation(obj_));
  }

 private:
  // The map that holds the last part of `key`, its keys declared; nullopt where an optional
  // key's map is absent.
  std::optional<ConfigNode> map_of(const std::string& key, Need need) {
    const std::vector<std::string> parts = split_key_path(key);
    ConfigNode map = node_;
    std::string path;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (need == Need::kOptional && !map.has(parts[i])) return std::nullopt;
      map = map.at(parts[i], "a map");
      path = join_key_path(path, parts[i]);
      map.allow_keys(keys_.keys_of(path));  // also refuses a value that is not a map
    }
    return map;
  }

  // The node of `key` or, where the file does not give it, of its nearest enclosing map.
  ConfigNode locate(const std::string& key) const {
    ConfigNode at = node_;
    for (const std::string& part : split_key_path(key)) {
      if (part.empty() || !at.is_map() || !at.has(part)) break;
      at = at.at(part);
    }
    return at;
  }

  static void read_value(const ConfigNode& map, const std::string& leaf, const FieldInfo& info, double& v) {
    const std::string what = expected_value(info, false, false);
    const ConfigNode c = map.at(leaf, what);
    const double x = c.as_double();
    if (!info.range.contains(x)) c.fail("expected " + what + ", got " + c.describe());
    v = x;
  }
  static void read_value(const ConfigNode& map, const std::string& leaf, const FieldInfo& info, int& v) {
    const std::string what = expected_value(info, true, false);
    const ConfigNode c = map.at(leaf, what);
    const long x = c.as_int();  // the whole text range-checked, never narrowed first
    if (!info.range.contains(static_cast<double>(x))) c.fail("expected " + what + ", got " + c.describe());
    v = static_cast<int>(x);
  }
  static void read_value(const ConfigNode& map, const std::string& leaf, const FieldInfo& info, Eigen::Vector3d& v) {
    const std::string what = expected_value(info, false, true);
    const ConfigNode c = map.at(leaf, what);
    const Eigen::Vector3d x = map.get_vector3(leaf);
    if (!in_range(info.range, x)) c.fail("expected " + what + ", got " + value_text(x));
    v = x;
  }

  S& obj_;
  ConfigNode node_;
  KeyCollector<S> keys_;
};

}  // namespace param_detail

template <class S>
void read_params(const ConfigNode& node, S& s, const std::vector<std::string>& also_allowed) {
  param_detail::Reader<S> reader(s, node, also_allowed);
  ParamSchema<S>::visit(reader);
}

/// A default S with every field the file gives read into it.
template <class S>
S read_params(const ConfigNode& node) {
  S s{};
  read_params(node, s);
  return s;
}

}  // namespace glidetrack
