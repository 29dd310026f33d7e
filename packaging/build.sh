#!/usr/bin/env bash
# Sets up everything on Debian 12: installs the packages, configures and builds the
# release preset (build/release). Safe to re-run; only what changed is rebuilt.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/packaging/install-deps.sh"
cd "$root"
cmake --preset release
cmake --build --preset release
