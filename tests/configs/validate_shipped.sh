#!/usr/bin/env bash
# Every brick manifest that ships in configs/ is valid against the plugins this tree builds, and
# the embedded default is one of them.
set -euo pipefail
brick=$1 configs=$2
manifests=$(grep -l '^brick:' "$configs"/*.yaml)
[ -n "$manifests" ] || { echo "FAIL: no brick manifest in $configs"; exit 1; }
# shellcheck disable=SC2086
"$brick" validate $manifests
for required in ranger3d-sim ranger3d-local ranger3d-per-image ranger3d-usb ncb demo; do
  [ -f "$configs/$required.yaml" ] || { echo "FAIL: configs/$required.yaml is missing"; exit 1; }
done
echo "PASS: $(echo "$manifests" | wc -l) shipped manifests are valid"
