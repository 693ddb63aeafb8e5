"""uvms_mission --sim end to end: the default CP-survey scenario, the same
without the reaction feed-forward, a run killed half-way, and the report
tool on a mission's own log.

What the mission should do comes from the configuration, not from a run:
the six probe points of apps/config/localization.yaml, the desired force and
tolerance of apps/config/girona1000.yaml and force.yaml, the telemetry rates
of apps/config/telemetry.yaml. Counts are taken from the LCM log with the
`lcm` package, which nobody here wrote.

Environment (tests/e2e/CMakeLists.txt): UVMS_MISSION (the binary),
UVMS_LCM_PYTHON (generated uvms_lcm package), UVMS_SOURCE_DIR.
"""

import json
import os
import signal
import struct
import subprocess
import sys
import time
from collections import Counter

import lcm
import pytest
import yaml

MISSION = os.environ["UVMS_MISSION"]
NAV = os.environ["UVMS_NAV"]
TYPES = os.environ["UVMS_LCM_PYTHON"]
SOURCE = os.environ["UVMS_SOURCE_DIR"]
CONFIG = os.path.join(SOURCE, "apps", "config")
PHASES = ["localize", "approach", "dock", "probe", "undock", "surface"]

sys.path.insert(0, TYPES)
import uvms_lcm  # noqa: E402

TYPE_BY_FINGERPRINT = {cls._get_packed_fingerprint(): cls
                       for cls in (getattr(uvms_lcm, n) for n in dir(uvms_lcm) if n.endswith("_t"))}


def load_yaml(name):
    with open(os.path.join(CONFIG, name)) as f:
        return yaml.safe_load(f)


def run_mission(out_dir, *extra, check_code=None):
    summary = out_dir / "summary.json"
    log = out_dir / "mission.lcmlog"
    result = subprocess.run(
        [MISSION, "--sim", "--summary", str(summary), "--log", str(log), *extra],
        cwd=out_dir, capture_output=True, text=True, timeout=1200)
    if check_code is not None:
        assert result.returncode == check_code, result.stdout + result.stderr
    with open(summary) as f:
        return result, json.load(f), log


def read_log(path):
    """[(channel, utime of the message [us], message)] in log order."""
    events = []
    for event in lcm.EventLog(str(path), "r"):
        cls = TYPE_BY_FINGERPRINT.get(event.data[:8])
        if cls is not None:
            message = cls.decode(event.data)
            events.append((event.channel, message.utime, message))
    return events


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("default")
    result, summary, log = run_mission(out, check_code=0)
    return result, summary, read_log(log), log


@pytest.fixture(scope="module")
def uncompensated_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("no_feedforward")
    result, summary, log = run_mission(out, "--set", "mission.feedforward_factor=0",
                                       check_code=1)
    return result, summary, read_log(log)


# docs/mission.md, "Touch metrics": fixed before any run measured them, in
# apps/config/touch_acceptance.yaml.
TOUCH_ACCEPTANCE = load_yaml("touch_acceptance.yaml")
TOUCH_THRESHOLDS = {metric: rule.get("max", rule.get("min"))
                    for metric, rule in TOUCH_ACCEPTANCE["thresholds"].items()}


def test_default_mission_touches_meet_the_whole_contact_thresholds(default_run):
    _, summary, _, _ = default_run
    assert set(TOUCH_THRESHOLDS) == {"contact_rms_error", "overshoot", "time_to_band",
                                     "in_band_fraction", "cp_window_force_error"}
    for p in summary["probe_points"]:
        assert p["contact_samples"] > 100, p
        assert p["overshoot"] <= TOUCH_THRESHOLDS["overshoot"], p
        assert 0.0 <= p["time_to_band"] <= TOUCH_THRESHOLDS["time_to_band"], p
        assert p["in_band_fraction"] >= TOUCH_THRESHOLDS["in_band_fraction"], p
        assert 0.0 <= p["cp_window_force_error"] <= TOUCH_THRESHOLDS["cp_window_force_error"], p


# docs/mission.md, "Touch metrics": on the plant's default mismatch (the
# camera's calibration error above all) the probe hits, rebounds to a third
# of the force and creeps back over a second and a half, and the RMS error
# over the whole contact passed 4 N at four points. Since issue 19 the touch
# is held while the CP reading settles (about 1.1 s more in the band), which
# brings the whole-contact RMS under 4 N on this run: the arrival is no
# better, the contact longer (docs/mission.md says so).
def test_default_mission_touches_meet_the_whole_contact_rms_threshold(default_run):
    _, summary, _, _ = default_run
    for p in summary["probe_points"]:
        assert p["contact_rms_error"] <= TOUCH_THRESHOLDS["contact_rms_error"], p


def test_default_mission_ends_at_the_surface_by_its_own_tree(default_run):
    # Surfaced by the Surface node, magnet released: not by the float-up
    # that follows a tree that ended below the surface.
    _, summary, _, _ = default_run
    assert summary["tree_end"]["surfaced"] and not summary["after_tree"]["floated_up"]
    assert not summary["tree_end"]["magnet_attached"]
    assert summary["tree_end"]["piston"] < 0.005
    assert summary["tree_end"]["arms_folded"], summary["tree_end"]


