"""The emulator's camera stream read by GStreamer's own tools, nobody's code
here: gst-launch-1.0 receives uvms_emulator's raw RTP video (RFC 4175) on
127.0.0.1 with udpsrc and rtpvrawdepay (which checks every packet's line,
offset and length headers) and writes the frames as GRAY8 to a file. The
frames must have the camera's size (apps/config/camera.yaml, 800 x 600),
come no faster than its 10 Hz, and show the scene, each frame with fresh
sensor noise. How fast they come depends on the machine: the emulator
renders every frame (60-85 ms of CPU at the default 4 x 4 supersampling,
docs/benchmarks.md), and on this shared two-core build machine its worker
gets about half a core: 4-5 frames per second were measured. The lower
bound (2 Hz) only says that the stream flows.

Then our own bring-up check on the same stream: `uvms_hw camera` through
the vehicle's OpenCV driver, detecting the scenario's tags."""
import json
import shutil
import subprocess
import time

import numpy as np
import pytest
import yaml

from test_uvms_emulator import Emulator, emulated_hardware, free_udp_port

WIDTH, HEIGHT, RATE = 800, 600, 10.0
LISTEN = 4.0  # [s]


def receiver(port, out):
    caps = ("application/x-rtp,media=(string)video,clock-rate=(int)90000,"
            "encoding-name=(string)RAW,sampling=(string)BGR,depth=(string)8,"
            f"width=(string){WIDTH},height=(string){HEIGHT}")
    return ["gst-launch-1.0", "-q", "udpsrc", "address=127.0.0.1", f"port={port}",
            "buffer-size=8000000", f"caps={caps}", "!", "rtpvrawdepay", "!", "videoconvert",
            "!", "video/x-raw,format=GRAY8", "!", "filesink", f"location={out}"]


@pytest.mark.skipif(shutil.which("gst-launch-1.0") is None, reason="gstreamer1.0-tools missing")
def test_gst_launch_reads_the_emulated_camera(request, tmp_path):
    path, data, _ = emulated_hardware(tmp_path, sections=("camera",))
    port = free_udp_port()
    data["camera"]["port"] = port
    with open(path, "w") as f:
        yaml.safe_dump(data, f)
    emulator = Emulator(request, tmp_path, path)
    out = tmp_path / "frames.gray"
    try:
        gst = subprocess.Popen(receiver(port, out), stderr=subprocess.PIPE, text=True)
        time.sleep(LISTEN)
        gst.send_signal(2)  # SIGINT: gst-launch stops and flushes the file
        _, err = gst.communicate(timeout=10)
    finally:
        stats = emulator.close()
    assert '"camera"' in stats, stats
    raw = out.read_bytes()
    assert len(raw) % (WIDTH * HEIGHT) == 0, f"{len(raw)} bytes is no whole number of frames: {err}"
    frames = np.frombuffer(raw, dtype=np.uint8).reshape(-1, HEIGHT, WIDTH)
    assert 2.0 * LISTEN <= len(frames) <= LISTEN * RATE + 2, len(frames)
    # The simulated scene: water, the structure's paint, the tags' black and white.
    last = frames[-1]
    assert last.std() > 5.0, last.std()
    # Two frames are two renders: the sensor noise differs.
    assert np.any(frames[-1] != frames[-2])


def test_uvms_hw_camera_detects_the_scenario_tags_on_the_emulated_stream(request, tmp_path):
    """The vehicle's bring-up check (docs/deployment.md, "Camera bring-up")
    end to end: `uvms_hw camera` opens the OpenCV driver the hardware YAML
    names on the emulator's stream and detects the default scenario's three
    tags (ids 91, 122, 176, apps/config/sim/default_scenario.yaml)."""
    path, data, _ = emulated_hardware(tmp_path, sections=("camera",))
    data["camera"]["port"] = free_udp_port()
    with open(path, "w") as f:
        yaml.safe_dump(data, f)
    emulator = Emulator(request, tmp_path, path)
    try:
        run = subprocess.run([request.config.getoption("--uvms-hw"), "camera", "--config", path,
                              "--frames", "10"], capture_output=True, text=True, timeout=60)
    finally:
        emulator.close()
    assert run.returncode == 0, run.stderr
    report = json.loads(run.stdout)["camera"]
    assert (report["width"], report["height"], report["frames"]) == (WIDTH, HEIGHT, 10)
    assert report["failed_grabs"] == 0 and report["failure"] == ""
    assert 0.0 < report["mean_period"] < 1.0, report
    seen = {tag["id"] for tag in report["tags"] if tag["frames"] >= 8}
    assert seen == {91, 122, 176}, report["tags"]
