#!/usr/bin/env bash
# Regenerates what docs/reproduction.md quotes, one study at a time:
#
#   bash docs/reproduce.sh STUDY [--no-run]
#
#   seed-2d        10,816 disks, strain rate 2e-3        (~16 min on one core)
#   seed-3d        4,096 spheres, strain rate 2e-3       (~45 min, measured on a shared machine)
#   seed-2d-rate   the 2D rate check, strain rate 5e-4   (~43 min)
#   seed-3d-rate   the 3D rate check, strain rate 1e-3   (~68 min)
#   fig3           only the combined 2D + 3D Fig. 3, from existing seed-2d and seed-3d runs
#   contact-law    docs/contact-law.md: rolling resistance mu_r = 0, 0.05, 0.1, 0.2 (Type 3) and
#                  0.2 (Type 1), each on the quick preset's 1,200 disks (to 30 % axial strain)
#                  and 500 spheres (to 15 %, at strain rate 0.02): ten runs, ~2-5 min each on
#                  one idle core; `CL_JOBS=N` runs N side by side
#   contact-law-seed  the same study at the seed sizes and protocol (seed-2d and seed-3d presets,
#                  to 59 % strain: ten runs, ~0.5 h (2D) to ~1 h (3D) each on one core); its
#                  summary to docs/results/contact-law-seed/, its figures to
#                  docs/figures/contact-law-seed/, then the numbers check (a dimension none of
#                  whose runs has finished is left out: --no-run on the 2D runs alone works)
#   shapes         docs/shapes-study.md: aspect ratios 1.0 (disks; and the ovals' path at
#                  aspect 1), 1.25, 1.5 (ellipses and four-arc ovals) on the quick preset's
#                  1,200 particles (to 30 % axial strain), spheres and prolate spheroids of
#                  aspect 1.5 on its 500 (to 10 %, at strain rate 0.02) and on the tiny preset's
#                  300 (to 5 %): ten runs (docs/shapes_study.py --cases), ~20 min of CPU on one
#                  core (the 500 spheroids ~6 min of it); `CL_JOBS=N` runs N side by side
#   shapes-seed    the same study at the seed sizes and protocol (seed-2d and seed-3d presets,
#                  to 59 % strain; hours per shaped run); its summary goes to
#                  docs/results/shapes-seed/ (not committed)
#   tiny           a self-check of this script in seconds (writes nothing under docs/)
#
# Each study: builds the example DEM driver (CMake preset `release`, -O3; incremental), runs
# it with one thread into RUNS/STUDY (`--threads 1`; the results do not depend on the thread
# count), runs examples/plot_figures.py on the run, copies the tables, summaries and figures to
# the paths reproduction.md reads (docs/results/, docs/figures/seed/), saying for each file
# whether it is byte-identical to the one it replaces, and finally runs the numbers check
# docs/check_reproduction.py. The combined Fig. 3 (2D and 3D in one plot) needs both seed-2d
# and seed-3d runs in RUNS: it is made after whichever of the two finishes second, or with
# `fig3`. --no-run reuses a finished run in RUNS/STUDY instead of running the driver.
#
# Environment: ROLLKIN_RUNS (default: out/ in the repository, which git ignores), ROLLKIN_DEM
# (a driver binary, used as it is; default build/release/examples/dem, the -O3 `release`
# preset, brought up to date). Needs cmake, ninja, g++, Eigen, CLI11 and Debian's
# /usr/bin/python3 with python3-matplotlib and python3-numpy. The speed comparison with LAMMPS
# in reproduction.md is separate:
# `bash bench/lammps_baseline.sh DEM RUNS/seed-3d/3d` (and RUNS/seed-2d/2d), which needs
# Debian's `lammps` package.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; }
study=""
run=1
for a in "$@"; do
  case "$a" in
    --no-run) run=0 ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "reproduce.sh: unknown option $a" >&2; usage >&2; exit 2 ;;
    *) [[ -z $study ]] || { echo "reproduce.sh: one study at a time" >&2; exit 2; }; study="$a" ;;
  esac
