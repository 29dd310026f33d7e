#!/usr/bin/env bash
# README command 1: set up everything, then run the main job on the built-in default
# scene: the GUI when a display is present, otherwise the headless pipeline, which writes
# its results to ./results (or $1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/packaging/build.sh"
bin="$root/build/release/app"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$bin/soilfabric"
fi
out="${1:-$root/results}"
"$bin/soilfabric-cli" run --out "$out"
echo "results in $out:"
ls -l "$out"
