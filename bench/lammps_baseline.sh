#!/usr/bin/env bash
# Same-run speed comparison of the DEM driver's loading step with Debian's LAMMPS on the same
# packing, contact law and loading (docs/reproduction.md, "Speed"): ns per particle-step,
# one thread / one process, interleaved repetitions, medians and their ratio.
#
#   bash bench/lammps_baseline.sh DEM_BINARY RUN_DIR [--steps N] [--reps R] [--checkpoint CK]
#       [--kernels BENCH_BINARY] [--rolling] [--preset P]
#
# RUN_DIR is the 3d/ (or 2d/) folder of a full `dem --preset seed-3d` (seed-2d) run: its
# state_zero.json and particles_zero.csv give LAMMPS the packing at the start of loading. The
# driver re-creates the same packing deterministically (`--preset seed-3d --threads 1
# --max-loading-steps 0`, a checkpoint at the start of loading; the script checks the contact
# count against state_zero.json) and then times N loading steps from it (--resume), while LAMMPS
# (gran/hooke/history 1e5 1e5 200 NULL 0.5 1, nve/sphere, deform of the vertical axis at erate
# -2e-3, press/berendsen on the lateral axes, the driver's time step; in.triaxial / in.biaxial)
# times N steps from the same positions (its "Loop time", wall-clock). The driver's wall time is
# compared with it (its CPU time is printed too; on a loaded machine the two differ).
# --checkpoint CK reuses the output folder of an earlier `--max-loading-steps 0` run of the same
# build (CK/ck.log its log) instead of compacting again (about 10 min for seed-3d).
# --kernels BENCH_BINARY (bench/rollkin_bench, the Google Benchmark executable of the per-contact
# kernels) also times, after each repetition, rollkin's full decomposition per contact (spheres
# path and batched, double, this dimension; CPU time) and prints it against LAMMPS's whole step
# per contact (its CPU time per particle-step x particles / contacts at the start of loading).
# --rolling turns rolling and twisting resistance on in both (3D only): the driver with
# `--mu-roll 0.1 --k-roll 1e5 --gamma-roll 50 --mu-twist 0.1 --k-twist 100 --gamma-twist 1`
# (rollkin's law, contact_law.hpp), LAMMPS with `pair granular` (hooke, linear_history,
# `rolling sds 1e5 50 0.1`, `twisting marshall`; in.triaxial_rolling, erate = the preset's).
# --preset P (default seed-3d / seed-2d) times another packing size, e.g. `--preset quick` with
# the 3d/ folder of a quick run (the driver is always run with `--dim` of RUN_DIR).
# Needs `apt-get install lammps` (installed if missing, as root).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=bench/rolling_options.sh
source "$here/rolling_options.sh"
steps=4000
reps=3
ckdir=""
kernels=""
rolling=0
preset=""
args=()
while (($#)); do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --checkpoint) ckdir="$2"; shift 2 ;;
    --kernels) kernels="$2"; shift 2 ;;
    --rolling) rolling=1; shift ;;
    --preset) preset="$2"; shift 2 ;;
    -h|--help) sed -n '2,32p' "$0"; exit 0 ;;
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
if [[ $dim == 3 ]]; then input=in.triaxial; else input=in.biaxial; fi
[[ -n $preset ]] || preset=seed-$dim"d"
extra=(--dim "$dim")
lvars=()
if ((rolling)); then
  [[ $dim == 3 ]] || { echo "--rolling: 3D only (LAMMPS's twisting marshall)" >&2; exit 2; }
  input=in.triaxial_rolling
  extra+=("${rolling_options[@]}")
  if [[ $preset == quick ]]; then erate=-1e-2; else erate=-2e-3; fi
  lvars=(-var kroll 1e5 -var groll 50 -var muroll 0.1 -var erate "$erate")
fi
if ! command -v lmp > /dev/null; then
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends lammps
fi
work="$(mktemp -d /tmp/lammps_baseline.XXXXXX)"
trap 'rm -rf "$work"' EXIT

/usr/bin/python3 "$here/lammps/packing_to_lammps.py" "$run" zero "$work/packing.data"
if [[ -n "$ckdir" ]]; then
  cp -r "$ckdir" "$work/ck"
  cp "$ckdir/ck.log" "$work/ck.log"
else
  "$dem" --preset "$preset" "${extra[@]}" --threads 1 --no-analysis -o "$work/ck" \
    --max-loading-steps 0 --status-every 1000 > "$work/ck.log" 2>&1
  cp "$work/ck.log" "$work/ck/ck.log"
fi
dt=$(sed -n 's/.*dt \([0-9.e+-]*\) (stability.*/\1/p' "$work/ck.log")
want=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['contacts'])" \
  "$run/state_zero.json")
