#!/usr/bin/env bash
# The shipped configs/ranger3d-replay.yaml end to end in the real host: a sedan pass recorded by
# `sfc scan` (3001 profiles), replayed -> vehicle-model -> console: one pass, one inspection, one
# final model of the vehicle.
# The manifest is copied beside a fresh recording at the relative path it names.
set -euo pipefail
brick=$1 scan=$2 config=$3 scene=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$config" "$work/manifest.yaml"
"$scan" "$scene" --passes 1 --seed 7 -o "$work/recordings/sedan_exhaust" > /dev/null
rc=0
"$brick" run "$work/manifest.yaml" > "$work/out" 2> "$work/err" || rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: sfc-brick exited $rc"; cat "$work/err"; exit 1; }
final=$(grep -c "modeler.superquadrics #.*(final)" "$work/out" || true)
[ "$final" -eq 1 ] || { echo "FAIL: expected 1 final model of the replayed inspection, got $final"; cat "$work/out" "$work/err"; exit 1; }
if grep -q "superquadric_set: 0 parts" "$work/out"; then echo "FAIL: the model has no part"; exit 1; fi
if grep "module summary" "$work/err" | grep -qv "errors=0 restarts=0"; then
  echo "FAIL: a module reported errors"; grep "module summary" "$work/err"; exit 1
fi
grep -q "end of stream: 3001 profiles, 6 range images" "$work/err" || { echo "FAIL: the replay did not log its end of stream"; cat "$work/err"; exit 1; }
grep -q "every sensor reached end of stream; brick drained" "$work/err" || { echo "FAIL: the brick did not drain at end of stream"; exit 1; }
echo "PASS: a replayed sedan pass (6 range images) became one vehicle model and the brick exited 0"
