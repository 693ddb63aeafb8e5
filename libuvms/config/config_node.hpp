#pragma once

// Strict, position-aware access to YAML configuration.
//
// Every configuration file of the robot goes through ConfigNode so that a bad
// file is rejected with a message a person can act on: the file, the line and
// column, the dotted key path, and what was expected. Nothing is defaulted
// silently: a key is either required, or optional with the default spelled
// out at the call site, and `expectOnly` turns an unknown (misspelled) key
// into an error instead of an ignored line.

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace uvms {

/// Thrown when configuration is missing, malformed or out of range. The
/// message starts with "file:line:col: key.path:".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A YAML node together with the file it came from and its key path.
class ConfigNode {
 public:
  /// Parses a file; syntax errors become ConfigError with the file's position.
  static ConfigNode loadFile(const std::string& path);
  /// Parses text; `source_name` stands in for the file name in messages.
  static ConfigNode parse(const std::string& text, const std::string& source_name);
  /// Wraps an already parsed node (used to apply `--set` overrides first).
  ConfigNode(YAML::Node node, std::string source_name, std::string key_path = "");

  /// The node at `key` of this map; a missing key is an error.
  ConfigNode operator[](const std::string& key) const;
  /// The node at `key`, or nothing when the key is absent.
  std::optional<ConfigNode> optional(const std::string& key) const;
  bool has(const std::string& key) const;

  /// Rejects any key of this map not in `allowed` (typos must not be ignored).
  void expectOnly(const std::vector<std::string>& allowed) const;

  /// This scalar converted to T; a wrong type is an error naming the key.
  template <typename T>
  T as() const;
  /// This scalar as a file path: a relative one is resolved against the
  /// folder of the file the node came from (configuration files name each
  /// other relative to themselves), and normalized.
  std::string asPath() const;
  /// Shorthands for required (and optional, with an explicit default) keys.
  template <typename T>
  T get(const std::string& key) const {
    return (*this)[key].as<T>();
  }
  template <typename T>
  T get(const std::string& key, const T& default_value) const {
    const auto child = optional(key);
    return child ? child->as<T>() : default_value;
  }
  /// A finite number in [lo, hi]; anything else is an error naming the range.
  double getInRange(const std::string& key, double lo, double hi) const;
  double getInRange(const std::string& key, double lo, double hi, double default_value) const;
  /// A sequence of finite numbers of exactly `size` entries (any size if < 0).
  std::vector<double> getNumbers(const std::string& key, int size = -1) const;

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  /// The elements of this sequence; a non-sequence is an error.
  std::vector<ConfigNode> elements() const;
  /// The keys of this map in file order; a non-map is an error.
  std::vector<std::string> keys() const;

  /// "file:line:col" of this node (1-based), for messages.
  std::string where() const;
  const std::string& keyPath() const { return key_path_; }
  const std::string& sourceName() const { return source_name_; }
  const YAML::Node& yaml() const { return node_; }

  /// Throws ConfigError "where: key.path: message".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  ConfigNode child(const YAML::Node& node, const std::string& key) const;

  YAML::Node node_;
  std::string source_name_;
  std::string key_path_;
};

}  // namespace uvms
