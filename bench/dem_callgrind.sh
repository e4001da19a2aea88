#!/usr/bin/env bash
# Instructions per particle-step of the DEM driver's loading step, with valgrind's callgrind
# (deterministic, so repeatable on a loaded machine, unlike timings), for one or more driver
# binaries from the same checkpoint.
#
#   bash bench/dem_callgrind.sh [--preset seed-3d|seed-2d|quick] [--dim 2|3] [--steps N] \
#       [--keep DIR] [--extra "ARGS"] [--rolling] CKDIR BIN [BIN ...]
#
# CKDIR is the output folder of `BIN --preset P --threads 1 --no-analysis -o CKDIR
# --max-loading-steps 0` (a checkpoint at the start of loading; all BINs must read its format).
# Each BIN resumes it on one thread and runs N loading steps (default 200) under callgrind,
# collecting only inside Run<Dim>::load() (the loading loop: steps, servo, history rows); the
# count divided by N x particles is printed. --extra passes more driver options (e.g.
# "--measure-every-step"); --rolling adds the rolling and twisting resistance of
# `lammps_baseline.sh --rolling` (3D; CKDIR made with them); --keep DIR keeps the callgrind.out files (for callgrind_annotate).
# --dim picks the dimension of a preset with both (quick; default 3, seed-2d: 2) and passes it on.
set -euo pipefail
# shellcheck source=bench/rolling_options.sh
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/rolling_options.sh"
preset=seed-3d
dim=""
steps=200
keep=""
extra=""
args=()
while (($#)); do
  case "$1" in
    --preset) preset="$2"; shift 2 ;;
    --dim) dim="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    --extra) extra="$extra $2"; shift 2 ;;
    --rolling) extra="$extra ${rolling_options[*]}"; shift ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) args+=("$1"); shift ;;
  esac
done
((${#args[@]} >= 2)) || { echo "usage: bash bench/dem_callgrind.sh [options] CKDIR BIN [BIN ...]" >&2; exit 2; }
command -v valgrind > /dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
ck="${args[0]}"
if [[ -z $dim ]]; then
  if [[ $preset == seed-2d ]]; then dim=2; else dim=3; fi
fi
extra="--dim $dim $extra"
[[ -f "$ck/${dim}d/checkpoint.bin" ]] || { echo "no $ck/${dim}d/checkpoint.bin" >&2; exit 2; }
work="$(mktemp -d /tmp/dem_callgrind.XXXXXX)"
trap 'rm -rf "$work"' EXIT
[[ -n "$keep" ]] && mkdir -p "$keep"
for ((k = 1; k < ${#args[@]}; ++k)); do
  bin="${args[$k]}"
  rm -rf "$work/run"
  cp -r "$ck" "$work/run"
  out="$work/cg.$k"
  # shellcheck disable=SC2086
  valgrind --tool=callgrind --callgrind-out-file="$out" --collect-atstart=no \
    "--toggle-collect=dem::Run<$dim>::load()" \
    "$bin" --preset "$preset" --threads 1 --no-analysis -o "$work/run" --resume \
    --max-loading-steps "$steps" --status-every 1000 $extra > "$work/log.$k" 2>&1 ||
    { echo "$bin failed:"; tail -5 "$work/log.$k"; exit 1; }
  ir=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out")
  np=$(sed -n 's/.*\] \([0-9]*\) \(disks\|spheres\|ellipses\|ovals\|ellipsoids\),.*/\1/p' "$work/log.$k" | head -1)
  [[ -n "$ir" && -n "$np" && "$ir" != 0 ]] || { echo "no count for $bin (see $work/log.$k)"; cat "$work/log.$k"; exit 1; }
  python3 -c "import sys; ir, n, s = map(int, sys.argv[1:4]); print('%s: %d Ir in %d steps x %d particles = %.1f Ir/particle-step' % (sys.argv[4], ir, s, n, ir / s / n))" \
    "$ir" "$np" "$steps" "$bin"
  [[ -n "$keep" ]] && cp "$out" "$keep/callgrind.out.$k"
done
