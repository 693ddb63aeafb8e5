#include "apps/uvms_mission/mission_telemetry.hpp"

namespace uvms::apps {
namespace {

TelemetryQuat quaternionOf(const Eigen::Isometry3d& pose) noexcept {
  return toTelemetry(Eigen::Quaterniond(pose.linear()));
}

TelemetryVec3 positionOf(const Eigen::Isometry3d& pose) noexcept {
  return toTelemetry(Eigen::Vector3d(pose.translation()));
}

}  // namespace

MissionTelemetry::MissionTelemetry(TelemetryPublisher& publisher,
                                   const mission::VehicleRuntime& runtime,
                                   const mission::CameraStructureLocalizer& localizer,
                                   double contact_threshold)
    : publisher_(publisher),
      runtime_(runtime),
      localizer_(localizer),
      contact_threshold_(contact_threshold),
      magnet_frame_(runtime.model().roleFrame("magnet")),
      probe_frame_(runtime.model().roleFrame("probe_tip")) {}

void MissionTelemetry::publishTick(double now) noexcept {
  const mission::TickState& state = runtime_.state();
  const Model& model = runtime_.model();

  VehicleStateSample vehicle;
  vehicle.position = positionOf(state.vehicle_pose);
  vehicle.orientation = quaternionOf(state.vehicle_pose);
  vehicle.velocity = toTelemetry(state.vehicle_velocity);
  publisher_.publish(now, vehicle);

  joints_.count = 0;
  for (int i = 0; i < model.nq; ++i) {
    joints_.add(
        model.joints[static_cast<std::size_t>(model.q_joints[static_cast<std::size_t>(i)])].name,
        state.q[i], state.qdot[i], state.effort[i]);
  }
  publisher_.publish(now, joints_);

  ToolPosesSample tools;
  const Data& data = runtime_.data();
  tools.eca_position = positionOf(data.oMf[static_cast<std::size_t>(magnet_frame_)]);
  tools.eca_orientation = quaternionOf(data.oMf[static_cast<std::size_t>(magnet_frame_)]);
  tools.probe_position = positionOf(data.oMf[static_cast<std::size_t>(probe_frame_)]);
  tools.probe_orientation = quaternionOf(data.oMf[static_cast<std::size_t>(probe_frame_)]);
  publisher_.publish(now, tools);

  const TaskPrioritySolver& solver = runtime_.solver();
  tasks_.count = 0;
  for (int k = 0; k < solver.hierarchy().size(); ++k) {
    const TaskReport& report = solver.report(TaskId(k));
    tasks_.add(solver.hierarchy().task(k).name(), report.enabled, report.active, report.error_norm,
               report.within_tolerance);
  }
  publisher_.publish(now, tasks_);

  const ContactForceController& contact = runtime_.contactForce();
  const ContactForceOutput& out = contact.output();
  FtWrenchSample ft;
  ft.raw = toTelemetry(state.ft_raw);
  ft.compensated = toTelemetry(out.contact.tip);
  publisher_.publish(now, ft);

  AdmittanceSample admittance;
  const AdaptiveAdmittance& adaptive = contact.admittance();
  admittance.active = state.touching;
  admittance.desired_position = positionOf(runtime_.touchTarget());
  admittance.desired_orientation = quaternionOf(runtime_.touchTarget());
  admittance.deformed_position = positionOf(out.admittance.compliant_pose);
  admittance.deformed_orientation = quaternionOf(out.admittance.compliant_pose);
  admittance.probe_position = tools.probe_position;
  admittance.stiffness = toTelemetry(out.admittance.stiffness);
  admittance.desired_wrench = toTelemetry(adaptive.desiredWrench());
  admittance.measured_wrench = toTelemetry(out.admittance.wrench);
  admittance.force_tolerance = adaptive.params().force_tolerance;
  publisher_.publish(now, admittance);

  VehicleControlSample control;
  control.velocity_mode = runtime_.vehicleController().velocityControl();
  control.desired_velocity = toTelemetry(Eigen::Matrix<double, 6, 1>(state.zeta.head<6>()));
  control.body_wrench = toTelemetry(state.body_wrench);
  control.feedforward_wrench = toTelemetry(state.feedforward_wrench);
  control.setThrusterSetpoints(state.thruster_setpoints);
  publisher_.publish(now, control);

  ContactDetectorSample detector;
  detector.surge_velocity = state.vehicle_velocity[0];
  detector.filtered_derivative = state.surge_acceleration;
  detector.threshold = contact_threshold_;
  detector.detected = state.surge_acceleration < contact_threshold_;
  publisher_.publish(now, detector);

  MissionPhaseSample phase;
  phase.phase.assign(runtime_.phase());
  phase.probe_point_index = runtime_.probePoint();
  phase.probe_points_total = static_cast<int>(runtime_.structureFix().probes.size());
  publisher_.publish(now, phase);
  publisher_.publishStats(now);
}

void MissionTelemetry::publishLocalization(double now) noexcept {
  if (localizer_.framesProcessed() != frames_seen_) {
    frames_seen_ = localizer_.framesProcessed();
    MarkerDetectionsSample markers;
    for (const mission::DetectedMarker& marker : localizer_.latestMarkers()) {
      markers.add(marker.id, marker.position);
    }
    publisher_.publish(now, markers);
  }
  if (localizer_.fitsAttempted() != fits_seen_) {
    fits_seen_ = localizer_.fitsAttempted();
    const CylinderFit& fit = localizer_.latestFit();
    CylinderFitSample sample;
    sample.converged = fit.ok();
    sample.centre = toTelemetry(fit.centre);
    sample.radius = fit.radius;
    sample.depth = fit.top_depth;
    sample.residual_rms = fit.residual_rms;
    sample.num_markers = static_cast<int>(fit.inlier_ids.size());
    publisher_.publish(now, sample);
  }
}

}  // namespace uvms::apps
