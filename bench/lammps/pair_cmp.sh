#!/usr/bin/env bash
# pair_style rollkin/granular: two builds' trajectories compared bit for bit (cmp of the dumps of
# every atom's position, velocity and spin at %.17g, sorted by id): 1,000 overlapping
# polydisperse spheres under fix deform (pair_cost.sh's packing), 600 steps, in the modes
# default, compatible, rolling and twisting off (both), hertz with twisting sds and transport
# classical, and two atom types of different kinds (modes and transports per type pair); 1 rank
# newton on and off, 2 ranks; each ROLLKIN_SIMD given (e.g. "generic avx2 automatic").
#   bash bench/lammps/pair_cmp.sh BEFORE_LMP AFTER_LMP [simd ...]
set -euo pipefail
(($# >= 2)) || { echo "usage: $0 BEFORE_LMP AFTER_LMP [simd ...]" >&2; exit 2; }
before="$(realpath "$1")" after="$(realpath "$2")"
shift 2
simds=("$@")
((${#simds[@]})) || simds=(automatic)
work="$(mktemp -d /tmp/pair_cmp.XXXXXX)"
trap 'rm -rf "$work"' EXIT
k="hooke 1000 5 damping mass_velocity" t="tangential linear_history 800 0.5 0.5"
rt="rolling sds 500 10 0.2 twisting marshall"
declare -A modes=(
  [default]="pair_coeff * * $k $t $rt"
  [compatible]="pair_coeff * * $k $t $rt rolling_measure type1 transport project"
  [off]="pair_coeff * * $k $t"
  [off_compatible]="pair_coeff * * $k $t transport project"
  [hertz]="pair_coeff * * hertz 3000 0.5 $t rolling sds 500 10 0.2 twisting sds 50 1 0.1 transport classical"
  [types]="pair_coeff * * $k $t $rt
pair_coeff 2 2 hertz 3000 0.5 damping viscoelastic $t twisting marshall transport project
pair_coeff 1 2 $k $t rolling sds 500 10 0.2 rolling_measure type1"
)
for m in "${!modes[@]}"; do
  for newton in on off; do
    cat > "$work/in.$m.$newton" <<EOF2
units lj
atom_style sphere
boundary p p p
newton $newton
comm_modify vel yes
neighbor 0.05 bin
lattice sc 1.0
region box block 0 10 0 10 0 10
create_box 2 box
create_atoms 1 box
set type 1 type/fraction 2 0.4 2026
variable d atom 1.0+0.1*((id*7919)%101)/101
set group all diameter v_d
set group all density 1.9
displace_atoms all random 0.08 0.08 0.08 4928459 units box
pair_style rollkin/granular
${modes[$m]}
fix 1 all nve/sphere
fix 2 all deform 1 x erate -0.03 y erate -0.03 z erate -0.03 remap x
timestep 0.0005
thermo 200
dump d all custom 600 dump.\${tag} id x y z vx vy vz omegax omegay omegaz
dump_modify d format float %.17g sort id
run 600
EOF2
  done
done
fail=0 runs=0
for simd in "${simds[@]}"; do
  for m in "${!modes[@]}"; do
    for ranks in "1 on" "1 off" "2 on"; do
      read -r np newton <<< "$ranks"
      for b in before after; do
        bin=$before; [[ $b == after ]] && bin=$after
        (cd "$work" && ROLLKIN_SIMD=$simd mpirun --allow-run-as-root --oversubscribe -x ROLLKIN_SIMD -np "$np" "$bin" \
          -in "in.$m.$newton" -var tag "$b" -log none -screen none > /dev/null 2>&1) ||
          { echo "$m np $np newton $newton ROLLKIN_SIMD=$simd: the $b run failed" >&2; exit 1; }
      done
      runs=$((runs + 1))
      if cmp -s "$work/dump.before" "$work/dump.after"; then
        echo "identical: $m, $np rank(s), newton $newton, ROLLKIN_SIMD=$simd ($(wc -l < "$work/dump.after") lines)"
      else
        echo "DIFFERENT: $m, $np rank(s), newton $newton, ROLLKIN_SIMD=$simd"; fail=1
      fi
    done
  done
done
echo "$runs comparisons, $( ((fail)) && echo "some differ" || echo "all identical")"
exit $fail
