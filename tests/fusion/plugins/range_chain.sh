#!/usr/bin/env bash
# The 3D range chain end to end in the real host: simulated scanner -> range-mesh -> segment ->
# superquadric-fit -> console, one pass of the sedan scene (3001 profiles = 6 range images).
set -euo pipefail
brick=$1 manifest=$2
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
"$brick" run "$manifest" > "$out" 2> "$err" || { echo "FAIL: sfc-brick exited $?"; cat "$err"; exit 1; }
sets=$(grep -c "fitter.superquadrics #" "$out" || true)
[ "$sets" -eq 6 ] || { echo "FAIL: expected 6 superquadric sets (one per range image), got $sets"; cat "$err"; exit 1; }
if grep -q "superquadric_set: 0 parts" "$out"; then echo "FAIL: an image produced no part"; exit 1; fi
if grep "module summary" "$err" | grep -qv "errors=0 restarts=0"; then
  echo "FAIL: a module reported errors"; grep "module summary" "$err"; exit 1
fi
grep -q "every sensor reached end of stream; brick drained" "$err" || { echo "FAIL: the brick did not drain at end of stream"; exit 1; }
echo "PASS: 6 range images became 6 superquadric sets"
