#include "apps/common/app_main.hpp"

#include <exception>
#include <iostream>

#include "apps/common/cli.hpp"

namespace uvms::apps {

int runApp(const AppInfo& app, int (*run)(int, char**), int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << app.name << ": " << e.what() << "\n\n" << app.usage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << app.name << ": " << e.what() << '\n';
    return app.error_status;
  }
}

}  // namespace uvms::apps
