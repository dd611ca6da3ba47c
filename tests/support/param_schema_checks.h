// SPDX-License-Identifier: BSD-3-Clause
// What the schema tests of every area share (io/param_schema.h):
//   * member_count<S>(): the number of members of an aggregate, counted at compile time by the
//     brace-initialisation trick (S{any, any, ...} is well formed for up to that many);
//   * declared_member_offsets<S>(): the byte offset of each member a schema declares, so that a
//     test sees that the declarations name distinct members;
//   * ParamYaml: a file written from a struct's values through its schema, one key a line,
//     with the line of every key, to read back and to edit one value of;
//   * expect_exact_range_ends(): every finite end of every range, through the reader and the check.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "glidetrack/io/config_reader.h"
#include "glidetrack/io/param_schema.h"

namespace glidetrack::test {

namespace detail {

// Converts to any member type; never called, only named in unevaluated brace-initialisation.
struct AnyMember {
  template <class T>
  operator T() const;
};

template <class S, class Indices, class = void>
struct BraceConstructible : std::false_type {};
template <class S, std::size_t... I>
struct BraceConstructible<S, std::index_sequence<I...>,
                          std::void_t<decltype(S{(static_cast<void>(I), AnyMember{})...})>> : std::true_type {};

template <class S, std::size_t N>
constexpr std::size_t count_members() {
  if constexpr (N > 64) {
    return N;
  } else if constexpr (BraceConstructible<S, std::make_index_sequence<N + 1>>::value) {
    return count_members<S, N + 1>();
  } else {
    return N;
  }
}

template <class S>
struct OffsetCollector : ParamVisitor<S> {
  const S& obj;
  std::vector<std::pair<std::string, std::ptrdiff_t>>& out;
  OffsetCollector(const S& o, std::vector<std::pair<std::string, std::ptrdiff_t>>& v) : obj(o), out(v) {}

  template <class M>
  void add(const char* name, M S::*m) {
    out.emplace_back(name, reinterpret_cast<const char*>(&(obj.*m)) - reinterpret_cast<const char*>(&obj));
  }
  template <class F>
  void field(const F& f) {
    if constexpr (F::kOwnMember) add(f.info.name, f.member);
  }
  template <class E>
  void choice(const Choice<S, E>& c) {
    add(c.info.name, c.member);
  }
  template <class Sub>
  void block(const Block<S, Sub>& b) {
    add(b.name, b.member);
  }
  template <class M>
  void not_a_parameter(const NotAParameter<S, M>& n) {
    add(n.name, n.member);
  }
};

}  // namespace detail

/// Members of the aggregate S (its direct members; a member struct counts once).
template <class S>
constexpr std::size_t member_count() {
  return detail::count_members<S, 0>();
}

/// (name, byte offset) of every member of S that its schema declares, in declaration order.
template <class S>
std::vector<std::pair<std::string, std::ptrdiff_t>> declared_member_offsets() {
  const S s{};
  std::vector<std::pair<std::string, std::ptrdiff_t>> out;
  detail::OffsetCollector<S> c(s, out);
  ParamSchema<S>::visit(c);
  return out;
}

/// A YAML file of a struct's settings, written through its schema: one key a line, in block
/// style, every block the struct reads, each value exact.
class ParamYaml {
 public:
  /// The settings of s; optional keys (and optional blocks) too unless only_required.
  template <class S>
  static ParamYaml of(const S& s, bool only_required = false) {
    ParamYaml y;
    Writer<S> w(s, y.root_, only_required);
    ParamSchema<S>::visit(w);
    return y;
  }

