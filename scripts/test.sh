#!/usr/bin/env bash
# From a new machine: install what is missing, build, and run the whole test
# suite (GoogleTest through ctest). GUI tests that render run under xvfb-run.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
build="${KINESIM_BUILD_DIR:-$here/build}"
cd "$build"
ctest --output-on-failure -j"$(nproc)" "$@"
