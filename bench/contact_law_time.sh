#!/usr/bin/env bash
# Time (ns) per contact evaluation of the library's contact law, two revisions side by side
# (docs/contact-law.md, "Speed"; the details in docs/contact-law-speed.md):
#
#   [CXX=clang++] [LANES=1] bash bench/contact_law_time.sh [BEFORE_REV] [REPS]     (defaults: HEAD, 5)
#
# Builds bench/contact_law_cost.cpp of the work tree (-O3, no -march, as contact_law_cost.sh;
# with the compiler $CXX, g++ by default) twice: against the work tree's include/ and
# examples/dem, and against BEFORE_REV's (git
# archive). Then runs the two binaries in turn, REPS times each, in every case (3D exact with the
# step rotations given, as the driver's force loop passes them, rolling and twisting on and off;
# 3D on with the law computing them; 2D on and off), each run timing 15 rounds of 20 steps over
# 4,096 pairs. Prints, for each build, the median over the REPS runs of their median round and
# of their lowest round (the least disturbed on a loaded machine),
# the ratio after / before, and whether the two builds' digests of the final histories are
# equal (they must be: the same bits). LANES=1: one build of the work tree with -DLANES, run as
# "before" and, with ROLLKIN_BENCH_LANES=1, as "after": 3D with the step rotations given through
# spring_update_lanes (the pairs in blocks of 16, the law four by four in AVX2 lanes where the CPU
# has them, else two by two in SSE2 lanes; ROLLKIN_SIMD=generic: SSE2), the other cases the same
# code (their ratio shows the noise). Pin it and give it priority for a time figure:
#   setsid taskset -c 1 bash bench/contact_law_time.sh REV 5 > out &  echo -10 > /proc/$!/autogroup
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rev="${1:-HEAD}"
reps="${2:-5}"
work="$(mktemp -d /tmp/contact_law_time.XXXXXX)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/src"
git -C "$root" archive "$rev" include examples/dem | tar -x -C "$work/src"
cxx="${CXX:-g++} -std=c++17 -O3 -DNDEBUG -fno-math-errno -isystem /usr/include/eigen3"
# the builds at the lowest priority, in a session of their own (the runs keep the caller's)
setsid -w bash -c "echo 19 > /proc/self/autogroup
  $cxx ${LANES:+-DLANES} -I '$root/include' -I '$root/examples/dem' '$root/bench/contact_law_cost.cpp' -o '$work/after' &&
  if [[ -n '${LANES:-}' ]]; then cp '$work/after' '$work/before'; else
  $cxx -I '$work/src/include' -I '$work/src/examples/dem' '$root/bench/contact_law_cost.cpp' -o '$work/before'; fi"
[[ -n "${LANES:-}" ]] && rev="the work tree one at a time (LANES=1: after in lanes, the same binary)"
echo "ns per contact evaluation (${CXX:-g++}), before = $rev, after = the work tree; medians of $reps runs in turn ($(uptime))"
for args in "3 on exact given" "3 off exact given" "3 on exact self" "2 on exact self" "2 off exact self"; do
  for k in $(seq "$reps"); do
    for b in before after; do
      if [[ -n "${LANES:-}" && $b == after ]]; then ROLLKIN_BENCH_LANES=1 "$work/$b" $args 15 > "$work/out"
      else "$work/$b" $args 15 > "$work/out"; fi
      sed -n 's/^ns per evaluation: median \([0-9.]*\), lowest \([0-9.]*\).*/\1 \2/p' "$work/out" >> "$work/ns.$b"
      sed -n 's/^digest //p' "$work/out" > "$work/digest.$b"
    done
  done
  same=$(cmp -s "$work/digest.before" "$work/digest.after" && echo "same bits" || echo "DIGESTS DIFFER")
  /usr/bin/python3 - "$args" "$same" "$work/ns.before" "$work/ns.after" << 'EOF'
import statistics, sys
b = [[float(v) for v in x.split()] for x in open(sys.argv[3])]
a = [[float(v) for v in x.split()] for x in open(sys.argv[4])]
for k, what in ((0, 'median rounds'), (1, 'lowest rounds')):
    mb, ma = statistics.median(x[k] for x in b), statistics.median(x[k] for x in a)
    print('%-18s %s: before %7.2f  after %7.2f  after/before %.3f  (%s; runs: before %s, after %s)'
          % (sys.argv[1], what, mb, ma, ma / mb, sys.argv[2], ' '.join('%.1f' % x[k] for x in b),
             ' '.join('%.1f' % x[k] for x in a)))
EOF
  rm -f "$work/ns.before" "$work/ns.after"
done
