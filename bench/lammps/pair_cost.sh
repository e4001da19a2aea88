#!/usr/bin/env bash
# pair_style rollkin/granular against pair granular with the same sub-models, and against
# gran/hooke/history with rolling and twisting off (with the exact transport, and with `transport
# project`, gran/hooke/history's own, as the compatible mode's sliding), on the same packing
# (overlapping polydisperse spheres on a jiggled cubic lattice, compressed by fix deform) in one
# run of this script.
#
# Instructions (callgrind Ir) per particle-step in the pair styles' compute() (1,000 spheres,
# 200 steps, 1 rank):
#   bash bench/lammps/pair_cost.sh [rollkin-lmp]   (default build/release/examples/lammps/rollkin-lmp;
#                                                   needs valgrind)
#   bash bench/lammps/pair_cost.sh --np 2 [rollkin-lmp]   (the same on 2 ranks, newton on: Ir of
#                                                   both ranks' compute() per particle-step)
#   bash bench/lammps/pair_cost.sh --split rollkin-lmp
#       the pair style's compute() split into the law (pair_law::law_step_lanes: rollkin::spring_update_lanes
#       on a block of contacts, a function of its own in every build) and the pair style's own walk,
#       in the modes compatible, default and both with rolling and twisting off
#
# Time: the "Pair" row of LAMMPS's "MPI task timing breakdown" (timer full) in ns per
# particle-step: its wall time (on 2 ranks the slowest rank's) and its CPU time summed over the
# ranks (wall x %CPU, which other processes on the same vCPU do not lengthen); 8,000 spheres,
# 1,000 steps, every style once per repetition, the repetitions interleaved, medians:
#   bash bench/lammps/pair_cost.sh --time [--np 2] [--reps R] rollkin-lmp [rollkin-lmp-2 ...]
#       1 rank pinned to vCPU 1 (taskset -c 1); 2 ranks bound to one vCPU each (mpirun --bind-to
#       core). Several binaries (a before and an after) run the rollkin styles in the same
#       interleaved loop; the reference styles (Debian's LAMMPS, the same in every binary) run
#       with the first. Run it at a high priority, in a session of its own:
#       setsid bash bench/lammps/pair_cost.sh --time BIN > out.txt 2>&1 & echo -10 > /proc/$!/autogroup
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
split=0 np=1 time=0 reps=3
while (($#)); do
  case "$1" in
    --np) np="$2"; shift 2 ;;
    --split) split=1; shift ;;
    --time) time=1; shift ;;
    --reps) reps="$2"; shift 2 ;;
    *) break ;;
  esac
