#!/bin/sh
# spec-fft.sh -- time of spec-fft on 22,000 samples x 20 channels (3 h at
# 0.5 s: ts/motion [nt][6], ts/line_tension [nt][14]) with the defaults
# (Bartlett, 2048-point segments, half overlap: 20 segments per channel),
# next to the floor: the same stream passed through (hdbcopy --copy).
# Whole processes: the mean of RUNS runs (default 20) in a row, best of 5
# such batches.  Target: under
# 20 ms.
#
#   sh bench/spec-fft.sh [BUILD_DIR]
# The input is made by bench/spec-fft-input.c, compiled here with cc
# against the build's libhk_hdb.a (NT overrides the 22,000 samples).
set -eu

build=${1:-build}
runs=${RUNS:-20}
root=$(cd "$(dirname "$0")/.." && pwd)
for f in tools/spec-fft lib/libhk_hdb.a; do
    if [ ! -e "$build/$f" ]; then
        echo "spec-fft.sh: $build/$f not built (cmake --build $build)" >&2
        exit 1
    fi
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/spec-fft-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
${CC:-cc} -std=c17 -O2 -I"$root/lib/hdb" "$root/bench/spec-fft-input.c" \
    "$build/lib/libhk_hdb.a" $(pkg-config --libs libxxhash) -lm -o "$tmp/spec-fft-input"
"$tmp/spec-fft-input" ${NT:-22000} >"$tmp/in.hdb"
bytes=$(wc -c <"$tmp/in.hdb")

now() { date +%s%N; }
# Mean time of one run over a batch of RUNS back-to-back runs (so the cost
# of reading the clock, itself a process, is spread over the batch); the
# best of 5 batches.
best() {
    b=
    k=0
    while [ "$k" -lt 5 ]; do
        t0=$(now)
        i=0
        while [ "$i" -lt "$runs" ]; do
            "$@" <"$tmp/in.hdb" >/dev/null
            i=$((i + 1))
        done
        t1=$(now)
        t=$(((t1 - t0) / runs))
        if [ -z "$b" ] || [ "$t" -lt "$b" ]; then b=$t; fi
        k=$((k + 1))
    done
    echo "$b"
}

t_fft=$(best "$build/tools/spec-fft")
if [ -x "$build/bench/hdbcopy" ]; then
    t_copy=$(best "$build/bench/hdbcopy" --copy)
    floor="hdbcopy --copy (floor)"
else
    t_copy=$(best cat)
    floor="cat (floor)"
fi
awk -v f="$t_fft" -v c="$t_copy" -v n="$bytes" -v r="$runs" -v fl="$floor" 'BEGIN {
    printf "input: %.2f MB, %s samples x 20 channels, mean of %d runs, best of 5 batches\n", n / 1e6, ENVIRON["NT"] ? ENVIRON["NT"] : 22000, r
    printf "%-24s %8.2f ms\n", "spec-fft", f / 1e6
    printf "%-24s %8.2f ms\n", fl, c / 1e6
    printf "ratio %.1f; target: spec-fft under 20 ms: %s\n", f / c, f < 20e6 ? "met" : "NOT met"
}'
