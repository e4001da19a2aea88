#!/usr/bin/env bash
# The ellipse/ellipsoid/oval driver against the disk/sphere driver on the same particle count, in
# one run (docs/shapes.md): ns per particle-step of the loading (CPU time, one thread, median of R
# interleaved repetitions), callgrind Ir per particle-step (repeatable), and the fraction of the
# loading's Ir inside the contact solver (callgrind's inclusive cost of ellipsoid_contact, or of
# oval_contact for ovals) and, where the compiler left them out of line, inside the pair's force
# (ellipsoid_contact_force: the solver, make_contact, spring_update; solved_contact_force: the last
# two).
#
#   bash bench/shapes_step.sh [--dim 3|2] [--shape ellipse|oval|ellipsoid] [--n N] [--aspect A]
#       [--axes a:b:c] [--preset P] [--steps S] [--reps R] [--cg-steps C] BIN
#                                              (BIN: a Release build of examples/dem)
#
# --shape: 2D ellipse (default) or oval (four-arc ovals), 3D ellipsoid; --axes a:b:c (3D): triaxial
# ellipsoids instead of the spheroids of --aspect.
# Both shapes compact the preset's packing of N particles (frictionless, to --compaction-tol-imb
# 0.02), checkpoint at the start of loading, then each repetition resumes that checkpoint and
# times S loading steps; callgrind counts C loading steps from the same checkpoint
# (bench/dem_callgrind.sh). Defaults: 3D, 500 particles, aspect 1.5, quick, S 2000, R 3, C 100.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
dim=3; n=500; aspect=1.5; axes=""; shape=""; preset=quick; steps=2000; reps=3; cg=100; bin=""
while (($#)); do
  case "$1" in
    --dim) dim="$2"; shift 2 ;;
    --n) n="$2"; shift 2 ;;
    --aspect) aspect="$2"; shift 2 ;;
    --axes) axes="$2"; shift 2 ;;
    --shape) shape="$2"; shift 2 ;;
    --preset) preset="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --cg-steps) cg="$2"; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) bin="$1"; shift ;;
  esac
done
[[ -n "$bin" ]] || { echo "usage: bash bench/shapes_step.sh [options] BIN" >&2; exit 2; }
command -v callgrind_annotate > /dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
if [[ $dim == 2 ]]; then round=disks; shape="${shape:-ellipse}"; else round=spheres; shape="${shape:-ellipsoid}"; fi
case "$dim:$shape" in
  2:ellipse) shaped=ellipses; solver='ellipsoid_contact<' ;;
  2:oval) shaped=ovals; solver='oval_contact\(' ;;
  3:ellipsoid) shaped=ellipsoids; solver='ellipsoid_contact<' ;;
  *) echo "--shape $shape does not go with --dim $dim" >&2; exit 2 ;;
esac
[[ -z $axes || $dim == 3 ]] || { echo "--axes needs --dim 3" >&2; exit 2; }
form="--aspect $aspect"
[[ -n $axes ]] && form="--axes $axes"
declare -A extra=([$round]="--dim $dim --n$dim $n --compaction-tol-imb 0.02"
                  [$shaped]="--dim $dim --n$dim $n --compaction-tol-imb 0.02 --shape $shape $form")
work="$(mktemp -d /tmp/shapes_step.XXXXXX)"
trap 'rm -rf "$work"' EXIT
common=(--preset "$preset" --threads 1 --no-analysis --status-every 100000)
for s in $round $shaped; do
  # shellcheck disable=SC2086
  "$bin" "${common[@]}" ${extra[$s]} -o "$work/ck.$s" --max-loading-steps 0 > "$work/warm.$s.log" 2>&1 ||
    { echo "compaction of the $s failed:"; tail -5 "$work/warm.$s.log"; exit 1; }
done
declare -A all
for ((r = 1; r <= reps; ++r)); do
  for s in $round $shaped; do
    rm -rf "$work/run"; cp -r "$work/ck.$s" "$work/run"
    # shellcheck disable=SC2086
    line=$("$bin" "${common[@]}" ${extra[$s]} -o "$work/run" --resume --max-loading-steps "$steps" 2>&1 |
      grep "loading:" || true)
    ns=$(sed -n 's/.* = \([0-9.]*\) ns\/particle-step wall (\([0-9.]*\) CPU.*/\2/p' <<<"$line")
    nc=$(sed -n 's/.* CPU, all threads), \([0-9]*\) contacts.*/\1/p' <<<"$line")
    [[ -n "$ns" ]] || { echo "no timing line for the $s"; exit 1; }
    echo "rep $r  $s  $ns ns/particle-step (CPU), $nc contacts at the end"
    all[$s]+="$ns "
  done
done
med() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
mr=$(med "${all[$round]}"); ms=$(med "${all[$shaped]}")
echo "median CPU over $reps x $steps loading steps ($preset, $n particles, 1 thread):"
awk -v a="$mr" -v b="$ms" -v r=$round -v s=$shaped \
  'BEGIN { printf "  %s %s ns, %s %s ns: %.2fx\n", r, a, s, b, b / a }'
for s in $round $shaped; do
  # shellcheck disable=SC2086
  bash "$here/dem_callgrind.sh" --preset "$preset" --dim "$dim" --steps "$cg" --keep "$work/cg.$s" \
    --extra "${extra[$s]#--dim $dim }" "$work/ck.$s" "$bin" > "$work/cg.$s.txt"
  ir=$(sed -n 's/.* = \([0-9.]*\) Ir\/particle-step/\1/p' "$work/cg.$s.txt")
  all[ir.$s]=$ir
  echo "callgrind, $cg loading steps: $s $ir Ir/particle-step"
done
awk -v a="${all[ir.$round]}" -v b="${all[ir.$shaped]}" 'BEGIN { printf "  Ir ratio %.2fx\n", b / a }'
out="$work/cg.$shaped/callgrind.out.1"
total=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out")
callgrind_annotate --inclusive=yes --threshold=100 "$out" 2> /dev/null |
  grep -E "$solver|ellipsoid_contact_force<|oval_contact_force\\(|solved_contact_force<" | sed 's/,//g' |
  awk -v t="$total" '{ f = $1; $1 = ""; sub(/ \([0-9.]*%\)/, ""); printf "  %5.1f %% inclusive:%s\n", 100 * f / t, substr($0, 1, 110) }'
