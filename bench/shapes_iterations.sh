#!/usr/bin/env bash
# Newton iterations of the ellipse/ellipsoid contact solver on seeded random contacts, cold and
# warm-started, at aspect ratios 1.25-3 (docs/shapes.md). Counts only; deterministic.
#
#   bash bench/shapes_iterations.sh          (needs g++ and Eigen)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$(mktemp -d /tmp/shapes_iterations.XXXXXX)"
trap 'rm -rf "$work"' EXIT
g++ -std=c++17 -O2 -DNDEBUG -isystem /usr/include/eigen3 -I "$root/include" -I "$root/examples/dem" \
  "$root/bench/shapes_iterations.cpp" -o "$work/iterations"
"$work/iterations"
