#!/bin/sh
# spec-bin.sh -- speed of wave binning and of the slow-drift force:
#   spec-bin with 10,000 components (JONSWAP, equal bins, random phases),
#   against `hdb ls` of its output (the floor: start a process, read a stream);
#   one slow-drift force evaluation for 10,000 components, O(n) Newman against
#   the O(n^2) double sum (bench/spec-bin-qtf.c, built as BUILD/bench/spec-bin-qtf against the
#   build's libhk_waves.a).
# Best of RUNS runs (default 5).  Target: spec-bin "instantaneous" (< 0.1 s).
#
#   sh bench/spec-bin.sh [BUILD_DIR]
set -eu
build=${1:-build}
runs=${RUNS:-5}
root=$(cd "$(dirname "$0")/.." && pwd)
for exe in tools/spec-bin tools/hdb lib/waves/libhk_waves.a lib/libhk_hdb.a; do
    if [ ! -e "$build/$exe" ]; then
        echo "spec-bin.sh: $build/$exe not built (cmake --build $build)" >&2
        exit 1
    fi
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/spec-bin-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

now() { date +%s%N; }
best() {
    b=
    i=0
    while [ "$i" -lt "$runs" ]; do
        t0=$(now)
        "$@" > /dev/null 2>&1
        t1=$(now)
        t=$((t1 - t0))
        if [ -z "$b" ] || [ "$t" -lt "$b" ]; then b=$t; fi
        i=$((i + 1))
    done
    echo "$b"
}
ms() { awk -v n="$1" 'BEGIN { printf "%.1f ms", n / 1e6 }'; }

sb="$build/tools/spec-bin --new --spectrum jonswap --hs 2.6 --tp 10 --bins 10000 --range 0.2:2.5 --heading 180 -q"
$sb -o "$tmp/w.hdb"
t_sb=$(best $sb -o "$tmp/w.hdb")
t_ee=$(best $sb --equal-energy -o "$tmp/e.hdb")
t_ls=$(best "$build/tools/hdb" ls "$tmp/w.hdb")
echo "spec-bin, 10,000 components:        $(ms "$t_sb")"
echo "spec-bin --equal-energy, 10,000:    $(ms "$t_ee")"
echo "hdb ls of the output (the floor):   $(ms "$t_ls")"

"$build/bench/spec-bin-qtf" 10000 100
