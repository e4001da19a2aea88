#!/usr/bin/env bash
# The batched-kernel benchmark (bench/bench_batch.cpp) and its ratios, from one run: batched
# decompose / streaming pass (same bytes in and out) on 1 and 2 threads, on every vector path
# the CPU has (generic, avx2, avx512: rollkin::SimdPath), and float / double throughput. Both the
# wall-clock time and the process CPU time (all threads) are reported: on a loaded shared machine
# the CPU time is the steadier of the two.
#
# With BASELINE=<git revision>, that revision's benchmark is built too and the two binaries run
# in interleaved rounds (REPS rounds, one repetition of each benchmark per round, so that both
# see the same load); the tables then give the medians of both, side by side.
#
# usage: bench/run_batch.sh [extra Google Benchmark flags]
# env:   BUILD_DIR (default <repo>/build-bench-batch), CXX (default g++), REPS (default 5),
#        BASELINE (a git revision; unset: this tree alone), NO_BUILD=1 (run the binaries an
#        earlier run built in BUILD_DIR, e.g. to time them at another priority than the build)
# Build: -std=c++17 -O3 -DNDEBUG -fopenmp, no -march (generic x86-64, as Debian's LAMMPS).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build-bench-batch}"
cxx="${CXX:-g++}"
reps="${REPS:-5}"
mkdir -p "$build"
compile() {  # compile <source tree> <exe>
  if [[ -n "${NO_BUILD:-}" ]]; then
    [[ -x "$2" ]] || { echo "run_batch.sh: NO_BUILD: $2 is missing" >&2; exit 1; }
    return
  fi
  echo "# building $2" >&2
  "$cxx" -std=c++17 -O3 -DNDEBUG -fopenmp -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion \
    -Wshadow -Werror -I"$1/include" -isystem /usr/include/eigen3 "$1/bench/bench_batch.cpp" \
    -o "$2" -lbenchmark -pthread
}
compile "$root" "$build/rollkin_bench_batch"
names=(current)
exes=("$build/rollkin_bench_batch")
if [[ -n "${BASELINE:-}" ]]; then
  src="$build/baseline-src"
  if [[ -z "${NO_BUILD:-}" ]]; then
    rm -rf "$src" && mkdir -p "$src"
    git -C "$root" archive "$BASELINE" include bench | tar -x -C "$src"
  fi
  compile "$src" "$build/rollkin_bench_batch_baseline"
  names+=(baseline)
  exes+=("$build/rollkin_bench_batch_baseline")
fi
rm -f "$build"/bench_batch.*.json
if [[ ${#exes[@]} -eq 1 ]]; then
  "${exes[0]}" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
    --benchmark_format=json --benchmark_out="$build/bench_batch.current.1.json" --benchmark_out_format=json "$@" >/dev/null
else
  for r in $(seq "$reps"); do
    for i in "${!exes[@]}"; do
      "${exes[$i]}" --benchmark_min_time=0.3 --benchmark_format=json \
        --benchmark_out="$build/bench_batch.${names[$i]}.$r.json" --benchmark_out_format=json "$@" >/dev/null
    done
  done
fi
python3 - "$build" "${names[@]}" <<'PY'
import glob, json, statistics, sys
build, names = sys.argv[1], sys.argv[2:]
med, context = {}, None
for n in names:
    runs = {}
    for f in sorted(glob.glob(f"{build}/bench_batch.{n}.*.json")):
        d = json.load(open(f))
        context = d["context"]
        for b in d["benchmarks"]:
            if b.get("aggregate_name", "median") != "median":
                continue
            runs.setdefault(b["run_name"], []).append(b)
    med[n] = {k: {key: statistics.median(x[key] for x in v) for key in ("real_time", "cpu_time")}
              for k, v in runs.items()}
def t(n, name, key):
    return med[n][name][key]
cur = med[names[0]]
paths = [p for p in ("generic", "avx2", "avx512") if f"BM_batch_decompose<double>/{p}/1/process_time/real_time" in cur]
head = " | ".join(f"{n} wall | {n} CPU" for n in names)
print(f"| measure | path | threads | {head} |")
print("|---|---|---:|" + "---:|---:|" * len(names))
for th in (1, 2):
    for p in paths:
        for s in ("double", "float"):
            b, st = f"BM_batch_decompose<{s}>/{p}/{th}/process_time/real_time", f"BM_stream<{s}>/{th}/process_time/real_time"
            if b not in cur or st not in cur:
                continue
            cells = " | ".join(f"{t(n,b,'real_time')/t(n,st,'real_time'):.2f} | {t(n,b,'cpu_time')/t(n,st,'cpu_time'):.2f}" for n in names)
            print(f"| batched decompose / streaming pass, {s} | {p} | {th} | {cells} |")
        bd, bf = f"BM_batch_decompose<double>/{p}/{th}/process_time/real_time", f"BM_batch_decompose<float>/{p}/{th}/process_time/real_time"
        if bd not in cur or bf not in cur:
            continue
        cells = " | ".join(f"{t(n,bd,'real_time')/t(n,bf,'real_time'):.2f} | {t(n,bd,'cpu_time')/t(n,bf,'cpu_time'):.2f}" for n in names)
        print(f"| float / double throughput (batched decompose) | {p} | {th} | {cells} |")
print()
head = " | ".join(f"{n} wall ms | {n} CPU ms (all threads)" for n in names)
print(f"| benchmark (median) | {head} |")
print("|---|" + "---:|---:|" * len(names))
for k in cur:
    print(f"| {k} | " + " | ".join(f"{med[n][k]['real_time']:.1f} | {med[n][k]['cpu_time']:.1f}" for n in names) + " |")
c = context
print(f"(host {c.get('host_name')}, {c.get('num_cpus')} CPUs at {c.get('mhz_per_cpu')} MHz, load {c.get('load_avg')}, "
      f"openmp {c.get('openmp')}, {c.get('contacts')} contacts)")
PY
