#!/usr/bin/env bash
# Builds the seed corpus of every fuzz target from the files Kinesim ships and
# tests with: OUT/<target>/<sha1 of the content>, one file per distinct input.
#   fuzz/make_seed_corpus.sh OUT [TARGET...]
# Sources: models/, data/, tests/data/, tests/bad_inputs/, fuzz/regressions/
# and, when present, ../shared/opensim-models and ../shared/reference.
# Files above the size cap of their target are left out: big seeds slow every
# execution and add little coverage over the smaller files of the same kind.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: make_seed_corpus.sh OUT [TARGET...]}
shift
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  targets=(trc storage osim vtp stl obj ik_setup id_setup external_loads fd_setup control_set)
fi

sources=("$here/models" "$here/data" "$here/tests/data" "$here/tests/bad_inputs")
for extra in "$here/../shared/opensim-models" "$here/../shared/reference"; do
  [[ -d "$extra" ]] && sources+=("$extra")
done

# Adds one input (a file, or stdin with "-") to OUT/<target>, named by content.
add() {
  local target=$1 file=$2 dir="$out/$1" sum
  mkdir -p "$dir"
  if [[ "$file" == "-" ]]; then
    local tmp
    tmp=$(mktemp)
    cat >"$tmp"
    sum=$(sha1sum "$tmp" | cut -c1-40)
    mv "$tmp" "$dir/$sum"
  else
    sum=$(sha1sum "$file" | cut -c1-40)
    cp "$file" "$dir/$sum"
  fi
}

# Files under the sources whose name matches one of the patterns, at most
# MAX bytes.
find_files() {
  local max=$1
  shift
  local args=()
  for p in "$@"; do args+=(-o -iname "$p"); done
  find "${sources[@]}" -type f -size -"$max"c \( -false "${args[@]}" \) -print0
}

# XML files whose text holds the given element.
find_xml_with() {
  local element=$1
  find_files 262144 '*.xml' | while IFS= read -r -d '' f; do
    if grep -q "<$element[ >]" "$f"; then printf '%s\0' "$f"; fi
  done
}

for t in "${targets[@]}"; do
  case "$t" in
    trc) find_files 262144 '*.trc' | while IFS= read -r -d '' f; do add trc "$f"; done ;;
    storage) find_files 262144 '*.sto' '*.mot' | while IFS= read -r -d '' f; do add storage "$f"; done ;;
    osim) find_files 307200 '*.osim' | while IFS= read -r -d '' f; do add osim "$f"; done ;;
    vtp) find_files 204800 '*.vtp' | while IFS= read -r -d '' f; do add vtp "$f"; done ;;
    stl) find_files 262144 '*.stl' | while IFS= read -r -d '' f; do add stl "$f"; done ;;
    obj) find_files 262144 '*.obj' | while IFS= read -r -d '' f; do add obj "$f"; done ;;
    ik_setup) find_xml_with InverseKinematicsTool | while IFS= read -r -d '' f; do add ik_setup "$f"; done ;;
    id_setup) find_xml_with InverseDynamicsTool | while IFS= read -r -d '' f; do add id_setup "$f"; done ;;
    fd_setup) find_xml_with ForwardTool | while IFS= read -r -d '' f; do add fd_setup "$f"; done ;;
    control_set) find_xml_with ControlSet | while IFS= read -r -d '' f; do add control_set "$f"; done ;;
    external_loads)
      # The XML alone (the target then uses the pendulum's data), and the
      # XML with the data file it names after a %%DATA%% line.
      find_xml_with ExternalLoads | while IFS= read -r -d '' f; do
        add external_loads "$f"
        data=$(sed -n 's:.*<datafile>\(.*\)</datafile>.*:\1:p' "$f" | head -1)
        data="$(dirname "$f")/$data"
        if [[ -f "$data" && $(stat -c %s "$data") -lt 262144 ]]; then
          { cat "$f"; printf '\n%%%%DATA%%%%\n'; cat "$data"; } | add external_loads -
        fi
      done
      ;;
    *) echo "make_seed_corpus: unknown target '$t'" >&2; exit 1 ;;
  esac
  # Earlier findings are seeds too: their neighbourhood is where bugs were.
  if [[ -d "$here/fuzz/regressions/$t" ]]; then
    find "$here/fuzz/regressions/$t" -type f -print0 | while IFS= read -r -d '' f; do add "$t" "$f"; done
  fi
  mkdir -p "$out/$t"
  echo "make_seed_corpus: $t: $(find "$out/$t" -type f | wc -l) seeds"
done