done
[[ -n $study ]] || { usage >&2; exit 2; }

runs="${ROLLKIN_RUNS:-$root/out}"
dem="${ROLLKIN_DEM:-$root/build/release/examples/dem}"
py=/usr/bin/python3
figs=docs/figures/seed
res=docs/results

# study -> driver options, dimension folders, results prefix, whether figures are committed
case "$study" in
  seed-2d)      opts=(--preset seed-2d);                    dims=(2d);    prefix=seed-2d;          withfigs=1 ;;
  seed-3d)      opts=(--preset seed-3d);                    dims=(3d);    prefix=seed-3d;          withfigs=1 ;;
  seed-2d-rate) opts=(--preset seed-2d --strain-rate 5e-4); dims=(2d);    prefix=seed-2d_rate5e-4; withfigs=0 ;;
  seed-3d-rate) opts=(--preset seed-3d --strain-rate 1e-3); dims=(3d);    prefix=seed-3d_rate1e-3; withfigs=0 ;;
  tiny)         opts=(--preset tiny);                       dims=(2d 3d); prefix=tiny;             withfigs=1 ;;
  fig3)         opts=();                                    dims=();      prefix="";               withfigs=0 ;;
  contact-law|contact-law-seed|shapes|shapes-seed) opts=();     dims=();      prefix="";               withfigs=0 ;;
  *) echo "reproduce.sh: unknown study '$study'" >&2; usage >&2; exit 2 ;;
esac

[[ -x $py ]] || { echo "reproduce.sh: needs Debian's /usr/bin/python3 (with python3-matplotlib)" >&2; exit 2; }

started=$SECONDS
say() { printf '%s\n' "$*"; }

# The driver every study runs: ROLLKIN_DEM as it is, or the `release` preset's (-O3) brought up
# to date (configured once; an incremental build, nothing to do if the driver is up to date).
build_driver() {
  if [[ -n ${ROLLKIN_DEM:-} ]]; then
    [[ -x $dem ]] || { echo "reproduce.sh: ROLLKIN_DEM=$dem is not an executable" >&2; exit 2; }
    return
  fi
  [[ -f build/release/CMakeCache.txt ]] || { say "configuring: cmake --preset release"; cmake --preset release >/dev/null; }
  say "building the driver: cmake --build build/release --target rollkin_dem_driver"
  cmake --build build/release --target rollkin_dem_driver -j "${JOBS:-2}" >/dev/null
}

