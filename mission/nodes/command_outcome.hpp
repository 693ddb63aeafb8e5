#pragma once

// What a robot command returns to the mission node that gave it: accepted,
// or refused with the reason. The node turns a refusal into FAILURE with the
// reason in its failure message (the tree's event stream and trace), so no
// refused command goes unnoticed.

#include <string>
#include <utility>

namespace uvms::mission {

/// Accepted (ok) or refused with a reason a mission operator can read.
struct [[nodiscard]] CommandOutcome {
  bool ok = true;
  std::string reason;  ///< why it was refused (empty when ok)

  /// Accepted (allocates nothing).
  static CommandOutcome accepted() noexcept { return {}; }
  /// Refused because of `why`.
  static CommandOutcome refused(std::string why) { return {false, std::move(why)}; }

  explicit operator bool() const noexcept { return ok; }
};

}  // namespace uvms::mission
