#!/usr/bin/env bash
# The pair style in a LAMMPS study (issue 16, item 4; docs/pair-style.md, "Triaxial study"): a
# driver packing in triaxial compression under `fix deform ... remap v` (bench/lammps/
# in.pair_study: in.triaxial_remap's servo with damping time 0.003, which holds the lateral
# stress within 2 % of p0 at strain rate 0.02; the driver's time step and strain rate), with
# mu_r in {0, 0.1}:
#   granular    pair granular  hooke 1e5 200 damping mass_velocity limit_damping tangential
#               linear_history 1e5 0.5 0.5 rolling sds 1e5 GR mu_r twisting marshall
#   rollkin     pair rollkin/granular, default mode (Type 3, exact), the same coefficients
#   rollkin_nt  the same without twisting: the driver's law
#   driver      the driver's own run of that law (its history.csv)
# RUN0 and RUN1 are the 3d/ folders of driver runs with --k-roll 1e5 --gamma-roll 100 and
# --mu-roll 0 and 0.1, twisting off: the contact-law study's (`docs/reproduce.sh contact-law`,
# quick preset, 500 spheres, strain rate 0.02), or seed-3d runs (4,096 spheres, --erate 0.002;
# docs/pair-style.md has both commands). LAMMPS starts from each run's state at the start
# of loading (packing_to_lammps.py). The driver's rolling dashpot is gamma_r m_eff v, LAMMPS's
# per velocity: GR = 100 x the mean m_eff (printed). Writes OUT/<case>_mu<mu_r>.csv (step,
# strain, q/p0, lateral stress/p0, contacts, 2M/N, mean |Type 3|/(D e'), mean |Type 1 x n|/e',
# mean |twist|/e', every 200 steps; the driver's, to the same strain: step, strain, q/p0,
# lateral stress/p0 = p/p0 - q/(3 p0), contacts) and prints the tables (pair_study_report.py,
# whose definitions docs/check_pair_study.py compares the page with).
#
#   bash bench/lammps/pair_study.sh RMP OUT RUN0 RUN1 [--strain S] [--erate E] [--dt DT] [--jobs J]
#        [--strains LIST] [--mus MUS]
#        RMP: build/release/examples/lammps/rollkin-lmp; S: the LAMMPS runs' final strain
#        (default -0.041); E: the driver's strain rate (default 0.02); DT: its time step (default:
#        from RUN1/../run-3d.log or run.log); J: LAMMPS runs at a time, 1 or 2 (default 2);
#        LIST: the strains of the q/p0 table (default -1.7e-3,-3.4e-3,-0.01,-0.02,-0.04);
#        MUS: "0", "0.1" or "0 0.1" (default), the cases to run now (into the same OUT)
#   bash bench/lammps/pair_study.sh --report OUT [--strains LIST]      (the tables again)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
report() {  # OUT [--strains LIST]: the tables (bench/lammps/pair_study_report.py)
  /usr/bin/python3 "$here/pair_study_report.py" "$@"
}
if [[ "${1:-}" == "--report" ]]; then shift; report "$@"; exit 0; fi
(($# >= 4)) || { sed -n '2,30p' "$0" >&2; exit 2; }
lmp="$(realpath "$1")" out="$(realpath -m "$2")" run0="$(realpath -m "$3")" run1="$(realpath -m "$4")"
shift 4
strain=-0.041 erate=0.02 dt="" jobs=2 strains=() mus="0 0.1"
while (($#)); do
  case "$1" in
    --strain) strain="$2"; shift 2 ;;
    --erate) erate="$2"; shift 2 ;;
    --dt) dt="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --strains) strains=(--strains "$2"); shift 2 ;;
    --mus) mus="$2"; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
[[ -x "$lmp" ]] || { echo "not an executable: $lmp" >&2; exit 2; }
runs=()
for mu in $mus; do
  case $mu in 0) runs+=("$run0") ;; 0.1) runs+=("$run1") ;; *) echo "--mus: 0 and/or 0.1" >&2; exit 2 ;; esac
done
for r in "${runs[@]}"; do
  [[ -f "$r/state_zero.json" && -f "$r/particles_zero.csv" && -f "$r/history.csv" ]] ||
    { echo "$r is not a finished driver run's 3d/ folder" >&2; exit 2; }
