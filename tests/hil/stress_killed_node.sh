#!/usr/bin/env bash
# Runs the killed-node scenario of the hil suite many times in a row, beside the rest of the test suite, and
# counts the runs that fail (docs/hil.md, "Stress: the killed-node scenario").
set -uo pipefail

usage() {
  cat <<'EOF'
usage: tests/hil/stress_killed_node.sh [--build DIR] [--runs N] [--beside suite|vcan|none] [--beside-jobs J]
                                       [--filter GTEST_FILTER] [--timeout S] [--log DIR]

Runs hil_vcan_test --gtest_filter=GTEST_FILTER (default: the killed-node test) N times in a row (default 50),
each through tools/vcan-run (one user-mode Linux boot per run where the kernel has no CAN), while the rest of
the suite runs over and over beside it:
  --beside suite   ctest on DIR without hil.vcan (the default: the host tests and the other vcan tests)
  --beside vcan    only the other vcan tests (ctest -L vcan without hil.vcan)
  --beside none    nothing beside it
--beside-jobs J is ctest's -j for that load (default 1: with the runs themselves, two things at once, as
`ctest -j2` runs the suite). --timeout S bounds one run (default 300; a run that hangs counts as a failure).
Each failed run's output and its work directory (hil.out, hil.err, the status files) are kept under --log DIR
(default DIR/stress-killed-node). The last line is "stress: R runs, F failures"; the exit status is 0 when F
is 0, 1 when a run failed, 2 for bad usage or a missing build.
EOF
}

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd -P)
build=$root/build/host-debug
runs=50
beside=suite
beside_jobs=1
filter='*KilledNode*'
timeout=300
log=
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=${2:?}; shift 2 ;;
    --runs) runs=${2:?}; shift 2 ;;
    --beside) beside=${2:?}; shift 2 ;;
    --beside-jobs) beside_jobs=${2:?}; shift 2 ;;
    --filter) filter=${2:?}; shift 2 ;;
    --timeout) timeout=${2:?}; shift 2 ;;
    --log) log=${2:?}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "stress_killed_node.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case $runs in ''|*[!0-9]*) echo "stress_killed_node.sh: --runs wants a number, not '$runs'" >&2; exit 2 ;; esac
case $beside in suite|vcan|none) ;; *) echo "stress_killed_node.sh: --beside suite, vcan or none" >&2; exit 2 ;; esac
build=$(cd "$build" 2>/dev/null && pwd -P) || { echo "stress_killed_node.sh: no build directory" >&2; exit 2; }
test_exe=$build/tests/hil/hil_vcan_test
[ -x "$test_exe" ] || { echo "stress_killed_node.sh: no $test_exe (build the hil_vcan_test target)" >&2; exit 2; }
log=${log:-$build/stress-killed-node}
mkdir -p "$log"
work=$build/tests/hil/work

# The load beside the runs: ctest over and over in a session of its own, so that it can be stopped as a whole
# (each vcan test's tools/vcan-run stops its guest on SIGTERM).
load_pid=
stop_load() {
  if [ -n "$load_pid" ]; then
    kill -TERM -- "-$load_pid" 2>/dev/null
    wait "$load_pid" 2>/dev/null
    load_pid=
  fi
}
trap 'stop_load; exit 130' INT TERM
trap stop_load EXIT
if [ "$beside" != none ]; then
  labels=()
  [ "$beside" = vcan ] && labels=(-L vcan)
  setsid bash -c 'while :; do ctest --test-dir "$0" "${@}" >/dev/null 2>&1; done' \
    "$build" "${labels[@]}" -E '^hil\.vcan$' -j "$beside_jobs" &
  load_pid=$!
fi

echo "stress: $runs runs of $filter beside: $beside (load $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores)"
failures=0
for ((i = 1; i <= runs; ++i)); do
  start=$(date +%s.%N)
  out=$log/run-$i.log
  "$root/tools/vcan-run" --timeout "$timeout" -- "$test_exe" --gtest_filter="$filter" >"$out" 2>&1
  status=$?
  took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  if [ "$status" -eq 0 ]; then
    echo "run $i/$runs: ok ($took s, load $(cut -d' ' -f1 /proc/loadavg))"
    rm -f "$out"
  else
    failures=$((failures + 1))
    [ -d "$work/kill" ] && cp -r "$work/kill" "$log/run-$i.work"
    echo "run $i/$runs: FAILED (exit $status, $took s): $out"
    grep -E 'Failure|stuck|hil did not finish|status:' "$out" | head -n 20 | sed 's/^/    /'
  fi
done
stop_load
echo "stress: $runs runs, $failures failures"
[ "$failures" -eq 0 ]
