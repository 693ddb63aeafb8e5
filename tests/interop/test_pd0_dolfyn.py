"""Our PD0 decoder against dolfyn's RDI reader (dolfyn.io.rdi): a recording
generated in Python (pd0_recording.py) reads in dolfyn, and every ensemble
dolfyn reads decodes identically in ours; garbage and a corrupted ensemble
in the stream cost ours only that ensemble."""
import json
import os
import random
import subprocess

import numpy as np
import pytest
import scipy.integrate

import pd0_recording

# dolfyn 1.3.0 (its newest release) predates NumPy 2 and SciPy 1.14: give it
# the three names it still uses, with their documented replacements.
np.RankWarning = np.exceptions.RankWarning
np.NaN = np.nan
scipy.integrate.cumtrapz = scipy.integrate.cumulative_trapezoid
import dolfyn  # noqa: E402


@pytest.fixture(scope="module")
def tool():
    path = os.environ.get("UVMS_NAV_CODEC_TOOL")
    assert path, "set UVMS_NAV_CODEC_TOOL"
    return path


def ours(tool, path):
    out = subprocess.run([tool, "pd0-decode", str(path)], check=True, capture_output=True, text=True)
    lines = [json.loads(line) for line in out.stdout.splitlines()]
    return lines[:-1], lines[-1]


def f32(value):
    """dolfyn keeps these variables in float32: equal to its 24-bit mantissa."""
    return pytest.approx(float(value), rel=2e-7, abs=1e-6)


def random_ensembles(rng, n):
    fields = []
    for k in range(n):
        velocity = [rng.randint(-2000, 2000) for _ in range(4)]
        if k % 5 == 3:
            velocity[rng.randrange(4)] = -32768  # a beam without bottom
        fields.append(dict(number=1000 + k, heading=rng.randint(0, 35999),
                           pitch=rng.randint(-2000, 2000), roll=rng.randint(-2000, 2000),
                           velocity_mm_s=velocity,
                           range_cm=[rng.randint(0, 9000) for _ in range(3)] + [rng.randint(60000, 90000)],
                           pressure_dapa=rng.randint(0, 500000), temperature=rng.randint(-200, 3000),
                           depth_dm=rng.randint(0, 3000)))
    return fields


def test_generated_recording_reads_identically_in_dolfyn_and_ours(tool, tmp_path):
    rng = random.Random(8)
    fields = random_ensembles(rng, 25)
    path = tmp_path / "dive.pd0"
    path.write_bytes(b"".join(pd0_recording.ensemble(**f) for f in fields))

    ds = dolfyn.read(str(path))
    decoded, counters = ours(tool, path)
    assert counters["ensembles"] == len(fields)
    assert counters["bad_checksum"] == 0
    # dolfyn's reader stops at the last ensemble it cannot see a successor
    # for; every ensemble it does read must match ours.
    n = ds["vel_bt"].shape[1]
    assert n >= len(fields) - 1
    assert ds.attrs["coord_sys"] == "inst"
    assert ds.attrs["beam_angle"] == 25
    assert ds.attrs["n_beams"] == 4
    for k in range(n):
        e = decoded[k]
        f = fields[k]
        assert e["ensemble"] == int(ds["number"].values[k]) == f["number"]
        assert e["coordinates"] == 1  # instrument
        assert e["beam_angle"] == 25
        assert e["heading"] == f32(ds["heading"].values[k])
        assert e["pitch"] == f32(ds["pitch"].values[k])
        assert e["roll"] == f32(ds["roll"].values[k])
        assert e["temperature"] == f32(ds["temp"].values[k])
        # dolfyn reports pressure in dbar; ours in Pa.
        assert e["pressure_pa"] == f32(ds["pressure"].values[k] * 1e4)
        for beam in range(4):
            theirs_v = float(ds["vel_bt"].values[beam, k])
            if f["velocity_mm_s"][beam] == -32768:
                assert e["velocity"][beam] is None
                assert theirs_v == pytest.approx(-32.768)  # dolfyn keeps the raw marker
            else:
                assert e["velocity"][beam] == f32(theirs_v)
                assert e["velocity"][beam] == pytest.approx(f["velocity_mm_s"][beam] / 1000.0)
            assert e["range"][beam] == f32(ds["dist_bt"].values[beam, k])
            assert e["range"][beam] == pytest.approx(f["range_cm"][beam] / 100.0)
            assert e["correlation"][beam] == int(ds["corr_bt"].values[beam, k])
            assert e["percent_good"][beam] == int(ds["prcnt_gd_bt"].values[beam, k])
        assert e["skipped"] == 1  # the water profile


def test_garbage_and_a_corrupted_ensemble_cost_only_that_ensemble(tool, tmp_path):
    rng = random.Random(3)
    fields = random_ensembles(rng, 6)
    chunks = [pd0_recording.ensemble(**f) for f in fields]
    bad = bytearray(chunks[2])
    bad[40] ^= 0xFF
    chunks[2] = bytes(bad)
    path = tmp_path / "noisy.pd0"
    path.write_bytes(b"\x00\x7f\x13" + b"".join(c + b"\x7f\xaa" for c in chunks))
    decoded, counters = ours(tool, path)
    assert [e["ensemble"] for e in decoded] == [f["number"] for i, f in enumerate(fields) if i != 2]
    assert counters["bad_checksum"] == 1
    assert counters["garbage_bytes"] > 0