def test_default_mission_runs_every_phase_in_order(default_run):
    result, summary, _, _ = default_run
    assert summary["outcome"] == "succeeded", result.stdout
    assert [p["name"] for p in summary["phases"]] == PHASES
    assert all(p["duration"] > 0 for p in summary["phases"])
    # cp_survey.yaml's Surface: depth 0.5 m, within its default tolerance of
    # 0.3 m (mission/nodes/vehicle_nodes.cpp).
    assert summary["surfaced"] and summary["final_depth"] <= 0.5 + 0.3
    assert not summary["recovered"]
    assert summary["tick_faults"] == 0
    assert summary["errors"] == []


def test_default_mission_probes_every_point_inside_the_force_band(default_run):
    _, summary, events, _ = default_run
    planned = len(load_yaml("localization.yaml")["setpoints"]["probes"])
    assert planned == 6
    desired = load_yaml("girona1000.yaml")["mission"]["contact_force"]
    tolerance = load_yaml("force.yaml")["admittance"]["force_tolerance"]
    assert summary["probe_points_planned"] == planned
    points = summary["probe_points"]
    assert [p["index"] for p in points] == list(range(1, planned + 1))
    for p in points:
        assert p["probed"], p
        assert p["desired_force"] == desired
        assert desired - tolerance <= p["settled_min"] <= p["settled_max"] <= desired + tolerance, p
    # The same count from the log, by the lcm package.
    probed = [m.probe_point_index for _, _, m in events
              if isinstance(m, uvms_lcm.mission_event_t) and m.kind == "point_probed"]
    assert probed == list(range(1, planned + 1))
    # And the force itself, from the admittance channel (50 Hz): each touch is
    # a run of messages with the compliant touch active; in the last second of
    # each, every measured force is inside the band.
    touches, current = [], []
    for _, utime, m in events:
        if isinstance(m, uvms_lcm.admittance_state_t):
            if m.active:
                current.append((utime / 1e6, m.measured_wrench[2]))
            elif current:
                touches.append(current)
                current = []
    assert len(touches) == planned
    for touch in touches:
        end = touch[-1][0]
        last_second = [f for t, f in touch if t > end - 1.0 + 1e-6]
        assert len(last_second) >= 45
        assert all(abs(f - desired) <= tolerance for f in last_second), last_second
    assert summary["detachments"] == 0


# docs/cp_survey.md: the scenario's meter (apps/config/sim/default_scenario.yaml)
# and the under-protected spot placed on the fourth probe point by choice.
CP_SURVEY = load_yaml("sim/default_scenario.yaml")["cp_survey"]
PROTECTED_AT_OR_BELOW = -0.80  # [V] vs Ag/AgCl/seawater, DNV-RP-B401


def test_default_mission_records_six_settled_cp_readings_matching_the_field(default_run):
    _, summary, events, _ = default_run
    setpoints = load_yaml("localization.yaml")["setpoints"]["probes"]
    noise = CP_SURVEY["meter"]["noise"]
    readings = summary["cp_readings"]
    assert [r["point"] for r in readings] == list(range(1, len(setpoints) + 1))
    desired = load_yaml("girona1000.yaml")["mission"]["contact_force"]
    tolerance = load_yaml("force.yaml")["admittance"]["force_tolerance"]
    for r, setpoint in zip(readings, setpoints):
        # The mean of about ten readings of the settled meter: within its
        # noise of the simulated field at the tip (3 sigma of one reading).
        assert abs(r["potential"] - r["true_potential"]) <= 3 * noise, r
        assert r["spread"] <= 3 * noise and r["samples"] >= 8, r
        assert r["reference_electrode"] == CP_SURVEY["meter"]["reference_electrode"]
        assert desired - tolerance <= r["force_min"] <= r["force_mean"] <= r["force_max"] \
            <= desired + tolerance, r
        # Where the tip touched, from the controller's own fit: its setpoint,
        # within the touch's position tolerance (3 cm) on a 4.5 m radius.
        assert abs(r["angle"] - setpoint["angle"]) <= 0.03 / 4.5, (r, setpoint)
        assert abs(r["height"] - setpoint["height"]) <= 0.03, (r, setpoint)
        assert r["window_start"] < r["time"]
    # The scenario's choice: the fourth point lies on an under-protected
    # spot, the others on protected steel.
    under = [r["point"] for r in readings if r["potential"] > PROTECTED_AT_OR_BELOW]
    assert under == [4], readings
    # The same readings on the telemetry channel of the log.
    logged = [m for _, _, m in events if isinstance(m, uvms_lcm.cp_reading_t)]
    assert [m.probe_point_index for m in logged] == [r["point"] for r in readings]
    for m, r in zip(logged, readings):
        assert m.potential == pytest.approx(r["potential"], abs=1e-12)
        assert m.reference_electrode == r["reference_electrode"]


@pytest.fixture(scope="module")
def unpunctured_run(tmp_path_factory):
    # A coating the 20 N touch cannot puncture (30 N): the tip rests on it
    # and the meter's circuit stays open.
    out = tmp_path_factory.mktemp("unpunctured")
    result, summary, log = run_mission(
        out, "--quiet", "--set", "scenario.cp_survey.coating.puncture_force=30", check_code=1)
    return result, summary, read_log(log)


