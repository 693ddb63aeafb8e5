#!/usr/bin/env bash
# Fuzzes the parsers of outside bytes and text (tests/fuzz, docs/reliability.md):
#
#   tools/fuzz.sh [TARGET...] [--runs N] [--max-time S] [--work DIR] [--seed N]
#
# Builds the fuzz preset (clang, libFuzzer, ASan + UBSan) into build/fuzz,
# then runs each TARGET (default: every target, i.e. every folder of
# tests/fuzz/corpus) one after the other, niced, for N executions (default
# 1000000) or S seconds, whichever ends first. Each run first replays the
# target's seeds (tests/fuzz/corpus/TARGET) and its work corpus, then fuzzes
# (with tests/fuzz/TARGET.dict and TARGET.options when they exist);
# new interesting inputs go to the work corpus DIR/TARGET/corpus (default
# DIR: ~/.cache/uvms/fuzz, outside the checkout), crash reproducers to
# DIR/TARGET/artifacts, libFuzzer's output to DIR/TARGET/fuzz.log.
# Prints per target the executions, coverage (libFuzzer's final cov: edges
# and ft: features), corpus size, time and result, as a Markdown table.
# Exit status 1 if any target crashed (or leaked, hung, ran out of memory).
# UVMS_FUZZ_NICE sets the niceness of the fuzzers (default 10).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${ROOT}/build/fuzz"
CORPUS_DIR="${ROOT}/tests/fuzz/corpus"
export CCACHE_BASEDIR="${ROOT}" CCACHE_NOHASHDIR=1

runs=1000000
max_time=0
work="${XDG_CACHE_HOME:-${HOME}/.cache}/uvms/fuzz"
seed=1
targets=()
while (($#)); do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --max-time) max_time="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    -h | --help) sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
if ((${#targets[@]} == 0)); then
  for dir in "${CORPUS_DIR}"/*/; do
    targets+=("$(basename "${dir}")")
  done
fi
for target in "${targets[@]}"; do
  if [[ ! -d "${CORPUS_DIR}/${target}" ]]; then
    echo "fuzz.sh: no target ${target} (no ${CORPUS_DIR}/${target})" >&2
    exit 2
  fi
done

cmake --preset fuzz -S "${ROOT}" >/dev/null
cmake --build "${BUILD_DIR}" --target "${targets[@]}"

# The last "cov: ... ft: ... corp: N/..." figures libFuzzer printed.
last_stat() {
  grep -o "$2: [0-9]*" "$1" | tail -1 | cut -d' ' -f2
}

rows=()
failed=0
for target in "${targets[@]}"; do
  dir="${work}/${target}"
  mkdir -p "${dir}/corpus" "${dir}/artifacts"
  args=(-runs="${runs}" -seed="${seed}" -timeout=10 -print_final_stats=1
    -artifact_prefix="${dir}/artifacts/")
  ((max_time > 0)) && args+=(-max_total_time="${max_time}")
  [[ -f "${ROOT}/tests/fuzz/${target}.dict" ]] && args+=(-dict="${ROOT}/tests/fuzz/${target}.dict")
  # <target>.options: a libFuzzer option (-name=value) or an environment
  # variable (NAME=value) a line, '#' comments.
  environment=()
  if [[ -f "${ROOT}/tests/fuzz/${target}.options" ]]; then
    while read -r option; do
      case "${option}" in
        '' | '#'*) ;;
        -*) args+=("${option}") ;;
        *) environment+=("${option}") ;;
      esac
    done <"${ROOT}/tests/fuzz/${target}.options"
  fi
  before=$(find "${dir}/artifacts" -type f | wc -l)
  start=$(date +%s%N)
  status=0
  env "${environment[@]}" nice -n "${UVMS_FUZZ_NICE:-10}" "${BUILD_DIR}/tests/fuzz/${target}" "${args[@]}" "${dir}/corpus" \
    "${CORPUS_DIR}/${target}" >"${dir}/fuzz.log" 2>&1 || status=$?
  seconds=$((($(date +%s%N) - start + 500000000) / 1000000000))
  executions=$(grep -o 'stat::number_of_executed_units: [0-9]*' "${dir}/fuzz.log" | tail -1 | cut -d' ' -f2)
  crashes=$(($(find "${dir}/artifacts" -type f | wc -l) - before))
  result=ok
  if ((status != 0 || crashes > 0)); then
    result="CRASH (exit ${status}, ${crashes} reproducer(s) in ${dir}/artifacts; see ${dir}/fuzz.log)"
    failed=1
  fi
  rows+=("| ${target} | ${executions:-?} | $(last_stat "${dir}/fuzz.log" cov) | $(last_stat "${dir}/fuzz.log" ft) | $(last_stat "${dir}/fuzz.log" corp) | ${seconds} | ${result} |")
  echo "${rows[-1]}"
done

echo
echo "| target | executions | cov | ft | corpus | time [s] | result |"
echo "|---|---:|---:|---:|---:|---:|---|"
printf '%s\n' "${rows[@]}"
exit "${failed}"
