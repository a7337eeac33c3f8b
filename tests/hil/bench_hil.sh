#!/usr/bin/env bash
# Speed of host-in-the-loop against the in-process run (docs/hil.md), and the bus load of both robot sizes.
#
#   tests/hil/bench_hil.sh BUILD_DIR [SECONDS] [SEED] [NODE_IMAGE]
#
# Runs `vertebra learn` and `vertebra hil` (through tools/vcan-run: natively where the kernel has vcan, else in
# user-mode Linux) on snake6 for SECONDS simulated seconds (default 60), then a 24-module snake (--segments 25)
# for a sixth of the time, both ways. Prints simulated seconds per wall second (the lockstep
# part, from summary.json) and the worst-case bus load at 1 Mbit/s and 500 kbit/s. With NODE_IMAGE (the bus node
# image of the cortex-m4 build) also snake6 with QEMU nodes (`hil --nodes qemu`), twice: as it runs, and with
# -icount shift=0 (--icount), where the images' busy ticks per cycle x 40 are instructions; it prints what the
# images report: busy ticks (instructions) and UART bytes per cycle (SECONDS must be at least 60: an image
# reports every 600 cycles). Not a test: figures depend on the machine and its load (printed first).
set -euo pipefail
build=${1:?usage: bench_hil.sh BUILD_DIR [SECONDS] [SEED] [NODE_IMAGE]}
seconds=${2:-60}
seed=${3:-1}
node_image=${4:-}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd -P)
exe=$(cd "$build" && pwd -P)/sim_host/vertebra
[ -x "$exe" ] || { echo "bench_hil.sh: no $exe (build the 'vertebra' target)" >&2; exit 2; }
out=$(mktemp -d "${TMPDIR:-/tmp}/vertebra-hil-bench.XXXXXX")
trap 'rm -rf "$out"' EXIT

report() {  # NAME DIR
  /usr/bin/python3 - "$1" "$2/summary.json" <<'PY'
import json, sys
name, path = sys.argv[1], sys.argv[2]
s = json.load(open(path))
b = s["bus"]
rate = s.get("socketcan", {}).get("simulated_s_per_wall_s")
wall = s.get("socketcan", {}).get("lockstep_wall_s")
line = f"{name:<28} {s['seconds']:6.0f} s simulated"
if rate is not None:
    line += f", lockstep {wall:7.2f} s wall = {rate:6.2f} simulated s per wall s"
line += f"; bus {b['frames_per_s']:7.1f} frames/s, load {100 * b['load_1mbit']:5.2f} % at 1 Mbit/s, "
line += f"{100 * b['load_500kbit']:5.2f} % at 500 kbit/s"
print(line)
PY
}

echo "load: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
cd "$root"
start=$(date +%s.%N)
"$exe" learn --robot configs/snake6.toml --seconds "$seconds" --seed "$seed" --out "$out/learn6" --no-trajectory |
  head -n 1
report "snake6 in-process" "$out/learn6"
"$root/tools/vcan-run" --timeout 3600 -- "$exe" hil --iface vcan0 --robot configs/snake6.toml --seconds "$seconds" \
  --seed "$seed" --out "$out/hil6" --no-trajectory >/dev/null
report "snake6 hil over vcan" "$out/hil6"
cmp -s "$out/learn6/learning.csv" "$out/hil6/learning.csv" && echo "snake6: learning.csv identical" ||
  echo "snake6: learning.csv DIFFERS"

# What the QEMU nodes' consoles report (every 600 cycles): mean busy ticks and UART bytes per cycle, per module.
image_reports() {  # DIR FACTOR UNIT
  for log in "$1"/qemu/module_*.log; do
    grep 'busy ticks per cycle' "$log" | tail -n 1 |
      awk -v f="$2" -v unit="$3" '{ for (i = 1; i <= NF; ++i) {
          if ($i == "(max") busy = $(i-1)
          if ($i == "in") rx = $(i+1)
          if ($i == "out") tx = $(i+1); sub(";", "", tx) }
        printf "  %s %s: %d %s per cycle, UART bytes per cycle in %d, out %d\n", $1, $2, busy * f, unit, rx, tx }'
  done
}

if [ -n "$node_image" ]; then
  "$exe" hil --nodes qemu --node-image "$node_image" --robot configs/snake6.toml --seconds "$seconds" \
    --seed "$seed" --out "$out/qemu6" --no-trajectory >/dev/null
  report "snake6 hil, QEMU nodes" "$out/qemu6"
  cmp -s "$out/learn6/learning.csv" "$out/qemu6/learning.csv" && echo "snake6 QEMU: learning.csv identical" ||
    echo "snake6 QEMU: learning.csv DIFFERS"
  image_reports "$out/qemu6" 40 "ns busy (40 ns ticks)"
  "$exe" hil --nodes qemu --icount --node-image "$node_image" --robot configs/snake6.toml --seconds "$seconds" \
    --seed "$seed" --out "$out/qemu6i" --no-trajectory >/dev/null
  report "snake6 hil, QEMU -icount" "$out/qemu6i"
  cmp -s "$out/learn6/learning.csv" "$out/qemu6i/learning.csv" && echo "snake6 QEMU -icount: learning.csv identical" ||
    echo "snake6 QEMU -icount: learning.csv DIFFERS"
  image_reports "$out/qemu6i" 40 instructions
fi

short=$(( seconds / 6 > 0 ? seconds / 6 : 1 ))
"$exe" learn --robot configs/snake6.toml --segments 25 --seconds "$short" --seed "$seed" --out "$out/learn24" \
  --no-trajectory | head -n 1
report "24 modules in-process" "$out/learn24"
"$root/tools/vcan-run" --timeout 3600 -- "$exe" hil --iface vcan0 --robot configs/snake6.toml --segments 25 \
  --seconds "$short" --seed "$seed" --out "$out/hil24" --no-trajectory >/dev/null
report "24 modules hil over vcan" "$out/hil24"
cmp -s "$out/learn24/learning.csv" "$out/hil24/learning.csv" && echo "24 modules: learning.csv identical" ||
  echo "24 modules: learning.csv DIFFERS"
echo "elapsed: $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f", b - a }') s"
