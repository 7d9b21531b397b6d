#!/bin/sh
# study.sh MAKE MAKEFILE BIN OUT -- the validation Makefile end to end: the
# products exist, are whole databases, and the summary says what the study is.
set -eu
make=$1 makefile=$2 bin=$3 out=$4
fail() { echo "study.sh: $*" >&2; exit 1; }
rm -rf "$out"
umask 022
"$make" --no-print-directory -f "$makefile" OUT="$out" BIN="$bin" > "$out.log" 2>&1 ||
    { cat "$out.log"; fail "make failed"; }
for f in tanker.hdb tanker-irf.hdb; do
    "$bin/hdb" check "$out/$f" > /dev/null || fail "$f is not a whole database"
done
grep -q '^depth *22.68 m' "$out/summary.txt" || fail "summary: no depth 22.68 m"
grep -q '^headings *3: 90 135 180 deg' "$out/summary.txt" || fail "summary: headings"
grep -q 'estimated by the Ogilvie relation' "$out/summary.txt" || fail "summary: no Ogilvie A(inf)"
# written through a temporary file, yet with the mode the umask gives
[ "$(stat -c %a "$out/tanker.hdb")" = 644 ] || fail "tanker.hdb has mode $(stat -c %a "$out/tanker.hdb")"
ls "$out" | grep -q '\.tmp' && fail "a temporary file was left behind"
# -o onto a pipe (or a device such as /dev/null) writes into it; renaming a
# temporary file over it would replace it with a regular file
fifo="$out/fifo"
mkfifo "$fifo"
"$bin/hdb" ls "$fifo" > "$out/fifo.ls" &
"$bin/hdb" rm -o "$fifo" -i "$out/tanker.hdb" hydro/stiffness || fail "hdb rm -o FIFO failed"
wait
[ -p "$fifo" ] || fail "-o FIFO replaced the FIFO"
grep -q '^hydro/omega' "$out/fifo.ls" || fail "nothing came through the FIFO"
rm -f "$fifo"
# the HAMS limits were dropped, and irf's estimate took their place
"$bin/hdb" ls "$out/tanker.hdb" | grep -q added_mass_inf && fail "HAMS A(inf) not dropped"
"$bin/hdb" ls -l "$out/tanker-irf.hdb" | grep -q 'method: ogilvie' || fail "no Ogilvie A(inf)"
# three tools wrote it, in order
[ "$("$bin/hdb" history "$out/tanker-irf.hdb" | awk '{print $3}' | tr '\n' ' ')" = "wamit2db hdb irf " ] ||
    fail "history: $("$bin/hdb" history "$out/tanker-irf.hdb")"
# a second make has nothing to redo
"$make" --no-print-directory -f "$makefile" OUT="$out" BIN="$bin" -q "$out/summary.txt" ||
    fail "make would redo an up-to-date product"
echo "study.sh: ok"
