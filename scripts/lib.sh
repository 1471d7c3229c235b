# Shared by scripts/run and scripts/test: install what is missing, then
# configure and build (Release, out of tree in build/). Source, don't run.
set -euo pipefail

EIHA_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
EIHA_BUILD=${EIHA_BUILD_DIR:-$EIHA_ROOT/build}

eiha_install_packages() {
  local wanted missing=()
  wanted=$(grep -v '^\s*#' "$EIHA_ROOT/scripts/packages.txt" | grep -v '^\s*$')
  for pkg in $wanted; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "== installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

eiha_build() {
  local generator=()
  command -v ninja >/dev/null && [ ! -f "$EIHA_BUILD/Makefile" ] && generator=(-G Ninja)
  if [ ! -f "$EIHA_BUILD/CMakeCache.txt" ]; then
    echo "== configuring (Release) in $EIHA_BUILD"
    cmake -S "$EIHA_ROOT" -B "$EIHA_BUILD" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release
  fi
  echo "== building"
  cmake --build "$EIHA_BUILD" --parallel "${EIHA_JOBS:-$(nproc)}" "$@"
}
