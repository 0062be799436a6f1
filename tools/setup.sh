#!/usr/bin/env bash
# Idempotent set-up: installs the Debian packages that are missing, then
# configures and builds the native core (Release, warnings as errors).
# Usage: tools/setup.sh [--no-build]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

packages=(
  build-essential cmake pkg-config
  blender
  libglm-dev libopenimageio-dev openimageio-tools python3-openimageio
  pybind11-dev python3-pybind11 python3-dev
  libepoxy-dev libegl-dev libgl1-mesa-dri libegl-mesa0
  libgtest-dev libtbb-dev libhwy-dev
  python3-numpy python3-pytest python3-matplotlib python3-skimage
  xvfb xauth xdotool
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

[ "${1:-}" = "--no-build" ] && exit 0

build="$root/build"
# Builds before the add-on was staged under build/ wrote the module into the
# source tree; remove that stale copy so nothing can import it.
rm -f "$root"/addon/adaptive_ssm/_native*.so
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DASSM_WERROR=ON \
      -DPython_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build "$build" -j"$(nproc)"
