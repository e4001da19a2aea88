#!/usr/bin/env bash
# Instructions (callgrind Ir) per contact evaluation of rollkin's contact law (springs.hpp,
# spring_update on the spheres path; transports exact, classical, project; rolling and
# twisting off and on) against the example driver's own law (examples/dem/contact_law.hpp: one
# pair at a time, and in 3D two pairs side by side as its force loop runs it), in one binary
# and one run. Prints Ir per evaluation and the ratios to the driver's law.
#
#   bash bench/contact_law_cost.sh          (needs g++, Eigen, valgrind)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
command -v valgrind > /dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
work="$(mktemp -d /tmp/contact_law_cost.XXXXXX)"
trap 'rm -rf "$work"' EXIT
g++ -std=c++17 -O3 -DNDEBUG -isystem /usr/include/eigen3 -I "$root/include" -I "$root/examples/dem" \
  "$root/bench/contact_law_cost.cpp" -o "$work/cost"
count() {  # args: Ir per evaluation
  local out="$work/cg.$RANDOM" n ir
  n=$(valgrind --tool=callgrind --callgrind-out-file="$out" --collect-atstart=no \
        "--toggle-collect=*run_*" "$work/cost" "$@" 2>/dev/null | sed -n 's/^evaluations //p')
  ir=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out")
  awk -v a="$ir" -v b="$n" 'BEGIN { printf "%.1f", a / b }'
}
echo "Ir per contact evaluation (callgrind, g++ -O3, 4,096 pairs x 40 steps)"
echo "| dim | driver's law | as its loop runs it | exact off | on | classical off | project off | on |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for dim in 2 3; do
  d1=$(count $dim driver)
  if [[ $dim == 3 ]]; then d2=$(count $dim driver2); else d2=$d1; fi
  e0=$(count $dim exact); e1=$(count $dim exact on); c0=$(count $dim classical)
  p0=$(count $dim project); p1=$(count $dim project on)
  r() { awk -v a="$1" -v b="$d2" 'BEGIN { printf "%s (%.2fx)", a, a / b }'; }
  echo "| ${dim}D | $d1 | $d2 | $(r $e0) | $(r $e1) | $(r $c0) | $(r $p0) | $(r $p1) |"
done