def test_a_touch_that_does_not_puncture_the_coating_is_no_reading_and_is_retouched(
        unpunctured_run):
    result, summary, events = unpunctured_run
    assert summary["cp_readings"] == [], summary["cp_readings"]
    first = summary["probe_points"][0]
    # The force was there (GoToCompliantPose succeeded), the reading never
    # settled; the tree's retry touched again, then gave the point up.
    assert first["probed"] and first["attempts"] == 2, first
    failures = [m.text for _, _, m in events
                if isinstance(m, uvms_lcm.mission_event_t) and m.kind == "retry"
                and "CP reading" in m.text]
    assert failures == ["CP reading at probe point 1 failed"] * 2, failures
    assert any("did not settle" in e for e in summary["errors"]), summary["errors"]
    assert summary["recovered"] and "probe" in summary["abort_cause"], result.stdout
    assert summary["tree_end"]["surfaced"]


def test_a_lost_cp_meter_fails_the_readings_not_the_vehicle(default_run, tmp_path):
    # The meter's link cut from the middle of the second point's touch on:
    # its watchdog faults the device, RecordCpReading fails with the
    # device's reason, the tree re-touches and gives up, and the vehicle was
    # never held for it (the meter is the survey's instrument, not the
    # vehicle's).
    _, default_summary, _, _ = default_run
    start = default_summary["cp_readings"][0]["time"] + 2.0
    assert start < default_summary["cp_readings"][1]["window_start"]
    fault = f"scenario.faults=[{{type: dropout, device: cp_meter, start: {start}}}]"
    result, summary, _ = run_mission(tmp_path, "--quiet", "--set", fault, check_code=1)
    assert [r["point"] for r in summary["cp_readings"]] == [1], summary["cp_readings"]
    assert summary["tick_faults"] == 0, summary["first_fault"]
    assert any("the CP meter is not ok: feedback timeout" in e for e in summary["errors"]), \
        summary["errors"]
    assert summary["probe_points"][1]["attempts"] == 2
    assert summary["recovered"] and summary["tree_end"]["surfaced"], result.stdout


def test_default_mission_log_holds_every_channel_at_its_rate(default_run):
    _, summary, events, _ = default_run
    telemetry = load_yaml("telemetry.yaml")["telemetry"]
    rates = telemetry["rates"]
    prefix = telemetry["channel_prefix"]
    groups = {"VEHICLE_STATE": "state", "JOINT_STATE": "state", "TOOL_POSES": "state",
              "TASK_STATUS": "tasks", "FT_WRENCH": "force", "ADMITTANCE": "force",
              "VEHICLE_CONTROL": "control", "CONTACT_DETECTOR": "control",
              "MISSION_PHASE": "mission", "TELEMETRY_STATS": "stats"}
    counts = Counter(channel for channel, _, _ in events)
    duration = summary["mission_time"]
    for suffix, group in groups.items():
        expected = rates[group] * duration
        assert abs(counts[prefix + suffix] - expected) <= 0.02 * expected + 2, (suffix, counts)
    for suffix in ["BT_EVENT", "MISSION_EVENT", "MARKER_DETECTIONS", "CYLINDER_FIT", "CP_READING",
                   "HEALTH"]:
        assert counts[prefix + suffix] > 0, suffix
    # A run without faults: every device came up and none latched.
    assert summary["faults"] == []
    health = [m for channel, _, m in events if channel == prefix + "HEALTH"]
    assert not any(m.latched or m.change == "latched" for m in health)
    assert {m.device for m in health if m.state == "ok"} >= {
        "eca", "bravo", "piston", "thrusters", "ft_sensor", "navigation",
        "ins", "dvl", "pressure", "gps", "camera"}
    # The watched-only sensors stayed ok too: none reported a fault.
    assert not any(m.state == "fault" for m in health), [
        (m.device, m.reason) for m in health if m.state == "fault"]
    # Periodic messages are stamped with the mission clock at their rate.
    stamps = [utime for channel, utime, _ in events if channel == prefix + "VEHICLE_STATE"]
    steps = {b - a for a, b in zip(stamps, stamps[1:])}
    assert steps == {int(round(1e6 / rates["state"]))}


def test_without_feedforward_the_magnet_detaches_while_probing_and_the_recovery_surfaces(
        uncompensated_run, default_run):
    # The scenario's magnet is the physical estimate of docs/mission.md ("The
    # magnet's strength"), not a figure chosen for this test: uncompensated,
    # the probe's reaction about the magnet tips it off, by moment, once the
    # first touches have been made (this seed: after 4 of 6 points; the
    # 200-seed campaign of docs/mission.md: 0 to 6, mostly 3; asserted here:
    # at least the first).
    result, summary, events = uncompensated_run
    assert summary["outcome"] == "failed"
    assert summary["detachments"] >= 1, result.stdout
    first = next(m for m in summary["magnet_events"] if m["type"].startswith("detached"))
    assert first["phase"] == "probe"
    holding_moment = load_yaml("sim/default_scenario.yaml")["magnet"]["holding_moment"]
    assert first["type"] == "detached (moment)" and first["moment"] >= holding_moment, first
    probed_before = [p for p in summary["probe_points"]
                     if p["probed"] and p["probed_time"] < first["time"]]
    assert probed_before and probed_before[0]["index"] == 1, summary["probe_points"]
    assert summary["recovered"]
    assert "probe" in summary["abort_cause"]
    assert [p["name"] for p in summary["phases"]][-1] == "abort"
    assert summary["surfaced"]
    kinds = [m.kind for _, _, m in events if isinstance(m, uvms_lcm.mission_event_t)]
    assert "detached" in kinds and "abort" in kinds
    # The compensated run, same scenario and seed: no detachment.
    assert default_run[1]["detachments"] == 0


