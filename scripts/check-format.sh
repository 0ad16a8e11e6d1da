#!/usr/bin/env bash
# Fails if any C++ file differs from the project's clang-format style.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
files=$(git ls-files '*.cpp' '*.h' '*.hpp' '*.cc')
[[ -z "$files" ]] && exit 0
bad=$(echo "$files" | xargs clang-format --dry-run 2>&1 | grep -c 'warning:' || true)
if [[ "${bad:-0}" -gt 0 ]]; then
  echo "check-format: $bad clang-format difference(s); run: git ls-files '*.cpp' '*.h' | xargs clang-format -i" >&2
  # sed -n (not head) reads all its input: head would end the pipe early
  # and pipefail would turn the SIGPIPE into exit code 141.
  echo "$files" | xargs clang-format --dry-run 2>&1 | grep 'warning:' | sed -n '1,20p' >&2
  exit 1
fi
echo "check-format: clean."
