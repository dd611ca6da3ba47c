// SPDX-License-Identifier: BSD-3-Clause
// One declaration per setting: the parameter schema of a configuration struct.
//
// Each struct that a file configures (controller gains, estimator and sensor settings) has a
// ParamSchema<S> next to it, which lists every member once: its YAML key path, its unit, its
// valid range with open or closed ends, whether a file must give it (the default is the
// struct's own initialiser), and one line of meaning. Everything that names, reads or checks a
// setting is driven by that one list:
//   * the YAML reader (io/param_reader.h): every key, its line, its range and unknown keys;
//   * check_params() below, which validate() and check() of each struct call;
//   * numbers_of() below, the numeric fields by key path (the tuner's parameter names);
//   * param_rows() below, the rows of the reference table docs/parameters.md;
//   * the Python bindings' attributes and docstrings (python/src/bindings.h).
//
// A schema is a visitor function, in the manner of Drake's Serialize(Archive*):
//
//   template <> struct ParamSchema<TurnRateYawGains> {
//     template <class V> static void visit(V& v) {
//       using namespace param;
//       using G = TurnRateYawGains;
//       v.field(number("tail_budget", &G::tail_budget, "1", in_open_closed(0.0, 1.0),
//                      "share of the tail range the wanted yaw rate may use"));
//       v.field(number("lookahead", &G::lookahead, "m", non_negative(), "...").optional());
//       ...
//     }
//   };
//
// Declarations are:
//   field(number | integer | vector3 (...))   a member read at its key ("a.b" is key b of map a);
//   choice(...)                                an enum member read as one of its names;
//   block(...)                                 a member struct with a schema of its own, read
//                                              from the map at its key (required, .optional(),
//                                              or .when(condition): only for some other setting);
//   not_a_parameter(...)                       a member no file sets, with the reason;
//   rule(key, statement, holds, expectation)   a relation between fields, reported at `key`.
// The field (of a member of S itself), choice, block and not_a_parameter declarations name every
// member of the struct exactly once, which tests/*/test_param_schema.cpp check against the
// member count of the aggregate.
//
// The schema is used when a file is read or a struct is checked, never in a control loop.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "glidetrack/util/format.h"

namespace glidetrack {

/// An interval of the real line, each end open or closed; an infinite end is open. Only finite
/// numbers lie in a range.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_closed = false, hi_closed = false;
  /// How the interval reads where its ends are not plain numbers, e.g. "[0, pi/2)"; else null.
  const char* label = nullptr;

  bool contains(double v) const {
    return std::isfinite(v) && (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi);
  }
  bool has_lower() const { return std::isfinite(lo); }
  bool has_upper() const { return std::isfinite(hi); }
  /// The interval alone: "(0, 1]", "[0, pi/2)", "> 0", ">= 0", "finite".
  std::string interval() const;
  /// As an expectation reads after "a number": "in (0, 1]", "> 0", "" for any finite number.
  std::string condition() const;
};

// The declarations of a schema, in their own namespace (a schema's visit() opens it).
namespace param {

inline Range finite() { return {}; }
inline Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Range in_closed(double lo, double hi, const char* label = nullptr) { return {lo, hi, true, true, label}; }
inline Range in_open(double lo, double hi, const char* label = nullptr) { return {lo, hi, false, false, label}; }
inline Range in_closed_open(double lo, double hi, const char* label = nullptr) { return {lo, hi, true, false, label}; }
inline Range in_open_closed(double lo, double hi, const char* label = nullptr) { return {lo, hi, false, true, label}; }

}  // namespace param

/// Whether a file must give a key. An optional key keeps the struct's default when absent.
enum class Need { kRequired, kOptional };

/// What a field declaration says, whatever the member's type.
struct FieldInfo {
  const char* key;   ///< YAML key path from the struct's own map: "k_z", "process_noise.period"
  const char* name;  ///< the member's name, also its Python attribute: "k_z", "q_period"
  const char* unit;  ///< SI unit; "1" for a pure number, "" for a choice
  Range range;       ///< of the value (of each element of a vector)
  Need need;
  const char* meaning;  ///< one line
};

