#include "libuvms/vehicle/thruster_layout.hpp"

#include <cmath>
#include <sstream>

#include "libuvms/common/assert.hpp"
#include "libuvms/config/config_node.hpp"

namespace uvms {
namespace {

Eigen::Vector3d readVector(const ConfigNode& node, const std::string& key) {
  const auto v = node.getNumbers(key, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Thruster readThruster(const ConfigNode& node) {
  node.expectOnly({"name", "position", "direction", "weight", "polynomial"});
  const auto name = node.get<std::string>("name");
  if (name.empty()) {
    node["name"].fail("thruster name must not be empty");
  }
  const Eigen::Vector3d position = readVector(node, "position");
  Eigen::Vector3d direction = readVector(node, "direction");
  // A direction is a unit vector written with finite precision: accept the
  // rounding of a hand-written cos/sin, reject anything that is not meant
  // to be unit length (a scaled direction would silently scale the thrust).
  if (std::abs(direction.norm() - 1.0) > 1e-6) {
    std::ostringstream msg;
    msg << "direction must be a unit vector (norm " << direction.norm() << ")";
    node["direction"].fail(msg.str());
  }
  direction.normalize();
  const double weight = node.getInRange("weight", 1e-6, 1e6, 1.0);
  return Thruster{name, position, direction, weight,
                  ThrusterPolynomial::fromConfig(node["polynomial"])};
}

}  // namespace

ThrusterLayout loadThrusterLayout(const std::string& path) {
  return loadThrusterLayout(ConfigNode::loadFile(path));
}

ThrusterLayout loadThrusterLayout(const ConfigNode& root) {
  root.expectOnly({"allocated_dofs", "thrusters"});
  ThrusterLayout layout;
  const ConfigNode dofs = root["allocated_dofs"];
  layout.allocated_dofs = readVehicleDofs(dofs);
  bool any = false;
  for (bool d : layout.allocated_dofs) {
    any = any || d;
  }
  if (!any) {
    dofs.fail("at least one DOF must be allocated");
  }
  const ConfigNode list = root["thrusters"];
  for (const auto& item : list.elements()) {
    Thruster thruster = readThruster(item);
    for (const auto& other : layout.thrusters) {
      if (other.name == thruster.name) {
        item["name"].fail("duplicate thruster name '" + thruster.name + "'");
      }
    }
    layout.thrusters.push_back(std::move(thruster));
  }
  if (layout.thrusters.empty()) {
    list.fail("at least one thruster is required");
  }
  return layout;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> thrusterConfigurationMatrix(const ThrusterLayout& layout) {
  const auto n = static_cast<Eigen::Index>(layout.thrusters.size());
  Eigen::Matrix<double, 6, Eigen::Dynamic> tcm(6, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Thruster& t = layout.thrusters[static_cast<std::size_t>(i)];
    tcm.block<3, 1>(0, i) = t.direction;
    tcm.block<3, 1>(3, i) = t.position.cross(t.direction);
  }
  return tcm;
}

void thrustToSetpoints(const ThrusterLayout& layout,
                       const Eigen::Ref<const Eigen::VectorXd>& thrust,
                       Eigen::Ref<Eigen::VectorXd> setpoints) noexcept {
  UVMS_ASSERT(thrust.size() == setpoints.size());
  UVMS_ASSERT(static_cast<std::size_t>(thrust.size()) == layout.thrusters.size());
  for (Eigen::Index i = 0; i < thrust.size(); ++i) {
    setpoints[i] =
        layout.thrusters[static_cast<std::size_t>(i)].polynomial.setpointForThrust(thrust[i]);
  }
}

}  // namespace uvms
