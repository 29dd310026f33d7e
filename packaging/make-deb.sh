#!/bin/sh
# Builds the Debian package build/release/soilfabric_VERSION_amd64.deb: both executables,
# the desktop entry and icon, the example scenes (/usr/share/soilfabric/scenes) and the
# docs. Install it with: sudo apt install ./build/release/soilfabric_*_amd64.deb
set -eu
cd "$(dirname "$0")/.."
./packaging/build.sh
cd build/release
cpack -G DEB
ls -l soilfabric_*_amd64.deb
