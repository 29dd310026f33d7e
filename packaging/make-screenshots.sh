#!/bin/sh
# Pictures of the desktop application's main states for docs/screenshots/, made by the GUI
# test under Xvfb (software OpenGL) from a build in build/release.
# Usage: packaging/make-screenshots.sh   (after ./packaging/run-tests.sh or a release build)
set -eu
cd "$(dirname "$0")/.."
test -x build/release/tests/test_main_window || {
  echo "make-screenshots: build first (cmake --preset release && cmake --build --preset release)" >&2
  exit 1
}
mkdir -p docs/screenshots
SOILFABRIC_SCREENSHOT_DIR="$PWD/docs/screenshots" \
  xvfb-run -a -s "-screen 0 1600x1000x24" build/release/tests/test_main_window >/dev/null
ls docs/screenshots
