#!/usr/bin/env bash
# The batched-kernel benchmark (bench/bench_batch.cpp) and its ratios, from one run: batched
# decompose / streaming pass (same bytes in and out) on 1 and 2 threads, on every vector path
# the CPU has (generic, avx2, avx512: rollkin::SimdPath), and float / double throughput. Both the wall-clock time and the process CPU time (all threads) are reported:
# on a loaded shared machine the CPU time is the steadier of the two.
#
# usage: bench/run_batch.sh [extra Google Benchmark flags]
# env:   BUILD_DIR (default <repo>/build-bench-batch), CXX (default g++), REPS (default 5)
# Build: -std=c++17 -O3 -DNDEBUG -fopenmp, no -march (generic x86-64, as Debian's LAMMPS).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build-bench-batch}"
cxx="${CXX:-g++}"
mkdir -p "$build"
exe="$build/rollkin_bench_batch"
echo "# building $exe" >&2
"$cxx" -std=c++17 -O3 -DNDEBUG -fopenmp -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion \
  -Wshadow -Werror -I"$root/include" -isystem /usr/include/eigen3 "$root/bench/bench_batch.cpp" \
  -o "$exe" -lbenchmark -pthread
json="$build/bench_batch.json"
"$exe" --benchmark_repetitions="${REPS:-5}" --benchmark_report_aggregates_only=true \
  --benchmark_format=json --benchmark_out="$json" --benchmark_out_format=json "$@" >/dev/null
python3 - "$json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
med = {b["run_name"]: b for b in d["benchmarks"] if b.get("aggregate_name") == "median"}
def t(name, key):
    return med[name][key]
paths = [p for p in ("generic", "avx2", "avx512") if f"BM_batch_decompose<double>/{p}/1/process_time/real_time" in med]
print("| measure | path | threads | wall ratio | CPU ratio |")
print("|---|---|---:|---:|---:|")
for th in (1, 2):
    for p in paths:
        for s in ("double", "float"):
            b, st = f"BM_batch_decompose<{s}>/{p}/{th}/process_time/real_time", f"BM_stream<{s}>/{th}/process_time/real_time"
            print(f"| batched decompose / streaming pass, {s} | {p} | {th} | {t(b,'real_time')/t(st,'real_time'):.2f} | {t(b,'cpu_time')/t(st,'cpu_time'):.2f} |")
        bd, bf = f"BM_batch_decompose<double>/{p}/{th}/process_time/real_time", f"BM_batch_decompose<float>/{p}/{th}/process_time/real_time"
        print(f"| float / double throughput (batched decompose) | {p} | {th} | {t(bd,'real_time')/t(bf,'real_time'):.2f} | {t(bd,'cpu_time')/t(bf,'cpu_time'):.2f} |")
print()
print("| benchmark (median) | wall ms | CPU ms (all threads) | wall ns/contact |")
print("|---|---:|---:|---:|")
for n, b in med.items():
    print(f"| {n} | {b['real_time']:.1f} | {b['cpu_time']:.1f} | {b['ns_per_contact']*1e9 if b['ns_per_contact']<1 else b['ns_per_contact']:.1f} |")
c = d["context"]
print(f"(host {c.get('host_name')}, {c.get('num_cpus')} CPUs at {c.get('mhz_per_cpu')} MHz, load {c.get('load_avg')}, "
      f"openmp {c.get('openmp')}, {c.get('contacts')} contacts)")
PY
