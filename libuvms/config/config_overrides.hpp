#pragma once

// Command-line overrides of configuration values, `SCOPE.KEY.PATH=VALUE`
// (uvms_mission --set), applied to a parsed document before the strict
// loaders read it, so an overridden value is validated exactly like one
// written in the file and no file is edited to try a variation.
//
// An assignment belongs to the document named by its first path component
// when that component is one of the scopes the caller declares ("force",
// "scenario", ...), else to the root document. Map keys along the path must
// exist, except the last one, which may be added (the loader then decides
// whether it is allowed); integer components index sequences. VALUE is YAML
// ("0.5", "[1, 2, 3]", "{x: 1}"). The new nodes carry no file position, so a
// loader's error names the file and key path but no line: the value is not
// in the file.

#include <string>
#include <vector>

#include "libuvms/config/config_node.hpp"

namespace uvms {

/// The `--set` assignments of one run, routed to the documents they override.
class ConfigOverrides {
 public:
  ConfigOverrides() = default;
  /// Parses `KEY.PATH=VALUE` assignments; a scope in `scopes` as the first
  /// component selects a document. Throws ConfigError naming the assignment
  /// when one is malformed (no '=', an empty key component, bad YAML).
  ConfigOverrides(const std::vector<std::string>& assignments,
                  const std::vector<std::string>& scopes);

  /// Applies, in command-line order, the assignments of `scope` ("" for the
  /// root document) to `document` and returns it. The document is modified
  /// in place (YAML nodes share their data): pass one loaded for this run.
  /// Throws ConfigError naming the assignment and the document when a key
  /// along the path does not exist or an index is out of range.
  ConfigNode apply(ConfigNode document, const std::string& scope) const;

  /// Loads `path` and applies the assignments of `scope`.
  ConfigNode loadFile(const std::string& path, const std::string& scope) const;

  /// The assignments no apply() call has used so far (a scope this run does
  /// not load), so that a mistyped or pointless override is an error rather
  /// than silently ignored.
  std::vector<std::string> unused() const;

  bool empty() const noexcept { return assignments_.empty(); }

 private:
  struct Assignment {
    std::string text;  // as given, for messages
    std::string scope;
    std::vector<std::string> path;  // below the scope
    YAML::Node value;
  };
  std::vector<Assignment> assignments_;
  mutable std::vector<bool> used_;
};

}  // namespace uvms
