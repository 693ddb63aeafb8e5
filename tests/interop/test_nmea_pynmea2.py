"""Our NMEA 0183 framer, decoders and encoders against pynmea2: sentences
pynmea2 writes decode to the values pynmea2 reads back from them, the
sentences we write parse in pynmea2 (checksum checked) to the values we
encoded, and both reject the same corrupted lines."""
import json
import os
import random
import subprocess

import pynmea2
import pytest
from pynmea2.types.proprietary import ash, rdi, sxn


@pytest.fixture(scope="module")
def tool():
    path = os.environ.get("UVMS_NAV_CODEC_TOOL")
    assert path, "set UVMS_NAV_CODEC_TOOL"
    return path


def decode(tool, tmp_path, text):
    path = tmp_path / "stream.nmea"
    path.write_bytes(text.encode("ascii"))
    out = subprocess.run([tool, "nmea-decode", str(path)], check=True, capture_output=True, text=True)
    lines = [json.loads(line) for line in out.stdout.splitlines()]
    return lines[:-1], lines[-1]


def dm(value, degrees_width):
    """Degrees to NMEA (d)ddmm.mmmm and hemisphere-free magnitude."""
    a = abs(value)
    d = int(a)
    return f"{d:0{degrees_width}d}{(a - d) * 60.0:09.6f}"


def pynmea2_sentences(rng, n):
    """Random sentences rendered by pynmea2, with the values pynmea2 parses back."""
    out = []
    for i in range(n):
        lat = rng.uniform(-89.0, 89.0)
        lon = rng.uniform(-179.0, 179.0)
        t = f"{rng.randrange(24):02d}{rng.randrange(60):02d}{rng.uniform(0, 59.99):06.3f}"
        kind = i % 9
        if kind == 0:
            m = pynmea2.HDT("HE", "HDT", (f"{rng.uniform(0, 359.99):.2f}", "T"))
        elif kind == 1:
            m = pynmea2.GGA("GP", "GGA", (t, dm(lat, 2), "N" if lat >= 0 else "S", dm(lon, 3),
                                          "E" if lon >= 0 else "W", str(rng.choice([1, 2, 4, 5])),
                                          f"{rng.randrange(4, 20):02d}", f"{rng.uniform(0.5, 3):.1f}",
                                          f"{rng.uniform(-10, 100):.2f}", "M", "49.5", "M", "", ""))
        elif kind == 2:
            m = pynmea2.RMC("GN", "RMC", (t, "A", dm(lat, 2), "N" if lat >= 0 else "S", dm(lon, 3),
                                          "E" if lon >= 0 else "W", f"{rng.uniform(0, 10):.3f}",
                                          f"{rng.uniform(0, 359.9):.2f}", "171226", "", "", "A"))
        elif kind == 3:
            m = pynmea2.DPT("SD", "DPT", (f"{rng.uniform(0, 300):.3f}", f"{rng.uniform(-1, 1):.3f}"))
        elif kind == 4:
            m = pynmea2.XDR("YX", "XDR", ("P", f"{rng.uniform(1.0, 40.0):.6f}", "B", "PRESS"))
        elif kind == 5:
            m = ash.ASHRATT("ASH", ["R", t, f"{rng.uniform(0, 359.99):.3f}", "T",
                                    f"{rng.uniform(-30, 30):+.3f}", f"{rng.uniform(-30, 30):+.3f}",
                                    f"{rng.uniform(-1, 1):+.3f}", f"{rng.uniform(0, 1):.3f}",
                                    f"{rng.uniform(0, 1):.3f}", f"{rng.uniform(0, 2):.3f}", "1", "1"])
        elif kind == 6:
            m = rdi.RDID("RDI", ["D", f"{rng.uniform(-30, 30):+.2f}", f"{rng.uniform(-30, 30):+.2f}",
                                 f"{rng.uniform(0, 359.99):.2f}"])
        elif kind == 7:
            m = sxn.SXN23("SXN", ["", "23", f"{rng.uniform(-30, 30):.2f}", f"{rng.uniform(-30, 30):.2f}",
                                  f"{rng.uniform(0, 359.99):.2f}", f"{rng.uniform(-1, 1):.2f}"])
        else:
            m = sxn.SXN24("SXN", ["", "24", f"{rng.uniform(-9, 9):.2f}", f"{rng.uniform(-9, 9):.2f}",
                                  f"{rng.uniform(-9, 9):.2f}", f"{rng.uniform(-1, 1):.2f}"])
        out.append(str(m))
    return out


