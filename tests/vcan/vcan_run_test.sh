#!/usr/bin/env bash
# Tests of tools/vcan-run itself: exit status, stdout/stderr passthrough, arguments, working directory and
# environment, interfaces, the timeout (the command's and a hung guest's), usage errors, clean-up, and the native
# paths (run inside user-mode Linux when this kernel has no vcan, so that CI exercises them too).
#   usage: vcan_run_test.sh PATH/TO/vcan-run
set -uo pipefail

vcan_run=${1:?usage: vcan_run_test.sh PATH/TO/vcan-run}
vcan_run=$(cd "$(dirname "$vcan_run")" && pwd -P)/$(basename "$vcan_run")

work=$(mktemp -d "${TMPDIR:-/tmp}/vcan-run-test.XXXXXX")
trap 'rm -rf -- "$work"' EXIT
# vcan-run's own temporary directories go here, so the test can see that none is left behind.
export TMPDIR=$work/tmp
mkdir -p "$TMPDIR"

failures=0
check() {  # check DESCRIPTION EXPECTED ACTUAL
  if [ "$2" == "$3" ]; then
    echo "ok   $1"
  else
    echo "FAIL $1"
    echo "     expected: $(printf '%q' "$2")"
    echo "     actual:   $(printf '%q' "$3")"
    failures=$((failures + 1))
  fi
}

no_leftovers() {
  check "$1: no temporary directory left behind" "" "$(ls -A "$TMPDIR")"
}

# ---- one run: status, both streams, arguments, directory, environment, interfaces, files -------------------
run_dir="$work/a dir"
mkdir -p "$run_dir"
cd "$run_dir" || exit 1
script='ip link show dev vcan1 >/dev/null || exit 90
echo "cwd=$(pwd)"
echo "var=$VCAN_RUN_TEST_VAR"
printf "[%s]" "$@"; echo
echo "to stderr" >&2
echo written >result.txt
exit 3'
VCAN_RUN_TEST_VAR='a b  c' "$vcan_run" --ifaces 2 -- bash -c "$script" run-test 'x y' '' '*' "it's" \
  >"$work/out" 2>"$work/err"
