#!/usr/bin/env bash
# Compile cost of rollkin (header-only: paid in every TU that includes it). Compiles, 3 times
# each, a TU that includes only <Eigen/Core> and TUs that include <rollkin/rollkin.hpp> (alone,
# with decompose<double, 3> on a general Contact instantiated, and with decompose on a
# SphereContact), the general decompose TU again with the opt-in instantiations declared extern
# (-DROLLKIN_EXTERN_TEMPLATES: what a TU linked with rollkin::instantiations compiles), the same
# TU through the lean include <rollkin/general.hpp> instead of the umbrella, and the
# one TU that compiles those instantiations (<rollkin/instantiate.hpp>, once per program), and
# prints the smallest CPU time (user + sys) and the largest peak memory (/usr/bin/time -v
# "Maximum resident set size") of each, per optimisation level.
#
# usage: bench/compile_cost.sh [OPT ...]     default: -O0 -O2
# env:   CXX (default g++), EIGEN_INCLUDE (default /usr/include/eigen3), SKIP_INSTANTIATIONS=1
#        leaves out the instantiations' TU (a minute per compilation)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cxx="${CXX:-g++}"
eigen="${EIGEN_INCLUDE:-/usr/include/eigen3}"
opts=("$@")
[[ ${#opts[@]} -gt 0 ]] || opts=(-O0 -O2)
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
cat >"$dir/eigen_only.cpp" <<'CPP'
#include <Eigen/Core>
double dot3(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.dot(b); }
CPP
cat >"$dir/rollkin_include.cpp" <<'CPP'
#include <rollkin/rollkin.hpp>
double dot3(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.dot(b); }
CPP
cat >"$dir/rollkin_decompose.cpp" <<'CPP'
#include <rollkin/rollkin.hpp>
rollkin::Checked<rollkin::Modes<double, 3>> run(const rollkin::Contact<double, 3>& c,
                                                const rollkin::PairMotion<double, 3>& m) {
  return rollkin::decompose(c, m);
}
CPP
cat >"$dir/rollkin_spheres_decompose.cpp" <<'CPP'
#include <rollkin/rollkin.hpp>
rollkin::Checked<rollkin::Modes<double, 3>> run(const rollkin::SphereContact<double, 3>& c,
                                                const rollkin::PairMotion<double, 3>& m) {
  return rollkin::decompose(c, m);
}
CPP
cp "$dir/rollkin_decompose.cpp" "$dir/rollkin_decompose_extern.cpp"
sed 's|rollkin/rollkin.hpp|rollkin/general.hpp|' "$dir/rollkin_decompose.cpp" >"$dir/general_decompose_extern.cpp"
echo '#include <rollkin/instantiate.hpp>' >"$dir/rollkin_instantiations.cpp"
declare -A extra=([rollkin_decompose_extern]=-DROLLKIN_EXTERN_TEMPLATES
                  [general_decompose_extern]=-DROLLKIN_EXTERN_TEMPLATES)
tus=(eigen_only rollkin_include rollkin_decompose rollkin_spheres_decompose rollkin_decompose_extern
     general_decompose_extern)
[[ -n ${SKIP_INSTANTIATIONS:-} ]] || tus+=(rollkin_instantiations)
echo "| TU | flags | CPU s | peak MB | extra CPU s | extra MB |"
echo "|---|---|---:|---:|---:|---:|"
for opt in "${opts[@]}"; do
  base_t="" base_m=""
  for tu in "${tus[@]}"; do
    best="" rss=0
    for _ in 1 2 3; do
      /usr/bin/time -v -o "$dir/time.txt" "$cxx" -std=c++17 $opt ${extra[$tu]:-} -I"$root/include" \
        -isystem "$eigen" -c "$dir/$tu.cpp" -o /dev/null
      u=$(sed -n 's/.*User time (seconds): //p' "$dir/time.txt")
      s=$(sed -n 's/.*System time (seconds): //p' "$dir/time.txt")
      m=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$dir/time.txt")
      c=$(awk -v u="$u" -v s="$s" 'BEGIN { printf "%.2f", u + s }')
      if [[ -z $best ]] || awk -v a="$c" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$c; fi
      ((m > rss)) && rss=$m
    done
    mb=$(awk -v m="$rss" 'BEGIN { printf "%.0f", m / 1024 }')
    [[ -n $base_t ]] || { base_t=$best; base_m=$mb; }
    printf '| %s | %s | %s | %s | %+.2f | %+d |\n' "$tu" "$opt ${extra[$tu]:-}" "$best" "$mb" \
      "$(awk -v a="$best" -v b="$base_t" 'BEGIN { print a - b }')" "$((mb - base_m))"
  done
done
echo "($("$cxx" --version | head -n1); Eigen $(sed -n 's/#define EIGEN_\(WORLD\|MAJOR\|MINOR\)_VERSION //p' "$eigen/Eigen/src/Core/util/Macros.h" | paste -sd.))"
