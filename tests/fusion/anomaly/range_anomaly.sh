#!/usr/bin/env bash
# The anomaly check in the real host on the real 3D range chain: sim-scanner -> range-mesh ->
# segment -> superquadric-fit -> anomaly -> console, one pass per brick run.
#   1. the clean sedan (seed 1) is recorded as the reference;
#   2. the sedan with a foreign object (seed 2) against it must raise an anomaly ALARM naming an
#      added part near where the object is;
#   3. the clean sedan again with another noise seed (3) must raise no anomaly alarm.
set -euo pipefail
brick=$1 source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scenes=$source_dir/configs/scenes
calibration=$source_dir/configs/calibration/sim-ranger.yaml

manifest() {  # name scene seed anomaly-config: writes $work/name.yaml
  local name=$1 scene=$2 seed=$3 anomaly=$4
  cat > "$work/$name.yaml" <<YAML
brick: anomaly-test
supervision: {watchdog: 120}
modules:
  - name: scanner
    kind: sensor
    plugin: sim-scanner
    config: {scene: $scenes/$scene, calibration: $calibration, seed: $seed, realtime: false, passes: 1,
             profiles_per_image: ${PROFILES_PER_IMAGE:-512}}
  - name: mesher
    kind: fusion
    plugin: range-mesh
    inputs: {images: scanner.images}
    config: {calibration: $calibration}
  - name: segmenter
    kind: fusion
    plugin: segment
    inputs: {mesh: mesher.mesh}
  - name: fitter
    kind: fusion
    plugin: superquadric-fit
    inputs: {parts: segmenter.parts}
  - name: anomaly
    kind: fusion
    plugin: anomaly
    inputs: {parts: fitter.superquadrics}
    config: {sets_per_scan: ${SETS_PER_SCAN:-6}, $anomaly}
  - name: console
    kind: comms
    plugin: console
    inputs: {frames: anomaly.alarms}
YAML
}

run() {  # name scene seed anomaly-config
  local name=$1 scene=$2 seed=$3
  manifest "$@"
  local start=$SECONDS
  if ! "$brick" run "$work/$name.yaml" > "$work/$name.out" 2> "$work/$name.err"; then
    echo "FAIL: $name: sfc-brick exited non-zero"; cat "$work/$name.err"; exit 1
  fi
  echo "--- $name ($scene, seed $seed, $((SECONDS - start)) s):"
  grep "anomaly.alarms" "$work/$name.out" || true
  if grep "module summary" "$work/$name.err" | grep -qv "errors=0 restarts=0"; then
    echo "FAIL: $name: a module reported errors"; grep "module summary" "$work/$name.err"; exit 1
  fi
}

# A reference that is not there is refused before anything runs, naming the file.
manifest absent sedan_exhaust.yaml 1 "reference: $work/absent.json"
if "$brick" run "$work/absent.yaml" > /dev/null 2> "$work/absent.err"; then echo "FAIL: an absent reference was accepted"; exit 1; fi
grep -q "anomaly reference $work/absent.json: cannot be read" "$work/absent.err" ||
  { echo "FAIL: the absent reference was not named"; cat "$work/absent.err"; exit 1; }

run record sedan_exhaust.yaml 1 "record_reference: $work/sedan.json"
grep -q "INFO anomaly .*reference recorded" "$work/record.out" || { echo "FAIL: no reference recorded"; exit 1; }
[ -s "$work/sedan.json" ] || { echo "FAIL: $work/sedan.json is empty"; exit 1; }
echo "reference: $(grep -c '"label"' "$work/sedan.json") parts"

run foreign sedan_with_foreign_object.yaml 2 "reference: $work/sedan.json"
run clean sedan_exhaust.yaml 3 "reference: $work/sedan.json"

fail=0
[ "$(grep -c "anomaly.alarms" "$work/foreign.out")" -eq 1 ] || { echo "FAIL: foreign: expected one alarm frame per scan"; fail=1; }
[ "$(grep -c "anomaly.alarms" "$work/clean.out")" -eq 1 ] || { echo "FAIL: clean: expected one alarm frame per scan"; fail=1; }
if ! grep -q " ALARM anomaly .*added part" "$work/foreign.out"; then
  echo "FAIL: the foreign object raised no anomaly alarm with an added part"; fail=1
else
  # The alarm's location is the first (largest) added part: within 0.15 m of the object's centre.
  read -r x y z < <(grep " ALARM anomaly" "$work/foreign.out" | sed -E 's/^.* ALARM anomaly [^(]*\(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\).*/\1 \2 \3/')
  awk -v x="$x" -v y="$y" -v z="$z" 'BEGIN { d = sqrt((x-1.3)^2 + (y+0.25)^2 + (z-0.403)^2); printf "foreign object found %.3f m from its true centre\n", d; exit !(d < 0.15) }' ||
    { echo "FAIL: the alarm's location ($x, $y, $z) is not at the foreign object (1.3, -0.25, 0.403)"; fail=1; }
fi
if grep -qE " (ALARM|CRITICAL) anomaly" "$work/clean.out"; then
  echo "FAIL: the clean sedan (another noise seed) raised an anomaly alarm"; fail=1
fi
[ $fail -eq 0 ] && echo "PASS: the foreign object raised an anomaly alarm at its place; the clean scan did not"
exit $fail