/// A member of S of type M (double, int or Eigen::Vector3d) read at its key.
template <class S, class M>
struct Field {
  static constexpr bool kOwnMember = true;  ///< a member of S itself (a Python attribute of S)
  using Value = M;
  FieldInfo info;
  M S::*member;

  M& of(S& s) const { return s.*member; }
  const M& of(const S& s) const { return s.*member; }
  Field optional() const {
    Field f = *this;
    f.info.need = Need::kOptional;
    return f;
  }
};

/// A member of a member of S, where the file's layout and the struct's differ: the weight c of
/// Eq. (8) is a key of the preset but lives in its ErrorSettings.
template <class S, class Sub, class M>
struct NestedField {
  static constexpr bool kOwnMember = false;
  using Value = M;
  FieldInfo info;  ///< info.name is the attribute path, e.g. "errors.c"
  Sub S::*outer;
  M Sub::*inner;

  M& of(S& s) const { return (s.*outer).*inner; }
  const M& of(const S& s) const { return (s.*outer).*inner; }
};

/// An enum member of S read as one of its names.
template <class S, class E>
struct Choice {
  FieldInfo info;  ///< range unused
  E S::*member;
  std::vector<std::pair<std::string, E>> names;

  std::vector<std::string> allowed() const {
    std::vector<std::string> out;
    for (const auto& n : names) out.push_back(n.first);
    return out;
  }
  std::string name_of(E e) const {
    for (const auto& n : names)
      if (n.second == e) return n.first;
    return {};
  }
  Choice optional() const {
    Choice c = *this;
    c.info.need = Need::kOptional;
    return c;
  }
};

/// When a block is read.
enum class BlockNeed {
  kRequired,
  kOptional,  ///< absent: every field keeps the struct's default
  kWhen,      ///< required where `applies` holds for the struct read so far, refused elsewhere
};

/// A member struct of S, with a ParamSchema of its own, read from the map at `key`.
template <class S, class Sub>
struct Block {
  const char* key;
  const char* name;  ///< the member's name (Python attribute)
  Sub S::*member;
  const char* meaning;
  BlockNeed need = BlockNeed::kRequired;
  bool (*applies)(const S&) = nullptr;  ///< kWhen
  const char* condition = nullptr;      ///< kWhen: where it applies, as the file says it ("yaw: sideslip")

  Block optional() const {
    Block b = *this;
    b.need = BlockNeed::kOptional;
    return b;
  }
  Block when(bool (*holds)(const S&), const char* text) const {
    Block b = *this;
    b.need = BlockNeed::kWhen;
    b.applies = holds;
    b.condition = text;
    return b;
  }
  bool in_use(const S& s) const { return need != BlockNeed::kWhen || applies(s); }
};

/// A member of S that is not a setting of the file, with the reason.
template <class S, class M>
struct NotAParameter {
  const char* name;
  M S::*member;
  const char* reason;
};

/// The schema of S: a specialisation with `template <class V> static void visit(V& v)`, which
/// declares every member of S in reading order (see the top of this file).
template <class S>
struct ParamSchema;

