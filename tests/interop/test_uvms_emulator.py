"""uvms_emulator against peers nobody here wrote, and against our own
uvms_hw: the `canopen` package as a CANopen master driving an emulated
CiA 402 drive, the `dronecan` package decoding and commanding an emulated
ESC (its CRCs, tail bytes and transfer IDs checked by it), Blueprint Lab's
bplprotocol (bplsdk) talking BPL to the emulated Bravo over UDP, pynmea2
and dolfyn reading the navigation sensors' streams off their ptys with
pyserial, and our own drivers end to end: `uvms_hw list` finding every
device of the emulated vehicle ok, the CP meter's lines through our
CpMeterDriver (cp_meter_tool), the navigation sensors through our
NavSensorSuite and FilteredNavigation reaching a valid navigation
(nav_wire_tool).

Each test starts its own emulator on a hardware YAML of its own (ptys linked
in the test's folder, a free UDP port), waits for its --ports file and ends
it with SIGTERM. Waits are bounded polls."""
import json
import math
import os
import signal
import socket
import struct
import subprocess
import time

import can
import canopen
import dronecan
import numpy as np
import pynmea2
import pytest
import scipy.integrate
import serial
from bplsdk.bplprotocol import BPLProtocol, PacketID, PacketReader
from dronecan.transport import Frame, Transfer
from pynmea2.types.proprietary import ash

from conftest import source_dir
from hw_peers import wait_until

# dolfyn 1.3.0 predates NumPy 2 and SciPy 1.14 (as in test_pd0_dolfyn.py).
np.RankWarning = np.exceptions.RankWarning
np.NaN = np.nan
scipy.integrate.cumtrapz = scipy.integrate.cumulative_trapezoid
import dolfyn  # noqa: E402

ESC_STATUS, NODE_STATUS, RAW_COMMAND, GET_NODE_INFO = 1034, 341, 1030, 1


def free_udp_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def emulated_hardware(tmp_path, sections=None):
    """The repository's emulated hardware YAML with the test's own wires;
    `sections` keeps only those top-level sections (and the buses they use).
    Without `sections` the camera is left out: its stream has its own test
    (test_camera_stream.py), and rendering would only load the machine."""
    text = open(os.path.join(source_dir(), "apps", "config", "girona1000_hw_emulated.yaml")).read()
    text = text.replace("/tmp/uvms_emulator/", str(tmp_path) + "/")
    port = free_udp_port()
    text = text.replace("port: 6789", f"port: {port}")
    import yaml
    data = yaml.safe_load(text)
    if sections is None:
        data.pop("camera", None)
    else:
        data = {k: v for k, v in data.items() if k in sections or k == "can_buses"}
        used = {v["bus"] for k, v in data.items() if isinstance(v, dict) and "bus" in v}
        data["can_buses"] = {k: v for k, v in data["can_buses"].items() if k in used}
        if not data["can_buses"]:
            del data["can_buses"]
    path = tmp_path / "hw.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path), data, port


def emulator_binary(request):
    binary = request.config.getoption("--uvms-emulator")
    assert binary, "pass --uvms-emulator PATH"
    return binary


