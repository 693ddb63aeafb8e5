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
                                   const mission::MissionProgress& progress,
                                   const mission::LocalizerObservations& localizer,
                                   double contact_threshold)
    : publisher_(publisher),
      runtime_(runtime),
      progress_(progress),
      localizer_(localizer),
      contact_threshold_(contact_threshold),
      magnet_frame_(runtime.pipeline().model().roleFrame("magnet")),
      probe_frame_(runtime.pipeline().model().roleFrame("probe_tip")) {}

template <typename Sample>
void MissionTelemetry::send(double now, const Sample& sample) noexcept {
  const PublishStatus status = publisher_.publish(now, sample);
  if (status != PublishStatus::kQueued && status != PublishStatus::kNotDue) {
    ++refused_;
  }
}

void MissionTelemetry::publishTick(double now) noexcept {
  const mission::TickState& state = runtime_.state();
  const mission::SensedState& sensed = state.sensed;
  const mission::ControlPipeline& pipeline = runtime_.pipeline();
  const Model& model = pipeline.model();

  VehicleStateSample vehicle;
  vehicle.position = positionOf(sensed.vehicle_pose);
  vehicle.orientation = quaternionOf(sensed.vehicle_pose);
  vehicle.velocity = toTelemetry(sensed.vehicle_velocity);
  vehicle.position_stddev = sensed.navigation.position_stddev;
  vehicle.heading_stddev = sensed.navigation.heading_stddev;
  vehicle.missing_aiding = static_cast<int>(sensed.navigation.missing_aiding);
  vehicle.anchored = state.anchored;
  send(now, vehicle);

  joints_.count = 0;
  for (int i = 0; i < model.nq; ++i) {
    joints_.add(
        model.joints[static_cast<std::size_t>(model.q_joints[static_cast<std::size_t>(i)])].name,
        sensed.q[i], sensed.qdot[i], sensed.effort[i]);
  }
  send(now, joints_);

  ToolPosesSample tools;
  const Data& data = pipeline.data();
  tools.eca_position = positionOf(data.oMf[static_cast<std::size_t>(magnet_frame_)]);
  tools.eca_orientation = quaternionOf(data.oMf[static_cast<std::size_t>(magnet_frame_)]);
  tools.probe_position = positionOf(data.oMf[static_cast<std::size_t>(probe_frame_)]);
  tools.probe_orientation = quaternionOf(data.oMf[static_cast<std::size_t>(probe_frame_)]);
  send(now, tools);

  const TaskPrioritySolver& solver = pipeline.taskPriority().solver();
  tasks_.count = 0;
  for (int k = 0; k < solver.hierarchy().size(); ++k) {
    const TaskReport& report = solver.report(TaskId(k));
    tasks_.add(solver.hierarchy().task(k).name(), report.enabled, report.active, report.error_norm,
               report.within_tolerance);
  }
  send(now, tasks_);

  const ContactForceController& contact = pipeline.contact().controller();
  const ContactForceOutput& out = contact.output();
  FtWrenchSample ft;
  ft.raw = toTelemetry(sensed.ft_raw);
  ft.compensated = toTelemetry(out.contact.tip);
  send(now, ft);

  AdmittanceSample admittance;
  const AdaptiveAdmittance& adaptive = contact.admittance();
  admittance.active = state.contact.touching;
  admittance.desired_position = positionOf(pipeline.contact().desiredFrame());
  admittance.desired_orientation = quaternionOf(pipeline.contact().desiredFrame());
  admittance.deformed_position = positionOf(out.admittance.compliant_pose);
  admittance.deformed_orientation = quaternionOf(out.admittance.compliant_pose);
  admittance.probe_position = tools.probe_position;
  admittance.stiffness = toTelemetry(out.admittance.stiffness);
  admittance.desired_wrench = toTelemetry(adaptive.desiredWrench());
  admittance.measured_wrench = toTelemetry(out.admittance.wrench);
  admittance.force_tolerance = adaptive.params().force_tolerance;
  send(now, admittance);

  VehicleControlSample control;
  control.velocity_mode = pipeline.vehicleActuation().controller().velocityControl();
  control.desired_velocity = toTelemetry(Eigen::Matrix<double, 6, 1>(state.zeta.head<6>()));
  control.body_wrench = toTelemetry(state.body_wrench);
  control.feedforward_wrench = toTelemetry(Eigen::Matrix<double, 6, 1>(state.contact.feedforward));
  control.setThrusterSetpoints(state.commands.thruster_setpoints);
  send(now, control);

  ContactDetectorSample detector;
  detector.surge_velocity = sensed.vehicle_velocity[0];
  detector.filtered_derivative = state.surge_acceleration;
  detector.threshold = contact_threshold_;
  detector.detected = state.surge_acceleration < contact_threshold_;
  send(now, detector);

  MissionPhaseSample phase;
  phase.phase.assign(progress_.phase());
  phase.probe_point_index = progress_.probePoint();
  phase.probe_points_total = static_cast<int>(runtime_.structureFix().probes.size());
  send(now, phase);
  if (const PublishStatus stats = publisher_.publishStats(now);
      stats != PublishStatus::kQueued && stats != PublishStatus::kNotDue) {
    ++refused_;
  }
}

void MissionTelemetry::publishLocalization(double now) noexcept {
  if (localizer_.framesProcessed() != frames_seen_) {
    frames_seen_ = localizer_.framesProcessed();
    MarkerDetectionsSample markers;
    for (const mission::DetectedMarker& marker : localizer_.latestMarkers()) {
      markers.add(marker.id, marker.position);
    }
    send(now, markers);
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
    send(now, sample);
  }
}

}  // namespace uvms::apps