namespace param {

// Declarations, with S deduced from the member pointer.
template <class S>
Field<S, double> number(const char* key, double S::*m, const char* unit, Range r, const char* meaning) {
  return {{key, key, unit, r, Need::kRequired, meaning}, m};
}
template <class S>
Field<S, double> number(const char* key, const char* name, double S::*m, const char* unit, Range r,
                        const char* meaning) {
  return {{key, name, unit, r, Need::kRequired, meaning}, m};
}
template <class S, class Sub>
NestedField<S, Sub, double> number(const char* key, const char* name, Sub S::*outer, double Sub::*inner,
                                   const char* unit, Range r, const char* meaning) {
  return {{key, name, unit, r, Need::kRequired, meaning}, outer, inner};
}
/// An integer; its range must be closed and finite.
template <class S>
Field<S, int> integer(const char* key, int S::*m, const char* unit, Range r, const char* meaning) {
  return {{key, key, unit, r, Need::kRequired, meaning}, m};
}
template <class S>
Field<S, int> integer(const char* key, const char* name, int S::*m, const char* unit, Range r, const char* meaning) {
  return {{key, name, unit, r, Need::kRequired, meaning}, m};
}
template <class S>
Field<S, Eigen::Vector3d> vector3(const char* key, Eigen::Vector3d S::*m, const char* unit, Range r,
                                  const char* meaning) {
  return {{key, key, unit, r, Need::kRequired, meaning}, m};
}
template <class S>
Field<S, Eigen::Vector3d> vector3(const char* key, const char* name, Eigen::Vector3d S::*m, const char* unit, Range r,
                                  const char* meaning) {
  return {{key, name, unit, r, Need::kRequired, meaning}, m};
}
template <class S, class E>
Choice<S, E> choice(const char* key, E S::*m, std::vector<std::pair<std::string, E>> names, const char* meaning) {
  return {{key, key, "", Range{}, Need::kRequired, meaning}, m, std::move(names)};
}
template <class S, class E>
Choice<S, E> choice(const char* key, const char* name, E S::*m, std::vector<std::pair<std::string, E>> names,
                    const char* meaning) {
  return {{key, name, "", Range{}, Need::kRequired, meaning}, m, std::move(names)};
}
template <class S, class Sub>
Block<S, Sub> block(const char* key, Sub S::*m, const char* meaning) {
  return {key, key, m, meaning};
}
template <class S, class Sub>
Block<S, Sub> block(const char* key, const char* name, Sub S::*m, const char* meaning) {
  return {key, name, m, meaning};
}
template <class S, class M>
NotAParameter<S, M> not_a_parameter(const char* name, M S::*m, const char* reason) {
  return {name, m, reason};
}

}  // namespace param

/// A visitor that does nothing; visitors derive from it and hide what they handle.
template <class S>
struct ParamVisitor {
  template <class F>
  void field(const F&) {}
  template <class E>
  void choice(const Choice<S, E>&) {}
  template <class Sub>
  void block(const Block<S, Sub>&) {}
  template <class M>
  void not_a_parameter(const NotAParameter<S, M>&) {}
  void rule(const char*, const char*, bool (*)(const S&), std::string (*)(const S&)) {}
};

/// "a.b" + "c" -> "a.b.c".
inline std::string join_key_path(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : key.empty() ? prefix : prefix + "." + key;
}

/// What the value of a field must be, as a message says it: "a number in (0, 1] [1]",
/// "an integer in [1, 100]", "a sequence of 3 finite numbers [m]".
std::string expected_value(const FieldInfo& info, bool is_integer, bool is_vector);

namespace param_detail {

inline std::string value_text(double v) { return shortest_decimal(v); }
inline std::string value_text(int v) { return std::to_string(v); }
inline std::string value_text(const Eigen::Vector3d& v) {
  return "[" + shortest_decimal(v[0]) + ", " + shortest_decimal(v[1]) + ", " + shortest_decimal(v[2]) + "]";
}
inline bool in_range(const Range& r, double v) { return r.contains(v); }
inline bool in_range(const Range& r, int v) { return r.contains(static_cast<double>(v)); }
inline bool in_range(const Range& r, const Eigen::Vector3d& v) {
  return r.contains(v[0]) && r.contains(v[1]) && r.contains(v[2]);
}
template <class M>
constexpr bool is_integer = std::is_same_v<M, int>;
template <class M>
constexpr bool is_vector = std::is_same_v<M, Eigen::Vector3d>;

// The first field or rule of a struct that its values break.
template <class S>
struct Checker : ParamVisitor<S> {
  const S& obj;
  std::string prefix;
  std::optional<std::pair<std::string, std::string>>& problem;  // key path, expectation

  Checker(const S& o, std::string p, std::optional<std::pair<std::string, std::string>>& out)
      : obj(o), prefix(std::move(p)), problem(out) {}

