#pragma once

// A small command-line parser for the apps: long options with a fixed number
// of values, and errors that say which option is wrong. Usage errors are
// reported as UsageError so that main() can exit with status 2.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace uvms::apps {

/// A command-line mistake (unknown option, missing or malformed value).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parsed command line: each option with the values that followed it.
class CommandLine {
 public:
  /// `arity` gives, per accepted option (with "--"), how many values it takes;
  /// -1 means "all values up to the next option" (such an option may be
  /// repeated; its values accumulate in order).
  CommandLine(int argc, const char* const* argv, const std::map<std::string, int>& arity);

  bool has(const std::string& option) const { return values_.count(option) != 0; }
  /// The values of `option` (empty if absent).
  const std::vector<std::string>& values(const std::string& option) const;
  /// The single value of `option`, or `fallback` if absent.
  std::string value(const std::string& option, const std::string& fallback) const;
  /// The values of `option` as finite numbers.
  std::vector<double> numbers(const std::string& option) const;
  /// Arguments that are not options (in order).
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

/// Parses a finite double, or throws UsageError naming `what`.
double parseNumber(const std::string& text, const std::string& what);

}  // namespace uvms::apps
