#!/usr/bin/env bash
# Instructions per tick (gate + update) of each bench variant, two commits side by side, counted by callgrind:
# repeatable on a noisy, shared machine where the bench's nanoseconds are not. Each commit's tank library is
# built as run.sh builds it; tick_driver.cpp (this directory, the working tree's) runs N1 and N2 ticks and
# the difference of the two totals over N2 − N1 is one tick's count, without the setup.
#   docs/results/tank-bench/callgrind.sh BEFORE AFTER        e.g. callgrind.sh c1ab9f8 HEAD
# Needs valgrind. Leaves nothing outside a temporary directory.
set -euo pipefail
before=${1:?before commit} after=${2:?after commit}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
build() {  # commit → $work/<commit>/tick_driver
  local commit=$1 dir=$work/$1 flags=""
  mkdir -p "$dir"
  git -C "$root" archive "$commit" src/tank cmake/EtankInstall.cmake | tar -x -C "$dir"
  if grep -q -- -fno-semantic-interposition "$dir/cmake/EtankInstall.cmake"; then
    flags=-fno-semantic-interposition
  fi
  g++ -O3 -DNDEBUG -fPIC -std=c++20 $flags -shared -Wl,-soname,libetank_tank.so.0.2 -I"$dir/src" \
      $(find "$dir/src/tank" -name '*.cpp') -o "$dir/libetank_tank.so.0.2"
  ln -sf libetank_tank.so.0.2 "$dir/libetank_tank.so"
  g++ -O3 -DNDEBUG -std=c++20 -I"$dir/src" "$here/tick_driver.cpp" -L"$dir" -letank_tank -Wl,-rpath,"$dir" \
      -o "$dir/tick_driver"
}
instructions() {  # driver variant ticks → total Ir
  valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$1" "$2" "$3" >/dev/null 2>&1
  callgrind_annotate "$work/cg.out" 2>/dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'
}
build "$before"
build "$after"
n1=10000 n2=110000
printf '%-20s %12s %12s\n' variant "$before" "$after"
for variant in gate_update_1 gate_update_7 hard linear cosine power refill two_ports two_ports_no_limit; do
  line=$(printf '%-20s' "$variant")
  for commit in "$before" "$after"; do
    a=$(instructions "$work/$commit/tick_driver" "$variant" $n1)
    b=$(instructions "$work/$commit/tick_driver" "$variant" $n2)
    line+=$(awk -v a="$a" -v b="$b" -v n=$((n2 - n1)) 'BEGIN { printf " %12.1f", (b - a) / n }')
  done
  echo "$line"
done
