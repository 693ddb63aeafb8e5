#pragma once

// The end-of-mission summary of uvms_mission: what a person reads at the end
// of a run and what `--summary FILE` writes as JSON for the campaign tool and
// the e2e tests. The JSON schema is documented in docs/mission.md; every
// figure in it is computed by MissionMonitor from the run itself.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "apps/uvms_mission/realtime_report.hpp"
#include "mission/nodes/robot.hpp"

namespace uvms::apps {

/// One mission phase (SetPhase) and how long it ran [s].
struct PhaseRecord {
  std::string name;
  double start = 0.0;
  double duration = 0.0;
};

/// Contact-force statistics of one probe point. The "settled" figures are
/// over the last `settle_window` seconds of the point's last touch: the
/// window in which GoToCompliantPose decides the touch is done.
struct ProbePointRecord {
  int index = 0;             ///< 1-based, in probing order
  int attempts = 0;          ///< touches begun
  bool probed = false;       ///< a touch reached pose and force within tolerance
  double probed_time = 0.0;  ///< [s] mission time it did
  double desired_force = 0.0;
  double force_tolerance = 0.0;
  int samples = 0;            ///< control ticks in contact, all touches
  double rms_error = 0.0;     ///< [N] of force - desired over those ticks
  double peak_force = 0.0;    ///< [N]
  double settled_mean = 0.0;  ///< [N]
  double settled_min = 0.0;   ///< [N]
  double settled_max = 0.0;   ///< [N]
  bool within_band = false;   ///< settled_min and settled_max inside desired +- tolerance
  // Judged over the whole contact, not over the touch's own end condition
  // (1 s inside the band): "contact" is every control tick of a touch from
  // the first at which the force reached 10 % of the desired force.
  int contact_samples = 0;
  double contact_rms_error = 0.0;  ///< [N] of force - desired over the contact
  double overshoot = 0.0;          ///< [N] peak force above the desired one (0 if none)
  /// [s] from first contact to first entry into the band, the last touch's
  /// (negative: never entered)
  double time_to_band = -1.0;
  double in_band_fraction = 0.0;  ///< of the contact ticks, inside desired +- tolerance
  /// [N] the largest |force - desired| at the control rate during the
  /// windows of the point's CP readings (negative: no reading at the point)
  double cp_window_force_error = -1.0;
};

/// A settled CP reading at a probe point (RecordCpReading), and on the
/// simulator the field's true potential where the tip touched.
struct CpReadingRecord {
  mission::CpPointReading reading;
  /// [V] the simulated field at the tip (ground truth; NaN on the vehicle)
  double true_potential = 0.0;
};

/// A magnet attachment or detachment (simulator ground truth).
struct MagnetRecord {
  double time = 0.0;
  std::string type;  ///< "attached", "detached (force)", "detached (moment)", "released"
  std::string phase;
  int probe_point = 0;
  double tension = 0.0;  ///< [N]
  double moment = 0.0;   ///< [N m]
};

/// A device fault latched by the control tick (DeviceHealthMonitor), or a
/// failed attempt to release the magnet (device "magnet_release").
struct FaultRecord {
  std::string device;  ///< Device::name
  std::string reason;  ///< the device's reason, or what failed
  double time = 0.0;   ///< [s] when it latched (or, watched only, was reported)
  std::string phase;   ///< the mission phase then
  /// [s] when the device reported ok again (its fault stayed latched); -1: never
  double recovered = -1.0;
  double cleared = -1.0;  ///< [s] when the mission cleared the latch; -1: never
  /// False for a watched-only device (the CP meter, a navigation sensor, the
  /// camera): reported, never latched, so `recovered` ends it.
  bool latched = true;
  /// [s] when it began: the device's last valid feedback before it (a
  /// silent device is noticed a timeout later); negative: unknown, `time`.
  double start = -1.0;
};

/// Contacts of one collision body of the vehicle (hull part, arm link) with
/// the structure over the run (simulator ground truth). A contact is a run
/// of control ticks in whose physics steps the body touched.
struct BodyContactRecord {
  std::string body;           ///< its name in the plant's collision geometry
  int episodes = 0;           ///< separate contacts
  double max_force = 0.0;     ///< [N] largest contact force
  double contact_time = 0.0;  ///< [s] control periods spent touching
  /// [s] end of the first control period in which it touched
  double first_time = 0.0;
  std::string first_phase;    ///< the phase then
  int first_probe_point = 0;  ///< the probe point then (0: before the first)
};

/// The navigation estimate against the simulator's truth (on the vehicle:
/// not measured, samples = 0).
struct NavigationErrorRecord {
  long samples = 0;               ///< control ticks compared
  double initial_position = 0.0;  ///< [m] |p_estimate - p_true| at the first tick
  /// [m] of |e(t) - e(first tick)|, e = p_estimate - p_true: the drift
  double position_rms = 0.0;
  double position_max = 0.0;         ///< [m]
  double final_drift = 0.0;          ///< [m] |error at the end - error at the start|
  double heading_rms = 0.0;          ///< [rad]
  double heading_max = 0.0;          ///< [rad]
  double velocity_rms = 0.0;         ///< [m/s] body linear velocity
  double max_position_stddev = 0.0;  ///< [m] the filter's own horizontal one-sigma, largest
};

/// The vehicle when the tree ended (simulator ground truth), before anything
/// the app does afterwards: what the mission itself achieved.
struct TreeEndRecord {
  double time = 0.0;             ///< [s] mission time the tree ended
  double depth = 0.0;            ///< [m] of base_link
  bool surfaced = false;         ///< depth within the surfaced limit
  bool magnet_attached = false;  ///< the magnet still holds the structure
  double piston = 0.0;           ///< [m] piston extension (0: retracted)
  /// [rad] largest distance of an arm joint from its folded pose (the
  /// plant's trim configuration, which is the trajectories' folded pose).
  double arm_fold_error = 0.0;
  bool arms_folded = false;  ///< arm_fold_error within kArmsFoldedTolerance
};

/// [rad] An arm whose every joint is within this of its folded pose is
/// stowed inside the frame. ESTIMATE: 3 degrees, a few millimetres at the
/// Bravo's ~0.1 m links beyond the frame's clearance.
inline constexpr double kArmsFoldedTolerance = 0.05;

/// [m] The depth at which the vehicle counts as surfaced: the Surface node
/// of cp_survey.yaml ends within its 0.3 m tolerance of 0.5 m.
inline constexpr double kSurfacedDepth = 1.0;

/// What happened after the tree ended: a vehicle left below the surface
/// with its thrusters off floats up (positively buoyant), followed for a
/// bounded time.
struct AfterTreeRecord {
  bool floated_up = false;  ///< the vehicle was followed floating up
  double duration = 0.0;    ///< [s] of floating
};

/// One device's link over the run (the vehicle mode): what its driver
/// counted on the wire, and how regularly its feedback arrived as the
/// control tick saw it. A feedback update is a tick at which the device's
/// last-feedback time had moved; its gap is the time since the previous
/// one. Late: gaps longer than twice the median gap, i.e. at least one
/// expected sample missing or delayed.
struct LinkRecord {
  std::string name;     ///< the device's name (Device::name)
  std::string wire;     ///< its transport, e.g. "udp 127.0.0.1:6789", "slcan arm"
  double packets = 0;   ///< packets, frames or lines received and accepted
  double rejected = 0;  ///< received and refused (checksum, format)
  /// UDP only: datagrams from another source than the device, dropped
  double foreign = 0;
  /// UDP only: datagrams lost before delivery (truncated, empty, or the
  /// kernel's full receive queue behind the per-poll bound)
  double dropped = 0;
  long feedback_updates = 0;
  long late = 0;
  double median_gap = 0.0;  ///< [s]
  double max_gap = 0.0;     ///< [s] (includes the start-up wait's first gap)
};

/// Everything the summary reports.
struct MissionSummary {
  std::string outcome = "failed";  ///< "succeeded" or "failed"
  std::string reason;              ///< why it failed (empty on success)
  double mission_time = 0.0;       ///< [s] on the mission clock
  double wall_time = 0.0;          ///< [s] real time the run took
  bool recovered = false;          ///< the Abort recovery ran
  std::string abort_cause;         ///< the failed phase and leaf that started it
  /// At the end of the run, after the float-up (see tree_end for the state
  /// the tree itself left).
  bool surfaced = false;
  double final_depth = 0.0;  ///< [m]: on the vehicle, the navigation's estimate
  /// "simulator" (lock-step, the monitor reads the plant's truth) or
  /// "hardware" (the devices' drivers; no truth in this process).
  std::string world = "simulator";
  /// The simulator's truth at the tree's end and after it (absent on the
  /// vehicle: the emulator, which is the world there, reports its own).
  std::optional<TreeEndRecord> tree_end;
  std::optional<AfterTreeRecord> after_tree;
  std::vector<PhaseRecord> phases;
  std::vector<ProbePointRecord> probe_points;
  int probe_points_planned = 0;
  std::vector<CpReadingRecord> cp_readings;  ///< in the order they were taken
  std::vector<MagnetRecord> magnet_events;
  int detachments = 0;
  /// The bodies that touched the structure (empty: none did, or the vehicle).
  std::vector<BodyContactRecord> body_contacts;
  int tick_faults = 0;  ///< control ticks that held the vehicle (NaN, device fault)
  std::string first_fault;
  /// Every latched device fault and every failed magnet release, in order.
  std::vector<FaultRecord> faults;
  /// [N m] the largest tipping moment on the attached magnet over the run
  /// (simulator truth; -1 on the vehicle).
  double magnet_peak_moment = -1.0;
  std::vector<std::string> errors;  ///< BT runtime errors and failure messages
  std::string log_path;
  long log_errors = 0;    ///< failed writes, flushes and syncs of the log
  std::string log_error;  ///< the first, naming the file and errno (empty: none)
  /// CPU time of the control tick over the run (the thread's CPU clock) [s].
  double tick_cpu_median = 0.0;
  double tick_cpu_p99 = 0.0;
  double tick_cpu_max = 0.0;
  NavigationErrorRecord navigation;
  long overruns = 0;            ///< control-period overruns (vehicle clock)
  double worst_lateness = 0.0;  ///< [s]
  /// [s] mission time of the deadline the worst overrun missed (-1: none)
  double worst_lateness_at = -1.0;
  /// [s] largest delay from a release to the control thread's wake-up
  double worst_wakeup_latency = 0.0;
  std::vector<LinkRecord> links;  ///< the vehicle mode's devices (empty on the simulator)
  /// The vehicle mode's overruns explained, machine latency, threads.
  std::optional<RealtimeReport> realtime;
  std::string scenario;
  long long seed = 0;
};

/// Writes the summary as one JSON object (docs/mission.md).
void writeSummaryJson(const MissionSummary& summary, std::ostream& out);
/// Prints it for a person: phases, probe points, magnet events, outcome.
void printSummary(const MissionSummary& summary, std::ostream& out);

}  // namespace uvms::apps