  /// Sets the text of the value at key path `key` (which must be written).
  void set(const std::string& key, const std::string& value) {
    Node* n = &root_;
    std::size_t from = 0;
    while (true) {
      const std::size_t dot = key.find('.', from);
      n = &n->child(key.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
      if (dot == std::string::npos) break;
      from = dot + 1;
    }
    n->value = value;
  }

  /// The text, each line prefixed by `indent` spaces; `first_line` is the line number of its
  /// first line in the whole file, for line_of().
  std::string text(int indent = 0, int first_line = 1) {
    lines_.clear();
    std::string out;
    int line = first_line;
    emit(root_, "", indent, line, out);
    return out;
  }
  /// The line of key path `key` in the last text().
  int line_of(const std::string& key) const {
    const auto it = lines_.find(key);
    return it == lines_.end() ? 0 : it->second;
  }

 private:
  struct Node {
    std::string value;  // a leaf's text; empty for a map
    std::vector<std::pair<std::string, Node>> children;
    Node& child(const std::string& name) {
      for (auto& c : children)
        if (c.first == name) return c.second;
      children.emplace_back(name, Node{});
      return children.back().second;
    }
  };

  template <class S>
  struct Writer : ParamVisitor<S> {
    const S& obj;
    Node& node;
    bool only_required;
    Writer(const S& o, Node& n, bool r) : obj(o), node(n), only_required(r) {}

    Node& at(const std::string& key) {
      Node* n = &node;
      std::size_t from = 0;
      while (true) {
        const std::size_t dot = key.find('.', from);
        n = &n->child(key.substr(from, dot == std::string::npos ? std::string::npos : dot - from));
        if (dot == std::string::npos) return *n;
        from = dot + 1;
      }
    }
    template <class F>
    void field(const F& f) {
      if (only_required && f.info.need == Need::kOptional) return;
      at(f.info.key).value = param_detail::value_text(f.of(obj));
    }
    template <class E>
    void choice(const Choice<S, E>& c) {
      if (only_required && c.info.need == Need::kOptional) return;
      at(c.info.key).value = c.name_of(obj.*c.member);
    }
    template <class Sub>
    void block(const Block<S, Sub>& b) {
      if (!b.in_use(obj) || (only_required && b.need == BlockNeed::kOptional)) return;
      Writer<Sub> w(obj.*b.member, at(b.key), only_required);
      ParamSchema<Sub>::visit(w);
    }
  };

  void emit(const Node& n, const std::string& path, int indent, int& line, std::string& out) {
    for (const auto& [name, child] : n.children) {
      const std::string key = join_key_path(path, name);
      lines_[key] = line++;
      out += std::string(static_cast<std::size_t>(indent), ' ') + name + ":";
      if (child.children.empty()) {
        out += " " + child.value + "\n";
      } else {
        out += "\n";
        emit(child, key, indent + 2, line, out);
      }
    }
  }

  Node root_;
  std::map<std::string, int> lines_;
};

namespace detail {

// Every real-valued and integer field that s reads (blocks it does not read left out), with a
// pointer into s.
struct RangedField {
  std::string key;
  FieldInfo info;
  double* number = nullptr;
  int* integer = nullptr;
};

template <class S>
struct RangedCollector : ParamVisitor<S> {
  S& obj;
  std::string prefix;
  std::vector<RangedField>& out;
  RangedCollector(S& o, std::string p, std::vector<RangedField>& v) : obj(o), prefix(std::move(p)), out(v) {}

