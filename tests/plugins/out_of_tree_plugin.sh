#!/usr/bin/env bash
# Installs the project into a scratch prefix, builds plugins/template out of tree against the
# installed SDK with find_package(SfcBrick), and runs a brick with the installed host that loads it.
set -euo pipefail
build_dir=$1 source_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix

cmake --install "$build_dir" --prefix "$prefix" > "$scratch/install.log"
cp -r "$prefix/share/sfc/plugin-template" "$scratch/my-plugin"
cmake -S "$scratch/my-plugin" -B "$scratch/my-plugin/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$scratch/configure.log"
cmake --build "$scratch/my-plugin/build" > "$scratch/build.log"
plugin=$(find "$scratch/my-plugin/build" -name scale.so)
[ -n "$plugin" ] || { echo "FAIL: the out-of-tree build produced no scale.so"; exit 1; }

# The installed host lists it from the extra path, read from its descriptor.
"$prefix/bin/sfc-brick" plugins --json --path "$(dirname "$plugin")" > "$scratch/plugins.json"
grep -q "\"file\": \"$plugin\"" "$scratch/plugins.json" || { echo "FAIL: sfc-brick plugins did not list $plugin"; cat "$scratch/plugins.json"; exit 1; }

# And runs it in a brick beside the installed plugins.
mkdir -p "$scratch/brick"
cat > "$scratch/brick/brick.yaml" <<YAML
brick: out-of-tree
plugin_paths: [$(dirname "$plugin")]
modules:
  - name: ticker
    kind: sensor
    plugin: ticker
    config: {rate_hz: 200, count: 20}
  - name: scale
    kind: fusion
    plugin: scale
    inputs: {in: ticker.samples}
    config: {gain: 3}
  - name: console
    kind: comms
    plugin: console
    inputs: {frames: scale.out}
YAML
"$prefix/bin/sfc-brick" run "$scratch/brick/brick.yaml" > "$scratch/run.out" 2> "$scratch/run.err"
lines=$(grep -c "scale.out #" "$scratch/run.out" || true)
if [ "$lines" -ne 20 ]; then
  echo "FAIL: expected 20 frames through the out-of-tree plugin, saw $lines"; cat "$scratch/run.err"; exit 1
fi
echo "PASS: out-of-tree plugin built against the installed SDK moved 20 frames"
