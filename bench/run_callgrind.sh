#!/usr/bin/env bash
# Instruction counts per contact of every rollkin kernel, and their ratio to the LAMMPS-style
# baseline kernel, with valgrind --tool=callgrind (deterministic: repeatable on a noisy shared
# machine, unlike timings). See docs/performance.md.
#
# usage: bench/run_callgrind.sh [TYPE:DIM ...]       default: double:3 float:3 double:2 float:2
# env:   BUILD_DIR   where the driver and the callgrind files go (default <repo>/build-bench-callgrind)
#        CXX         compiler (default g++); CXXFLAGS_EXTRA appended to the flags below
#        EIGEN_INCLUDE  Eigen 3.4 include dir (default /usr/include/eigen3)
#        KERNELS     space-separated kernel names to run (default: all; baseline_lammps always runs)
#        REPS        timed passes over the batch per run (default 2; the count is exact anyway)
#        DRIVER      use this prebuilt driver instead of building one
#
# Build: the driver bench/callgrind_driver.cpp + bench/kernel_table.cpp (same seeded
# 4096-contact batch and kernels as the Google Benchmark executable) with -std=c++17 -O3
# -DNDEBUG (no -march), collection switched on only around the timed passes (CALLGRIND_TOGGLE_COLLECT, --collect-atstart=no), so
# Ir/contact = callgrind total / contacts processed, for the kernel alone.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build-bench-callgrind}"
cxx="${CXX:-g++}"
eigen="${EIGEN_INCLUDE:-/usr/include/eigen3}"
reps="${REPS:-2}"
configs=("$@")
[[ ${#configs[@]} -gt 0 ]] || configs=(double:3 float:3 double:2 float:2)

command -v valgrind >/dev/null || { echo "run_callgrind.sh: valgrind not found (apt-get install valgrind)" >&2; exit 1; }
mkdir -p "$build/callgrind"

driver="${DRIVER:-$build/callgrind_driver}"
if [[ -z "${DRIVER:-}" ]]; then
  flags=(-std=c++17 -O3 -DNDEBUG -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Werror)
  echo "# building $driver" >&2
  # shellcheck disable=SC2086
  "$cxx" "${flags[@]}" ${CXXFLAGS_EXTRA:-} -I"$root/include" -isystem "$eigen" \
    "$root/bench/callgrind_driver.cpp" "$root/bench/kernel_table.cpp" -o "$driver" -lbenchmark -pthread
fi
if ! "$driver" --info | grep -q '^callgrind_client_requests=1$'; then
  echo "run_callgrind.sh: driver built without <valgrind/callgrind.h> (install valgrind);" \
       "counts would include start-up" >&2
  exit 1
fi

list="$("$driver" --list)"
selected=()
while read -r k; do
  if [[ -z "${KERNELS:-}" || "$k" == baseline_lammps || " $KERNELS " == *" $k "* ]]; then
    selected+=("$k")
  fi
done < <(awk '!seen[$1]++ { print $1 }' <<<"$list")

tsv="$build/callgrind/callgrind.tsv"
printf 'kernel\ttype\tdim\tIr_per_contact\tratio_to_baseline\n' >"$tsv"
declare -A ir
for cfg in "${configs[@]}"; do
  type="${cfg%%:*}" dim="${cfg##*:}"
  for k in "${selected[@]}"; do
    grep -q "^$k $type $dim\$" <<<"$list" || continue
    out="$build/callgrind/$k.$type.$dim.out"
    stdout="$(valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$out" \
      "$driver" "$k" "$type" "$dim" "$reps" 2>/dev/null)"
    processed="$(sed -n 's/.*contacts_processed=\([0-9]*\).*/\1/p' <<<"$stdout")"
    total="$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$out" | head -n1)"
    [[ -n "$total" ]] || total="$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out" | head -n1)"
    ir["$k|$cfg"]="$(awk -v t="$total" -v n="$processed" 'BEGIN { printf "%.1f", t / n }')"
    base="${ir["baseline_lammps|$cfg"]}"
    ratio="$(awk -v a="${ir["$k|$cfg"]}" -v b="$base" 'BEGIN { printf "%.2f", a / b }')"
    printf '%s\t%s\t%s\t%s\t%s\n' "$k" "$type" "$dim" "${ir["$k|$cfg"]}" "$ratio" >>"$tsv"
    echo "# $k $type ${dim}D: ${ir["$k|$cfg"]} Ir/contact (x$ratio)" >&2
  done
done

# Markdown table: one row per kernel, Ir/contact and ratio to the baseline per configuration.
header="| kernel |"
rule="|---|"
for cfg in "${configs[@]}"; do
  header+=" ${cfg%%:*} ${cfg##*:}D Ir/contact | ratio |"
  rule+="---:|---:|"
done
echo "$header"
echo "$rule"
for k in "${selected[@]}"; do
  row="| $k |"
  for cfg in "${configs[@]}"; do
    v="${ir["$k|$cfg"]:-}"
    if [[ -z "$v" ]]; then
      row+=" – | – |"
    else
      row+=" $v | $(awk -v a="$v" -v b="${ir["baseline_lammps|$cfg"]}" 'BEGIN { printf "%.2f", a / b }') |"
    fi
  done
  echo "$row"
done
echo "(TSV: $tsv; valgrind $(valgrind --version | sed 's/valgrind-//'), $("$cxx" --version | head -n1), REPS=$reps)"
