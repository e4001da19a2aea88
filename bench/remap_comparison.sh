#!/usr/bin/env bash
# History under imposed affine remapping: the example driver against LAMMPS on the same packing
# (docs/objectivity-audit.md, "Affine remapping: remap x against remap v").
#
#   bash bench/remap_comparison.sh DEM_BINARY RUN_DIR [--steps N] [--mu0] [--keep DIR]
#   bash bench/remap_comparison.sh --report DIR     (the tables again, from a --keep DIR)
#
# RUN_DIR is the 3d/ folder of a full `dem --preset seed-3d` run: its state_zero.json and
# particles_zero.csv give LAMMPS the packing at the start of loading (bench/lammps/
# packing_to_lammps.py). The driver re-creates that packing deterministically (`--preset seed-3d
# --threads 1 --max-loading-steps 0`; the contact count is checked against state_zero.json),
# then runs N loading steps from it (--resume; default 20,000, strain -3.4e-3). LAMMPS runs the
# same N steps from the same positions with the same law, time step and servo
# (bench/lammps/in.triaxial_remap), once with `fix deform ... remap x` and once with `remap v`.
# Prints q/p0 of the three runs at matched strains (-1.7e-3, -3.4e-3 and the end of the runs),
# interpolated linearly in each run's own record (every 100 steps). --mu0 repeats all three with
# mu = 0 (a second driver compaction: mu is part of the driver's checkpoint signature).
# Needs Debian's LAMMPS (`apt-get install lammps`). Takes about 13 minutes (29 with --mu0) on a
# loaded two-core machine, most of it the driver's compaction.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
steps=20000
mu0=0
keep=""
report=""
args=()
while (($#)); do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --mu0) mu0=1; shift ;;
    --keep) keep="$2"; shift 2 ;;
    --report) report="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) args+=("$1"); shift ;;
  esac
done
print_tables() {  # work mu0
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import csv, os, sys
work, mu0 = sys.argv[1], sys.argv[2] == "1"

def interp(rows, s):
    """q/p0 at strain s (rows: (strain, q) in order of decreasing strain)."""
    for (s0, q0), (s1, q1) in zip(rows, rows[1:]):
        if (s0 - s) * (s1 - s) <= 0 and s0 != s1:
            return q0 + (q1 - q0) * (s - s0) / (s1 - s0)
    return float("nan")

def load(label):
    d = [(float(r["strain"]), float(r["q_over_p0"]))
         for r in csv.DictReader(open(os.path.join(work, "dem_%s.csv" % label)))]
    x = [tuple(map(float, l.split()[1:3])) for l in open(os.path.join(work, "lmp_x_%s.txt" % label))]
    v = [tuple(map(float, l.split()[1:3])) for l in open(os.path.join(work, "lmp_v_%s.txt" % label))]
    return x, v, d

for label, mu in [("mu", "0.5")] + ([("mu0", "0")] if mu0 else []):
    x, v, d = load(label)
    end = max(x[-1][0], v[-1][0], d[-1][0])  # the least compressed end of the three
    print("\nq/p0 at matched strain, mu = %s (LAMMPS gran/hooke/history, fix deform erate -2e-3)" % mu)
    print("| strain | LAMMPS `remap x` | LAMMPS `remap v` | our driver | remap x / driver | remap v / driver "
          "| remap x - driver | remap v - driver |")
    print("|---|---|---|---|---|---|---|---|")
    for s in (-1.7e-3, -3.4e-3, end):
        qx, qv, qd = interp(x, s), interp(v, s), interp(d, s)
        print("| %.4g | %.3f | %.3f | %.3f | %.3f | %.3f | %+.3f | %+.3f |"
              % (s, qx, qv, qd, qx / qd, qv / qd, qx - qd, qv - qd))
EOF
}
if [[ -n "$report" ]]; then
  print_tables "$report" "$([[ -f "$report/dem_mu0.csv" ]] && echo 1 || echo 0)"
  exit 0
fi
if ((${#args[@]} != 2)); then
  echo "usage: bash bench/remap_comparison.sh DEM_BINARY RUN_DIR [--steps N] [--mu0] [--keep DIR]" >&2
  exit 2
fi
dem="${args[0]}"
run="${args[1]}"
[[ -x "$dem" ]] || { echo "not an executable: $dem" >&2; exit 2; }
[[ -f "$run/state_zero.json" && -f "$run/particles_zero.csv" ]] ||
  { echo "$run lacks state_zero.json / particles_zero.csv (a seed-3d run's 3d/ folder)" >&2; exit 2; }
command -v lmp > /dev/null || { echo "LAMMPS (lmp) not found: apt-get install lammps" >&2; exit 2; }
dim=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['dim'])" "$run/state_zero.json")
[[ $dim == 3 ]] || { echo "$run is not a 3D run" >&2; exit 2; }
if [[ -n "$keep" ]]; then
  work="$keep"
  mkdir -p "$work"
else
  work="$(mktemp -d /tmp/remap_comparison.XXXXXX)"
  trap 'rm -rf "$work"' EXIT
fi
want=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['contacts'])" \
  "$run/state_zero.json")
/usr/bin/python3 "$here/lammps/packing_to_lammps.py" "$run" zero "$work/packing.data" > /dev/null

# One driver case: compaction (checked against RUN_DIR), then N loading steps; history every 100.
driver() {  # mu label
  local mu="$1" out="$work/dem_$2"
  local common=(--preset seed-3d --threads 1 --no-analysis -o "$out" --mu "$mu"
                --history-points 34448 --status-every 1000)
  "$dem" "${common[@]}" --max-loading-steps 0 > "$out.log" 2>&1
  local got
  got=$(sed -n 's/.*compacted at step [0-9]*:.* contacts \([0-9]*\),.*/\1/p' "$out.log")
  if [[ "$got" != "$want" ]]; then
    echo "the driver's packing differs from $run (contacts $got vs $want): other build or parameters?" >&2
    exit 1
  fi
  "$dem" "${common[@]}" --resume --max-loading-steps "$steps" >> "$out.log" 2>&1
  cp "$out/3d/history.csv" "$work/dem_$2.csv"
  sed -n 's/.*, dt \([0-9.e+-]*\) (stability.*/\1/p' "$out.log" | head -1 > "$work/dt_$2"
}
lammps() {  # remap mu label dt
  (cd "$work" && lmp -in "$here/lammps/in.triaxial_remap" -var data "$work/packing.data" \
    -var dt "$4" -var steps "$steps" -var remap "$1" -var mu "$2" -var every 100 \
    -log none -echo none 2>&1) | sed -n 's/^qp: //p' > "$work/lmp_$3.txt"
  [[ -s "$work/lmp_$3.txt" ]] || { echo "LAMMPS ($1, mu $2) printed no q/p0" >&2; exit 1; }
}

start=$SECONDS
cases=("0.5 mu")
((mu0)) && cases+=("0 mu0")
for c in "${cases[@]}"; do
  read -r mu label <<<"$c"
  driver "$mu" "$label"
  dt=$(cat "$work/dt_$label")
  lammps x "$mu" "x_$label" "$dt"
  lammps v "$mu" "v_$label" "$dt"
  echo "mu = $mu: driver and LAMMPS (remap x, remap v) done, dt $dt, $steps loading steps ($((SECONDS - start)) s so far)" >&2
done

print_tables "$work" "$mu0"
echo "wall time: $((SECONDS - start)) s" >&2
