#!/usr/bin/env bash
# What `vertebra hil --nodes qemu` would cost with the emulators inside user-mode Linux, next to the bus, rather
# than beside it (docs/hil.md, "Why the pieces sit where they do").
#
#   tests/hil/bench_qemu_inside_uml.sh BUILD_DIR NODE_IMAGE [SECONDS] [SEED]
#
# Writes snake6's provisioning records with a short `hil --nodes qemu` run, then inside one tools/vcan-run
# starts a `vertebra qemu-node` per module there, attaches their ptys with tools/vcan/attach-slcan (the same
# acceptance filters as hil; a guest pty needs no relay) and runs `vertebra sim` for SECONDS (default 3)
# simulated seconds. Prints the lockstep's simulated seconds per wall second and whether learning.csv equals the
# in-process run's. Not a test: the figure depends on the machine and its load (printed first).
set -euo pipefail
build=${1:?usage: bench_qemu_inside_uml.sh BUILD_DIR NODE_IMAGE [SECONDS] [SEED]}
image=$(realpath "${2:?usage: bench_qemu_inside_uml.sh BUILD_DIR NODE_IMAGE [SECONDS] [SEED]}")
seconds=${3:-3}
seed=${4:-8}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd -P)
exe=$(cd "$build" && pwd -P)/sim_host/vertebra
[ -x "$exe" ] || { echo "bench_qemu_inside_uml.sh: no $exe (build the 'vertebra' target)" >&2; exit 2; }
out=$(mktemp -d "${TMPDIR:-/tmp}/vertebra-qemu-inside.XXXXXX")
trap 'rm -rf "$out"' EXIT
robot=$root/configs/snake6.toml

echo "load: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
"$exe" hil --nodes qemu --node-image "$image" --robot "$robot" --seconds 1 --seed "$seed" --out "$out/records" \
  >/dev/null 2>&1
"$exe" learn --robot "$robot" --seconds "$seconds" --seed "$seed" --out "$out/learn" --no-trajectory >/dev/null

cat >"$out/guest.sh" <<GUEST
set -u
for j in 1 2 3 4 5; do
  "$exe" qemu-node --image "$image" --provisioning "$out/records/qemu/module_\$j.provisioning" \\
    --tty-link /dev/shm/module_\$j.tty --log "$out/module_\$j.log" --start-timeout 300 2>"$out/node_\$j.err" &
done
for j in 1 2 3 4 5; do
  for _ in \$(seq 1 3000); do [ -e /dev/shm/module_\$j.tty ] && break; sleep 0.1; done
done
lines=()
for j in 1 2 3 4 5; do
  lines+=("\$(readlink -f /dev/shm/module_\$j.tty)=07E:7FF,0BE:7FF,0C\$j:7FF,140:7C0,780:7C0,30\$j:7FF")
done
MODPROBE=\$(cat /proc/sys/kernel/modprobe) "$root/tools/vcan/attach-slcan" vcan0 "\${lines[@]}" || exit 1
"$exe" sim --iface vcan0 --robot "$robot" --seconds "$seconds" --seed "$seed" --out "$out/sim" --timeout-ms 5000 \\
  --no-trajectory >/dev/null
status=\$?
kill \$(jobs -p) 2>/dev/null
exit \$status
GUEST
"$root/tools/vcan-run" --timeout 3600 -- bash "$out/guest.sh"
/usr/bin/python3 - "$out/sim/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))["socketcan"]
print(f"snake6, QEMU nodes inside user-mode Linux: {s['cycles']} cycles, lockstep {s['lockstep_wall_s']:.1f} s wall = "
      f"{s['simulated_s_per_wall_s']:.3f} simulated s per wall s, longest cycle {s['longest_cycle_wait_ms']:.0f} ms")
PY
cmp -s "$out/learn/learning.csv" "$out/sim/learning.csv" && echo "learning.csv identical to the in-process run's" ||
  echo "learning.csv DIFFERS from the in-process run's"