class Emulator:
    def __init__(self, request, tmp_path, hardware, extra=()):
        self.ports_file = tmp_path / "ports.json"
        self.process = subprocess.Popen(
            [emulator_binary(request), "--hardware", hardware, "--ports", str(self.ports_file),
             "--duration", "120", *extra],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        assert wait_until(lambda: self.ports_file.exists() and self.ports_file.stat().st_size > 0
                          or self.process.poll() is not None, timeout=60), "no --ports file"
        assert self.process.poll() is None, self.process.communicate()
        self.ports = json.loads(self.ports_file.read_text())

    def close(self):
        self.process.send_signal(signal.SIGTERM)
        out, err = self.process.communicate(timeout=20)
        assert self.process.returncode == 0, err
        return out


@pytest.fixture
def emulator_factory(request, tmp_path):
    started = []

    def start(sections=None, extra=()):
        hardware, data, port = emulated_hardware(tmp_path, sections)
        emulator = Emulator(request, tmp_path, hardware, extra)
        started.append(emulator)
        return emulator, hardware, data, port

    yield start
    for emulator in started:
        if emulator.process.poll() is None:
            emulator.close()


def test_uvms_hw_list_finds_every_emulated_device_ok(request, emulator_factory):
    emulator, hardware, data, _ = emulator_factory()
    assert set(emulator.ports["devices"]) >= {"esc0", "esc5", "drive1", "drive5", "bravo", "bravo_ft"}
    uvms_hw = request.config.getoption("--uvms-hw")
    result = subprocess.run([uvms_hw, "list", "--config", hardware, "--timeout", "10"],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stdout + result.stderr
    out = json.loads(result.stdout)
    states = {d["name"]: d["state"] for d in out["devices"]}
    assert states == {"thrusters": "ok", "eca_arm": "ok", "eca_piston": "ok", "bravo": "ok",
                      "bravo_ft": "ok", "cp_meter": "ok"}
    thrusters = next(d for d in out["devices"] if d["name"] == "thrusters")
    assert [n["node_id"] for n in thrusters["nodes"]] == [20, 21, 22, 23, 24, 25]
    assert all(n.get("name") == "uvms_emulator.esc" for n in thrusters["nodes"])
    eca = next(d for d in out["devices"] if d["name"] == "eca_arm")
    assert [d["nmt_state"] for d in eca["drives"]] == [5, 5, 5, 5]
    assert all(d["drive_state"] == "operation enabled" for d in eca["drives"])
    assert all(d["product_code"] == 0x402 for d in eca["drives"])
    bravo = next(d for d in out["devices"] if d["name"] == "bravo")
    assert [j["mode"] for j in bravo["joints"]] == [3] * 6
    assert bravo["rejected_packets"] == 0
    # A second bring-up finds them again (the devices keep no stale state).
    again = subprocess.run([uvms_hw, "list", "--config", hardware, "--timeout", "10"],
                           capture_output=True, text=True, timeout=60)
    assert again.returncode == 0, again.stdout


def test_uvms_hw_jogs_and_spins_the_plant_through_the_wires(request, emulator_factory):
    """Commands from the wire drive the simulator's plant, and its feedback
    comes back: uvms_hw jog and spin against the emulated vehicle."""
    _, hardware, _, _ = emulator_factory()
    uvms_hw = request.config.getoption("--uvms-hw")

    def run(*args):
        result = subprocess.run([uvms_hw, *args, "--config", hardware, "--deadman", "0"],
                                capture_output=True, text=True, timeout=60)
        assert result.returncode == 0, result.stdout + result.stderr
        out = json.loads(result.stdout)
        assert out["started"] == "ok" and out["final_state"] == "ok"
        return out["samples"]

    # ECA joint 1 at 0.05 rad/s for 2 s (0.5 rad/s^2 profile, 0.3 s servo lag).
    eca = run("jog", "--joint", "eca_joint1", "--value", "0.05", "--duration", "2")
    assert abs(eca[-1]["velocity"] - 0.05) < 0.005
    assert 0.05 < eca[-1]["position"] - eca[0]["position"] < 0.1
    # A Bravo joint at -0.1 rad/s (0.05 s servo lag).
    bravo = run("jog", "--joint", "bravo_joint2", "--value", "-0.1", "--duration", "2")
    assert abs(bravo[-1]["velocity"] + 0.1) < 0.005
    assert -0.22 < bravo[-1]["position"] - bravo[0]["position"] < -0.15
    # The piston to 30 mm in profile position mode (URDF rate 0.02 m/s).
    piston = run("jog", "--joint", "eca_piston", "--value", "0.03", "--duration", "3")
    assert abs(piston[-1]["position"] - 0.03) < 0.001
    # Thruster 2 at setpoint 0.15: the plant's rotor spins up.
    spin = run("spin", "--thruster", "2", "--setpoint", "0.15", "--duration", "2")
    assert spin[0]["rpm"] == 0 and spin[-1]["rpm"] > 0


def test_a_scheduled_fault_is_what_uvms_hw_list_reports(request, tmp_path, emulator_factory):
    faults = tmp_path / "faults.yaml"
    faults.write_text("faults:\n  - {at: 0.0, target: bravo, fault: silent}\n"
                      "  - {at: 0.0, target: drive3, fault: fault}\n"
                      "  - {at: 0.0, target: 'bus:vehicle', fault: silent}\n")
    emulator, hardware, _, _ = emulator_factory(extra=("--faults", str(faults)))
    uvms_hw = request.config.getoption("--uvms-hw")
    result = subprocess.run([uvms_hw, "list", "--config", hardware, "--timeout", "6"],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 1, result.stdout + result.stderr
    devices = {d["name"]: d for d in json.loads(result.stdout)["devices"]}
    assert devices["bravo"]["state"] == "fault"
    assert devices["bravo"]["reason"] == "bravo: not every joint reported feedback in velocity mode at start"
    assert devices["bravo_ft"]["state"] == "ok"  # the F/T sensor on the same link is not silenced
    assert devices["eca_arm"]["state"] == "fault"
    # Its EMCY went out at the fault, before uvms_hw listened; the drive stays in
    # Fault: the driver's fault resets are refused while the cause lasts.
    assert devices["eca_arm"]["drives"][2]["drive_state"] == "fault"
    assert devices["eca_arm"]["drives"][2]["fault_resets"] >= 1
    # The vehicle bus dropped: not one ESC is heard; the arm bus is fine.
    assert devices["thrusters"]["state"] == "fault"
    assert devices["thrusters"]["reason"] == "thrusters: not every ESC reported status at start"
    assert devices["thrusters"]["nodes"] == []
    assert devices["eca_piston"]["state"] == "ok"
    stats = json.loads(emulator.close().splitlines()[-2])
    bravo = next(d for d in stats["devices"] if d["name"] == "bravo")
    assert bravo["sent"] == 0 and bravo["suppressed"] > 0


@pytest.mark.parametrize("section, entry, error", [
    ("thrusters", "{at: 1.0, target: esc9, fault: silent}", "no emulated device or bus 'esc9'"),
    # A navigation sensor has no fault report on its wire.
    ("navigation_sensors", "{at: 1.0, target: dvl, fault: fault}", "'dvl' has no fault report"),
])
def test_a_bad_fault_schedule_is_refused_naming_the_line(request, tmp_path, section, entry, error):
    hardware, _, _ = emulated_hardware(tmp_path, {section})
    faults = tmp_path / "faults.yaml"
    faults.write_text(f"faults:\n  - {entry}\n")
    result = subprocess.run([emulator_binary(request), "--hardware", hardware, "--faults", str(faults),
                             "--duration", "1"], capture_output=True, text=True, timeout=60)
    assert result.returncode == 1
    assert "faults.yaml:2" in result.stderr and error in result.stderr, result.stderr


def test_canopen_master_drives_an_emulated_cia402_drive(emulator_factory):
    emulator, _, data, _ = emulator_factory({"eca_arm"})
    link = emulator.ports["can_buses"]["arm"]["link"]
    network = canopen.Network()
    network.connect(interface="slcan", channel=link, bitrate=1000000, sleep_after_open=0)
    try:
        node = network.add_node(1, canopen.ObjectDictionary())
        # canopen's default 0.3 s is short for a loaded two-core machine
        # running two emulating processes and this one.
        node.sdo.RESPONSE_TIMEOUT = 2.0
        assert struct.unpack("<I", node.sdo.upload(0x1000, 0))[0] == 0x00020192
        assert struct.unpack("<I", node.sdo.upload(0x1018, 2))[0] == 0x402
        node.sdo.download(0x1017, 0, struct.pack("<H", 50))
        assert node.nmt.wait_for_heartbeat(timeout=2) == "PRE-OPERATIONAL"
        node.nmt.state = "OPERATIONAL"
        assert wait_until(lambda: node.nmt.wait_for_heartbeat(timeout=1) == "OPERATIONAL", timeout=3)

        def statusword():
            return struct.unpack("<H", node.sdo.upload(0x6041, 0))[0]

        assert statusword() & 0x4F == 0x40  # switch on disabled
        node.sdo.download(0x6060, 0, struct.pack("<b", 3))  # profile velocity
        for controlword, pattern in ((0x06, 0x21), (0x07, 0x23), (0x0F, 0x27)):
            node.sdo.download(0x6040, 0, struct.pack("<H", controlword))
            assert wait_until(lambda: statusword() & 0x6F == pattern, timeout=2), hex(statusword())
        counts_per_rad = data["eca_arm"]["joints"][0]["counts_per_unit"]
        node.sdo.download(0x60FF, 0, struct.pack("<i", int(0.05 * counts_per_rad)))

        def velocity():
            return struct.unpack("<i", node.sdo.upload(0x606C, 0))[0] / counts_per_rad

        # The plant's ECA joint servo (0.3 s lag) reaches 0.05 rad/s.
        assert wait_until(lambda: abs(velocity() - 0.05) < 0.005, timeout=5), velocity()
        with pytest.raises(canopen.SdoAbortedError) as missing:
            node.sdo.upload(0x2000, 0)
        assert missing.value.code == 0x06020000
        with pytest.raises(canopen.SdoAbortedError) as read_only:
            node.sdo.download(0x6041, 0, struct.pack("<H", 0))
        assert read_only.value.code == 0x06010002

        # Heartbeat consumer: monitor node 0x7F for 200 ms; the master's
        # heartbeats stop, the drive sends EMCY 0x8130 and faults (0x6007 = 1).
        node.sdo.download(0x1016, 1, struct.pack("<I", (0x7F << 16) | 200))
        for _ in range(10):
            network.send_message(0x77F, bytes([5]))
            time.sleep(0.05)
        emcy = node.emcy.wait(0x8130, timeout=3)
        assert emcy is not None
        assert wait_until(lambda: statusword() & 0x4F == 0x08, timeout=2)  # fault
    finally:
        network.disconnect()


class Collector:
    """Decodes DroneCAN transfers from a python-can bus, keeping partial
    multi-frame transfers from one call to the next."""

    def __init__(self, bus):
        self.bus = bus
        self.pending = {}

    def __call__(self, seconds, types):
        out = []
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            message = self.bus.recv(timeout=0.01)
            if message is None or not message.is_extended_id:
                continue
            # The data type from the identifier first: assembling every frame
            # in Python cannot keep up with six ESCs on a loaded machine.
            can_id = message.arbitration_id
            data_type = (can_id >> 16) & 0xFF if can_id & 0x80 else (can_id >> 8) & 0xFFFF
            if data_type not in types:
                continue
            frame = Frame(message.arbitration_id, message.data)
            if frame.bytes[-1] & 0x80:  # start of transfer
                self.pending[frame.transfer_key] = []
            elif frame.transfer_key not in self.pending:
                continue  # the rest of a transfer that began before we listened
            self.pending[frame.transfer_key].append(frame)
            if frame.bytes[-1] & 0x40:
                transfer = Transfer()
                transfer.from_frames(self.pending.pop(frame.transfer_key))
                if transfer.data_type_id in types:
                    out.append(transfer)
        return out


def send(bus, transfer):
    for f in transfer.to_frames():
        bus.send(can.Message(arbitration_id=f.message_id, is_extended_id=True, data=bytes(f.bytes)))


def test_dronecan_commands_and_reads_emulated_escs(emulator_factory):
    emulator, _, _, _ = emulator_factory({"thrusters"})
    link = emulator.ports["can_buses"]["vehicle"]["link"]
    bus = can.Bus(interface="slcan", channel=link, bitrate=1000000, sleep_after_open=0)
    collect = Collector(bus)
    try:
        nodes = {t.source_node_id for t in collect(2.5, {NODE_STATUS})}  # once a second each
        assert nodes == {20, 21, 22, 23, 24, 25}
        statuses = collect(1.2, {ESC_STATUS})
        # 50 Hz per ESC for 1.2 s, six ESCs: 360 (a loaded machine may stall
        # the emulator, which then skips the releases it missed).
        assert 250 < len(statuses) < 380
        assert {t.payload.esc_index for t in statuses} == set(range(6))
        # RawCommand: ESC 2 at +0.5 for 1.5 s, streamed at 50 Hz as a host would,
        # reading the ESCs' status meanwhile.
        tid, during = 0, []
        end = time.monotonic() + 1.5
        while time.monotonic() < end:
            command = dronecan.uavcan.equipment.esc.RawCommand(cmd=[0, 0, 4096, 0, 0, 0])
            send(bus, Transfer(payload=command, source_node_id=100, transfer_id=tid,
                               transfer_priority=8, service_not_message=False))
            tid = (tid + 1) % 32
            during += collect(0.02, {ESC_STATUS})
        spinning = [t.payload.rpm for t in during if t.payload.esc_index == 2][-10:]
        assert len(spinning) == 10 and min(spinning) > 0, spinning
        assert all(t.payload.rpm == 0 for t in during[-30:] if t.payload.esc_index == 3)
        # No more commands: the ESC's 200 ms command timeout stops it (the
        # plant's rotor then spins down with its own lag).
        after = collect(2.0, {ESC_STATUS})
        stopped = [t.payload.rpm for t in after if t.payload.esc_index == 2][-10:]
        assert len(stopped) == 10 and max(abs(r) for r in stopped) < 0.05 * max(spinning), stopped
        # GetNodeInfo, encoded and decoded by dronecan.
        request = dronecan.uavcan.protocol.GetNodeInfo.Request()
        send(bus, Transfer(payload=request, source_node_id=100, dest_node_id=22, transfer_id=3,
                           transfer_priority=24, service_not_message=True, request_not_response=True))
        answers = []
        deadline = time.monotonic() + 5.0
        while not answers and time.monotonic() < deadline:
            answers = [t for t in collect(0.1, {GET_NODE_INFO}) if not t.request_not_response]
        assert answers and answers[0].source_node_id == 22
        assert answers[0].payload.name.decode() == "uvms_emulator.esc"
    finally:
        bus.shutdown()


def test_bplprotocol_talks_to_the_emulated_bravo(emulator_factory):
    emulator, _, data, port = emulator_factory({"bravo"})
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.settimeout(0.5)
    reader = PacketReader()
    try:
        def ask(device, packet_ids):
            sock.sendto(BPLProtocol.encode_packet(device, PacketID.REQUEST, bytes(packet_ids)),
                        ("127.0.0.1", port))
            packets, deadline = [], time.monotonic() + 1.0
            while time.monotonic() < deadline and len(packets) < len(packet_ids):
                try:
                    packets += reader.receive_bytes(sock.recv(4096))
                except socket.timeout:
                    break
            return packets

        answer = ask(0x07, [PacketID.MODE, PacketID.SOFTWARE_VERSION])
        assert [(d, p) for d, p, _ in answer] == [(0x07, PacketID.MODE), (0x07, PacketID.SOFTWARE_VERSION)]
        assert answer[0][2] == bytes([0x00])  # standby after power-up (assumed)
        position = ask(0x03, [PacketID.POSITION])
        angle = BPLProtocol.decode_floats(position[0][2])[0]
        assert 0.0 <= angle < 6.2832  # reported wrapped into [0, 2 pi)
        wrench = ask(0x0D, [PacketID.ATI_FT_READING])
        assert len(BPLProtocol.decode_floats(wrench[0][2])) == 6
        # A velocity demand switches the joint to velocity mode (protocol 5.2).
        sock.sendto(BPLProtocol.encode_packet(0x07, PacketID.VELOCITY, BPLProtocol.encode_floats([0.05])),
                    ("127.0.0.1", port))
        assert wait_until(lambda: ask(0x07, [PacketID.MODE])[0][2] == bytes([0x03]), timeout=2)
    finally:
        sock.close()


# The navigation sensors and the CP meter (issues 19 and 20).

def capture(links, seconds):
    """Every byte that arrives on each pty link within `seconds`, read with
    pyserial from the moment the link is opened and flushed."""
    ports = {name: serial.Serial(path, 115200, timeout=0) for name, path in links.items()}
    try:
        for port in ports.values():
            port.reset_input_buffer()
        data = {name: bytearray() for name in ports}
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            for name, port in ports.items():
                data[name] += port.read(65536)
            time.sleep(0.005)
        return data
    finally:
        for port in ports.values():
            port.close()


def sentences(data):
    """The whole NMEA lines of a capture (the first may have been cut by
    the flush at open, the last by the end of the capture)."""
    lines = bytes(data).split(b"\r\n")[1:-1]
    return [line.decode("ascii") for line in lines]


def ensembles(data):
    """The complete PD0 ensembles of a capture, found by their header and
    length and kept only when their checksum (the byte sum) holds."""
    out, at = [], 0
    while True:
        at = data.find(b"\x7f\x7f", at)
        if at < 0 or at + 4 > len(data):
            return out
        length = struct.unpack_from("<H", data, at + 2)[0]
        end = at + length + 2
        if end <= len(data) and sum(data[at:at + length]) & 0xFFFF == struct.unpack_from(
                "<H", data, at + length)[0]:
            out.append(bytes(data[at:end]))
            at = end
        else:
            at += 1


def angle_difference(a, b):
    return (a - b + 180.0) % 360.0 - 180.0


NAV_SENSORS = ("imu", "dvl", "ahrs", "gps", "depth")


# The scenario's vehicle starts at 2.2 m depth heading east (90 deg) over a
# 5 m seabed in a 0.02 m/s current (apps/config/sim/default_scenario.yaml).
# With its thrusters idle it rises on its 5 N of net buoyancy
# (girona1000_plant.yaml): about 2 cm/s after 4 s here, 0.3 m in 9 s.
START_DEPTH = 2.2


def test_navigation_sensors_stream_their_formats_on_their_ptys(emulator_factory, tmp_path):
    emulator, _, _, _ = emulator_factory({"navigation_sensors"})
    links = {name: emulator.ports["streams"][name]["link"] for name in NAV_SENSORS}
    seconds = 4.0
    data = capture(links, seconds)

    # IMU: $VNYMR at 100 Hz ([SCN] ins rate). pynmea2 has no VNYMR type:
    # its framing and checksum, then the twelve fields.
    imu = sentences(data["imu"])
    assert 0.75 * 100 * seconds < len(imu) < 1.1 * 100 * seconds, len(imu)
    for line in imu:
        match = pynmea2.NMEASentence.sentence_re.match(line)
        assert match and match.group("sentence_type").rstrip(",") == "VNYMR", line
        assert int(match.group("checksum"), 16) == pynmea2.NMEASentence.checksum(
            match.group("nmea_str"))
        fields = [float(x) for x in match.group("data").split(",")]
        assert len(fields) == 12
        # Holding still: the specific force is gravity's, the rates small.
        assert 9.5 < math.sqrt(sum(f * f for f in fields[6:9])) < 10.1, line
        assert max(abs(w) for w in fields[9:12]) < 0.05, line

    # AHRS: $PASHR at the INS's 100 Hz. The INS is mounted rolled and
    # yawed by pi (navigation.yaml, filter.attitude.mount rpy [pi, 0, pi]):
    # its own heading is the vehicle's plus 180 deg, 270 deg, within the
    # scenario's 0.5 deg heading bias and drift.
    ahrs = [pynmea2.parse(line, check=True) for line in sentences(data["ahrs"])]
    assert 0.75 * 100 * seconds < len(ahrs) < 1.1 * 100 * seconds, len(ahrs)
    assert all(isinstance(m, ash.ASHRATT) for m in ahrs)
    assert all(abs(angle_difference(m.true_heading, 270.0)) < 3.0 for m in ahrs)
    assert all(abs(angle_difference(abs(m.roll), 180.0)) < 3.0 and abs(m.pitch) < 3.0
               for m in ahrs)

    # Depth: $YXDPT at 5 Hz ([SCN] pressure rate); the pressure sensor is
    # 0.42 m above base_link (navigation.yaml filter.depth.mount). From the
    # start depth, rising.
    depth = [pynmea2.parse(line, check=True) for line in sentences(data["depth"])]
    assert 0.6 * 5 * seconds < len(depth) < 1.3 * 5 * seconds, len(depth)
    assert all(isinstance(m, pynmea2.DPT) for m in depth)
    depths = [float(m.depth) for m in depth]
    sensor_start = START_DEPTH - 0.42
    assert abs(depths[0] - sensor_start) < 0.1, depths
    assert all(sensor_start - 0.5 < d < sensor_start + 0.05 for d in depths), depths

    # GPS: the antenna is under water: the receiver reports at its 1 Hz
    # ([SCN] gps rate), without a fix (quality 0, the position fields empty).
    gps = [pynmea2.parse(line, check=True) for line in sentences(data["gps"])]
    assert 0.6 * 1 * seconds < len(gps) < 1.3 * 1 * seconds + 1, len(gps)
    assert all(isinstance(m, pynmea2.GGA) for m in gps)
    assert all(m.gps_qual == 0 and m.lat == "" and m.lon == "" for m in gps), gps

    # DVL: PD0 ensembles at 8 Hz ([SCN] dvl rate) read in dolfyn: bottom
    # lock at the seabed 5 m down, from the head 0.44 m below base_link.
    dvl = ensembles(data["dvl"])
    assert 0.6 * 8 * seconds < len(dvl) < 1.3 * 8 * seconds, len(dvl)
    path = tmp_path / "dvl.pd0"
    path.write_bytes(b"".join(dvl))
    ds = dolfyn.read(str(path))
    assert ds.attrs["coord_sys"] == "inst" and ds.attrs["beam_angle"] == 25
    n = ds["vel_bt"].shape[1]
    assert n >= len(dvl) - 1  # dolfyn needs a successor to accept an ensemble
    numbers = [int(x) for x in ds["number"].values]
    assert numbers == list(range(numbers[0], numbers[0] + n))  # none lost, in order
    assert np.all(np.abs(ds["vel_bt"].values[:3, :]) < 0.1)
    altitude = 5.0 - START_DEPTH - 0.44
    assert np.all((ds["dist_bt"].values > altitude - 0.05) & (ds["dist_bt"].values < altitude + 0.5))


def test_our_drivers_read_the_emulated_navigation_and_cp_meter(emulator_factory):
    """The real drivers on the emulated wires: NavSensorSuite and the
    FilteredNavigation the mission flies on reach a valid navigation at the
    scenario's pose; CpMeterDriver reads the meter's lines, open circuit
    (the probe touches nothing): floating, never settled."""
    emulator, hardware, _, _ = emulator_factory({"navigation_sensors", "cp_meter"})
    navigation = os.path.join(source_dir(), "apps", "config", "navigation.yaml")
    nav = subprocess.run([os.environ["UVMS_NAV_WIRE_TOOL"], hardware, navigation, "5"],
                         capture_output=True, text=True, timeout=60)
    assert nav.returncode == 0, nav.stderr
    out = json.loads(nav.stdout)
    assert out["state"] == "ok", out
    assert 0.0 < out["ok_at"] < 3.0, out
    assert START_DEPTH - 0.6 < out["position"][2] < START_DEPTH + 0.05, out  # base_link, rising
    assert abs(angle_difference(math.degrees(out["rpy"][2]), 90.0)) < 3.0, out
    assert max(abs(v) for v in out["velocity"]) < 0.15, out
    for name in ("imu", "dvl", "ahrs", "depth", "gps"):
        counters = out["streams"][name]
        assert counters["samples"] > 0, (name, counters)
        assert counters.get("bad_checksum", 0) == 0, (name, counters)
    # Under water every GGA is without a fix; every sensor's link is heard.
    assert out["streams"]["gps"]["no_fix"] == out["streams"]["gps"]["samples"], out
    assert out["sensors"] == {"ins": "ok", "dvl": "ok", "pressure": "ok", "gps": "ok"}, out

    link = emulator.ports["streams"]["cp_meter"]["link"]
    meter = subprocess.run([os.environ["UVMS_CP_METER_TOOL"], "read", link, "20", "10"],
                           capture_output=True, text=True, timeout=60)
    assert meter.returncode == 0, meter.stderr
    lines = [json.loads(line) for line in meter.stdout.splitlines()[1:]]
    readings, stats = lines[:-1], lines[-1]
    assert stats["readings"] == 20 and stats["bad_checksum"] == 0, stats
    assert stats["wrong_layout"] == 0 and stats["bad_value"] == 0, stats
    potentials = [r["potential"] for r in readings]
    # Open circuit (scenario cp_survey.meter): about -0.5 V, wandering.
    assert all(-1.5 < p < 0.5 for p in potentials), potentials
    assert len(set(potentials)) > 10, potentials

    stats = json.loads(emulator.close().splitlines()[-2])
    streams = {s["name"]: s for s in stats["streams"]}
    assert set(streams) == {"imu", "dvl", "ahrs", "gps", "depth", "cp_meter"}
    assert streams["dvl"]["samples"] > 0 and streams["dvl"]["bytes"] > 0
    assert streams["gps"]["samples"] > 0 and streams["gps"]["bytes"] > 0  # without a fix


def test_a_silenced_dvl_stops_its_bytes(emulator_factory, tmp_path):
    faults = tmp_path / "faults.yaml"
    faults.write_text("faults:\n  - {at: 0.0, target: dvl, fault: silent}\n")
    emulator, _, _, _ = emulator_factory({"navigation_sensors"}, extra=("--faults", str(faults)))
    links = {name: emulator.ports["streams"][name]["link"] for name in ("dvl", "depth")}
    data = capture(links, 2.0)
    assert len(data["dvl"]) == 0
    assert len(sentences(data["depth"])) >= 5  # the others go on
    stats = json.loads(emulator.close().splitlines()[-2])
    dvl = next(d for d in stats["devices"] if d["name"] == "dvl")
    assert dvl["sent"] == 0 and dvl["suppressed"] > 0
    assert next(s for s in stats["streams"] if s["name"] == "dvl")["bytes"] == 0

