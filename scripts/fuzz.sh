#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, build-fuzz/) and runs each for SECONDS.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      (default 60 s, every target)
# Environment: KINESIM_FUZZ_JOBS=N runs N targets at a time (default 1; the
# machines have 2 cores); KINESIM_FUZZ_DIR moves build-fuzz/.
# Each target's corpus grows in build-fuzz/corpus/<target>/ across runs,
# seeded from the shipped files (fuzz/make_seed_corpus.sh); a crash, leak,
# timeout or out-of-memory input lands in build-fuzz/findings/<target>/ and
# makes the script fail. Per-target logs and a summary table (executions,
# executions/s, coverage, findings) go to build-fuzz/logs/. docs/hardening.md
# says how to turn a finding into a regression input.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
[[ $# -gt 0 ]] && shift
build="${KINESIM_FUZZ_DIR:-$here/build-fuzz}"
jobs=${KINESIM_FUZZ_JOBS:-1}

CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DKINESIM_FUZZ=ON -DKINESIM_BUILD_APP=OFF -DKINESIM_BUILD_TESTS=OFF \
  -DKINESIM_BUILD_BENCH=OFF >/dev/null

targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  read -r -a targets < <(tr ';' ' ' <"$build/fuzz_targets.txt")
fi
# Only the fuzz executables and what they link: not the test suite or tools.
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

mkdir -p "$build/logs" "$build/findings"
"$here/fuzz/make_seed_corpus.sh" "$build/seeds" "${targets[@]}" >/dev/null

# Leaks are findings; Debian's uninstrumented libraries are covered by the
# suppressions (see the files for why each entry is there).
# verify_asan_link_order=0: clang's shared sanitizer runtime (see the root
# CMakeLists.txt) is not first in the executables' library list, which ASan
# only needs for libraries that intercept malloc before it; ours do not.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1:verify_asan_link_order=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$here/fuzz/ubsan.supp"
export LSAN_OPTIONS="suppressions=$here/fuzz/lsan.supp"

dictionary_for() {
  case "$1" in
    trc | storage | osim | vtp) echo "$here/fuzz/dict/$1.dict" ;;
    ik_setup | id_setup | external_loads | fd_setup | control_set) echo "$here/fuzz/dict/xml_setup.dict" ;;
    *) echo "" ;;
  esac
}

run_one() {
  local t=$1 dict
  dict=$(dictionary_for "$t")
  mkdir -p "$build/corpus/$t" "$build/findings/$t"
  local args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -max_len=307200
    -print_final_stats=1 -artifact_prefix="$build/findings/$t/")
  [[ -n "$dict" ]] && args+=(-dict="$dict")
  # The first folder receives new inputs; the seeds are read only.
  "$build/fuzz/fuzz_$t" "${args[@]}" "$build/corpus/$t" "$build/seeds/$t" \
    >"$build/logs/$t.log" 2>&1 || true
}

running=0
for t in "${targets[@]}"; do
  [[ -x "$build/fuzz/fuzz_$t" ]] || { echo "fuzz: no target fuzz_$t in this build" >&2; exit 1; }
  echo "fuzz: $t for ${seconds}s"
  run_one "$t" &
  running=$((running + 1))
  if [[ $running -ge $jobs ]]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait

summary="$build/logs/summary.txt"
failed=0
{
  printf '%-16s %12s %10s %8s %8s %8s %s\n' target executions "exec/s" cov corpus findings status
  for t in "${targets[@]}"; do
    log="$build/logs/$t.log"
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
    corpus=$(find "$build/corpus/$t" -type f | wc -l)
    findings=$(find "$build/findings/$t" -type f | wc -l)
    status=ok
    if [[ $findings -gt 0 ]] || ! grep -q '^stat::number_of_executed_units' "$log"; then
      status="FAILED (see $log)"
      failed=1
    fi
    printf '%-16s %12s %10s %8s %8s %8s %s\n' "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" \
      "$corpus" "$findings" "$status"
  done
} | tee "$summary"
exit $failed