def expected(parsed):
    """What our decoder must report for a sentence pynmea2 parsed."""
    if isinstance(parsed, pynmea2.HDT):
        return {"kind": "hdt", "heading": float(parsed.heading)}
    if isinstance(parsed, pynmea2.GGA):
        return {"kind": "gga", "latitude": parsed.latitude, "longitude": parsed.longitude,
                "quality": parsed.gps_qual, "satellites": int(parsed.num_sats),
                "hdop": float(parsed.horizontal_dil), "altitude": parsed.altitude,
                "utc": parsed.timestamp.hour * 3600 + parsed.timestamp.minute * 60
                + parsed.timestamp.second + parsed.timestamp.microsecond * 1e-6}
    if isinstance(parsed, pynmea2.RMC):
        return {"kind": "rmc", "latitude": parsed.latitude, "longitude": parsed.longitude,
                "speed_knots": parsed.spd_over_grnd, "course": parsed.true_course}
    if isinstance(parsed, pynmea2.DPT):
        return {"kind": "dpt", "depth": float(parsed.depth), "offset": float(parsed.offset)}
    if isinstance(parsed, pynmea2.XDR):
        t = parsed.get_transducer(0)
        return {"kind": "xdr", "pascal": float(t.value) * 1e5}
    if isinstance(parsed, ash.ASHRATT):
        return {"kind": "pashr", "heading": parsed.true_heading, "roll": parsed.roll,
                "pitch": parsed.pitch, "heave": parsed.heave, "roll_sd": parsed.roll_accuracy,
                "pitch_sd": parsed.pitch_accuracy, "heading_sd": parsed.heading_accuracy}
    if isinstance(parsed, sxn.SXN23):
        return {"kind": "psxn23", "roll": parsed.roll, "pitch": parsed.pitch, "heading": parsed.head,
                "heave": parsed.heave}
    if isinstance(parsed, sxn.SXN24):
        return {"kind": "psxn24", "roll_rate": parsed.roll_rate, "pitch_rate": parsed.pitch_rate,
                "yaw_rate": parsed.yaw_rate, "vertical_velocity": parsed.vertical_vel}
    assert isinstance(parsed, rdi.RDID)
    return {"kind": "prdid", "pitch": parsed.pitch, "roll": parsed.roll, "heading": parsed.heading}


def assert_matches(ours, theirs):
    assert ours["kind"] == theirs["kind"]
    for key, value in theirs.items():
        if key == "kind":
            continue
        assert ours[key] == pytest.approx(value, abs=1e-9), (key, ours, theirs)


def test_sentences_pynmea2_writes_decode_identically(tool, tmp_path):
    rng = random.Random(17)
    sentences = pynmea2_sentences(rng, 180)
    # Garbage between sentences and LF-only line ends as well as CR LF.
    stream = "".join(s + ("\r\n" if i % 3 else "\n") + ("junk" if i % 5 == 0 else "")
                     for i, s in enumerate(sentences))
    decoded, counters = decode(tool, tmp_path, stream)
    assert counters["sentences"] == len(sentences)
    assert counters["bad_checksum"] == 0
    assert len(decoded) == len(sentences)
    for ours, sentence in zip(decoded, sentences):
        assert_matches(ours, expected(pynmea2.parse(sentence, check=True)))


