#!/usr/bin/env bash
# Configures and builds Kinesim in build/ (Release flags without NDEBUG:
# Debian's Simbody needs that, see docs/building.md).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="${KINESIM_BUILD_DIR:-$here/build}"
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