  template <class F>
  void field(const F& f) {
    using M = typename F::Value;
    if constexpr (std::is_same_v<M, double>)
      out.push_back({join_key_path(prefix, f.info.key), f.info, &f.of(obj), nullptr});
    if constexpr (std::is_same_v<M, int>)
      out.push_back({join_key_path(prefix, f.info.key), f.info, nullptr, &f.of(obj)});
  }
  template <class Sub>
  void block(const Block<S, Sub>& b) {
    if (!b.in_use(obj)) return;
    RangedCollector<Sub> sub(obj.*b.member, join_key_path(prefix, b.key), out);
    ParamSchema<Sub>::visit(sub);
  }
};

template <class S>
std::vector<RangedField> ranged_fields(S& s) {
  std::vector<RangedField> out;
  RangedCollector<S> c(s, "", out);
  ParamSchema<S>::visit(c);
  return out;
}

}  // namespace detail

/// How a file holding a struct's keys is read: `header` (whole lines) comes first, the struct's
/// keys follow at `indent` spaces, and ConfigError paths name them after `prefix`.
struct ParamFile {
  std::string header;
  int indent = 0;
  std::string prefix;
  std::function<void(const std::string& text)> read;
};

/// Given the settings `base` (valid), for every real-valued and integer field it reads and each
/// finite end of the field's range: the end itself is accepted if the range is closed there and
/// refused if open, the next value inward is accepted and the next outward refused. Refused
/// means a ConfigError from file.read at the key's path and line whose expectation is the
/// range's ("expected a number in (0, 1], got ..."), and check_params() naming the key with the
/// same words; accepted means neither refuses the value for its range (a rule between fields
/// may still refuse it, as l > eps0 does for a tiny l). Returns the number of values tried.
template <class S>
int expect_exact_range_ends(const S& base, const ParamFile& file) {
  int tried = 0;
  S probe = base;
  const std::vector<detail::RangedField> fields = detail::ranged_fields(probe);
  const int first_line = 1 + static_cast<int>(std::count(file.header.begin(), file.header.end(), '\n'));
  for (const detail::RangedField& f : fields) {
    const Range& r = f.info.range;
    const bool integer = f.integer != nullptr;
    const std::string range_words = "expected " + expected_value(f.info, integer, false);
    struct Probe {
      double value;
      bool accepted;
    };
    std::vector<Probe> probes;
    const double step = 1.0;
    if (r.has_lower()) {
      probes.push_back({r.lo, r.lo_closed});
      probes.push_back({integer ? r.lo + step : std::nextafter(r.lo, r.hi), true});
      probes.push_back({integer ? r.lo - step : std::nextafter(r.lo, -INFINITY), false});
    }
    if (r.has_upper()) {
      probes.push_back({r.hi, r.hi_closed});
      probes.push_back({integer ? r.hi - step : std::nextafter(r.hi, r.lo), true});
      probes.push_back({integer ? r.hi + step : std::nextafter(r.hi, INFINITY), false});
    }
    for (const Probe& p : probes) {
      ++tried;
      const std::string text_value = integer ? std::to_string(static_cast<long>(p.value)) : shortest_decimal(p.value);
      SCOPED_TRACE(f.key + " = " + text_value);
      // Through the reader
      ParamYaml y = ParamYaml::of(base);
      y.set(f.key, text_value);
      const std::string text = file.header + y.text(file.indent, first_line);
      const std::string key_path = file.prefix + f.key;
      bool refused_for_range = false;
      try {
        file.read(text);
      } catch (const ConfigError& e) {
        refused_for_range = e.key_path() == key_path && e.expectation().rfind(range_words, 0) == 0;
        if (!p.accepted) {
          EXPECT_EQ(e.key_path(), key_path) << e.what();
          EXPECT_EQ(e.line(), y.line_of(f.key)) << e.what();
          EXPECT_EQ(e.expectation().rfind(range_words, 0), 0u) << e.what();
        }
      }
      EXPECT_EQ(refused_for_range, !p.accepted) << text;
      // Through the check of the struct
      S s = base;
      for (const detail::RangedField& g : detail::ranged_fields(s))
        if (g.key == f.key) {
          if (g.number) *g.number = p.value;
          if (g.integer) *g.integer = static_cast<int>(p.value);
        }
      const std::optional<ParamProblem> problem = first_problem(s);
      const bool checked_out = problem && problem->key == f.key && problem->expectation.rfind(range_words, 0) == 0;
      EXPECT_EQ(checked_out, !p.accepted) << (problem ? problem->text() : std::string("no problem"));
    }
  }
  return tried;
}

/// Given a struct type S, its schema declares every member once: as many declarations as the
/// aggregate has members, each at its own offset.
template <class S>
void expect_every_member_declared(const char* name) {
  SCOPED_TRACE(name);
  EXPECT_EQ(declared_member_count<S>(), member_count<S>())
      << name << " has a member its ParamSchema does not declare (or declares one twice)";
  const auto offsets = declared_member_offsets<S>();
  for (std::size_t i = 0; i < offsets.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_NE(offsets[i].second, offsets[j].second) << offsets[i].first << " and " << offsets[j].first;
}

}  // namespace glidetrack::test
