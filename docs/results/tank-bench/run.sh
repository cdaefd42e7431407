#!/usr/bin/env bash
# The tank's gate + update per variant (bench/tank_bench.cpp), two commits side by side: each commit's tank
# library built as the release build builds it (shared, -O3 -DNDEBUG -fPIC, plus the flags that commit's
# cmake/EtankInstall.cmake gives a library) with that commit's bench linked to it, then the two run
# alternately, so that a shared, noisy machine's drift falls on both.
#   docs/results/tank-bench/run.sh BEFORE AFTER [ROUNDS]      e.g. run.sh 9c497ab HEAD 5
# Prints one line per run and variant: commit, round, benchmark, median CPU ns of 5 repetitions.
# Needs the packages scripts/setup installs (g++, libbenchmark-dev). Leaves nothing outside a temporary
# directory.
set -euo pipefail
before=${1:?before commit} after=${2:?after commit} rounds=${3:-5}
root=$(cd "$(dirname "$0")/../../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build() {  # commit → $work/<commit>/tank_bench
  local commit=$1 dir=$work/$1 flags=""
  mkdir -p "$dir"
  git -C "$root" archive "$commit" src/tank bench/tank_bench.cpp cmake/EtankInstall.cmake | tar -x -C "$dir"
  if grep -q -- -fno-semantic-interposition "$dir/cmake/EtankInstall.cmake"; then
    flags=-fno-semantic-interposition
  fi
  g++ -O3 -DNDEBUG -fPIC -std=c++20 $flags -shared -Wl,-soname,libetank_tank.so.0.2 -I"$dir/src" \
      $(find "$dir/src/tank" -name '*.cpp') -o "$dir/libetank_tank.so.0.2"
  ln -sf libetank_tank.so.0.2 "$dir/libetank_tank.so"
  g++ -O3 -DNDEBUG -std=c++20 -I"$dir/src" "$dir/bench/tank_bench.cpp" -L"$dir" -letank_tank \
      -Wl,-rpath,"$dir" -lbenchmark -lbenchmark_main -lpthread -o "$dir/tank_bench"
}
build "$before"
build "$after"
for round in $(seq 1 "$rounds"); do
  for commit in "$before" "$after"; do
    "$work/$commit/tank_bench" --benchmark_filter='Variant|GateUpdate' --benchmark_repetitions=5 \
        --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
      awk -F, -v c="$commit" -v r="$round" '$1 ~ /_median"$/ { gsub(/"|_median/, "", $1); print c, r, $1, $4 }'
  done
done