  template <class F>
  void field(const F& f) {
    using M = typename F::Value;
    if (problem || in_range(f.info.range, f.of(obj))) return;
    problem.emplace(
        join_key_path(prefix, f.info.key),
        "expected " + expected_value(f.info, is_integer<M>, is_vector<M>) + ", got " + value_text(f.of(obj)));
  }
  template <class E>
  void choice(const Choice<S, E>& c) {
    if (problem || !c.name_of(obj.*c.member).empty()) return;
    std::string names;
    for (const std::string& n : c.allowed()) names += (names.empty() ? "" : ", ") + n;
    problem.emplace(join_key_path(prefix, c.info.key), "expected one of " + names + ", got another value");
  }
  template <class Sub>
  void block(const Block<S, Sub>& b) {
    if (problem) return;
    Checker<Sub> sub(obj.*b.member, join_key_path(prefix, b.key), problem);
    ParamSchema<Sub>::visit(sub);
  }
  void rule(const char* key, const char*, bool (*holds)(const S&), std::string (*expectation)(const S&)) {
    if (problem || holds(obj)) return;
    problem.emplace(join_key_path(prefix, key), expectation(obj));
  }
};

}  // namespace param_detail

/// A setting that a struct's values break: its key path and what was expected.
struct ParamProblem {
  std::string key;
  std::string expectation;  ///< "expected a number in (0, 1] [1], got 1.5"
  std::string text() const { return key + ": " + expectation; }
};

/// The first field (in reading order) outside its range, or rule broken, of s and its blocks.
template <class S>
std::optional<ParamProblem> first_problem(const S& s) {
  std::optional<std::pair<std::string, std::string>> p;
  param_detail::Checker<S> checker(s, "", p);
  ParamSchema<S>::visit(checker);
  if (!p) return std::nullopt;
  return ParamProblem{p->first, p->second};
}

/// Empty if every setting of s is valid, else "key.path: expected ..., got ...".
template <class S>
std::string check_params(const S& s) {
  const std::optional<ParamProblem> p = first_problem(s);
  return p ? p->text() : std::string();
}

/// One numeric setting of a struct, by key path.
struct NumberRef {
  std::string key;  ///< full key path from the struct's map
  double* value;
  FieldInfo info;
};

namespace param_detail {

template <class S>
struct NumberCollector : ParamVisitor<S> {
  S& obj;
  std::string prefix;
  bool in_use_only;
  std::vector<NumberRef>& out;

  NumberCollector(S& o, std::string p, bool only, std::vector<NumberRef>& v)
      : obj(o), prefix(std::move(p)), in_use_only(only), out(v) {}

  template <class F>
  void field(const F& f) {
    if constexpr (std::is_same_v<typename F::Value, double>)
      out.push_back({join_key_path(prefix, f.info.key), &f.of(obj), f.info});
  }
  template <class Sub>
  void block(const Block<S, Sub>& b) {
    if (in_use_only && !b.in_use(obj)) return;
    NumberCollector<Sub> sub(obj.*b.member, join_key_path(prefix, b.key), in_use_only, out);
    ParamSchema<Sub>::visit(sub);
  }
};

}  // namespace param_detail

/// Every real-valued setting of s by key path, in reading order. With in_use_only, the fields
/// of blocks that s's other settings leave unread (a yaw channel's gains under another channel)
/// are left out. The pointers point into s.
template <class S>
std::vector<NumberRef> numbers_of(S& s, bool in_use_only = true) {
  std::vector<NumberRef> out;
  param_detail::NumberCollector<S> c(s, "", in_use_only, out);
  ParamSchema<S>::visit(c);
  return out;
}

/// One row of the reference table of a struct's settings.
struct ParamRow {
  std::string key;        ///< full key path
  std::string attribute;  ///< the member path (Python attribute path), e.g. "gains.k_z", "errors.c"
  std::string kind;       ///< "number", "integer", "vector", "choice" or "block"
  std::string unit;
  std::string range;  ///< the interval, or the names of a choice
  std::string need;   ///< "required", "optional", or for a block "with yaw: sideslip"
  std::string value;  ///< the default (the struct's initialiser); empty for a block
  std::string meaning;
};

namespace param_detail {

template <class S>
struct RowCollector : ParamVisitor<S> {
  const S& obj;
  std::string key_prefix, attribute_prefix;
  std::vector<ParamRow>& out;

