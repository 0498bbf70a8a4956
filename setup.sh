#!/usr/bin/env bash
# sedsph set-up on Debian 12: installs the Debian packages that are missing, builds (Release) and then
#   ./setup.sh run     runs the main job on its default case and prints the .pvd to open in ParaView
#   ./setup.sh test    runs the whole test suite (this is what CI runs); tests labelled `slow` (long runs of
#                      the paper's ordering claims) only with SEDSPH_SLOW=1
#   ./setup.sh build   only installs and builds
# Idempotent: packages already present are skipped, the build is incremental.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(build-essential cmake paraview python3-paraview paraview-dev libcgal-dev libeigen3-dev
          libgtest-dev libbenchmark-dev libtomlplusplus-dev libcli11-dev xvfb xauth python3-matplotlib
          libopenmpi-dev openmpi-bin)
BUILD_DIR=${SEDSPH_BUILD_DIR:-build}
JOBS=${SEDSPH_JOBS:-$(nproc)}

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "setup: all ${#PACKAGES[@]} Debian packages present"
    return
  fi
  echo "setup: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >"$BUILD_DIR.configure.log" 2>&1 ||
    { cat "$BUILD_DIR.configure.log"; exit 1; }
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

mode=${1:-build}
case "$mode" in
  build|run|test) ;;
  *) echo "usage: $0 [build|run|test]" >&2; exit 2 ;;
esac
install_missing
build
case "$mode" in
  run)  exec scripts/main-job "$BUILD_DIR" ;;
  test)
    cd "$BUILD_DIR"
    if [ "${SEDSPH_SLOW:-0}" = 1 ]; then exec ctest --output-on-failure -j "$JOBS"; fi
    exec ctest --output-on-failure -j "$JOBS" -LE slow ;;
esac
