#include "mission/runtime/vehicle_actuation_stage.hpp"

#include "libuvms/common/assert.hpp"

namespace uvms::mission {

VehicleActuationStage::VehicleActuationStage(const ConfigNode& vehicle_controller,
                                             const ConfigNode& thrusters)
    : controller_(loadVehicleControllerConfig(vehicle_controller)),
      layout_(loadThrusterLayout(thrusters)),
      allocator_(layout_),
      allocation_(allocator_.thrusterCount()) {}

void VehicleActuationStage::update(const VehicleActuationInput& in,
                                   Eigen::Ref<Eigen::VectorXd> thruster_setpoints,
                                   VehicleActuationOutput& out) noexcept {
  UVMS_ASSERT(thruster_setpoints.size() == allocator_.thrusterCount());
  VehicleControlInput input;
  input.velocity_setpoint = in.velocity_setpoint;
  input.velocity = in.velocity;
  input.feedforward_wrench = in.feedforward;
  out.control = controller_.update(input, in.dt);
  out.allocation = allocator_.allocate(controller_.wrench(), allocation_);
  out.achieved_wrench = allocation_.achieved;
  thrustToSetpoints(layout_, allocation_.thrust, thruster_setpoints);
}

}  // namespace uvms::mission
