// SPDX-License-Identifier: BSD-3-Clause
// Strict reading of YAML configuration files (scenarios, vehicles, studies, presets).
// Every value is read through a ConfigNode, which knows its file, key path and line.
// A missing key, a key of the wrong type, a non-finite number, a value out of range or a
// key nobody read raises ConfigError, whose message names all four:
//   config/scenarios/x.yaml:12: initial_state.steady_glide.m0: expected a number in [-0.1, 0.1], got 'abc'
// The CLI maps ConfigError to exit code 2.
//
// Typical use:
//   const ConfigNode root = ConfigNode::load_file(path);
//   const double T = root.get_positive("duration");
//   const ConfigNode integ = root.at("integration");
//   ...
//   root.finish();  // rejects every key of the file that no reader asked for
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace glidetrack {

/// Largest configuration file read [bytes]: config files are written by hand.
inline constexpr std::size_t kMaxConfigFileBytes = 1u << 20;
/// Most YAML nodes (keys, values, maps and sequences) in one file, an alias counted at each
/// use. Bounds the reader's memory (a few KB per node) and refuses alias bombs.
inline constexpr std::size_t kMaxConfigNodes = 100000;

class ConfigError : public std::runtime_error {
 public:
  /// `what` is the expectation, phrased "expected ..., got ...".
  ConfigError(std::string file, int line, std::string key_path, std::string what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based; 0 when unknown
  const std::string& key_path() const { return key_path_; }  ///< empty for the top level
  const std::string& expectation() const { return expectation_; }

 protected:
  /// For errors of other file kinds (CSV) that compose their own message.
  ConfigError(std::string message, std::string file, int line, std::string key_path, std::string what);

 private:
  std::string file_;
  int line_;
  std::string key_path_;
  std::string expectation_;
};

/// The bytes of an input file, at most max_bytes. Throws ConfigError naming the file for a
/// directory, a missing or unreadable file, or a larger one ("expected <what> of at most ...").
std::string read_input_file(const std::string& path, std::size_t max_bytes, const char* what);

/// A view of one YAML node. Reading a key marks it used; finish() rejects unused keys.
/// Copies share their bookkeeping, so a key read through any copy counts as used.
/// Not thread-safe: read a file from one thread.
class ConfigNode {
 public:
  /// Loads a file. Throws ConfigError (with the parser's line) on a syntax error, a missing
  /// file, a directory, a file of more than kMaxConfigFileBytes or more than kMaxConfigNodes nodes.
  static ConfigNode load_file(const std::string& path);
  /// Parses text; `name` stands in for the file name in messages.
  static ConfigNode parse(const std::string& text, const std::string& name);

  ConfigNode(const ConfigNode&);
  ConfigNode& operator=(const ConfigNode&);
  ~ConfigNode();

  const std::string& file() const;
  const std::string& path() const;  ///< dotted key path, e.g. "controller.gains.k1" or "inputs[2].t"
  int line() const;                 ///< 1-based line of this node
  /// Directory of the file, for resolving relative paths; "." for parsed text.
  std::string directory() const;
  /// Resolves a path written in this file relative to the file's directory
  /// (absolute paths are returned unchanged).
  std::string resolve_path(const std::string& relative) const;

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool is_null() const;  ///< an empty value, as in "key:" with nothing after it
  /// True if this map has the key. Does not mark it used, but makes it a known key.
  bool has(const std::string& key) const;
  /// How the node reads in a message: 'text' for a scalar, "a map", "a sequence of 3", "nothing".
  std::string describe() const;

  /// Declares every key this map may hold (required and optional), so that an unknown-key
  /// error lists them all and a missing-key error can point at a misspelt key.
  /// ConfigError if this is not a map.
  void allow_keys(const std::vector<std::string>& keys) const;

  /// Child of a map; ConfigError if missing or if this is not a map.
  ConfigNode at(const std::string& key) const;
  /// The same, a missing key reported as "expected <expectation> (required key), got no such key".
  ConfigNode at(const std::string& key, const std::string& expectation) const;
  /// Elements of a sequence; ConfigError if this is not a sequence.
  std::vector<ConfigNode> elements() const;
  /// Keys of a map, in file order (all marked used).
  std::vector<std::string> keys() const;

  // Scalars of this node.
  double as_double() const;      ///< finite number
  long as_int() const;
  bool as_bool() const;          ///< true or false
  std::string as_string() const;

  // Typed reads of a required key; ConfigError if missing or of the wrong type.
  double get_double(const std::string& key) const;
  /// A number in [lo, hi].
  double get_double(const std::string& key, double lo, double hi) const;
  double get_positive(const std::string& key) const;      ///< finite and > 0
  double get_non_negative(const std::string& key) const;  ///< finite and >= 0
  long get_int(const std::string& key) const;
  /// An integer in [lo, hi], checked before any narrowing: "4294967297" is out of range, never 1.
  long get_int(const std::string& key, long lo, long hi) const;
  /// A path written in this file, resolved against its directory (resolve_path), that names
  /// a readable file; ConfigError at the key otherwise (missing, a directory, unreadable).
  std::string get_file(const std::string& key) const;
  bool get_bool(const std::string& key) const;
  std::string get_string(const std::string& key) const;
  /// One of the allowed strings.
  std::string get_choice(const std::string& key, const std::vector<std::string>& allowed) const;
  /// A sequence of exactly n numbers.
  std::vector<double> get_vector(const std::string& key, std::size_t n) const;
  Eigen::Vector3d get_vector3(const std::string& key) const;
  /// A sequence of exactly n numbers, each of magnitude at most max_abs [unit]; ConfigError at
  /// the first element beyond it.
  std::vector<double> get_vector(const std::string& key, std::size_t n, double max_abs, const char* unit) const;
  Eigen::Vector3d get_vector3(const std::string& key, double max_abs, const char* unit) const;
  /// A number of magnitude at most max_abs [unit], ConfigError at the key otherwise.
  double get_bounded(const std::string& key, double max_abs, const char* unit) const;

  // Optional keys: the default when absent, otherwise as the required form.
  double get_double_or(const std::string& key, double fallback) const;
  double get_bounded_or(const std::string& key, double fallback, double max_abs, const char* unit) const;
  long get_int_or(const std::string& key, long fallback) const;
  long get_int_or(const std::string& key, long fallback, long lo, long hi) const;
  bool get_bool_or(const std::string& key, bool fallback) const;
  std::string get_string_or(const std::string& key, const std::string& fallback) const;

  /// ConfigError at the first key, in file order, that no reader asked for. Checks this map
  /// and, recursively, every map and sequence read below it, so calling it once on the
  /// root after reading a whole file rejects every unknown key of the file.
  void finish() const;
  /// ConfigError at this node with the given expectation, e.g. fail("expected min < max").
  [[noreturn]] void fail(const std::string& what) const;

 private:
  struct Impl;
  explicit ConfigNode(std::shared_ptr<Impl> impl);
  ConfigNode required_child(const std::string& key, const char* expectation) const;
  std::shared_ptr<Impl> impl_;
};

}  // namespace glidetrack
