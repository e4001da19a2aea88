#!/usr/bin/env bash
# The README's demo: build the example DEM driver (Release) and run its quick preset
# (2D disks + 3D spheres, a few minutes on 2 cores), printing the paper-style tables and
# writing out/quick/{2d,3d}/ (history.csv, states, per-contact CSV, VTK); then the figures.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

pkgs=(cmake ninja-build g++ libeigen3-dev libcli11-dev zlib1g-dev python3-matplotlib python3-numpy)
missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "installing missing packages: ${missing[*]}"
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y "${missing[@]}"
fi

jobs="${JOBS:-2}"
bdir="${ROLLKIN_DEMO_BUILD:-build/demo}"   # override for side-by-side builds
out="${ROLLKIN_DEMO_OUT:-out/quick}"
cmake -S . -B "$bdir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DROLLKIN_BUILD_EXAMPLES=ON \
  -DROLLKIN_BUILD_TESTS=OFF -DROLLKIN_INSTALL=OFF
cmake --build "$bdir" -j "$jobs" --target rollkin_dem_driver
exe="$bdir/examples/dem"

"$exe" --preset quick --out "$out" "$@"

/usr/bin/python3 examples/plot_figures.py "$out"
echo "done: results in $out (relative to $root)"
