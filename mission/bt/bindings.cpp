#include "mission/bt/bindings.hpp"

#include <cstdlib>
#include <cxxabi.h>
#include <memory>
#include <string>

#include "mission/bt/blackboard.hpp"

namespace uvms::bt {
namespace {

std::string demangled(const std::type_info& type) {
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type.name());
}

}  // namespace

void Bindings::missing(const std::type_info& type) {
  throw BtError("no " + demangled(type) +
                " is bound to the tree (bt::Bindings given to buildTree)");
}

}  // namespace uvms::bt
