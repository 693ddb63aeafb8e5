#!/usr/bin/env bash
# The main job: the CP-survey mission in the built-in simulator, then the
# report of its log (tools/report/uvms_report.py).
#   tools/run_mission.sh BUILD_DIR [uvms_mission options...]
# Called by `tools/setup.sh mission` after the build. Runs happen in
# BUILD_DIR/mission_runs: logs/uvms_mission_NNNN.lcmlog (telemetry.yaml), the
# summary JSON beside it, the report in report_NNNN/. The exit status is the
# mission's (0 only when it succeeded).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="$(cd "$1" && pwd)"
shift
RUN_DIR="${BUILD_DIR}/mission_runs"
mkdir -p "${RUN_DIR}"
cd "${RUN_DIR}"

set +e
"${BUILD_DIR}/apps/uvms_mission/uvms_mission" --sim --summary summary.json "$@"
status=$?
set -e
if [[ ! -f summary.json ]] || ((status == 2)); then
  exit "${status}"
fi
log="$("${ROOT}/.venv/bin/python" -c 'import json; print(json.load(open("summary.json"))["log_path"])')"
name="$(basename "${log}" .lcmlog)"
cp summary.json "logs/${name}_summary.json"
"${ROOT}/.venv/bin/python" "${ROOT}/tools/report/uvms_report.py" "${log}" \
  --out "report_${name##*_}" --types "${BUILD_DIR}/tools/lcmtypes/python" >/dev/null
echo "summary: ${RUN_DIR}/logs/${name}_summary.json"
echo "report:  ${RUN_DIR}/report_${name##*_}/summary.md"
exit "${status}"