def test_a_failed_last_touch_fails_the_mission_and_the_recovery_surfaces(default_run, tmp_path):
    # The F/T sensor's reading jumps by 40 N along the probe axis once the
    # fifth point is probed (a fault its tare before the survey cannot see):
    # the last touch cannot hold the force in its band and fails. With the
    # setpoint stack already empty, the old tree ended the survey as a
    # success; the last point's failure must fail the probing phase.
    _, default_summary, _, _ = default_run
    points = default_summary["probe_points"]
    assert len(points) == 6
    start = points[4]["probed_time"] + 1.5
    assert start < points[5]["probed_time"] - 3.0  # before the last touch began
    fault = f"scenario.faults=[{{type: ft_bias_step, wrench: [0, 0, 40, 0, 0, 0], start: {start}}}]"
    result, summary, _ = run_mission(tmp_path, "--quiet", "--set", fault, check_code=1)
    assert summary["outcome"] == "failed"
    assert "probe" in summary["abort_cause"], result.stdout
    assert [p["probed"] for p in summary["probe_points"]] == [True] * 5 + [False]
    assert summary["recovered"]
    end = summary["tree_end"]
    assert end["surfaced"] and not end["magnet_attached"] and end["arms_folded"], end


@pytest.mark.parametrize("trim", [True, False])
def test_docked_in_a_current_the_held_trim_keeps_the_load_off_the_magnet(tmp_path, trim):
    # 0.08 m/s from the north: on the way in the velocity loops resist its
    # drag; docked, surge, sway and yaw are in thrust mode. With the trim
    # they keep applying what they spent (libuvms/vehicle/trim_estimator.hpp)
    # and the survey is made; without it the drag acts on the magnet, 1.4 m
    # from the hull's centre, and tips it off while probing (measured on the
    # default seed; docs/mission.md, "The trim").
    result, summary, _ = run_mission(
        tmp_path, "--quiet", "--set", "scenario.current=[0.08, 0, 0]",
        "--set", f"vehicle_controller.trim.enabled={'true' if trim else 'false'}")
    if trim:
        assert result.returncode == 0, result.stdout + result.stderr
        assert summary["detachments"] == 0
        assert [p["probed"] for p in summary["probe_points"]] == [True] * 6
    else:
        assert result.returncode == 1, result.stdout + result.stderr
        first = next(m for m in summary["magnet_events"] if m["type"].startswith("detached"))
        assert first["phase"] == "probe" and first["type"] == "detached (moment)", first
        end = summary["tree_end"]
        assert end["surfaced"] and not end["magnet_attached"] and end["arms_folded"], end


def test_a_magnet_that_does_not_hold_fails_the_attachment_test_while_docking(tmp_path):
    # 1 N of holding force: the magnet touches, but the attachment test's
    # backwards push (task 4's feed-forward) pulls the vehicle off. The
    # mission must stop at docking, before the Bravo ever presses.
    result, summary, _ = run_mission(tmp_path, "--quiet", "--set", "scenario.magnet.holding_force=1",
                                     check_code=1)
    assert summary["outcome"] == "failed"
    assert "TestAttachment" in summary["abort_cause"], result.stdout
    assert "dock" in summary["abort_cause"]
    assert "probe" not in [p["name"] for p in summary["phases"]]
    assert summary["probe_points"] == []


