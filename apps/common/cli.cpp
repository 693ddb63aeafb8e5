#include "apps/common/cli.hpp"

#include <cmath>
#include <cstdlib>

namespace uvms::apps {
namespace {

bool isOption(const std::string& arg) {
  // "-1.5" is a value, not an option.
  return arg.size() > 2 && arg[0] == '-' && arg[1] == '-';
}

}  // namespace

double parseNumber(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value)) {
    throw UsageError(what + ": '" + text + "' is not a finite number");
  }
  return value;
}

CommandLine::CommandLine(int argc, const char* const* argv,
                         const std::map<std::string, int>& arity) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (!isOption(arg)) {
      positional_.push_back(arg);
      continue;
    }
    const auto spec = arity.find(arg);
    if (spec == arity.end()) {
      throw UsageError("unknown option " + arg);
    }
    // A variadic option may be repeated (its values accumulate, as for
    // uvms_mission --set); a fixed-arity one given twice is a mistake.
    if (values_.count(arg) != 0 && spec->second >= 0) {
      throw UsageError("option " + arg + " given twice");
    }
    auto& out = values_[arg];
    if (spec->second < 0) {
      while (i + 1 < argc && !isOption(argv[i + 1])) {
        out.emplace_back(argv[++i]);
      }
      continue;
    }
    for (int k = 0; k < spec->second; ++k) {
      if (i + 1 >= argc || isOption(argv[i + 1])) {
        throw UsageError("option " + arg + " takes " + std::to_string(spec->second) +
                         " value(s), got " + std::to_string(k));
      }
      out.emplace_back(argv[++i]);
    }
  }
}

const std::vector<std::string>& CommandLine::values(const std::string& option) const {
  static const std::vector<std::string> kNone;
  const auto it = values_.find(option);
  return it == values_.end() ? kNone : it->second;
}

std::string CommandLine::value(const std::string& option, const std::string& fallback) const {
  const auto& v = values(option);
  return v.empty() ? fallback : v.front();
}

std::vector<double> CommandLine::numbers(const std::string& option) const {
  std::vector<double> out;
  for (const auto& text : values(option)) {
    out.push_back(parseNumber(text, option));
  }
  return out;
}

}  // namespace uvms::apps
