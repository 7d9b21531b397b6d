#!/bin/sh
# wamit-import.sh -- time to import the MSS tanker run (about 3.8 MB of WAMIT
# text) next to the floor: a plain strtod loop over the same files.
#   wamit2db tests/data/wamit/mss-tanker/tanker -q > /dev/null
#   strtodloop tests/data/wamit/mss-tanker/tanker.*   (the files it reads)
# Best of RUNS runs (default 5) each, as whole processes.  Target: the
# import under 0.2 s.
#
#   sh bench/wamit-import.sh [BUILD_DIR]
set -eu

build=${1:-build}
runs=${RUNS:-5}
root=$(cd "$(dirname "$0")/.." && pwd)
run=$root/tests/data/wamit/mss-tanker/tanker
for exe in tools/wamit2db bench/strtodloop; do
    if [ ! -x "$build/$exe" ]; then
        echo "wamit-import.sh: $build/$exe not built (cmake --build $build)" >&2
        exit 1
    fi
done
# the files an import reads (wamit.h); the .gdf mesh is not among them
files=
for ext in 1 2 3 4 7 8 9 hst 12d 12s cfg pot frc out; do
    if [ -f "$run.$ext" ]; then files="$files $run.$ext"; fi
done
bytes=$(cat $files | wc -c)

now() { date +%s%N; }
best() {
    b=
    i=0
    while [ "$i" -lt "$runs" ]; do
        t0=$(now)
        "$@" > /dev/null
        t1=$(now)
        t=$((t1 - t0))
        if [ -z "$b" ] || [ "$t" -lt "$b" ]; then b=$t; fi
        i=$((i + 1))
    done
    echo "$b"
}

t_import=$(best "$build/tools/wamit2db" "$run" -q)
# shellcheck disable=SC2086 # the file list is meant to split
t_strtod=$(best "$build/bench/strtodloop" $files)
awk -v i="$t_import" -v s="$t_strtod" -v n="$bytes" -v r="$runs" 'BEGIN {
    printf "input: %.2f MB of WAMIT text (mss-tanker), best of %d runs\n", n / 1e6, r
    printf "%-24s %7.3f s %8.1f MB/s\n", "wamit2db import", i / 1e9, n / 1e6 / (i / 1e9)
    printf "%-24s %7.3f s %8.1f MB/s\n", "strtod loop (floor)", s / 1e9, n / 1e6 / (s / 1e9)
    printf "ratio import / strtod loop: %.2f\n", i / s
    print (i / 1e9 < 0.2 ? "target met" : "TARGET MISSED") ": import under 0.2 s" }'