def test_our_sentences_parse_in_pynmea2(tool, tmp_path):
    rng = random.Random(5)
    rows = []
    for i in range(70):
        kind = ["hdt", "gga", "rmc", "dpt", "xdr", "pashr", "prdid"][i % 7]
        lat, lon = rng.uniform(-89, 89), rng.uniform(-179, 179)
        if kind == "hdt":
            values = {"heading": round(rng.uniform(0, 359.99), 2)}
            row = f"hdt {values['heading']}"
        elif kind == "gga":
            values = {"utc": round(rng.uniform(0, 86399), 3), "latitude": lat, "longitude": lon,
                      "quality": 1, "satellites": 9, "hdop": 1.2, "altitude": round(rng.uniform(-5, 50), 2)}
            row = f"gga {values['utc']} {lat!r} {lon!r} 1 9 1.2 {values['altitude']}"
        elif kind == "rmc":
            values = {"latitude": lat, "longitude": lon, "speed_knots": round(rng.uniform(0, 9), 3),
                      "course": round(rng.uniform(0, 359), 2)}
            row = f"rmc 100.0 {lat!r} {lon!r} {values['speed_knots']} {values['course']}"
        elif kind == "dpt":
            values = {"depth": round(rng.uniform(0, 300), 3), "offset": round(rng.uniform(-1, 1), 3)}
            row = f"dpt {values['depth']} {values['offset']}"
        elif kind == "xdr":
            values = {"pascal": round(rng.uniform(1e5, 4e6), 1)}
            row = f"xdr {values['pascal']}"
        else:
            values = {"roll": round(rng.uniform(-30, 30), 2), "pitch": round(rng.uniform(-30, 30), 2),
                      "heading": round(rng.uniform(0, 359), 2)}
            row = f"{kind} 3600.5 {values['roll']} {values['pitch']} {values['heading']} 0.1 0.01 0.02 0.5"
        rows.append((kind, values, row))
    spec = tmp_path / "spec.txt"
    spec.write_text("\n".join(r for _, _, r in rows) + "\n")
    # Bytes, not text: universal newlines would hide whether we end lines with CR LF.
    out = subprocess.run([tool, "nmea-encode", str(spec)], check=True, capture_output=True)
    lines = out.stdout.decode("ascii").split("\r\n")[:-1]
    assert len(lines) == len(rows)
    for (kind, values, _), line in zip(rows, lines):
        theirs = expected(pynmea2.parse(line, check=True))
        assert theirs["kind"] == kind
        for key, value in values.items():
            # Our encoder writes minutes to 1e-6 (0.002 m) and angles to 0.01 deg.
            tolerance = 1e-7 if key in ("latitude", "longitude") else 1e-6
            if key == "utc":
                continue
            assert theirs[key] == pytest.approx(value, abs=tolerance), (key, line)


def test_corrupted_sentences_are_rejected_by_both(tool, tmp_path):
    rng = random.Random(9)
    sentences = pynmea2_sentences(rng, 40)
    corrupted = []
    for i, s in enumerate(sentences):
        if i % 4 == 0:
            # Flip one payload character: the checksum no longer matches.
            at = rng.randrange(1, s.index("*"))
            s = s[:at] + chr(ord(s[at]) ^ 0x01) + s[at + 1:]
            with pytest.raises(pynmea2.ChecksumError):
                pynmea2.parse(s, check=True)
        corrupted.append(s)
    decoded, counters = decode(tool, tmp_path, "\r\n".join(corrupted) + "\r\n")
    assert counters["bad_checksum"] == 10
    assert counters["sentences"] == 30
    good = [s for i, s in enumerate(corrupted) if i % 4]
    for ours, sentence in zip(decoded, good):
        assert_matches(ours, expected(pynmea2.parse(sentence, check=True)))


def test_gga_without_a_fix_both_ways(tool, tmp_path):
    # A receiver without a fix (u-blox style: empty position, HDOP 99.99)
    # as pynmea2 writes it decodes as no fix, not as malformed.
    theirs = str(pynmea2.GGA("GP", "GGA", ("092725.00", "", "", "", "", "0", "00", "99.99",
                                            "", "", "", "", "", "")))
    decoded, counters = decode(tool, tmp_path, theirs + "\r\n")
    assert counters["sentences"] == 1
    assert decoded == [{"kind": "error", "address": "GPGGA", "result": "no_fix"}]
    # Ours parses in pynmea2 as quality 0 with the position fields empty.
    spec = tmp_path / "spec.txt"
    spec.write_text("gga 34045.5 41.98 2.82 0 3 0 0\n")
    out = subprocess.run([tool, "nmea-encode", str(spec)], check=True, capture_output=True)
    msg = pynmea2.parse(out.stdout.decode("ascii").strip(), check=True)
    assert isinstance(msg, pynmea2.GGA)
    assert msg.gps_qual == 0
    assert (msg.lat, msg.lat_dir, msg.lon, msg.lon_dir) == ("", "", "", "")
    assert msg.num_sats == "03"
    assert msg.timestamp.hour == 9 and msg.timestamp.minute == 27
