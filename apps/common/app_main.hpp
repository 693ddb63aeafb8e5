#pragma once

// The main() of every command-line app: run it, and turn an escaping
// exception into the same kind of message and exit status everywhere.

namespace uvms::apps {

/// How an app reports failures.
struct AppInfo {
  const char* name;   ///< prefix of every message ("uvms_kin")
  const char* usage;  ///< printed after a usage error
  /// Exit status for any other exception (bad input, a failed device...);
  /// a usage error always exits with 2.
  int error_status;
};

/// Returns run(argc, argv). A UsageError prints "name: message", a blank
/// line and the usage on stderr and returns 2; any other std::exception
/// prints "name: message" and returns app.error_status.
int runApp(const AppInfo& app, int (*run)(int, char**), int argc, char** argv);

}  // namespace uvms::apps
