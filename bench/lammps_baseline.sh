#!/usr/bin/env bash
# Same-run speed comparison of the DEM driver's loading step with Debian's LAMMPS on the same
# packing, contact law and loading (docs/reproduction.md, "Speed"): ns per particle-step,
# one thread / one process, interleaved repetitions, medians and their ratio.
#
#   bash bench/lammps_baseline.sh DEM_BINARY RUN_DIR [--steps N] [--reps R]
#
# RUN_DIR is the 3d/ (or 2d/) folder of a full `dem --preset seed-3d` (seed-2d) run: its
# state_zero.json and particles_zero.csv give LAMMPS the packing at the start of loading. The
# driver re-creates the same packing deterministically (`--preset seed-3d --threads 1
# --max-loading-steps 0`, a checkpoint at the start of loading; the script checks the contact
# count against state_zero.json) and then times N loading steps from it (--resume), while LAMMPS
# (gran/hooke/history 1e5 1e5 200 NULL 0.5 1, nve/sphere, deform of the vertical axis at erate
# -2e-3, press/berendsen on the lateral axes, the driver's time step; in.triaxial / in.biaxial)
# times N steps from the same positions (its "Loop time").
# Needs `apt-get install lammps` (installed if missing, as root).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
steps=4000
reps=3
args=()
while (($#)); do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) args+=("$1"); shift ;;
  esac
done
if ((${#args[@]} != 2)); then
  echo "usage: bash bench/lammps_baseline.sh DEM_BINARY RUN_DIR [--steps N] [--reps R]" >&2
  exit 2
fi
dem="${args[0]}"
run="${args[1]}"
[[ -x "$dem" ]] || { echo "not an executable: $dem" >&2; exit 2; }
[[ -f "$run/state_zero.json" && -f "$run/particles_zero.csv" ]] ||
  { echo "$run lacks state_zero.json / particles_zero.csv (a seed run's 3d/ or 2d/ folder)" >&2; exit 2; }
read -r dim natoms < <(/usr/bin/python3 -c "import json,sys; m=json.load(open(sys.argv[1])); print(m['dim'], m['particles'])" "$run/state_zero.json")
if [[ $dim == 3 ]]; then preset=seed-3d; input=in.triaxial; else preset=seed-2d; input=in.biaxial; fi
if ! command -v lmp > /dev/null; then
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends lammps
fi
work="$(mktemp -d /tmp/lammps_baseline.XXXXXX)"
trap 'rm -rf "$work"' EXIT

/usr/bin/python3 "$here/lammps/packing_to_lammps.py" "$run" zero "$work/packing.data"
dt=$(sed -n 's/.*dt \([0-9.e+-]*\) (stability.*/\1/p' < <("$dem" --preset "$preset" --threads 1 \
  --no-analysis -o "$work/ck" --max-loading-steps 0 --status-every 1000 2>&1 | tee "$work/ck.log"))
want=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['contacts'])" \
  "$run/state_zero.json")
got=$(sed -n 's/.*compacted at step [0-9]*:.* contacts \([0-9]*\),.*/\1/p' "$work/ck.log")
if [[ "$got" != "$want" ]]; then
  echo "the driver's packing differs from $run (contacts $got vs $want): other build or parameters?" >&2
  exit 1
fi
echo "packing: $natoms particles (${dim}D), $want contacts at the start of loading; dt $dt; $steps steps"
declare -a ours theirs
for ((r = 1; r <= reps; ++r)); do
  rm -rf "$work/run"
  cp -r "$work/ck" "$work/run"
  line=$("$dem" --preset "$preset" --threads 1 --no-analysis -o "$work/run" --resume \
    --max-loading-steps "$steps" --status-every 1000 2>&1 | grep "loading:")
  a=$(sed -n 's/.*(\([0-9.]*\) CPU.*/\1/p' <<<"$line")
  loop=$(cd "$work" && lmp -in "$here/lammps/$input" -var data "$work/packing.data" \
    -var dt "$dt" -var steps "$steps" -log none -echo none 2>&1 | sed -n 's/^Loop time of \([0-9.e+-]*\) .*/\1/p')
  [[ -n "$loop" ]] || { echo "LAMMPS printed no loop time" >&2; exit 1; }
  b=$(/usr/bin/python3 -c "import sys; print('%.2f' % (float(sys.argv[1]) * 1e9 / int(sys.argv[2]) / int(sys.argv[3])))" "$loop" "$steps" "$natoms")
  echo "rep $r: rollkin dem $a ns/particle-step (CPU), LAMMPS $b ns/particle-step (loop time)"
  ours+=("$a")
  theirs+=("$b")
done
/usr/bin/python3 - "${ours[*]}" "${theirs[*]}" <<'EOF'
import statistics, sys
a = [float(v) for v in sys.argv[1].split()]
b = [float(v) for v in sys.argv[2].split()]
ma, mb = statistics.median(a), statistics.median(b)
print("median: rollkin dem %.1f ns, LAMMPS %.1f ns per particle-step; ratio dem/LAMMPS = %.3f"
      % (ma, mb, ma / mb))
EOF
