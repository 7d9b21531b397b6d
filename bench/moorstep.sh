#!/bin/sh
# moorstep.sh BUILD -- the speed case of moorstep: the MSS tanker at the
# shipped berth (4 lines, 2 fenders), 15 wave components with second-order
# loads, 2200 s at 0.1 s with the full 6 x 6 convolution over 100 s of
# memory (targets: under 0.3 s; with --radiation state-space under 0.03 s).
# Prints, per radiation form, the best of RUNS (default 5) wall times of the
# whole tool (moorstep-parts --run: fork, exec and wait, with the child's
# CPU time; a shell's date(1) around the command would add the start of
# date itself, some milliseconds here) and of the time stepping alone
# (bench/moorstep-parts: moor_run without the reading, equilibrium, records
# and writing; with its CPU time, the check on a loaded machine), their
# ratios to the targets, and the plain cost estimate: the convolution's
# multiply-adds per step (36 x the kernel samples; for the state space 10
# per state per step, ssadvance.c) and the run's time per multiply-add.
set -eu
build=${1:-build}
here=$(cd "$(dirname "$0")/.." && pwd)
runs=${RUNS:-5}
B=$build/tools
P=$build/bench/moorstep-parts
tmp=$(mktemp -d "${TMPDIR:-/tmp}/moorbench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
"$B/wamit2db" -q "$here/tests/data/wamit/mss-tanker/tanker" |
    "$B/irf" -q --dt 0.1 --tmax 100 --state-space 0.03 |
    "$B/spec-bin" -q --spectrum jonswap --hs 2.6 --tp 10 --bins 15 --range 0.425:1.125 \
        --heading 180 --seed 1 - | "$B/qtf-newman" -q >"$tmp/in.hdb"

whole() {   # whole FORM wall|cpu: the best time of the tool, in seconds (one run per form)
    [ -f "$tmp/whole.$1" ] ||
        "$P" --run "$runs" "$B/moorstep" -q --berth "$berth" --radiation "$1" "$tmp/in.hdb" \
            >"$tmp/whole.$1"
    awk -v n="$2" '$1 == n { print $2 }' "$tmp/whole.$1"
}

best() {   # best RUNS wall time of the command, in seconds
    "$P" --run "$runs" "$@" | awk '$1 == "wall" { print $2 }'
}

part() {   # part NAME FORM: a line of moorstep-parts (one run of it per form)
    [ -f "$tmp/parts.$2" ] || "$P" "$berth" "$tmp/in.hdb" "$2" "$runs" >"$tmp/parts.$2"
    awk -v n="$1" '$1 == n { print $2 }' "$tmp/parts.$2"
}

berth=$here/share/berth/tanker-berth.yaml
"$B/moorstep" -q --berth "$berth" "$tmp/in.hdb" >"$tmp/out.hdb"
nk=$("$B/hdb" ls "$tmp/in.hdb" | awk '$1 == "irf/time" { gsub(/[][]/, "", $3); print $3 }')
nss=$("$B/hdb" cat "$tmp/in.hdb" irf/ss_order | awk '{ for (i = 1; i <= NF; i++) s += $i } END { print s }')
tl=$(whole L wall)
ul=$(whole L cpu)
tk=$(whole K wall)
ts=$(whole state-space wall)
us=$(whole state-space cpu)
sl=$(part stepping L)
cl=$(part stepping_cpu L)
ss=$(part stepping state-space)
cs=$(part stepping_cpu state-space)
tc=$(best cat "$tmp/in.hdb")
tt=$(best true)
awk -v nk="$nk" -v nss="$nss" -v tl="$tl" -v tk="$tk" -v ts="$ts" -v sl="$sl" -v cl="$cl" \
    -v ss="$ss" -v cs="$cs" -v tc="$tc" -v tt="$tt" -v ul="$ul" -v us="$us" 'BEGIN {
    steps = 22000; mac = 36 * (nk - 1); mss = 10 * nss
    printf "moorstep, 2200 s at 0.1 s (%d steps), kernel %d samples (100 s), 4 lines, 2 fenders, 15 components, second order\n", steps, nk
    printf "  convolution: %d multiply-adds per step, %.3g in all; state space: %d states, %d multiply-adds per step\n", mac, mac * steps, nss, mss
    printf "                 whole tool (CPU)             stepping alone (CPU)     target  tool/target  stepping/target\n"
    printf "  L form       %8.4f s (%.4f s)   %8.4f s (%.4f s)       0.3 s   %6.2f       %6.2f\n", tl, ul, sl, cl, tl / 0.3, sl / 0.3
    printf "  K form       %8.4f s\n", tk
    printf "  state space  %8.4f s (%.4f s)   %8.4f s (%.4f s)       0.03 s  %6.2f       %6.2f\n", ts, us, ss, cs, ts / 0.03, ss / 0.03
    printf "  plain cost estimate: L stepping %.3f ns per multiply-add of the convolution (whole tool %.3f ns);\n", 1e9 * sl / (mac * steps), 1e9 * tl / (mac * steps)
    printf "                       state-space stepping %.3f ns per multiply-add of its step\n", 1e9 * ss / (mss * steps)
    printf "  cat of the input %.4f s, true(1) %.4f s (starting a process)\n", tc, tt
}'
