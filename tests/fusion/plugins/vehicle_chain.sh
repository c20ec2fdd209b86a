#!/usr/bin/env bash
# One model per inspection end to end in the real host: simulated scanner (the sedan scene's three
# passes, one inspection) -> vehicle-model -> console. Expects a provisional model after each of
# the first two passes and one final model, every module free of errors, and the final model to
# describe the vehicle: at least five parts, a planar patch among them (the floor pan), coverage
# reported, and no part whose mean residual exceeds 5 mm; the threat check records the vehicle's
# reference in the brick's state directory.
set -euo pipefail
brick=$1 manifest=$2
out=$(mktemp) err=$(mktemp) state=$(mktemp -d)
trap 'rm -rf "$out" "$err" "$state"' EXIT
export XDG_STATE_HOME=$state   # the threat check records the sedan's reference there
"$brick" run "$manifest" > "$out" 2> "$err" || { echo "FAIL: sfc-brick exited $?"; cat "$err"; exit 1; }
provisional=$(grep -c "modeler.superquadrics #.*(provisional)" "$out" || true)
final=$(grep -c "modeler.superquadrics #.*(final)" "$out" || true)
[ "$provisional" -eq 2 ] || { echo "FAIL: expected 2 provisional models (after passes 0 and 1), got $provisional"; cat "$out"; exit 1; }
[ "$final" -eq 1 ] || { echo "FAIL: expected 1 final model, got $final"; cat "$out"; exit 1; }
line=$(grep "modeler.superquadrics #.*(final)" "$out")
parts=$(echo "$line" | sed -E 's/.*superquadric_set: ([0-9]+) parts.*/\1/')
[ "$parts" -ge 5 ] || { echo "FAIL: the final model has $parts parts, expected at least 5"; echo "$line"; exit 1; }
echo "$line" | grep -q "(3 passes, coverage" || { echo "FAIL: the final model carries no 3-pass summary"; echo "$line"; exit 1; }
echo "$line" | grep -q " patch," || { echo "FAIL: no planar patch in the final model"; echo "$line"; exit 1; }
worst=$(echo "$line" | grep -oE "residual [0-9.e+-]+ m" | awk '{ if ($2 > m) m = $2 } END { print m + 0 }')
awk -v w="$worst" 'BEGIN { exit !(w <= 0.005) }' || { echo "FAIL: a part's mean residual is $worst m (> 5 mm)"; echo "$line"; exit 1; }
if grep "module summary" "$err" | grep -qv "errors=0 restarts=0"; then
  echo "FAIL: a module reported errors"; grep "module summary" "$err"; exit 1
fi
grep -q "INFO threat .*reference of sim-sedan recorded" "$out" || { echo "FAIL: the threat check recorded no reference"; exit 1; }
[ -s "$state/sfc/ranger3d-local/references/sim-sedan/surface.ply" ] || { echo "FAIL: no reference in the brick's state directory"; exit 1; }
grep -q "every sensor reached end of stream; brick drained" "$err" || { echo "FAIL: the brick did not drain at end of stream"; exit 1; }
echo "PASS: 3 passes became 2 provisional models and 1 final model of $parts parts (worst mean residual $worst m)"