def test_a_killed_mission_leaves_a_readable_log(tmp_path):
    log = tmp_path / "killed.lcmlog"
    process = subprocess.Popen([MISSION, "--sim", "--quiet", "--log", str(log), "--realtime"],
                               cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    # Paced to the wall clock, the mission is still localizing after a few
    # seconds; the log is flushed every 0.1 s of real time.
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and (not log.exists() or log.stat().st_size < 200_000):
        assert process.poll() is None, process.stderr.read()
        time.sleep(0.05)
    process.send_signal(signal.SIGKILL)
    process.wait(timeout=30)
    assert process.returncode == -signal.SIGKILL
    # Every complete event decodes; an event cut by the kill can only be the
    # last one.
    events = []
    try:
        for event in lcm.EventLog(str(log), "r"):
            events.append(event)
    except (IOError, ValueError, struct.error):
        pass
    assert len(events) > 500
    decoded = [TYPE_BY_FINGERPRINT[e.data[:8]].decode(e.data) for e in events[:-1]]
    assert len(decoded) == len(events) - 1
    channels = {e.channel for e in events}
    assert "UVMS_VEHICLE_STATE" in channels and "UVMS_BT_EVENT" in channels


def test_the_report_tool_reads_the_mission_log(default_run, tmp_path):
    _, summary, _, log = default_run
    report = os.path.join(SOURCE, "tools", "report", "uvms_report.py")
    summary_path = tmp_path / "mission_summary.json"
    summary_path.write_text(json.dumps(summary))
    subprocess.run([sys.executable, report, str(log), "--out", str(tmp_path), "--types", TYPES,
                    "--summary", str(summary_path)],
                   check=True, timeout=600, capture_output=True)
    with open(tmp_path / "summary.json") as f:
        report_summary = json.load(f)
    for name in report_summary["figures"]:
        with open(tmp_path / name, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert report_summary["detachments"] == summary["detachments"]
    touches = sum(p["attempts"] for p in summary["probe_points"])
    assert len(report_summary["touch_figures"]) == touches
    assert report_summary["mission"]["tree_end"] == summary["tree_end"]

    # The report's touch metrics are a second computation, from the log's
    # force samples (50 Hz: every other control tick, the same tip force),
    # of what the monitor computed at the control rate (100 Hz). Sampled at
    # half the rate the figures differ by what a 10 ms tick can hold: the
    # contact's start and the band's entry each by one tick, a peak between
    # two logged samples (at most the monitor's, and the force moves less
    # than 0.5 N in 10 ms), the RMS and the in-band share of a noisy signal
    # over half its samples.
    points = report_summary["touch_acceptance"]["points"]
    assert [p["point"] for p in points] == [p["index"] for p in summary["probe_points"]]
    for mine, theirs in zip(points, summary["probe_points"]):
        assert abs(2 * mine["contact_samples"] - theirs["contact_samples"]) <= 3 * mine["touches"]
        assert mine["contact_rms_error"] == pytest.approx(theirs["contact_rms_error"], abs=0.2)
        assert theirs["overshoot"] - 0.5 <= mine["overshoot"] <= theirs["overshoot"] + 1e-9
        assert mine["time_to_band"] == pytest.approx(theirs["time_to_band"], abs=0.02)
        assert mine["in_band_fraction"] == pytest.approx(theirs["in_band_fraction"], abs=0.03)
        # The largest error over the CP window: at most the monitor's (half
        # its samples), and the force moves less than 0.5 N in 10 ms.
        assert theirs["cp_window_force_error"] - 0.5 <= mine["cp_window_force_error"] \
            <= theirs["cp_window_force_error"] + 1e-9
        # A point is accepted exactly when none of its own figures breaks a
        # threshold (the default plant breaks the contact RMS at some points).
        meets = (mine["contact_rms_error"] <= TOUCH_THRESHOLDS["contact_rms_error"]
                 and mine["overshoot"] <= TOUCH_THRESHOLDS["overshoot"]
                 and 0.0 <= mine["time_to_band"] <= TOUCH_THRESHOLDS["time_to_band"]
                 and mine["in_band_fraction"] >= TOUCH_THRESHOLDS["in_band_fraction"]
                 and mine["cp_window_force_error"] <= TOUCH_THRESHOLDS["cp_window_force_error"])
        assert mine["accepted"] == meets, mine


def test_the_cp_report_flags_the_under_protected_point(default_run, tmp_path):
    _, summary, _, log = default_run
    report = os.path.join(SOURCE, "tools", "report", "uvms_cp_report.py")
    summary_path = tmp_path / "mission_summary.json"
    summary_path.write_text(json.dumps(summary))
    result = subprocess.run([sys.executable, report, str(log), "--out", str(tmp_path),
                             "--types", TYPES, "--summary", str(summary_path)],
                            check=True, timeout=600, capture_output=True, text=True)
    assert "6 readings, 1 under-protected" in result.stdout, result.stdout
    with open(tmp_path / "cp_report.json") as f:
        cp = json.load(f)
    verdicts = {p["point"]: p["verdict"] for p in cp["points"]}
    assert verdicts == {1: "protected", 2: "protected", 3: "protected", 4: "UNDER-PROTECTED",
                        5: "protected", 6: "protected"}
    for mine, theirs in zip(cp["points"], summary["cp_readings"]):
        assert mine["potential"] == pytest.approx(theirs["potential"], abs=1e-12)
        assert mine["true_potential"] == theirs["true_potential"]
        # The report's own force error over the window, from the log's 50 Hz
        # samples, inside the band the reading was taken in.
        assert mine["window_force_samples"] >= 45 and mine["window_force_error"] <= 2.0, mine
    with open(tmp_path / "cp_readings.csv") as f:
        rows = f.read().splitlines()
    assert len(rows) == 7 and rows[4].split(",")[0] == "4" and "UNDER-PROTECTED" in rows[4]
    with open(tmp_path / "cp_map.png", "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert "| 4 | -0.7" in (tmp_path / "cp_report.md").read_text()


@pytest.mark.parametrize("args, expected", [
    (["--set", "mission.feedforward_factor=2"],
     "girona1000.yaml: mission.feedforward_factor: value 2 out of range"),
    (["--set", "misson.contact_force=10"], "no key 'misson'"),
    (["--set", "scenario.current=[.nan, 0, 0]"], "default_scenario.yaml: current"),
    (["--set", "force.admittance.force_tolerance=-1"], "force.yaml: admittance.force_tolerance"),
    (["--set", "mission.contact_force"], "expected KEY.PATH=VALUE"),
    (["--tree", "BROKEN_TREE"], "broken_tree.yaml:3"),
])
def test_bad_input_is_named_and_nothing_runs(tmp_path, args, expected):
    broken = tmp_path / "broken_tree.yaml"
    broken.write_text("main_tree: T\ntrees:\n  T: {root: {type: NoSuchNode}}\n")
    args = [str(broken) if a == "BROKEN_TREE" else a for a in args]
    result = subprocess.run([MISSION, "--sim", "--log", str(tmp_path / "x.lcmlog"), *args],
                            cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert result.returncode == 2, result.stdout + result.stderr
    assert expected in result.stderr, result.stderr
    assert not (tmp_path / "x.lcmlog").exists()  # rejected before anything started


@pytest.mark.parametrize("args, expected", [
    ([], "give one of --sim (the built-in simulator) and --hardware FILE"),
    (["--sim", "--hardware", "hw.yaml"], "give one of --sim"),
    (["--hardware", "hw.yaml", "--seed", "3"], "--seed is for --sim only"),
    (["--hardware", "hw.yaml", "--record-nav", "n.rec"], "--record-nav is for --sim only"),
    (["--sim", "--realtime", "--rt-priority", "10", "--rt-witness"],
     "--rt-witness needs --hardware and --realtime --rt-priority 1-98"),
    (["--hardware", "hw.yaml", "--rt-witness"], "--rt-witness needs --hardware and --realtime"),
])
def test_the_world_is_chosen_explicitly(tmp_path, args, expected):
    result = subprocess.run([MISSION, *args], cwd=tmp_path, capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 2, result.stdout + result.stderr
    assert expected in result.stderr, result.stderr


def test_a_lost_arm_holds_the_vehicle_names_the_device_and_floats_it_up(tmp_path):
    result, summary, log = run_mission(
        tmp_path, "--set", "scenario.faults=[{type: dropout, device: bravo, start: 60}]",
        check_code=1)
    assert summary["tick_faults"] > 0
    assert summary["first_fault"].startswith("device_fault (bravo: "), summary["first_fault"]
    assert [f["device"] for f in summary["faults"]] == ["bravo"], summary["faults"]
    assert summary["surfaced"], result.stdout
    # The summary keeps what the tree left apart from what followed it.
    assert summary["tree_end"]["surfaced"] == (not summary["after_tree"]["floated_up"])
    # A Bravo without its link cannot fold: the summary says so.
    assert not summary["tree_end"]["arms_folded"], summary["tree_end"]
    events = read_log(log)
    errors = [m.text for _, _, m in events
              if isinstance(m, uvms_lcm.mission_event_t) and m.kind == "error"]
    assert any("bravo" in text for text in errors), errors
    # The log runs to the end of the mission: nothing lost after the fault.
    last = max(utime for _, utime, _ in events) / 1e6
    assert last >= summary["mission_time"] - 1.0


# Safe state per phase (docs/reliability.md). Thresholds fixed before these
# tests first ran: the magnet's cited holding moment (the scenario's
# magnet.holding_moment, 11 N m, derived in docs/mission.md "The magnet's
# strength") is the limit the tipping moment must stay below while attached;
# the reactive health check must start the recovery within two tree ticks
# (0.2 s at rates.tree = 10 Hz) of the latch; a device's watchdog latches
# its fault within 1 s of the dropout (the sim devices' timeouts are at most
# 0.5 s, girona1000_plant.yaml).
HOLDING_MOMENT = load_yaml("sim/default_scenario.yaml")["magnet"]["holding_moment"]
REACTION_TIME = 0.2  # [s]
LATCH_TIME = 1.0     # [s]


def health_events(log):
    return [(utime / 1e6, m) for _, utime, m in read_log(log)
            if isinstance(m, uvms_lcm.device_health_t)]


def phase_start(summary, name):
    return next(p["start"] for p in summary["phases"] if p["name"] == name)


def assert_held_until_released(summary):
    """The magnet never tipped or pulled off: it stayed on until the abort's
    deliberate release, with its tipping moment below the holding moment."""
    assert summary["detachments"] == 0, summary["magnet_events"]
    types = [(m["type"], m["phase"]) for m in summary["magnet_events"]]
    assert types == [("attached", "dock"), ("released", "abort")], types
    assert 0.0 <= summary["magnet_peak_moment"] < HOLDING_MOMENT, summary["magnet_peak_moment"]
    assert not summary["tree_end"]["magnet_attached"]


@pytest.fixture(scope="module")
def bravo_dropout_while_probing(default_run, tmp_path_factory):
    # The Bravo's link cut while the probe presses at the second point (in
    # the second CP reading's window): the hardware-in-the-loop finding of
    # issue 21.
    start = default_run[1]["cp_readings"][1]["window_start"] + 0.3
    out = tmp_path_factory.mktemp("bravo_probing")
    result, summary, log = run_mission(
        out, "--quiet", "--set", f"scenario.faults=[{{type: dropout, device: bravo, start: {start}}}]",
        check_code=1)
    return start, result, summary, log


def test_a_bravo_dropout_while_probing_keeps_the_magnet_on_until_released_and_surfaces(
        bravo_dropout_while_probing):
    start, result, summary, log = bravo_dropout_while_probing
    faults = summary["faults"]
    assert faults and faults[0]["device"] == "bravo" and faults[0]["phase"] == "probe", faults
    assert start <= faults[0]["time"] <= start + LATCH_TIME, faults
    assert faults[0]["recovered"] < 0 and faults[0]["cleared"] < 0
    assert summary["recovered"]
    assert 0.0 <= phase_start(summary, "abort") - faults[0]["time"] <= REACTION_TIME, summary["phases"]
    assert_held_until_released(summary)
    assert summary["tree_end"]["surfaced"], result.stdout
    health = health_events(log)
    latched = [(t, m) for t, m in health if m.device == "bravo" and m.change == "latched"]
    assert len(latched) == 1 and latched[0][1].safe_phase == "probing", latched
    assert latched[0][1].phase == "probe" and latched[0][1].reason


def test_an_eca_dropout_while_docked_releases_with_the_piston_and_surfaces(default_run, tmp_path):
    # The ECA arm's drives lost between two touches (docked, not touching):
    # the piston is a device of its own and still acts, so the magnet is
    # released and the vehicle surfaces; the ECA cannot fold.
    start = default_run[1]["cp_readings"][0]["time"] + 0.5
    assert start < default_run[1]["cp_readings"][1]["window_start"]
    result, summary, log = run_mission(
        tmp_path, "--quiet", "--set", f"scenario.faults=[{{type: dropout, device: eca, start: {start}}}]",
        check_code=1)
    faults = summary["faults"]
    assert [f["device"] for f in faults] == ["eca"], faults
    assert start <= faults[0]["time"] <= start + LATCH_TIME
    assert 0.0 <= phase_start(summary, "abort") - faults[0]["time"] <= REACTION_TIME
    assert_held_until_released(summary)
    assert summary["tree_end"]["surfaced"], result.stdout
    assert not summary["tree_end"]["arms_folded"]
    latched = [m for _, m in health_events(log) if m.change == "latched"]
    assert [(m.device, m.safe_phase) for m in latched] in (
        [("eca", "docked")], [("eca", "probing")]), latched


def test_a_release_that_cannot_act_is_retried_reported_and_fails_the_mission(default_run, tmp_path):
    # The piston's drive lost while docked, for good: every release attempt
    # waits in vain for it, each failure is in the summary and the log, the
    # vehicle stays on the structure (nothing else can release the magnet)
    # and the mission fails.
    start = default_run[1]["cp_readings"][0]["time"] + 0.5
    result, summary, log = run_mission(
        tmp_path, "--quiet", "--set",
        f"scenario.faults=[{{type: dropout, device: piston, start: {start}}}]", check_code=1)
    faults = summary["faults"]
    assert faults[0]["device"] == "piston", faults
    releases = [f for f in faults if f["device"] == "magnet_release"]
    assert len(releases) == 3, faults
    assert all(f["phase"] == "abort" for f in releases)
    assert summary["tree_end"]["magnet_attached"]
    assert summary["detachments"] == 0
    events = read_log(log)
    errors = [m.text for _, _, m in events
              if isinstance(m, uvms_lcm.mission_event_t) and m.kind == "error"]
    assert sum("magnet release attempt" in text for text in errors) == 3, errors
    assert any("device fault latched: piston" in text for text in errors), errors


def test_a_fault_that_recovers_at_the_device_stays_latched(default_run, tmp_path):
    # The Bravo silent for 1.5 s while pressing: it reports ok again, yet the
    # probing is not resumed; the abort clears the latch only after the
    # release, to fold the arm (the mission's explicit decision).
    start = default_run[1]["cp_readings"][1]["window_start"] + 0.3
    fault = f"{{type: dropout, device: bravo, start: {start}, duration: 1.5}}"
    result, summary, log = run_mission(tmp_path, "--quiet", "--set", f"scenario.faults=[{fault}]",
                                       check_code=1)
    faults = summary["faults"]
    assert [f["device"] for f in faults] == ["bravo"], faults
    bravo = faults[0]
    assert bravo["time"] < bravo["recovered"] < bravo["cleared"], bravo
    release = next(m["time"] for m in summary["magnet_events"] if m["type"] == "released")
    assert bravo["cleared"] > release
    assert 0.0 <= phase_start(summary, "abort") - bravo["time"] <= REACTION_TIME
    probed_after = [p for p in summary["probe_points"] if p["probed"] and p["probed_time"] > bravo["time"]]
    assert probed_after == [], summary["probe_points"]
    assert_held_until_released(summary)
    assert summary["tree_end"]["arms_folded"] and summary["tree_end"]["surfaced"], summary["tree_end"]
    health = [(t, m) for t, m in health_events(log) if m.device == "bravo"]
    back = [m for t, m in health if m.change == "reported" and m.state == "ok" and t > bravo["time"]]
    assert back and back[0].latched, health


# Acceptance thresholds for the navigation of the default run, fixed before
# the campaign ran (docs/navigation.md): the estimate's drift from its start
# and its heading error against the simulator's truth.
MAX_DRIFT = 0.25          # [m] over the ~170 s mission
MAX_HEADING_ERROR = 2.0   # [deg]
DVL_MISSING = 1 << 2      # vehicle_state_t.missing_aiding bits
DEPTH_MISSING = 1 << 3


def vehicle_states(events):
    return [(utime / 1e6, m) for _, utime, m in events if isinstance(m, uvms_lcm.vehicle_state_t)]


def test_default_mission_flies_on_the_navigation_estimate(default_run):
    _, summary, events, _ = default_run
    nav = summary["navigation"]
    assert nav["samples"] > 10000
    assert nav["final_drift"] < MAX_DRIFT and nav["position_error_max"] < MAX_DRIFT, nav
    assert nav["heading_error_max"] < MAX_HEADING_ERROR * 3.141592653589793 / 180.0, nav
    states = vehicle_states(events)
    # The estimate reports its own uncertainty, and docked it was anchored.
    assert all(m.position_stddev > 0.0 for _, m in states[10:])
    phases = {p["name"]: (p["start"], p["start"] + p["duration"]) for p in summary["phases"]}
    probe_start, probe_end = phases["probe"]
    assert all(m.anchored for t, m in states if probe_start + 0.1 < t < probe_end - 0.1)
    assert not any(m.anchored for t, m in states if t < phases["dock"][0])


@pytest.mark.parametrize("fault, bit, start, end", [
    # 20 s without the DVL while approaching the structure: inertial only,
    # the covariance grows; the DVL comes back before docking.
    ("{type: dropout, device: dvl, start: 10, duration: 20}", DVL_MISSING, 10.0, 30.0),
    # The pressure sensor lost for the rest of the run from the middle of
    # the probing.
    ("{type: dropout, device: pressure, start: 70}", DEPTH_MISSING, 70.0, None),
])
def test_a_navigation_sensor_dropout_is_survived_or_ends_safely_and_shows_in_telemetry(
        tmp_path, fault, bit, start, end):
    result, summary, log = run_mission(tmp_path, "--quiet", "--set", f"scenario.faults=[{fault}]")
    assert summary["outcome"] == "succeeded" or (summary["recovered"] and summary["surfaced"]), \
        result.stdout
    assert summary["surfaced"], result.stdout
    states = vehicle_states(read_log(log))
    # Missing once the source's timeout has passed, and only then (the
    # timeouts of apps/config/navigation.yaml are at most 1 s).
    assert all(m.missing_aiding & bit for t, m in states if start + 1.5 < t < (end or 1e9) - 0.1)
    assert not any(m.missing_aiding & bit for t, m in states if 1.5 < t < start - 0.1)
    if end is not None:
        assert not any(m.missing_aiding & bit for t, m in states if end + 1.5 < t)


def test_without_its_ins_the_navigation_never_becomes_ready_and_nothing_moves(tmp_path):
    summary = tmp_path / "summary.json"
    result = subprocess.run(
        [MISSION, "--sim", "--quiet", "--summary", str(summary), "--log", str(tmp_path / "m.lcmlog"),
         "--set", "scenario.faults=[{type: dropout, device: ins, start: 0}]"],
        cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert result.returncode != 0
    assert "cannot start: device 'navigation'" in result.stderr, result.stderr
    assert "no IMU sample" in result.stderr


def test_a_recorded_dive_replays_in_uvms_nav_to_the_missions_own_estimate(tmp_path):
    # The simulator's sensor streams, written in their own formats while the
    # mission flies on them, read back through the real drivers and filter.
    recording = tmp_path / "dive.nav"
    _, summary, log = run_mission(tmp_path, "--quiet", "--max-time", "20",
                                  "--record-nav", str(recording), check_code=1)
    assert not any("navigation recording" in e for e in summary["errors"]), summary["errors"]
    result = subprocess.run([NAV, "replay", str(recording), "--format", "jsonl"],
                            capture_output=True, text=True, timeout=300, check=True)
    rows = [json.loads(line) for line in result.stdout.splitlines()]
    final = rows.pop()["summary"]
    assert rows, result.stderr
    latency = load_yaml("navigation.yaml")["sensors"]["imu"]["latency"]
    # An estimate is stamped with its IMU sample's time, read latency after
    # it in the tick that the log's vehicle state records.
    by_stamp = {round((r["stamp"] + latency) * 1e3): r for r in rows}
    compared = 0
    for t, m in vehicle_states(read_log(log)):
        r = by_stamp.get(round(t * 1e3))
        if r is None or t < 1.0:
            continue
        compared += 1
        assert max(abs(a - b) for a, b in zip(r["position"], m.position)) < 2e-3, (t, r, m)
    assert compared > 300, compared
    # Every stream's bytes went through its driver; the filter took the DVL.
    assert final["queues"] == {"imu_dropped": 0, "aiding_dropped": 0}
    assert final["filter"]["accepted"]["dvl"] > 100