  RowCollector(const S& o, std::string k, std::string a, std::vector<ParamRow>& v)
      : obj(o), key_prefix(std::move(k)), attribute_prefix(std::move(a)), out(v) {}

  template <class F>
  void field(const F& f) {
    using M = typename F::Value;
    const char* kind = is_integer<M> ? "integer" : is_vector<M> ? "vector" : "number";
    out.push_back({join_key_path(key_prefix, f.info.key), join_key_path(attribute_prefix, f.info.name), kind,
                   f.info.unit, f.info.range.interval(), f.info.need == Need::kRequired ? "required" : "optional",
                   value_text(f.of(obj)), f.info.meaning});
  }
  template <class E>
  void choice(const Choice<S, E>& c) {
    std::string names;
    for (const std::string& n : c.allowed()) names += (names.empty() ? "" : ", ") + n;
    out.push_back({join_key_path(key_prefix, c.info.key), join_key_path(attribute_prefix, c.info.name), "choice", "",
                   names, c.info.need == Need::kRequired ? "required" : "optional", c.name_of(obj.*c.member),
                   c.info.meaning});
  }
  template <class Sub>
  void block(const Block<S, Sub>& b) {
    const std::string key = join_key_path(key_prefix, b.key), attribute = join_key_path(attribute_prefix, b.name);
    const std::string need = b.need == BlockNeed::kRequired   ? "required"
                             : b.need == BlockNeed::kOptional ? "optional"
                                                              : std::string("with ") + b.condition;
    out.push_back({key, attribute, "block", "", "", need, "", b.meaning});
    RowCollector<Sub> sub(obj.*b.member, key, attribute, out);
    ParamSchema<Sub>::visit(sub);
  }
};

// Counts the declarations that name a member of S itself.
template <class S>
struct MemberCounter : ParamVisitor<S> {
  std::size_t count = 0;
  template <class F>
  void field(const F&) {
    count += F::kOwnMember ? 1 : 0;
  }
  template <class E>
  void choice(const Choice<S, E>&) {
    ++count;
  }
  template <class Sub>
  void block(const Block<S, Sub>&) {
    ++count;
  }
  template <class M>
  void not_a_parameter(const NotAParameter<S, M>&) {
    ++count;
  }
};

}  // namespace param_detail

/// A rule of a schema: the key it is reported at and what it states.
struct ParamRule {
  std::string key;        ///< full key path ("" for the struct's own map)
  std::string statement;  ///< e.g. "l > eps0"
};

namespace param_detail {

template <class S>
struct RuleCollector : ParamVisitor<S> {
  std::string prefix;
  std::vector<ParamRule>& out;
  RuleCollector(std::string p, std::vector<ParamRule>& v) : prefix(std::move(p)), out(v) {}
  template <class Sub>
  void block(const Block<S, Sub>& b) {
    RuleCollector<Sub> sub(join_key_path(prefix, b.key), out);
    ParamSchema<Sub>::visit(sub);
  }
  void rule(const char* key, const char* statement, bool (*)(const S&), std::string (*)(const S&)) {
    out.push_back({join_key_path(prefix, key), statement});
  }
};

}  // namespace param_detail

/// Every rule of S and its blocks, in reading order.
template <class S>
std::vector<ParamRule> param_rules() {
  std::vector<ParamRule> out;
  param_detail::RuleCollector<S> c("", out);
  ParamSchema<S>::visit(c);
  return out;
}

/// The rows of every block and field of S, in reading order, with the defaults of `defaults`.
template <class S>
std::vector<ParamRow> param_rows(const S& defaults = S{}) {
  std::vector<ParamRow> out;
  param_detail::RowCollector<S> c(defaults, "", "", out);
  ParamSchema<S>::visit(c);
  return out;
}

/// A Markdown table of rows: key, attribute (where it is not the key), unit, range, given, default,
/// meaning.
std::string param_table_markdown(const std::vector<ParamRow>& rows);

/// How many members of S its schema declares (fields, choices, blocks and non-parameters).
template <class S>
std::size_t declared_member_count() {
  param_detail::MemberCounter<S> c;
  ParamSchema<S>::visit(c);
  return c.count;
}

}  // namespace glidetrack
