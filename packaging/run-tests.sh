#!/usr/bin/env bash
# README command 2: set up everything, then run the whole test suite. GUI tests need an
# X server: without a display the suite runs inside its own Xvfb (xvfb-run -a picks a
# free display number, so it never touches another session's server).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/packaging/build.sh"
cd "$root"
jobs="$(nproc)"
if [ -n "${DISPLAY:-}" ]; then
  ctest --preset release -j "$jobs" "$@"
else
  xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset release -j "$jobs" "$@"
fi
