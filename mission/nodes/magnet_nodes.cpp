// ExtendMagnet, RetractMagnet, MagnetContactDetected, MagnetAttached.

#include <cmath>

#include "mission/nodes/mission_nodes.hpp"
#include "mission/nodes/node_support.hpp"

namespace uvms::mission {
namespace {

using bt::inputPort;
using bt::Status;

/// Drives the piston to one end of its stroke and waits until it is there.
class MovePiston final : public TimedAction {
 public:
  MovePiston(const bt::NodeConfig& config, MagnetInterface& magnet, bool extend)
      : TimedAction(config), magnet_(magnet), extend_(extend) {}

 private:
  Status onStart() override {
    if (!startClock()) {
      return Status::Failure;
    }
    target_ = extend_ ? magnet_.pistonExtended() : magnet_.pistonRetracted();
    if (const CommandOutcome commanded = magnet_.commandPiston(target_); !commanded) {
      return fail("piston command refused: " + commanded.reason);
    }
    return Status::Running;
  }

  Status onRunning() override {
    const auto* tolerance = getInput<double>("tolerance");
    if (tolerance == nullptr) {
      return Status::Failure;
    }
    if (std::abs(magnet_.pistonPosition() - target_) <= *tolerance) {
      return Status::Success;
    }
    return timedOut() ? Status::Failure : Status::Running;
  }

  MagnetInterface& magnet_;
  bool extend_;
  double target_ = 0.0;
};

/// Docking impact: the surge velocity drops suddenly when the magnet hits the
/// hull (Fig. 16), so its filtered derivative falls below a negative threshold.
class MagnetContactDetected final : public bt::ConditionNode {
 public:
  MagnetContactDetected(const bt::NodeConfig& config, VehicleInterface& vehicle)
      : ConditionNode(config), vehicle_(vehicle) {}

 private:
  Status check() override {
    const auto* threshold = getInput<double>("threshold");
    if (threshold == nullptr) {
      return Status::Failure;
    }
    return vehicle_.surgeAcceleration() < *threshold ? Status::Success : Status::Failure;
  }

  VehicleInterface& vehicle_;
};

/// Whether the vehicle is on the structure by its own record, so that a
/// recovery releases only a magnet that holds: a release that waits for a
/// lost piston while nothing is attached would keep the arms from folding.
class MagnetAttached final : public bt::ConditionNode {
 public:
  MagnetAttached(const bt::NodeConfig& config, MagnetInterface& magnet)
      : ConditionNode(config), magnet_(magnet) {}

 private:
  Status check() override { return magnet_.magnetAttached() ? Status::Success : Status::Failure; }

  MagnetInterface& magnet_;
};

}  // namespace

void registerMagnetNodes(bt::NodeFactory& factory) {
  const std::vector<bt::PortDeclaration> ports = {
      inputPort<double>("tolerance", "[m]").withDefault(0.002),
      inputPort<double>("timeout", "[s]").withDefault(20.0)};
  markBoundedByTimeout(factory.registerAction(
      "ExtendMagnet", "drives the magnet piston to its upper limit and waits until it is there",
      ports, [](const bt::NodeConfig& c) {
        return std::make_unique<MovePiston>(c, c.bound<MagnetInterface>(), true);
      }));
  markBoundedByTimeout(factory.registerAction(
      "RetractMagnet", "drives the magnet piston to its lower limit and waits until it is there",
      ports, [](const bt::NodeConfig& c) {
        return std::make_unique<MovePiston>(c, c.bound<MagnetInterface>(), false);
      }));
  factory
      .registerCondition(
          "MagnetContactDetected",
          "the docking impact: the filtered surge acceleration is below `threshold` (Fig. 16)",
          {inputPort<double>("threshold", "filtered surge acceleration threshold [m/s^2], < 0")},
          [](const bt::NodeConfig& c) {
            return std::make_unique<MagnetContactDetected>(c, c.bound<VehicleInterface>());
          })
      .check = [](const bt::LiteralView& literals, std::size_t, bt::Outcomes&) {
    const double* threshold = literals.get<double>("threshold");
    if (threshold != nullptr && !(*threshold < 0.0)) {
      throw bt::PortValueError("threshold", "must be negative (a deceleration)");
    }
  };
  factory.registerCondition(
      "MagnetAttached",
      "the vehicle is on the structure: anchored by the Docking tree and the piston not yet read "
      "retracted on a healthy device",
      {}, [](const bt::NodeConfig& c) {
        return std::make_unique<MagnetAttached>(c, c.bound<MagnetInterface>());
      });
}

}  // namespace uvms::mission
