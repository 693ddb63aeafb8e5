"""The fault matrix (issue 21, labels e2e and faults): every simulated device
lost for good 30 % into every phase of the CP survey, one test per cell
(`test_a_device_lost_in_a_phase_ends_safe[bravo-probe]`).

The cells, their placement and their judgement are tools/fault_matrix.py's
(`make_cells`, `run_matrix`, `judge`, `ENVELOPE`: the cell no policy can
bring to the criteria is held to exactly its documented breaks), so that this test and the table of
docs/reliability.md ("The fault matrix") say the same; the criteria are
written there with their reasons and were fixed before the first run. The
fault times come from the default mission run here first, never from a
guess, and each cell checks that its fault began in its phase.

The selected cells run together before the first of them is judged, two
missions at a time (UVMS_FAULT_MATRIX_JOBS), and the table of the run is
written to the session's temporary directory (its path is printed).

Environment (tests/e2e/CMakeLists.txt): UVMS_MISSION (the binary),
UVMS_LCM_PYTHON (generated uvms_lcm package), UVMS_SOURCE_DIR.
"""

import os
import sys
import time

import pytest

MISSION = os.environ["UVMS_MISSION"]
TYPES = os.environ["UVMS_LCM_PYTHON"]
SOURCE = os.environ["UVMS_SOURCE_DIR"]
JOBS = int(os.environ.get("UVMS_FAULT_MATRIX_JOBS", "2"))

sys.path.insert(0, os.path.join(SOURCE, "tools"))
import fault_matrix  # noqa: E402

CELLS = [(device, phase) for device in fault_matrix.DEVICES for phase in fault_matrix.PHASES]
TEST = "test_a_device_lost_in_a_phase_ends_safe"


class Matrix(dict):
    """{(device, phase): record}, short in a failure's traceback."""

    def __repr__(self):
        return f"<fault matrix of {len(self)} cells>"


@pytest.fixture(scope="module")
def nominal(tmp_path_factory):
    out = tmp_path_factory.mktemp("fault_matrix")
    windows, _ = fault_matrix.nominal_windows(MISSION, str(out))
    return out, windows


@pytest.fixture(scope="module")
def matrix(request, nominal):
    """{(device, phase): record} of every cell selected in this session."""
    out, windows = nominal
    selected = {(item.callspec.params["device"], item.callspec.params["phase"])
                for item in request.session.items
                if item.originalname == TEST and item.module is request.module}
    cells = [c for c in fault_matrix.make_cells(windows)
             if (c["device"], c["phase"]) in selected]
    begin = time.monotonic()
    records = fault_matrix.run_matrix(MISSION, str(out), cells, JOBS, TYPES)
    table = fault_matrix.markdown(records, windows, time.monotonic() - begin, JOBS,
                                  fault_matrix.commit_of(SOURCE))
    (out / "matrix.md").write_text(table)
    print(f"\nfault matrix: {out / 'matrix.md'}")
    return Matrix(((r["cell"]["device"], r["cell"]["phase"]), r) for r in records)


def test_the_nominal_mission_runs_the_matrix_phases(nominal):
    _, windows = nominal
    assert list(windows) == fault_matrix.PHASES
    assert all(end > start for start, end in windows.values()), windows


@pytest.mark.parametrize("device, phase", CELLS, ids=[f"{d}-{p}" for d, p in CELLS])
def test_a_device_lost_in_a_phase_ends_safe(matrix, device, phase):
    record = matrix[(device, phase)]
    run = record["run"]
    assert record["verdict"] != "misplaced", (
        f"{device} lost at {record['cell']['start']} s did not begin in {phase}: "
        f"{record['criteria']['fault began in its phase'][1]} (the phase times moved?)")
    if (device, phase) in fault_matrix.ENVELOPE:
        documented, why = fault_matrix.ENVELOPE[(device, phase)]
        failed = [name for name, (ok, _) in record["criteria"].items() if not ok]
        assert fault_matrix.in_envelope(record), (
            f"{device} lost at {record['cell']['start']} s in {phase}, a cell of the "
            f"documented envelope ({why}), broke {failed}, not exactly {list(documented)}:\n  "
            + "\n  ".join(fault_matrix.broken(record))
            + f"\nsummary {run['summary_path']}, log {run['log_path']}")
        return
    assert record["verdict"] in fault_matrix.ENDED_SAFE, (
        f"{device} lost at {record['cell']['start']} s in {phase} broke a criterion "
        f"({record['verdict']}):\n  "
        + "\n  ".join(fault_matrix.broken(record))
        + f"\nsummary {run['summary_path']}, log {run['log_path']}")
