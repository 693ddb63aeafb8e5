"""A navigation recording written by our NavSampleRecorder against independent
readers: its NMEA-framed streams parse in pynmea2 with the checksum checked
(HDT, PASHR, GGA, DPT to the values recorded; $VNYMR, for which pynmea2 has
no sentence type, through pynmea2's generic framing and checksum), and the
`dvl` stream's bytes, concatenated into a .pd0 file, read in dolfyn with the
recorded velocities and altitudes (instrument coordinates, 25 deg, 4 beams)."""
import math
import os
import random
import subprocess

import numpy as np
import pynmea2
import pytest
import scipy.integrate
from pynmea2.types.proprietary import ash

# dolfyn 1.3.0 predates NumPy 2 and SciPy 1.14 (as in test_pd0_dolfyn.py).
np.RankWarning = np.exceptions.RankWarning
np.NaN = np.nan
scipy.integrate.cumtrapz = scipy.integrate.cumulative_trapezoid
import dolfyn  # noqa: E402

ORIGIN = (41.98, 2.82)
FIX_STDDEV = 0.25
SENSORS = """sensors:
  imu: {transport: {type: udp, address: 127.0.0.1, port: 5001}, format: vnymr, latency: 0.008, attitude: false}
  dvl: {transport: {type: udp, address: 127.0.0.1, port: 5002}, format: pd0, latency: 0.05, beam_angle: 25}
  ahrs: {transport: {type: udp, address: 127.0.0.1, port: 5003}, format: nmea, latency: 0.005}
  gps: {transport: {type: udp, address: 127.0.0.1, port: 5004}, format: nmea, latency: 0.1,
        origin: {latitude: %r, longitude: %r}, fix_stddev: %r}
  depth: {transport: {type: udp, address: 127.0.0.1, port: 5005}, format: nmea, latency: 0.02,
          water_density: 1025, atmospheric_pressure: 101325}
""" % (ORIGIN[0], ORIGIN[1], FIX_STDDEV)


@pytest.fixture(scope="module")
def tool():
    path = os.environ.get("UVMS_NAV_CODEC_TOOL")
    assert path, "set UVMS_NAV_CODEC_TOOL"
    return path


def samples(rng):
    """Typed samples at the sensors' rates over 2 s, as (time, kind, values)."""
    out = []
    for k in range(1, 201):
        t = 0.01 * k
        out.append((t, "imu", [rng.uniform(-0.5, 0.5) for _ in range(3)]
                    + [rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-10.5, -9)]
                    + [rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-3.1, 3.1)]))
        if k % 10 == 0:
            out.append((t + 0.001, "attitude", [rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5),
                                                rng.uniform(-3.1, 3.1)]))
            out.append((t + 0.002, "heading", [rng.uniform(-3.1, 3.1)]))
            out.append((t + 0.003, "depth", [rng.uniform(0, 300)]))
        if k % 12 == 0:
            lock = 0 if k % 60 == 0 else 1
            out.append((t + 0.004, "dvl", [rng.uniform(-2, 2), rng.uniform(-2, 2),
                                           rng.uniform(-0.5, 0.5), lock, rng.uniform(0.5, 75)]))
        if k % 25 == 0:
            out.append((t + 0.005, "fix", [rng.uniform(-200, 200), rng.uniform(-200, 200),
                                           FIX_STDDEV * rng.choice([0.8, 1.0, 1.6])]))
    return out


def record(tool, tmp_path, rng):
    events = samples(rng)
    (tmp_path / "samples.txt").write_text(
        "".join("%s %.6f %s\n" % (kind, t, " ".join(repr(v) for v in values))
                for t, kind, values in events))
    (tmp_path / "sensors.yaml").write_text(SENSORS)
    recording = tmp_path / "dive.nav"
    subprocess.run([tool, "record", str(tmp_path / "samples.txt"), str(tmp_path / "sensors.yaml"),
                    str(recording)], check=True)
    records = []
    for line in recording.read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        t, stream, hex_bytes = line.split()
        records.append((float(t), stream, bytes.fromhex(hex_bytes)))
    return events, records


def wrap180(deg):
    return (deg + 180.0) % 360.0 - 180.0


def angle_close(a, b, tol):
    return abs(wrap180(a - b)) <= tol


def geodetic(north, east):
    """The fix's latitude and longitude from WGS84's radii of curvature at the
    origin (first order: under 1 cm over 300 m)."""
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    lat0 = math.radians(ORIGIN[0])
    w = 1 - e2 * math.sin(lat0) ** 2
    meridian = a * (1 - e2) / w ** 1.5
    normal = a / math.sqrt(w)
    return (ORIGIN[0] + math.degrees(north / meridian),
            ORIGIN[1] + math.degrees(east / (normal * math.cos(lat0))))


def corrupt(text):
    """The sentence with one data digit changed, its checksum kept."""
    i = next(i for i, c in enumerate(text) if c.isdigit() and i > 7)
    return text[:i] + ("1" if text[i] != "1" else "2") + text[i + 1:]