done
if [[ -z "$dt" ]]; then
  log="${runs[-1]}/../run-3d.log"  # docs/reproduce.sh's name; run.log otherwise
  [[ -f "$log" ]] || log="${runs[-1]}/../run.log"
  dt=$(sed -n 's/^\[3D\].*, dt \([0-9.e+-]*\) (stability.*/\1/p' "$log" 2> /dev/null | head -1 || true)
  [[ -n "$dt" ]] || { echo "no time step in $log: give --dt" >&2; exit 2; }
fi
work="$(mktemp -d /tmp/pair_study.XXXXXX)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
start=$SECONDS
steps=$(/usr/bin/python3 -c "import sys; print(round(-float(sys.argv[1]) / (float(sys.argv[2]) * float(sys.argv[3]))))" \
  "$strain" "$erate" "$dt")
gr=""
for mu in $mus; do
  run="$run0"; [[ $mu == 0.1 ]] && run="$run1"
  /usr/bin/python3 "$here/packing_to_lammps.py" "$run" zero "$work/mu$mu.data" > /dev/null
  # the rolling dashpot: 100 m_eff for two spheres of the mean mass (density 1)
  [[ -n "$gr" ]] || gr=$(/usr/bin/python3 - "$run/particles_zero.csv" <<'EOF'
import csv, math, sys
m = [4 / 3 * math.pi * float(r["radius"]) ** 3 for r in csv.DictReader(open(sys.argv[1]))]
m = sum(m) / len(m)
print("%.4g" % (100 * m / 2))
EOF
)
  /usr/bin/python3 - "$run/history.csv" "$out/driver_mu$mu.csv" "$strain" <<'EOF'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if float(r["strain"]) >= float(sys.argv[3]) - 1e-3]
with open(sys.argv[2], "w") as f:
    f.write("step,strain,q_over_p0,lateral_over_p0,contacts\n")
    for r in rows:  # triaxial: the lateral stress is p - q/3
        lat = float(r["p_over_p0"]) - float(r["q_over_p0"]) / 3
        f.write("%s,%s,%s,%.6g,%s\n" % (r["step"], r["strain"], r["q_over_p0"], lat, r["contacts"]))
EOF
  base="hooke 1e5 200 damping mass_velocity limit_damping tangential linear_history 1e5 0.5 0.5"
  printf 'pair_style granular\npair_coeff * * %s rolling sds 1e5 %s %s twisting marshall\n' "$base" "$gr" "$mu" > "$work/granular_mu$mu"
  printf 'pair_style rollkin/granular\npair_coeff * * %s rolling sds 1e5 %s %s twisting marshall\n' "$base" "$gr" "$mu" > "$work/rollkin_mu$mu"
  printf 'pair_style rollkin/granular\npair_coeff * * %s rolling sds 1e5 %s %s\n' "$base" "$gr" "$mu" > "$work/rollkin_nt_mu$mu"
done
echo "dt $dt, strain rate $erate, $steps steps to strain $strain, rolling dashpot gamma_r $gr" >&2
lammps_case() {  # case mu
  local c="$1" mu="$2"
  (cd "$work" && nice -n 10 "$lmp" -in "$here/in.pair_study" -var data "$work/mu$mu.data" \
     -var pair "$work/${c}_mu$mu" -var dt "$dt" -var steps "$steps" -var every 200 -var erate "$erate" -var pdamp 0.003 \
     -log "$work/log.${c}_mu$mu" -echo none -screen none)
  { echo "step,strain,q_over_p0,lateral_over_p0,contacts,coordination,type3_mean,type1_mean,twist_mean"
    sed -n 's/^qp: //p' "$work/log.${c}_mu$mu" | tr ' ' ','; } > "$out/${c}_mu$mu.csv"
  [[ $(wc -l < "$out/${c}_mu$mu.csv") -gt 10 ]] || { echo "LAMMPS $c mu_r $mu printed no q/p0" >&2; exit 1; }
  echo "$c mu_r $mu: $(grep -m1 '^Loop time' "$work/log.${c}_mu$mu") ($((SECONDS - start)) s)" >&2
}
[[ $jobs == 1 || $jobs == 2 ]] || { echo "--jobs is 1 or 2" >&2; exit 2; }
for mu in $mus; do
  if [[ $jobs == 2 ]]; then
    lammps_case rollkin $mu &
    p=$!
    lammps_case granular $mu
    wait $p
  else
    lammps_case rollkin $mu
    lammps_case granular $mu
  fi
  lammps_case rollkin_nt $mu
done
report "$out" "${strains[@]}"
echo "wall time: $((SECONDS - start)) s" >&2