done
bins=("$@")
((${#bins[@]})) || bins=("$root/build/release/examples/lammps/rollkin-lmp")
for k in "${!bins[@]}"; do
  [[ -x "${bins[k]}" ]] || { echo "no ${bins[k]}: cmake --preset release && cmake --build build/release --target rollkin_lmp" >&2; exit 1; }
  bins[k]="$(realpath "${bins[k]}")"
done
lmp="${bins[0]}"
if ((time)); then
  side=20 steps=1000
else
  side=10 steps=200
  command -v valgrind > /dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
fi
atoms=$((side * side * side))
work="$(mktemp -d /tmp/pair_cost.XXXXXX)"
trap 'rm -rf "$work"' EXIT
cat > "$work/in.pack" <<EOF2
units lj
atom_style sphere
boundary p p p
comm_modify vel yes
neighbor 0.05 bin
lattice sc 1.0
region box block 0 $side 0 $side 0 $side
create_box 1 box
create_atoms 1 box
variable d atom 1.0+0.1*((id*7919)%101)/101
set group all diameter v_d
set group all density 1.9
displace_atoms all random 0.08 0.08 0.08 4928459 units box
include \${pair}
fix 1 all nve/sphere
fix 2 all deform 1 x erate -0.03 y erate -0.03 z erate -0.03 remap x
timestep 0.0005
thermo 100
$( ((time)) && echo "timer full" )
run $steps
EOF2
t="tangential linear_history 800 0.5 0.5"
rt="rolling sds 500 10 0.2 twisting marshall"
k="hooke 1000 5 damping mass_velocity"
printf 'pair_style granular\npair_coeff * * %s limit_damping %s %s\n' "$k" "$t" "$rt" > "$work/granular"
printf 'pair_style rollkin/granular\npair_coeff * * %s %s %s rolling_measure type1 transport project\n' "$k" "$t" "$rt" > "$work/compatible"
printf 'pair_style rollkin/granular\npair_coeff * * %s %s %s\n' "$k" "$t" "$rt" > "$work/default"
printf 'pair_style granular\npair_coeff * * %s limit_damping %s\n' "$k" "$t" > "$work/granular_off"
printf 'pair_style gran/hooke/history 1000 800 5 2.5 0.5 1\npair_coeff * *\n' > "$work/hooke_history"
printf 'pair_style rollkin/granular\npair_coeff * * %s %s\n' "$k" "$t" > "$work/default_off"
# rolling and twisting off with pair granular's own transport: the compatible mode's sliding
printf 'pair_style rollkin/granular\npair_coeff * * %s %s transport project\n' "$k" "$t" > "$work/compatible_off"
r() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2fx", a / b }'; }
mpi=(mpirun --allow-run-as-root -np "$np")

if ((time)); then
  launch=(taskset -c 1)
  ((np > 1)) && launch=("${mpi[@]}" --bind-to core --map-by core)
  pairtime() {  # $1 style, $2 binary index, $3 repetition: ns per particle-step, "max avg"
    local log="$work/log.$1.$2.$3"
    (cd "$work" && "${launch[@]}" "${bins[$2]}" -in in.pack -var pair "$1" -log "$log" -screen none > /dev/null 2>&1) ||
      { echo "the run of $1 with ${bins[$2]} failed: see $log" >&2; exit 1; }
    # timer full: Pair | min | avg | max | %varavg | %CPU | %total; the CPU time of the ranks'
    # Pair sections is np x avg x %CPU (%CPU printed to 0.1: exact to 0.05 / %CPU)
    awk -v n=$((atoms * steps)) -v np="$np" '$1 == "Pair" && $2 == "|" {
      printf "%.1f %.1f\n", 1e9 * $7 / n, 1e9 * np * $5 * $11 / 100 / n; exit }' "$log"
  }
  refs=(granular hooke_history) ours=(compatible default default_off compatible_off)
  for ((rep = 0; rep < reps; rep++)); do
    for s in "${refs[@]}"; do pairtime "$s" 0 "$rep" >> "$work/t.$s.0"; done
    for s in "${ours[@]}"; do
      for b in "${!bins[@]}"; do pairtime "$s" "$b" "$rep" >> "$work/t.$s.$b"; done
    done
  done
  med() { sort -g | awk '{ a[NR] = $1 } END { printf "%.1f", NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
  what="wall"
  ((np > 1)) && what="wall, the slowest rank's"
  echo "Pair time, ns per particle-step (of all $atoms spheres), median of $reps interleaved runs ($steps steps, $np rank(s)); load: $(cut -d' ' -f1-3 /proc/loadavg)"
  for c in 1 2; do
    ((c == 1)) && echo "$what:"
    ((c == 2)) && echo && echo "CPU (the ranks' Pair CPU time summed; unlike the wall time, not lengthened by other processes on the vCPU):"
    gm=$(awk -v c=$c '{ print $c }' "$work/t.granular.0" | med)
    hm=$(awk -v c=$c '{ print $c }' "$work/t.hooke_history.0" | med)
    echo "| binary | pair granular | compatible | default | gran/hooke/history | rolling and twisting off | off, compatible |"
    echo "|---|---:|---:|---:|---:|---:|---:|"
    for b in "${!bins[@]}"; do
      cm=$(awk -v c=$c '{ print $c }' "$work/t.compatible.$b" | med)
      dm=$(awk -v c=$c '{ print $c }' "$work/t.default.$b" | med)
      om=$(awk -v c=$c '{ print $c }' "$work/t.default_off.$b" | med)
      pm=$(awk -v c=$c '{ print $c }' "$work/t.compatible_off.$b" | med)
      echo "| ${bins[b]#$root/} | $gm | $cm ($(r "$cm" "$gm")) | $dm ($(r "$dm" "$gm")) | $hm | $om ($(r "$om" "$hm")) | $pm ($(r "$pm" "$hm")) |"
    done
  done
  echo
  echo "every run (ns per particle-step, $what / CPU; the binaries numbered from 0):"
  for f in "$work"/t.*; do echo "${f##*/t.}: $(awk '{ printf "%s/%s ", $1, $2 }' "$f")"; done
  exit 0
fi

count() {  # Ir per particle-step inside the pair style's compute(), summed over the ranks
  local out="$work/cg.$1" run=()
  ((np > 1)) && run=("${mpi[@]}" --oversubscribe)
  rm -f "$out" "$out".*
  (cd "$work" && "${run[@]}" valgrind --tool=callgrind --callgrind-out-file="$out$( ((np > 1)) && echo .%p)" \
     --collect-atstart=no "--toggle-collect=*Pair*::compute(int, int)" "$lmp" -in in.pack -var pair "$1" \
     -log none -screen none > /dev/null 2>&1)
  ((np > 1)) && cat "$out".* > "$out"  # the summary lines of every rank
  sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out" |
    awk -v n=$((atoms * (steps + 1))) '{ a += $1 } END { printf "%.0f", a / n }'
}
if ((split)); then
  echo "Ir per particle-step in compute() and in the law (callgrind; $atoms spheres, $steps steps, 1 rank)"
  echo "| mode | compute() | the law (law_step_lanes) | the pair style's own walk | law share |"
  echo "|---|---:|---:|---:|---:|"
  for m in compatible default default_off compatible_off; do
    all=$(count $m)
    law=$(callgrind_annotate --inclusive=yes "$work/cg.$m" 2> /dev/null | grep 'law_step' | head -1 |
          awk '{ gsub(",", "", $1); print $1 }')
    [[ -n "$law" ]] || { echo "no law_step_lanes in the profile" >&2; exit 1; }
    awk -v a="$all" -v l="$law" -v n=$((atoms * (steps + 1))) -v m=$m \
      'BEGIN { printf "| %s | %.0f | %.0f | %.0f | %.0f%% |\n", m, a, l / n, a - l / n, 100 * l / n / a }'
  done
  exit 0
fi
g=$(count granular); c=$(count compatible); d=$(count default)
h=$(count hooke_history); go=$(count granular_off); o=$(count default_off); co=$(count compatible_off)
echo "Ir per particle-step in compute() (callgrind; $atoms spheres, $steps steps, $np rank(s); $(basename "$lmp"))"
echo "| sub-models | pair granular | rollkin/granular compatible | rollkin/granular default | gran/hooke/history |"
echo "|---|---:|---:|---:|---:|"
echo "| hooke, linear_history, rolling sds, twisting marshall | $g | $c ($(r $c $g)) | $d ($(r $d $g)) | |"
echo "| hooke, linear_history | $go | $co ($(r $co $go); $(r $co $h) of gran/hooke/history) | $o ($(r $o $go); $(r $o $h) of gran/hooke/history) | $h |"