def test_nmea_streams_parse_in_pynmea2_with_their_checksums(tool, tmp_path):
    events, records = record(tool, tmp_path, random.Random(21))
    assert len(records) == len(events)
    kinds = {"imu": "imu", "attitude": "ahrs", "heading": "ahrs", "depth": "depth", "fix": "gps",
             "dvl": "dvl"}
    seen = {}
    for (t, kind, values), (rt, stream, data) in zip(events, records):
        assert rt == pytest.approx(t, abs=1e-6)
        assert stream == kinds[kind]
        if stream == "dvl":
            continue
        text = data.decode("ascii")
        assert text.endswith("\r\n") and text.count("$") == 1
        line = text.strip()
        with pytest.raises(pynmea2.ChecksumError):
            pynmea2.parse(corrupt(line), check=True)
        seen[kind] = seen.get(kind, 0) + 1
        if kind == "imu":
            # pynmea2 knows no VNYMR: its framing and checksum, generically.
            match = pynmea2.NMEASentence.sentence_re.match(line)
            assert match and match.group("sentence_type").rstrip(",") == "VNYMR"
            assert int(match.group("checksum"), 16) == pynmea2.NMEASentence.checksum(
                match.group("nmea_str"))
            with pytest.raises(pynmea2.SentenceTypeError):
                pynmea2.parse(line, check=True)  # past the checksum, no type
            fields = [float(x) for x in match.group("data").split(",")]
            assert len(fields) == 12
            rate, force, rpy = values[0:3], values[3:6], values[6:9]
            assert angle_close(fields[0], math.degrees(rpy[2]), 6e-4)
            assert fields[1] == pytest.approx(math.degrees(rpy[1]), abs=6e-4)
            assert angle_close(fields[2], math.degrees(rpy[0]), 6e-4)
            assert fields[3:6] == [0.0, 0.0, 0.0]
            assert fields[6:9] == pytest.approx(force, abs=6e-4)
            assert fields[9:12] == pytest.approx(rate, abs=6e-7)
            continue
        msg = pynmea2.parse(line, check=True)
        if kind == "attitude":
            assert isinstance(msg, ash.ASHRATT)
            assert msg.roll == pytest.approx(math.degrees(values[0]), abs=6e-4)
            assert msg.pitch == pytest.approx(math.degrees(values[1]), abs=6e-4)
            assert angle_close(msg.true_heading, math.degrees(values[2]), 6e-4)
            assert 0.0 <= msg.true_heading < 360.0
        elif kind == "heading":
            assert isinstance(msg, pynmea2.HDT)
            assert angle_close(float(msg.heading), math.degrees(values[0]), 6e-3)
        elif kind == "depth":
            assert isinstance(msg, pynmea2.DPT)
            assert float(msg.depth) == pytest.approx(values[0], abs=6e-4)
        else:
            assert isinstance(msg, pynmea2.GGA)
            lat, lon = geodetic(values[0], values[1])
            assert msg.latitude == pytest.approx(lat, abs=2e-7)  # 2 cm
            assert msg.longitude == pytest.approx(lon, abs=2e-7)
            assert msg.gps_qual == 1
            assert float(msg.horizontal_dil) == pytest.approx(values[2] / FIX_STDDEV, abs=0.05)
    assert seen == {"imu": 200, "attitude": 20, "heading": 20, "depth": 20, "fix": 8}


def test_dvl_stream_reads_in_dolfyn_with_the_recorded_velocities(tool, tmp_path):
    events, records = record(tool, tmp_path, random.Random(5))
    dvl = [values for _, kind, values in events if kind == "dvl"]
    path = tmp_path / "dvl.pd0"
    path.write_bytes(b"".join(data for _, stream, data in records if stream == "dvl"))
    ds = dolfyn.read(str(path))
    assert ds.attrs["coord_sys"] == "inst"
    assert ds.attrs["beam_angle"] == 25
    assert ds.attrs["n_beams"] == 4
    n = ds["vel_bt"].shape[1]
    assert n >= len(dvl) - 1  # dolfyn needs a successor to accept an ensemble
    assert any(v[3] == 0 for v in dvl[:n]) and any(v[3] == 1 for v in dvl[:n])
    for k in range(n):
        vx, vy, vz, lock, altitude = dvl[k]
        vel = ds["vel_bt"].values[:, k]
        if lock:
            # mm/s on the wire, float32 in dolfyn.
            assert list(vel) == pytest.approx([vx, vy, vz, 0.0], abs=6e-4)
            assert list(ds["dist_bt"].values[:, k]) == pytest.approx([altitude] * 4, abs=6e-3)
        else:
            assert list(vel) == pytest.approx([-32.768] * 4)  # the bad marker, raw
            assert list(ds["dist_bt"].values[:, k]) == [0.0] * 4
