#!/bin/sh
# hdb-pipe.sh -- throughput of an HDB stream through a pipe, plain and
# through the library, e.g.
#   cat big.hdb | cat > /dev/null                   (the pipe itself)
#   cat big.hdb | hdbcopy --load | cat > /dev/null  (decode + re-encode)
#   cat big.hdb | hdbcopy --copy | cat > /dev/null  (verbatim pass-through)
# Each is timed RUNS times (best kept).  The target is that a pass-through
# keeps at least half of cat's throughput.
#
#   sh bench/hdb-pipe.sh [BUILD_DIR]
# Then the same with 1 MB pipes and with 1 MB stdio buffers (what-ifs, see
# README.md).
# Environment: BENCH_MB (size of the stream, default 1024), BENCH_DIR
# (where to put it, default $TMPDIR or /tmp), RUNS (default 3).
set -eu

build=${1:-build}
mb=${BENCH_MB:-1024}
dir=${BENCH_DIR:-${TMPDIR:-/tmp}}
runs=${RUNS:-3}
for exe in mkbig hdbcopy; do
    if [ ! -x "$build/bench/$exe" ]; then
        echo "hdb-pipe.sh: $build/bench/$exe not built (cmake --build $build)" >&2
        exit 1
    fi
done

big=$(mktemp "$dir/hdb-bench.XXXXXX")
trap 'rm -f "$big"' EXIT INT TERM
"$build/bench/mkbig" "$mb" > "$big"
bytes=$(wc -c < "$big")
# read it once so that every run finds it in the page cache
cat "$big" > /dev/null

now() { date +%s%N; }

# best SECONDS of RUNS runs of the pipeline in "$@" (a shell snippet)
best() {
    b=
    i=0
    while [ "$i" -lt "$runs" ]; do
        t0=$(now)
        sh -c "$1"
        t1=$(now)
        t=$((t1 - t0))
        if [ -z "$b" ] || [ "$t" -lt "$b" ]; then b=$t; fi
        i=$((i + 1))
    done
    echo "$b"
}

report() { # LABEL NANOSECONDS [BASE_NANOSECONDS]
    awk -v l="$1" -v t="$2" -v b="${3:-0}" -v n="$bytes" 'BEGIN {
        s = t / 1e9
        line = sprintf("%-34s %8.3f s %9.1f MB/s", l, s, n / 1e6 / s)
        if (b > 0) line = line sprintf("   %.2f x cat", b / t)
        print line }'
}

printf 'stream: %s MB in %s (f64 records of up to 256 MB and small ones), best of %s runs\n' \
    "$((bytes / 1000000))" "$big" "$runs"
copy=$build/bench/hdbcopy
t_cat=$(best "cat '$big' | cat > /dev/null")
report "cat | cat" "$t_cat"
# what a third stage costs by itself, on a machine with few cores
t_cat3=$(best "cat '$big' | cat | cat > /dev/null")
report "cat | cat | cat" "$t_cat3" "$t_cat"
# the library as the tools use it: hk_cli_init widens the tools' pipes to
# 1 MB, so the library lines do the same
t_load=$(best "cat '$big' | '$copy' --load --pipe 1048576 | cat > /dev/null")
report "cat | hdbcopy --load | cat" "$t_load" "$t_cat"
t_copy=$(best "cat '$big' | '$copy' --copy --pipe 1048576 | cat > /dev/null")
report "cat | hdbcopy --copy | cat" "$t_copy" "$t_cat"
# and a real tool, pass-through of every record
t_tool=$(best "cat '$big' | '$build/tools/hdb' rm -f no/such/record | cat > /dev/null")
report "cat | hdb rm -f (a tool) | cat" "$t_tool" "$t_cat"
# what-ifs: the kernel's default 64 KB pipes, a bigger stdio buffer
t=$(best "cat '$big' | '$copy' --load | cat > /dev/null")
report "  --load, 64 KB pipes" "$t" "$t_cat"
t=$(best "cat '$big' | '$copy' --copy | cat > /dev/null")
report "  --copy, 64 KB pipes" "$t" "$t_cat"
t=$(best "cat '$big' | '$copy' --copy --pipe 1048576 --buffer 1048576 | cat > /dev/null")
report "  --copy, 1 MB stdio buffers" "$t" "$t_cat"
# The verdict compares like with like: the library (or a tool) as the middle
# stage of a three-process pipe against cat as that middle stage.
awk -v c="$t_cat3" -v l="$t_load" -v p="$t_copy" -v t="$t_tool" 'BEGIN {
    printf "as the middle stage, against cat as the middle stage: --load %.2f x, --copy %.2f x, hdb rm %.2f x\n", c / l, c / p, c / t
    ok = (c / l >= 0.5 && c / p >= 0.5 && c / t >= 0.5)
    print (ok ? "target met" : "TARGET MISSED") ": a pass-through stage keeps >= 0.5 x the throughput of a cat stage" }'
