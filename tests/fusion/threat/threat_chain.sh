#!/usr/bin/env bash
# The threat check end to end in the real host: sim-scanner (every pass of a scene: one
# inspection) -> vehicle-model -> threat-check -> console, three runs against one references
# directory:
#   1. the clean sedan (seed 1): no reference yet, so it is recorded (INFO);
#   2. the clean sedan again, other noise (seed 3): clean (INFO), nothing added or missing;
#   3. the sedan with a package strapped under its floor pan (seed 2): an ALARM whose location is
#      within 5 cm of the package's true centre (1.30, -0.25, 0.403).
# Between them, `sfc reference` lists, shows, diffs and merges the recorded reference; then
# `record: never` without a reference is a WARNING naming the directory.
set -euo pipefail
brick=$1 scenes=$2 calibration=$3 reference_tool=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {  # name scene seed record
  cat > "$work/$1.yaml" <<YAML
brick: threat-test
modules:
  - name: scanner
    kind: sensor
    plugin: sim-scanner
    config: {scene: $scenes/$2, seed: $3, realtime: false, passes: 0}
  - name: modeler
    kind: fusion
    plugin: vehicle-model
    inputs: {images: scanner.images}
    config: {calibration: $calibration, progress: false}
  - name: threat
    kind: fusion
    plugin: threat-check
    inputs: {model: modeler.model}
    config: {references: $work/references, vehicle_id: sedan-1, record: $4}
  - name: console
    kind: comms
    plugin: console
    inputs: {frames: threat.alarms}
YAML
  "$brick" run "$work/$1.yaml" > "$work/$1.out" 2> "$work/$1.err" || { echo "FAIL: $1: sfc-brick exited $?"; cat "$work/$1.err"; exit 1; }
  grep "threat.alarms" "$work/$1.out" || true
  if grep "module summary" "$work/$1.err" | grep -qv "errors=0 restarts=0"; then
    echo "FAIL: $1: a module reported errors"; grep "module summary" "$work/$1.err"; exit 1
  fi
  [ "$(grep -c "threat.alarms" "$work/$1.out")" -eq 1 ] || { echo "FAIL: $1: expected one alarm frame for the one inspection"; exit 1; }
}
run record sedan_exhaust.yaml 1 first
grep -q "INFO threat .*reference of sedan-1 recorded" "$work/record.out" || { echo "FAIL: no reference recorded"; exit 1; }
[ -s "$work/references/sedan-1/surface.ply" ] && [ -s "$work/references/sedan-1/reference.json" ] ||
  { echo "FAIL: the reference files are missing"; ls -R "$work/references"; exit 1; }
# The same references by hand: listed, shown, the reference against itself clean, merged with itself.
[ "$("$reference_tool" list "$work/references")" = "sedan-1" ] || { echo "FAIL: sfc reference list"; exit 1; }
"$reference_tool" show "$work/references" sedan-1 | grep -q "sedan-1: from inspection .* points, extent" || { echo "FAIL: sfc reference show"; exit 1; }
"$reference_tool" diff "$work/references" sedan-1 "$work/references/sedan-1/surface.ply" | grep -q "^info sedan-1: clean" ||
  { echo "FAIL: sfc reference diff of the reference against itself is not clean"; exit 1; }
cp "$work/references/sedan-1/surface.ply" "$work/copy.ply"
"$reference_tool" merge "$work/references" sedan-2 "$work/copy.ply" "$work/copy.ply" | grep -q "merged from 2 models" || { echo "FAIL: sfc reference merge"; exit 1; }
{ "$reference_tool" show "$work/references" nobody 2>&1 || true; } | grep -q "no reference of nobody" || { echo "FAIL: show of an unknown vehicle"; exit 1; }
run clean sedan_exhaust.yaml 3 first
grep -q "INFO threat .*sedan-1: clean" "$work/clean.out" || { echo "FAIL: the clean sedan was not found clean"; exit 1; }
run foreign sedan_with_foreign_object.yaml 2 first
grep -q " ALARM threat .*1 added" "$work/foreign.out" || { echo "FAIL: the package raised no ALARM"; exit 1; }
read -r x y z < <(grep " ALARM threat" "$work/foreign.out" | sed -E 's/^.* ALARM threat [^(]*\(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\).*/\1 \2 \3/')
awk -v x="$x" -v y="$y" -v z="$z" 'BEGIN { d = sqrt((x-1.30)^2 + (y+0.25)^2 + (z-0.403)^2); printf "package found %.3f m from its true centre\n", d; exit !(d <= 0.05) }' ||
  { echo "FAIL: the alarm is not at the package"; exit 1; }
rm -rf "$work/references"
run never sedan_exhaust.yaml 1 never
grep -q "WARNING threat .*no reference of sedan-1 in $work/references" "$work/never.out" || { echo "FAIL: record: never without a reference is not a warning"; exit 1; }
echo "PASS: reference recorded, clean inspection clean, package found, a missing reference a warning"
