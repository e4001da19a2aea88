#!/usr/bin/env bash
# Instructions (callgrind Ir) per contact evaluation of the DEM driver's contact law against an
# earlier revision's law, in the same run (docs/contact-law.md, "Speed"; the details in docs/contact-law-speed.md):
#
#   bash bench/contact_law_cost.sh [OLD_REV]      (default OLD_REV: b3aecdb, the last driver
#                                                  with its own Cayley-transport law)
#
# Builds bench/contact_law_cost.cpp (-O3, no -march) against examples/dem/contact_law.hpp of the
# work tree (rollkin's spring_update_unchecked) and against OLD_REV's examples/dem (git show: its
# contact_law.hpp, lanes.hpp, pair_geometry.hpp, types.hpp), then counts each under callgrind:
# 2D and 3D, the current law with rolling and twisting off and on (and off with the classical
# and project transports), the old law one pair at a time and (3D) two pairs side by side as
# its force loop ran it. Prints Ir per evaluation and
# the ratios to the old law. Then the current law once more from a build with -mavx (the VEX
# encoding, three-operand SSE, no FMA: the same floating-point operations, fewer register
# copies), with each run's digest of the final histories compared to the plain build's (equal:
# the same bits), and built with -DSLIDING_ONLY (rolling and twisting off, their arithmetic compiled
# out: rollkin::sliding_only), its digests compared likewise. Last, 3D with the step rotations
# given (as the driver passes them), and 2D: one pair at a time, and the same pairs in blocks through
# spring_update_lanes (-DLANES, ROLLKIN_BENCH_LANES=1: four in AVX2 lanes, and with
# ROLLKIN_SIMD=generic two in SSE2 lanes), each digest compared with the one-at-a-time run's.
# Needs g++, Eigen and valgrind.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
old="${1:-b3aecdb}"
command -v valgrind > /dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
work="$(mktemp -d /tmp/contact_law_cost.XXXXXX)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/old"
for f in contact_law.hpp lanes.hpp pair_geometry.hpp types.hpp; do
  git -C "$root" show "$old:examples/dem/$f" > "$work/old/$f"
done
cxx=(g++ -std=c++17 -O3 -DNDEBUG -fno-math-errno -isystem /usr/include/eigen3 -I "$root/include")
"${cxx[@]}" -I "$root/examples/dem" "$root/bench/contact_law_cost.cpp" -o "$work/new"
"${cxx[@]}" -mavx -mno-fma -I "$root/examples/dem" "$root/bench/contact_law_cost.cpp" -o "$work/vex"
"${cxx[@]}" -DSLIDING_ONLY -I "$root/examples/dem" "$root/bench/contact_law_cost.cpp" -o "$work/tag"
"${cxx[@]}" -DSLIDING_ONLY -mavx -mno-fma -I "$root/examples/dem" "$root/bench/contact_law_cost.cpp" -o "$work/tagvex"
"${cxx[@]}" -DLANES -I "$root/examples/dem" "$root/bench/contact_law_cost.cpp" -o "$work/lanes"
"${cxx[@]}" -DLANES -DSLIDING_ONLY -I "$root/examples/dem" "$root/bench/contact_law_cost.cpp" -o "$work/lanestag"
"${cxx[@]}" -I "$work/old" -DOLD_LAW "$root/bench/contact_law_cost.cpp" -o "$work/old1"
"${cxx[@]}" -I "$work/old" -DOLD_LANES "$root/bench/contact_law_cost.cpp" -o "$work/old2"
count() {  # binary, args...: Ir per evaluation
  local out="$work/cg.$RANDOM"
  local n
  valgrind --tool=callgrind --callgrind-out-file="$out" --collect-atstart=no \
    "--toggle-collect=*run_law*" "$@" 2>/dev/null > "$out.txt"
  n=$(sed -n 's/^evaluations //p' "$out.txt")
  sed -n 's/^digest //p' "$out.txt" > "$work/digest.$(basename "$1").${*:2}"
  local ir
  ir=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out")
  /usr/bin/python3 -c "import sys; print('%.1f' % (int(sys.argv[1]) / int(sys.argv[2])))" "$ir" "$n"
}
echo "Ir per contact evaluation (callgrind; 4,096 pairs x 40 steps; old = $old):"
for dim in 2 3; do
  o1=$(count "$work/old1" $dim)
  n0=$(count "$work/new" $dim off)
  n1=$(count "$work/new" $dim on)
  line="${dim}D: old law $o1"
  ref=$o1
  if [[ $dim == 3 ]]; then
    o2=$(count "$work/old2" $dim)
    line+=", old law two side by side $o2"
    ref=$o2
  fi
  line+="; rollkin's law, rolling and twisting off $n0, on $n1"
  line+="; off with the classical transport $(count "$work/new" $dim off classical), project $(count "$work/new" $dim off project)"
  echo "$line"
  /usr/bin/python3 -c "import sys; r, a, b, c = map(float, sys.argv[1:5]); print('   ratios to the old law as the driver ran it: off %.2f, on %.2f (one pair at a time: off %.2f)' % (a / r, b / r, a / c))" "$ref" "$n0" "$n1" "$o1"
done
echo "The current law built with -mavx (VEX encoding, no FMA):"
for dim in 2 3; do
  line="${dim}D:"
  for mode in off on; do
    line+=" $mode $(count "$work/vex" $dim $mode)"
    if cmp -s "$work/digest.new.$dim $mode" "$work/digest.vex.$dim $mode"; then line+=" (same bits),"
    else line+=" (DIGESTS DIFFER),"; fi
  done
  echo "${line%,}"
done
echo "Rolling and twisting compiled out (-DSLIDING_ONLY: rollkin::sliding_only), exact, off:"
for dim in 2 3; do
  line="${dim}D:"
  for b in tag tagvex; do
    ref=new
    [[ $b == tagvex ]] && ref=vex
    line+=" $b $(count "$work/$b" $dim off)"
    if cmp -s "$work/digest.$ref.$dim off" "$work/digest.$b.$dim off"; then line+=" (the bits of $ref off),"
    else line+=" (DIGESTS DIFFER from $ref off),"; fi
  done
  echo "${line%,}"
done
echo "3D exact, the step rotations given, and 2D exact: one pair at a time, and in blocks in lanes (spring_update_lanes):"
for mode in off on tag 2d-off 2d-on 2d-tag; do
  b=lanes
  args=(3 off exact given)
  [[ $mode == on ]] && args=(3 on exact given)
  [[ $mode == 2d-off || $mode == 2d-tag ]] && args=(2 off exact self)
  [[ $mode == 2d-on ]] && args=(2 on exact self)
  [[ $mode == tag || $mode == 2d-tag ]] && b=lanestag
  one=$(count "$work/$b" "${args[@]}")
  cp "$work/digest.$b.${args[*]}" "$work/digest.one"
  line="$mode: one at a time $one"
  for path in avx2 generic; do
    ir=$(ROLLKIN_BENCH_LANES=1 ROLLKIN_SIMD=$path count "$work/$b" "${args[@]}")
    same=$(cmp -s "$work/digest.one" "$work/digest.$b.${args[*]}" && echo "same bits" || echo "DIGESTS DIFFER")
    lanes=4
    [[ $path == generic ]] && lanes=2
    line+=", $lanes lanes $ir ($same)"
  done
  echo "$line"
done
