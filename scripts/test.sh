#!/usr/bin/env bash
# Installs the Debian dependencies if missing, builds (Release) in build/ and runs the tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

"$root/scripts/install_deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j2
cd "$root/build"
ctest --output-on-failure -j2
