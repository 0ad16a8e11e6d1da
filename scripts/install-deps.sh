#!/usr/bin/env bash
# Installs the Debian packages Kinesim builds and tests with, only those that
# are missing (a second run is instant). See docs/building.md.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libsimbody-dev libeigen3-dev libtinyxml2-dev libsundials-dev zlib1g-dev
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-svg-dev
  libopenscenegraph-dev libgl1-mesa-dri libglx-mesa0
  xvfb xauth fonts-dejavu-core
  # The decimal-comma locale tests compile de_DE from its source in here.
  locales
  libgtest-dev libgmock-dev libbenchmark-dev clang-format
  # Hardening (docs/hardening.md): clang with libFuzzer and its sanitizer
  # runtimes for scripts/fuzz.sh; llvm for llvm-symbolizer (readable reports).
  clang libclang-rt-14-dev llvm
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present."
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
    echo "install-deps: not root and no sudo; install these as root: ${missing[*]}" >&2
    exit 1
  fi
fi
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
