#!/usr/bin/env bash
# Builds Kinesim with AddressSanitizer + UndefinedBehaviorSanitizer in
# build-asan/ (the default compiler, GCC on Debian) and runs the test suite
# under them. Any report fails the run: ASan aborts on its first error, UBSan
# is built with -fno-sanitize-recover, and leaks fail at exit.
#   scripts/sanitize.sh [CTEST ARGS...]
# What it covers (docs/hardening.md): every suite, GUI included, except the
# tests in KINESIM_SANITIZE_EXCLUDE (a ctest -E regex; by default the
# 100,000-frame IK test, whose sanitized time would not fit CI's budget and
# whose code the other tests cover, and the Xvfb render tests, where X's
# uninstrumented libxkbcommon reads past a buffer of its own as Qt connects).
# KINESIM_SANITIZE_APP=OFF leaves the GUI out.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build="${KINESIM_ASAN_DIR:-$here/build-asan}"
app=${KINESIM_SANITIZE_APP:-ON}
exclude=${KINESIM_SANITIZE_EXCLUDE-"HundredThousandFrame|render_tests"}

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DKINESIM_SANITIZE=ON \
  -DKINESIM_BUILD_APP="$app" -DKINESIM_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"

# Reports inside Debian's uninstrumented libraries that are not ours to fix
# are suppressed (fuzz/*.supp say what and why).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$here/fuzz/ubsan.supp"
export LSAN_OPTIONS="suppressions=$here/fuzz/lsan.supp"
cd "$build"
args=(--output-on-failure -j"$(nproc)")
[[ -n "$exclude" ]] && args+=(-E "$exclude")
ctest "${args[@]}" "$@"