check "exit status comes back" 3 "$?"
check "stdout comes back" "cwd=$run_dir
var=a b  c
[x y][][*][it's]" "$(cat "$work/out")"
check "stderr comes back" "to stderr" "$(cat "$work/err")"
check "files the command writes stay" written "$(cat "$run_dir/result.txt" 2>/dev/null)"
no_leftovers "normal run"
cd "$work" || exit 1

# ---- the command's timeout: stopped, 124, its output so far kept -------------------------------------------
start=$SECONDS
"$vcan_run" --timeout 1 -- bash -c 'echo started; echo "err started" >&2; sleep 120' >"$work/out" 2>"$work/err"
status=$?
elapsed=$((SECONDS - start))
check "timeout gives 124" 124 "$status"
check "timeout stops the command early" yes "$([ "$elapsed" -lt 60 ] && echo yes || echo "no (${elapsed}s)")"
check "output before the timeout comes back" started "$(cat "$work/out")"
check "timeout is reported" "err started
vcan-run: 'bash' ran past the 1s timeout and was killed" "$(cat "$work/err")"
no_leftovers "timeout"

# ---- vcan-run interrupted (SIGTERM, as from a test driver): the guest is stopped, nothing left behind --------
"$vcan_run" -- sleep 120 >/dev/null 2>&1 &
runner=$!
guest_pid=""
for ((i = 0; i < 300; ++i)); do
  # UML writes its pid file under the exchange directory once it runs; the command starts soon after.
  guest_pid=$(cat "$TMPDIR"/vcan-run.*/uml/pid 2>/dev/null | head -n 1)
  [ -n "$guest_pid" ] && break
  sleep 0.1
done
sleep 1
kill -TERM "$runner"
wait "$runner"
check "SIGTERM gives 143" 143 "$?"
check "SIGTERM stops the guest" gone "$([ -n "$guest_pid" ] && ! kill -0 "$guest_pid" 2>/dev/null && echo gone)"
no_leftovers "SIGTERM"

# ---- usage errors: 125 and a message, nothing started -------------------------------------------------------
"$vcan_run" >/dev/null 2>"$work/err"
check "no command gives 125" 125 "$?"
check "no command is explained" "vcan-run: no command given" "$(tail -n 1 "$work/err")"
"$vcan_run" --bogus -- true >/dev/null 2>"$work/err"
check "unknown option gives 125" 125 "$?"
check "unknown option is named" "vcan-run: unknown option '--bogus'" "$(tail -n 1 "$work/err")"
"$vcan_run" --ifaces 0 -- true >/dev/null 2>"$work/err"
check "zero interfaces is refused" 125 "$?"
"$vcan_run" --iface 'bad name' -- true >/dev/null 2>"$work/err"
check "a bad interface name is refused" 125 "$?"
"$vcan_run" --timeout soon -- true >/dev/null 2>"$work/err"
check "a bad timeout is refused" 125 "$?"
"$vcan_run" --mem 512 -- true >/dev/null 2>"$work/err"
check "a memory size without unit is refused" 125 "$?"

# ---- a guest that hangs (a stand-in for linux.uml that never powers off) -----------------------------------
fake_modules=$work/modules/6.1.0
mkdir -p "$fake_modules/kernel/drivers/net/can"
: >"$fake_modules/kernel/drivers/net/can/vcan.ko"
cat >"$work/hanging-uml" <<EOF
#!/bin/sh
[ "\$1" = --version ] && { echo 6.1.0; exit 0; }
echo \$\$ >"$work/hanging-uml.pid"
exec sleep 300
EOF
chmod +x "$work/hanging-uml"
start=$SECONDS
VCAN_RUN_UML=$work/hanging-uml VCAN_RUN_UML_MODULES=$fake_modules VCAN_RUN_GUEST_GRACE=1 \
  "$vcan_run" --mode uml --timeout 1 -- true >/dev/null 2>"$work/err"
status=$?
check "a hung guest gives 124" 124 "$status"
check "a hung guest is stopped in time" yes "$([ $((SECONDS - start)) -lt 30 ] && echo yes || echo no)"
check "a hung guest is reported" "vcan-run: user-mode Linux did not finish within 1s + 1s; it was stopped" \
  "$(tail -n 1 "$work/err")"
hung_pid=$(cat "$work/hanging-uml.pid" 2>/dev/null)
check "a hung guest is killed" gone "$([ -n "$hung_pid" ] && ! kill -0 "$hung_pid" 2>/dev/null && echo gone)"
no_leftovers "hung guest"

# ---- a guest that dies without running the command -----------------------------------------------------------
printf '#!/bin/sh\n[ "$1" = --version ] && { echo 6.1.0; exit 0; }\necho "Kernel panic - not syncing: test"\n' \
  >"$work/dying-uml"
chmod +x "$work/dying-uml"
VCAN_RUN_UML=$work/dying-uml VCAN_RUN_UML_MODULES=$fake_modules \
  "$vcan_run" --mode uml -- true >/dev/null 2>"$work/err"
check "a guest that dies gives 125" 125 "$?"
check "its console is shown" yes "$(grep -q 'Kernel panic - not syncing: test' "$work/err" && echo yes)"
no_leftovers "dying guest"

# ---- a guest that aborts as it powers off, after the command has finished ---------------------------------
# UML now and then ends on SIGABRT after the guest wrote the command's result: the result stands, and bash's
# report of the signal stays out of the command's stderr (it is shown with -v).
cat >"$work/aborting-uml" <<'EOF'
#!/bin/sh
[ "$1" = --version ] && { echo 6.1.0; exit 0; }
for a in "$@"; do case $a in vcan_run_dir=*) dir=${a#vcan_run_dir=} ;; esac; done
echo "its output" >"$dir/stdout"
echo "its error" >"$dir/stderr"
echo 7 >"$dir/status"
kill -ABRT $$
EOF
chmod +x "$work/aborting-uml"
VCAN_RUN_UML=$work/aborting-uml VCAN_RUN_UML_MODULES=$fake_modules \
  "$vcan_run" --mode uml -- true >"$work/out" 2>"$work/err"
check "an abort after the command gives its status" 7 "$?"
check "an abort after the command keeps its stdout" "its output" "$(cat "$work/out")"
check "an abort after the command keeps its stderr alone" "its error" "$(cat "$work/err")"
VCAN_RUN_UML=$work/aborting-uml VCAN_RUN_UML_MODULES=$fake_modules \
  "$vcan_run" -v --mode uml -- true >/dev/null 2>"$work/err"
check "-v reports the abort" yes \
  "$(grep -q "user-mode Linux ended abnormally after 'true' finished; its result stands: .*Aborted" "$work/err" && echo yes)"
no_leftovers "aborting guest"

# ---- the native paths: a private network namespace, and the shared one ------------------------------------
# Where this kernel has no vcan, user-mode Linux provides one that has: run the native checks there.
# Each vcan-run start costs many processes, slow under user-mode Linux: two runs cover both paths.
native_checks='set -u
v=$1
"$v" --mode native --ifaces 2 -- sh -c "ip -o link show type vcan | wc -l; exit 5"
echo "netns status $?"
"$v" --mode native --shared --iface vcanshared --timeout 3 -- \
  sh -c "ip link show dev vcanshared >/dev/null && echo present; sleep 60" 2>/dev/null
echo "shared status $?"
ip link show dev vcanshared >/dev/null 2>&1 && echo "shared interface left behind" || echo "shared interface removed"'
expected='2
netns status 5
present
shared status 124
shared interface removed'
if "$vcan_run" --mode native -- true 2>/dev/null; then
  actual=$(bash -c "$native_checks" native-checks "$vcan_run" 2>&1)
else
  actual=$("$vcan_run" -- bash -c "$native_checks" native-checks "$vcan_run" 2>&1)
fi
check "native modes" "$expected" "$actual"
no_leftovers "native modes"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all vcan-run checks passed"
