#!/bin/sh
# irf.sh BUILD -- irf on 500 frequencies x 36 entries x 2000 time steps
# (target: under 0.1 s), with `cat` of the same stream as the baseline.
# Its input comes from bench/irf/mkhydro.c (built as BUILD/bench/irf-mkhydro).
# Environment: RUNS (default 5, the best is kept), NW, M, NT.
set -eu
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
runs=${RUNS:-5}
nw=${NW:-500}
m=${M:-6}
nt=${NT:-2000}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/irfbench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
"$build/bench/irf-mkhydro" "$nw" "$m" >"$tmp/hydro.hdb"
dt=0.01
tmax=$(awk -v n="$nt" -v d="$dt" 'BEGIN { printf "%.6g", (n - 1) * d }')

best() {   # best RUNS wall time of the command, in seconds
    b=""
    i=0
    while [ $i -lt "$runs" ]; do
        s=$(date +%s.%N)
        "$@" >/dev/null 2>&1
        e=$(date +%s.%N)
        b=$(awk -v s="$s" -v e="$e" -v b="$b" 'BEGIN { t = e - s; if (b == "" || t < b) b = t; printf "%.4f", b }')
        i=$((i + 1))
    done
    echo "$b"
}

t_cat=$(best sh -c "cat '$tmp/hydro.hdb' > /dev/null")
t_irf=$(best "$build/tools/irf" -q --dt "$dt" --tmax "$tmax" "$tmp/hydro.hdb" -o "$tmp/out.hdb")
"$build/tools/irf" -q --dt "$dt" --tmax "$tmax" "$tmp/hydro.hdb" -o "$tmp/out.hdb"
echo "irf: $nw frequencies x $((m * m)) entries x $nt time steps: $t_irf s (cat of the input: $t_cat s; target < 0.1 s)"
