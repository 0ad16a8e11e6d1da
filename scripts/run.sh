#!/usr/bin/env bash
# From a new machine: install what is missing, build, and open Kinesim on
# the leg39 tutorial model.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
build="${KINESIM_BUILD_DIR:-$here/build}"
if [[ -x "$build/app/kinesim" ]]; then
  exec "$build/app/kinesim" "$here/models/leg39/leg39.osim" "$@"
fi
# Until the desktop shell exists, describe the model on the command line.
exec "$build/tools/kinesim-cmd" info "$here/models/leg39/leg39.osim"
