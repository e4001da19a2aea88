#!/usr/bin/env bash
# Instructions (callgrind Ir) per call of the ellipse/ellipsoid contact solver, cold and
# warm-started, against the sphere/disk contact geometry of the same 2,000 pairs (aspect 1.5),
# in one binary and one run (docs/shapes.md).
#
#   bash bench/shapes_solver_cost.sh          (needs g++, Eigen, valgrind)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
command -v valgrind > /dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
work="$(mktemp -d /tmp/shapes_solver_cost.XXXXXX)"
trap 'rm -rf "$work"' EXIT
g++ -std=c++17 -O3 -DNDEBUG -isystem /usr/include/eigen3 -I "$root/include" -I "$root/examples/dem" \
  "$root/bench/shapes_solver_cost.cpp" -o "$work/cost"
count() {  # args: dim which -> Ir per call
  local out="$work/cg.$1.$2" n ir
  n=$(valgrind --tool=callgrind --callgrind-out-file="$out" --collect-atstart=no \
        "--toggle-collect=*run_*" "$work/cost" "$@" 2>/dev/null | sed -n 's/^calls //p')
  ir=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out")
  awk -v a="$ir" -v b="$n" 'BEGIN { printf "%.0f", a / b }'
}
echo "Ir per call (callgrind, g++ -O3, 2,000 pairs, aspect 1.5, overlap up to 1e-3 of a semi-axis)"
echo "| dim | sphere geometry | ellipsoid, warm | ellipsoid, cold |"
echo "|---|---:|---:|---:|"
for dim in 2 3; do
  s=$(count $dim sphere); w=$(count $dim warm); c=$(count $dim cold)
  r() { awk -v a="$1" -v b="$s" 'BEGIN { printf "%s (%.0fx)", a, a / b }'; }
  echo "| ${dim}D | $s | $(r $w) | $(r $c) |"
done
