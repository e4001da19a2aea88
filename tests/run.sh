#!/usr/bin/env bash
# Full local/CI check: installs missing Debian packages, then runs the `ci` workflow (g++,
# Release, -Werror, tests + examples + packaging tests) and the `asan` preset's configure, build
# and tests (clang, ASan + UBSan; built during the ci tests). Works from
# any directory. Exits nonzero if anything fails.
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
# The two presets' steps (= cmake --workflow --preset ci, then asan), scheduled for two cores:
# the configures together; the ci build; the ci tests (about one core: the LAMMPS runs hold
# both ctest slots) with the asan build in the background at the lowest priority (nice 19: the
# cycles the tests leave idle; at equal priority the tests took twice as long), its output
# printed after the tests'; the asan tests.
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
step() {  # step <log> <command...>: run, output to <log>, exit status to <log>.rc
  local log=$1
  shift
  if "$@" >"$log" 2>&1; then echo 0 >"$log.rc"; else echo 1 >"$log.rc"; fi
}
ok() { [[ $(cat "$1.rc") == 0 ]]; }
say() { echo "run.sh [$((SECONDS - start)) s]: $*"; }
say "cmake --preset ci; cmake --preset asan"
step "$logs/asan_configure" cmake --preset asan &
step "$logs/ci_configure" cmake --preset ci
wait
cat "$logs/ci_configure" "$logs/asan_configure"
ci_ok=0 asan_ok=0
ok "$logs/ci_configure" && ci_ok=1
ok "$logs/asan_configure" && asan_ok=1
if ((ci_ok)); then
  say "cmake --build --preset ci"
  cmake --build --preset ci || ci_ok=0
fi
if ((asan_ok)); then
  say "cmake --build --preset asan (in the background, nice 19)"
  step "$logs/asan_build" nice -n 19 cmake --build --preset asan &
fi
if ((ci_ok)); then
  say "ctest --preset ci"
  ctest --preset ci || ci_ok=0
fi
wait
if ((asan_ok)); then
  say "cmake --build --preset asan: its output"
  cat "$logs/asan_build"
  ok "$logs/asan_build" || asan_ok=0
fi
if ((asan_ok)); then
  say "ctest --preset asan"
  ctest --preset asan || asan_ok=0
fi

summary=("ci $( ((ci_ok)) && echo ok || echo FAILED)" "asan $( ((asan_ok)) && echo ok || echo FAILED)")
say "${summary[*]}"
((ci_ok && asan_ok))
