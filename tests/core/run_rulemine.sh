#!/usr/bin/env bash
# Runs rulemine and checks its exit status and that stdout/stderr contain a pattern.
# usage: run_rulemine.sh RULEMINE EXPECTED_STATUS PATTERN [ARGS...]   (PATTERN '' = no check)
set -u
rulemine=$1 expected=$2 pattern=$3
shift 3
output=$("$rulemine" "$@" 2>&1 </dev/null)
status=$?
if [ "$status" -ne "$expected" ]; then
  echo "rulemine $*: exit status $status, expected $expected"; echo "$output"; exit 1
fi
if [ -n "$pattern" ] && ! grep -q -- "$pattern" <<<"$output"; then
  echo "rulemine $*: output lacks '$pattern'"; echo "$output"; exit 1
fi
echo "$output" | head -5
