#!/bin/sh
# moorstep.sh BUILD -- the speed case of moorstep: the MSS tanker at the
# shipped berth (4 lines, 2 fenders), 15 wave components with second-order
# loads, 2200 s at 0.1 s with the full 6 x 6 convolution over 100 s of
# memory (targets: under 0.3 s; with --radiation state-space under 0.03 s).
# Prints the best of RUNS (default 5) wall times, the convolution's
# multiply-adds per step (36 x the kernel samples) and the run's cost per
# multiply-add (the ratio to the plain cost estimate).
set -eu
build=${1:-build}
here=$(cd "$(dirname "$0")/.." && pwd)
runs=${RUNS:-5}
B=$build/tools
tmp=$(mktemp -d "${TMPDIR:-/tmp}/moorbench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
"$B/wamit2db" -q "$here/tests/data/wamit/mss-tanker/tanker" |
    "$B/irf" -q --dt 0.1 --tmax 100 --state-space 0.03 |
    "$B/spec-bin" -q --spectrum jonswap --hs 2.6 --tp 10 --bins 15 --range 0.425:1.125 \
        --heading 180 --seed 1 - | "$B/qtf-newman" -q >"$tmp/in.hdb"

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

berth=$here/share/berth/tanker-berth.yaml
"$B/moorstep" -q --berth "$berth" "$tmp/in.hdb" >"$tmp/out.hdb"
nk=$("$B/hdb" ls "$tmp/in.hdb" | awk '$1 == "irf/time" { gsub(/[][]/, "", $3); print $3 }')
tl=$(best "$B/moorstep" -q --berth "$berth" "$tmp/in.hdb")
tk=$(best "$B/moorstep" -q --berth "$berth" --radiation K "$tmp/in.hdb")
ts=$(best "$B/moorstep" -q --berth "$berth" --radiation state-space "$tmp/in.hdb")
tc=$(best cat "$tmp/in.hdb")
awk -v nk="$nk" -v tl="$tl" -v tk="$tk" -v ts="$ts" -v tc="$tc" 'BEGIN {
    steps = 22000; mac = 36 * (nk - 1)
    printf "moorstep, 2200 s at 0.1 s (%d steps), kernel %d samples (100 s), 4 lines, 2 fenders, 15 components, second order\n", steps, nk
    printf "  convolution: %d multiply-adds per step, %.3g in all\n", mac, mac * steps
    printf "  L form       %.4f s  (target 0.3 s)  %.3f ns per multiply-add of the convolution\n", tl, 1e9 * tl / (mac * steps)
    printf "  K form       %.4f s                  %.3f ns per multiply-add\n", tk, 1e9 * tk / (mac * steps)
    printf "  state space  %.4f s  (target 0.03 s)\n", ts
    printf "  cat of the input %.4f s\n", tc
}'