got=$(sed -n 's/.*compacted at step [0-9]*:.* contacts \([0-9]*\),.*/\1/p' "$work/ck.log")
if [[ "$got" != "$want" ]]; then
  echo "the driver's packing differs from $run (contacts $got vs $want): other build or parameters?" >&2
  exit 1
fi
echo "packing: $natoms particles (${dim}D, --preset $preset${lvars:+, rolling and twisting on}), $want contacts at the start of loading; dt $dt; $steps steps"
declare -a ours cpus theirs tcpus kjson
for ((r = 1; r <= reps; ++r)); do
  rm -rf "$work/run"
  cp -r "$work/ck" "$work/run"
  line=$("$dem" --preset "$preset" "${extra[@]}" --threads 1 --no-analysis -o "$work/run" --resume \
    --max-loading-steps "$steps" --status-every 1000 2>&1 | grep "loading:")
  a=$(sed -n 's/.* = \([0-9.]*\) ns\/particle-step wall.*/\1/p' <<<"$line")
  c=$(sed -n 's/.*(\([0-9.]*\) CPU.*/\1/p' <<<"$line")
  lout=$(cd "$work" && lmp -in "$here/lammps/$input" -var data "$work/packing.data" \
    -var dt "$dt" -var steps "$steps" "${lvars[@]}" -log none -echo none 2>&1)
  loop=$(sed -n 's/^Loop time of \([0-9.e+-]*\) .*/\1/p' <<<"$lout")
  [[ -n "$loop" ]] || { echo "LAMMPS printed no loop time" >&2; exit 1; }
  pct=$(sed -n 's/^\([0-9.]*\)% CPU use.*/\1/p' <<<"$lout")  # LAMMPS's CPU time / its loop time
  [[ -n "$pct" ]] || pct=100
  b=$(/usr/bin/python3 -c "import sys; print('%.2f' % (float(sys.argv[1]) * 1e9 / int(sys.argv[2]) / int(sys.argv[3])))" "$loop" "$steps" "$natoms")
  d=$(/usr/bin/python3 -c "import sys; print('%.2f' % (float(sys.argv[1]) * float(sys.argv[2]) / 100))" "$b" "$pct")
  echo "rep $r: rollkin dem $a ns/particle-step wall ($c CPU), LAMMPS $b ns/particle-step (loop time, wall; $d CPU)"
  if [[ -n "$kernels" ]]; then
    "$kernels" --benchmark_filter="BM_kernel<(spheres_step_decompose|batch_decompose), double, $dim>" \
      --benchmark_min_time=0.3 --benchmark_format=json --benchmark_out="$work/k$r.json" \
      --benchmark_out_format=json > /dev/null 2>&1
    kjson+=("$work/k$r.json")
  fi
  ours+=("$a")
  cpus+=("$c")
  theirs+=("$b")
  tcpus+=("$d")
done
/usr/bin/python3 - "${ours[*]}" "${theirs[*]}" "${cpus[*]}" "${tcpus[*]}" <<'EOF'
import statistics, sys
a, b, c, d = ([float(v) for v in arg.split()] for arg in sys.argv[1:5])
ma, mb, mc, md = (statistics.median(v) for v in (a, b, c, d))
print("median: rollkin dem %.1f ns wall (%.1f CPU), LAMMPS %.1f ns wall (%.1f CPU) per "
      "particle-step; ratio dem/LAMMPS wall/wall = %.3f, CPU/CPU = %.3f"
      % (ma, mc, mb, md, ma / mb, mc / md))
EOF
if [[ -n "$kernels" ]]; then
  /usr/bin/python3 - "${tcpus[*]}" "$natoms" "$want" "${kjson[@]}" <<'EOF'
import json, statistics, sys
lmp = statistics.median(float(v) for v in sys.argv[1].split())
natoms, contacts = int(sys.argv[2]), int(sys.argv[3])
per_contact = lmp * natoms / contacts
runs = {}
for f in sys.argv[4:]:
    for b in json.load(open(f))["benchmarks"]:
        runs.setdefault(b["name"].split(",")[0].split("<")[1], []).append(b["time_per_contact"] * 1e9)
print("LAMMPS's whole step: %.1f ns CPU per contact (%.1f ns per particle-step x %d / %d contacts)"
      % (per_contact, lmp, natoms, contacts))
for k, v in runs.items():
    m = statistics.median(v)
    print("rollkin %-24s %.1f ns CPU per contact (median of %d) = %.2f x LAMMPS's step per contact"
          % (k, m, len(v), m / per_contact))
EOF
fi