# Runs the driver command "$@" with its output in log $1 (under /usr/bin/time -v where it is,
# which appends the CPU time to the log), in the background; the caller waits. One home for
# the side-by-side studies (CL_JOBS).
pids=()
run_bg() {
  local log="$1"
  shift
  say "running: $*   (log: $log)"
  if [[ -x /usr/bin/time ]]; then /usr/bin/time -v "$@" </dev/null >"$log" 2>&1 &
  else "$@" </dev/null >"$log" 2>&1 & fi
  pids+=($!)
  if ((${#pids[@]} >= ${CL_JOBS:-1})); then
    wait "${pids[0]}" || { echo "a run failed (see its run log)" >&2; exit 1; }
    pids=("${pids[@]:1}")
  fi
}
wait_all() {
  for p in "${pids[@]}"; do wait "$p" || { echo "a run failed (see its run log)" >&2; exit 1; }; done
  pids=()
}

# Copies $1 to $2 and says whether $2 changed.
put() {
  local src="$1" dst="$2" how
  [[ -f $src ]] || { echo "reproduce.sh: missing output $src" >&2; exit 1; }
  mkdir -p "$(dirname "$dst")"
  if [[ ! -f $dst ]]; then how="new"
  elif cmp -s "$src" "$dst"; then how="identical"
  else how="CHANGED"; fi
  cp "$src" "$dst"
  say "  $dst  ($how)"
}

combined_fig3() {
  local d2="$runs/seed-2d/2d" d3="$runs/seed-3d/3d" png="$runs/fig3_stress_volume_2d_3d.png"
  if [[ -f $d2/history.csv && -f $d3/history.csv ]]; then
    say "combined Fig. 3 from $d2 and $d3:"
    "$py" examples/plot_figures.py --fig3 "$png" "$d2" "$d3" >/dev/null
    put "$png" "$figs/fig3_stress_volume_2d_3d.png"
  else
    say "combined Fig. 3: needs both $d2 and $d3 (run seed-2d and seed-3d; then \`bash docs/reproduce.sh fig3\`)"
    return 1
  fi
}

if [[ $study == fig3 ]]; then
  combined_fig3
  exit
fi

# The rolling-resistance study (docs/contact-law.md): one driver run per case, then
# docs/contact_law_study.py (summary.csv and figures) and its numbers check.
if [[ $study == contact-law || $study == contact-law-seed ]]; then
  cases=("mu0 0" "mu0.05 0.05" "mu0.1 0.1" "mu0.2 0.2" "mu0.2-type1 0.2 type1")
  law=(--k-roll 1e5 --gamma-roll 100)
  if [[ $study == contact-law ]]; then  # the committed study: quick sizes, shorter loadings
    sizes=("2d --preset quick --dim 2 --final-strain -0.3"
           "3d --preset quick --dim 3 --final-strain -0.15 --strain-rate 0.02")
    cres="$res/contact-law"; cfig=docs/figures/contact-law
  else
    sizes=("2d --preset seed-2d" "3d --preset seed-3d")
    cres="$res/contact-law-seed"; cfig=docs/figures/contact-law-seed
  fi
  out="$runs/$study"
  if ((run)); then
    build_driver
    [[ ! -e $out ]] || { echo "reproduce.sh: $out exists; remove it, or pass --no-run to reuse its runs" >&2; exit 2; }
    for c in "${cases[@]}"; do
      read -r name mu meas <<<"$c"
      for sz in "${sizes[@]}"; do
        read -r d szopts <<<"$sz"
        mkdir -p "$out/$name"
        # shellcheck disable=SC2206
        run_bg "$out/$name/run-$d.log" "$dem" $szopts "${law[@]}" --mu-roll "$mu" --rolling-measure "${meas:-type3}" --threads 1 -o "$out/$name"
      done
    done
    wait_all
    say "runs finished after $(( (SECONDS - started) / 60 )) min"
  fi
  "$py" docs/contact_law_study.py "$out" --results "$cres" --figures "$cfig" --tables
  say "numbers check: $py docs/check_contact_law.py"
  "$py" docs/check_contact_law.py || say "(the numbers quoted in docs/contact-law.md no longer all match: see above)"
  exit
fi

# The aspect-ratio study (docs/shapes-study.md): one driver run per case of
# docs/shapes_study.py --cases, then docs/shapes_study.py (summary.csv and figures) and its
# numbers check.
if [[ $study == shapes || $study == shapes-seed ]]; then
  if [[ $study == shapes ]]; then sel=(); sres="$res/shapes"  # the committed study
  else sel=(--seed); sres="$res/shapes-seed"; fi
  out="$runs/$study"
  if ((run)); then
    build_driver
    [[ ! -e $out ]] || { echo "reproduce.sh: $out exists; remove it, or pass --no-run to reuse its runs" >&2; exit 2; }
    while read -r name d copts; do
      mkdir -p "$out/$name"
      # shellcheck disable=SC2086
      run_bg "$out/$name/run-$d.log" "$dem" $copts --threads 1 -o "$out/$name"
    done < <("$py" docs/shapes_study.py --cases "${sel[@]}")
    wait_all
    say "runs finished after $(( (SECONDS - started) / 60 )) min"
  fi
  if [[ $study == shapes ]]; then
    "$py" docs/shapes_study.py "$out" --results "$sres" --figures docs/figures/shapes --tables
    say "numbers check: $py docs/check_shapes.py"
    "$py" docs/check_shapes.py || say "(the numbers quoted in docs/shapes-study.md no longer all match: see above)"
  else  # not committed: the summary beside the committed one, the figures in the run folder
    "$py" docs/shapes_study.py "$out" --results "$sres" --figures "$out/figures" --tables --seed
  fi
  exit
fi

if [[ $study == tiny ]]; then
  runs="${ROLLKIN_RUNS:-$(mktemp -d)}"   # a throw-away folder unless ROLLKIN_RUNS is set
  res="$runs/collected/results"
  figs="$runs/collected/figures"
fi
out="$runs/$study"

if ((run)); then
  build_driver
  if [[ -e $out ]]; then
    echo "reproduce.sh: $out exists; remove it, or pass --no-run to reuse that run" >&2
    exit 2
  fi
  mkdir -p "$out"
  cmd=("$dem" "${opts[@]}" --threads 1 -o "$out")
  say "running: ${cmd[*]}   (log: $out/run.log)"
  t0=$SECONDS
  if [[ -x /usr/bin/time ]]; then
    /usr/bin/time -v "${cmd[@]}" >"$out/run.log" 2>&1 || { tail -20 "$out/run.log" >&2; exit 1; }
  else
    "${cmd[@]}" >"$out/run.log" 2>&1 || { tail -20 "$out/run.log" >&2; exit 1; }
  fi
  say "driver finished in $(( (SECONDS - t0) / 60 )) min $(( (SECONDS - t0) % 60 )) s"
else
  for d in "${dims[@]}"; do
    [[ -f $out/$d/table.csv ]] || { echo "reproduce.sh: --no-run, but $out/$d has no finished run" >&2; exit 2; }
  done
fi

say "figures and summaries: $py examples/plot_figures.py $out"
"$py" examples/plot_figures.py "$out" >"$out/plot.log"

say "outputs:"
for d in "${dims[@]}"; do
  p="$prefix"
  if [[ $study == tiny ]]; then p="tiny-$d"; fi
  put "$out/$d/table.csv"            "$res/${p}_table.csv"
  put "$out/$d/states.csv"           "$res/${p}_states.csv"
  put "$out/$d/history_summary.csv"  "$res/${p}_history_summary.csv"
  put "$out/$d/orientation_bins.csv" "$res/${p}_orientation_bins.csv"
  if [[ $d == 2d ]]; then put "$out/$d/fig5_stats.txt" "$res/${p}_fig5_stats.txt"; fi
  if ((withfigs)); then
    put "$out/$d/fig4a_rolling_histogram_peak.png" "$figs/fig4a_rolling_histogram_peak_$d.png"
    put "$out/$d/fig4b_rolling_vs_orientation.png" "$figs/fig4b_rolling_vs_orientation_$d.png"
    if [[ $d == 2d ]]; then put "$out/$d/fig5_rolling_arrows_peak.png" "$figs/fig5_rolling_arrows_peak_$d.png"; fi
  fi
done
if [[ $study == seed-2d || $study == seed-3d ]]; then
  combined_fig3 || true
fi

if [[ $study == tiny ]]; then
  "$py" examples/plot_figures.py --fig3 "$figs/fig3_stress_volume_2d_3d.png" "$out/2d" "$out/3d" >/dev/null
  say "  $figs/fig3_stress_volume_2d_3d.png  (new)"
  say "tiny: every output present (in $runs/collected); nothing under docs/ was touched"
else
  say "numbers check: $py docs/check_reproduction.py"
  "$py" docs/check_reproduction.py || say "(the numbers quoted in docs/reproduction.md no longer all match: see above)"
fi
say "$study: done in $(( (SECONDS - started) / 60 )) min $(( (SECONDS - started) % 60 )) s"
