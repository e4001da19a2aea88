#!/usr/bin/env bash
# Instructions (callgrind Ir) per particle-step in the pair style's compute() of
# pair_style rollkin/granular against pair granular with the same sub-models, and against
# gran/hooke/history with rolling and twisting off, on the same packing (1,000 overlapping
# polydisperse spheres compressed by fix deform, 200 steps, 1 rank) in one run of this script.
#
#   bash bench/lammps/pair_cost.sh [rollkin-lmp]   (default build/release/examples/lammps/rollkin-lmp;
#                                                   needs valgrind)
#   bash bench/lammps/pair_cost.sh --np 2 [rollkin-lmp]   (the same on 2 ranks, newton on: Ir of
#                                                   both ranks' compute() per particle-step)
#   bash bench/lammps/pair_cost.sh --split rollkin-lmp
#       the pair style's compute() split into the law (rollkin::spring_update_unchecked) and the pair
#       style's own walk, for a rollkin-lmp built with -DROLLKIN_LAMMPS_LAW_NOINLINE, e.g.
#       cmake -S . -B build/split -G Ninja -DCMAKE_BUILD_TYPE=Release \
#         "-DCMAKE_CXX_FLAGS_RELEASE=-O3 -DNDEBUG -DROLLKIN_LAMMPS_LAW_NOINLINE" -DROLLKIN_BUILD_TESTS=OFF
#       cmake --build build/split --target rollkin_lmp
#       (the law's own call costs a few Ir more there than inlined)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
split=0 np=1
if [[ "${1:-}" == "--np" ]]; then np="$2"; shift 2; fi
if [[ "${1:-}" == "--split" ]]; then split=1; shift; fi
lmp="${1:-$root/build/release/examples/lammps/rollkin-lmp}"
[[ -x "$lmp" ]] || { echo "no $lmp: cmake --preset release && cmake --build build/release --target rollkin_lmp" >&2; exit 1; }
lmp="$(realpath "$lmp")"
command -v valgrind > /dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
work="$(mktemp -d /tmp/pair_cost.XXXXXX)"
trap 'rm -rf "$work"' EXIT
atoms=1000 steps=200
cat > "$work/in.pack" <<'EOF'
units lj
atom_style sphere
boundary p p p
comm_modify vel yes
neighbor 0.05 bin
lattice sc 1.0
region box block 0 10 0 10 0 10
create_box 1 box
create_atoms 1 box
variable d atom 1.0+0.1*((id*7919)%101)/101
set group all diameter v_d
set group all density 1.9
displace_atoms all random 0.08 0.08 0.08 4928459 units box
include ${pair}
fix 1 all nve/sphere
fix 2 all deform 1 x erate -0.03 y erate -0.03 z erate -0.03 remap x
timestep 0.0005
thermo 100
run 200
EOF
t="tangential linear_history 800 0.5 0.5"
rt="rolling sds 500 10 0.2 twisting marshall"
k="hooke 1000 5 damping mass_velocity"
printf 'pair_style granular\npair_coeff * * %s limit_damping %s %s\n' "$k" "$t" "$rt" > "$work/granular"
printf 'pair_style rollkin/granular\npair_coeff * * %s %s %s rolling_measure type1 transport project\n' "$k" "$t" "$rt" > "$work/compatible"
printf 'pair_style rollkin/granular\npair_coeff * * %s %s %s\n' "$k" "$t" "$rt" > "$work/default"
printf 'pair_style granular\npair_coeff * * %s limit_damping %s\n' "$k" "$t" > "$work/granular_off"
printf 'pair_style gran/hooke/history 1000 800 5 2.5 0.5 1\npair_coeff * *\n' > "$work/hooke_history"
printf 'pair_style rollkin/granular\npair_coeff * * %s %s\n' "$k" "$t" > "$work/default_off"
count() {  # Ir per particle-step inside the pair style's compute(), summed over the ranks
  local out="$work/cg.$1" run=()
  ((np > 1)) && run=(mpirun --allow-run-as-root --oversubscribe -np "$np")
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
  echo "| mode | compute() | the law (spring_update_unchecked) | the pair style's own walk | law share |"
  echo "|---|---:|---:|---:|---:|"
  for m in compatible default; do
    all=$(count $m)
    law=$(callgrind_annotate --inclusive=yes "$work/cg.$m" 2> /dev/null | grep 'law_step' | head -1 |
          awk '{ gsub(",", "", $1); print $1 }')
    [[ -n "$law" ]] || { echo "no law_step in the profile: build with -DROLLKIN_LAMMPS_LAW_NOINLINE" >&2; exit 1; }
    awk -v a="$all" -v l="$law" -v n=$((atoms * (steps + 1))) -v m=$m \
      'BEGIN { printf "| %s | %.0f | %.0f | %.0f | %.0f%% |\n", m, a, l / n, a - l / n, 100 * l / n / a }'
  done
  exit 0
fi
g=$(count granular); c=$(count compatible); d=$(count default)
h=$(count hooke_history); go=$(count granular_off); o=$(count default_off)
r() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2fx", a / b }'; }
echo "Ir per particle-step in compute() (callgrind; $atoms spheres, $steps steps, $np rank(s); $(basename "$lmp"))"
echo "| sub-models | pair granular | rollkin/granular compatible | rollkin/granular default | gran/hooke/history |"
echo "|---|---:|---:|---:|---:|"
echo "| hooke, linear_history, rolling sds, twisting marshall | $g | $c ($(r $c $g)) | $d ($(r $d $g)) | |"
echo "| hooke, linear_history | $go | | $o ($(r $o $go); $(r $o $h) of gran/hooke/history) | $h |"
