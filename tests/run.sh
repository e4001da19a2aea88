#!/usr/bin/env bash
# Full local/CI check: installs missing Debian packages, then runs the `ci` workflow (g++,
# Release, -Werror, tests + examples + packaging tests, bench built) and the `asan` workflow
# (clang, ASan + UBSan). Works from any directory. Exits nonzero if anything fails.
# ROLLKIN_BUILD_SUFFIX=-x puts the build trees in build-x/<preset> instead of build/<preset>.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

# g++ builds the ci preset; clang (with its sanitizer runtimes) the asan preset. LAMMPS, fmt and
# Open MPI for the in-situ compute and its tests (examples/lammps); matplotlib and numpy for
# the driver's figures.
packages=(cmake ninja-build g++ clang libclang-rt-14-dev libeigen3-dev catch2 libgtest-dev
          libbenchmark-dev pkg-config libcli11-dev zlib1g-dev python3-matplotlib python3-numpy
          lammps liblammps-dev libfmt-dev openmpi-bin libopenmpi-dev python3-lammps
          pybind11-dev python3-dev python3-pytest yade)
missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [[ $status == "install ok installed" ]] || missing+=("$pkg")
done
if ((${#missing[@]})); then
  echo "run.sh: installing missing packages: ${missing[*]}"
  sudo=()
  if ((EUID != 0)); then sudo=(sudo); fi
  "${sudo[@]}" apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}"
fi

start=$SECONDS
summary=()
failed=0
for preset in ci asan; do
  t0=$SECONDS
  echo "run.sh: cmake --workflow --preset $preset"
  if cmake --workflow --preset "$preset"; then
    summary+=("$preset ok ($((SECONDS - t0))s)")
  else
    summary+=("$preset FAILED ($((SECONDS - t0))s)")
    failed=1
  fi
done

echo "run.sh: ${summary[*]}; total $((SECONDS - start))s"
exit "$failed"
