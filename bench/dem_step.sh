#!/usr/bin/env bash
# Time the DEM driver's loading step (ns per particle-step, one thread) for one or more driver
# binaries in the same run, interleaved, so that their ratio is meaningful on a shared machine.
#
#   bash bench/dem_step.sh [--preset seed-3d|seed-2d] [--steps N] [--reps R] BIN [BIN ...]
#
# Each binary first compacts the preset's packing (frictionless, to --compaction-tol-imb 0.02)
# and loads for 2,000 steps, writing a checkpoint; then every repetition resumes that checkpoint
# and times N more loading steps (the driver's own timer over the loading steps only). Prints
# each run and the median per binary. Binaries with different checkpoint formats are fine: each
# uses its own checkpoint.
set -euo pipefail
preset=seed-3d
steps=4000
reps=3
bins=()
while (($#)); do
  case "$1" in
    --preset) preset="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) bins+=("$1"); shift ;;
  esac
done
if ((${#bins[@]} == 0)); then
  echo "usage: bash bench/dem_step.sh [--preset P] [--steps N] [--reps R] BIN [BIN ...]" >&2
  exit 2
fi
work="$(mktemp -d /tmp/dem_step.XXXXXX)"
trap 'rm -rf "$work"' EXIT
common=(--preset "$preset" --threads 1 --no-analysis --compaction-tol-imb 0.02 --status-every 1000)
warm=2000
for k in "${!bins[@]}"; do
  "${bins[$k]}" "${common[@]}" -o "$work/ck$k" --max-loading-steps "$warm" > "$work/warm$k.log" 2>&1 ||
    { echo "warm-up of ${bins[$k]} failed:"; cat "$work/warm$k.log"; exit 1; }
done
declare -A all
for ((r = 1; r <= reps; ++r)); do
  for k in "${!bins[@]}"; do
    rm -rf "$work/run$k"
    cp -r "$work/ck$k" "$work/run$k"
    line=$("${bins[$k]}" "${common[@]}" -o "$work/run$k" --resume \
      --max-loading-steps $((warm + steps)) 2>&1 | grep "loading:" || true)
    ns=$(sed -n 's/.* = \([0-9.]*\) ns\/particle-step wall (\([0-9.]*\) CPU.*/\2/p' <<<"$line")
    [[ -n "$ns" ]] || { echo "no timing line from ${bins[$k]}"; exit 1; }
    echo "rep $r  ${bins[$k]}  $ns ns/particle-step (CPU)"
    all[$k]+="$ns "
  done
done
echo "median over $reps repetitions of $steps loading steps ($preset, 1 thread):"
for k in "${!bins[@]}"; do
  med=$(tr ' ' '\n' <<<"${all[$k]}" | grep . | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  echo "  ${bins[$k]}: $med ns/particle-step"
done
