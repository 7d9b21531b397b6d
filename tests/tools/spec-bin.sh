#!/bin/bash
# spec-bin.sh -- spec-bin run as a user would.  Environment: SPECBIN, HDB,
# WAMIT2DB, DATA, WORK.  Checks the records, reproducibility by seed, the
# pass-through, the tabulated spectrum, and every kind of bad input.
set -u
mkdir -p "$WORK" && cd "$WORK" || exit 1
rm -f ./*.hdb ./*.err ./*.txt
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
ref=(--spectrum jonswap --hs 2.6 --tp 10 --bins 15 --range 0.425:1.125 --heading 180)

"$SPECBIN" "${ref[@]}" --seed 7 -o a.hdb 2>a.err || fail "reference run: $(cat a.err)"
"$HDB" ls a.hdb > ls.txt
for r in "waves/omega +f64 +\[15\] +rad/s" "waves/amplitude +f64 +\[15\] +m" \
         "waves/phase +f64 +\[15\] +rad" "waves/heading +f64 +\[15\] +deg" \
         "waves/spectrum_omega +f64 +\[201\] +rad/s" "waves/spectrum +f64" "history/0"; do
    grep -Eq "^$r" ls.txt || fail "record missing: $r"
done
grep -q 'the waves repeat every 134.6' a.err || fail "no repetition period: $(cat a.err)"
grep -q 'components 0.38977 m^2 (92.25 % of m0' a.err || fail "no fraction kept: $(cat a.err)"
"$HDB" ls -l a.hdb | grep -q 'seed: 7' || fail "seed attribute"
"$HDB" ls -l a.hdb | grep -q 'm0: 0.4225000000000' || fail "m0 attribute is not Hs^2/16"
# bin centres 0.425 + (i + 1/2) 0.7/15, heading 180
"$HDB" cat a.hdb waves/omega | awk '{ w = 0.425 + (NR - 0.5) * 0.7 / 15; if ((($1 - w) ^ 2) > 1e-28) bad = 1 }
    END { exit bad || NR != 15 }' || fail "bin centres"
"$HDB" cat a.hdb waves/heading | awk '$1 != 180 { bad = 1 } END { exit bad }' || fail "heading"
# sum a^2/2 against the attribute
sum=$("$HDB" cat a.hdb waves/amplitude | awk '{ s += $1 * $1 / 2 } END { printf "%.10f", s }')
[ "$sum" = "0.3897700483" ] || fail "sum a^2/2 = $sum"

# same seed, same bytes; another seed, other phases
SOURCE_DATE_EPOCH=0 "$SPECBIN" -q "${ref[@]}" --seed 7 > b.hdb
SOURCE_DATE_EPOCH=0 "$SPECBIN" -q "${ref[@]}" --seed 7 > c.hdb
cmp -s b.hdb c.hdb || fail "same seed gives different output"
"$SPECBIN" -q "${ref[@]}" --seed 8 > d.hdb
cmp -s <("$HDB" cat a.hdb waves/phase) <("$HDB" cat d.hdb waves/phase) && fail "seed 8 = seed 7"
cmp -s <("$HDB" cat a.hdb waves/amplitude) <("$HDB" cat d.hdb waves/amplitude) ||
    fail "seed changed the amplitudes"
# the first phase is 2 pi times (first xoshiro256** output of seed 7 >> 11) / 2^53,
# computed here with Python's integers
if command -v python3 > /dev/null; then
    want=$(python3 -c '
import math
M = (1 << 64) - 1
x = (7 + 0x9E3779B97F4A7C15) & M
s = []
for _ in range(4):
    z = x
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
    s.append(z ^ (z >> 31)); x = (x + 0x9E3779B97F4A7C15) & M
r = ((((s[1] * 5) & M) << 7 | ((s[1] * 5) & M) >> 57) & M) * 9 & M
print(repr(2 * math.pi * ((r >> 11) * 2.0 ** -53)))')
    got=$("$HDB" cat a.hdb waves/phase | head -1)
    awk -v a="$want" -v b="$got" 'BEGIN { exit !((a - b) ^ 2 < 1e-28) }' ||
        fail "first phase $got, Python says $want"
fi

# jitter, equal energy, spreading, random amplitudes
"$SPECBIN" "${ref[@]}" --jitter -o j.hdb 2>j.err || fail "jitter: $(cat j.err)"
grep -q 'no repetition period' j.err || fail "jitter: repetition reported"
"$HDB" ls -l j.hdb | grep -q 'repetition_period: none' || fail "jitter: attribute"
"$SPECBIN" -q "${ref[@]}" --equal-energy -o e.hdb || fail "equal energy"
"$HDB" cat e.hdb waves/amplitude | sort -u | wc -l | grep -q '^ *1$' || fail "equal energy: amplitudes differ"
"$SPECBIN" -q "${ref[@]}" --spreading 4 --directions 5 -o s.hdb || fail "spreading"
"$HDB" ls s.hdb | grep -Eq 'waves/heading +f64 +\[75\]' || fail "spreading: 15 x 5 components"
"$HDB" cat s.hdb waves/heading | head -5 | tr '\n' ' ' | grep -q '^36 108 180 252 324 $' ||
    fail "spreading: headings $("$HDB" cat s.hdb waves/heading | head -5 | tr '\n' ' ')"
"$SPECBIN" -q "${ref[@]}" --random-amplitude -o r.hdb || fail "random amplitude"
cmp -s <("$HDB" cat a.hdb waves/amplitude) <("$HDB" cat r.hdb waves/amplitude) &&
    fail "random amplitude: amplitudes unchanged"
for s in pm issc; do
    "$SPECBIN" -q --spectrum $s --hs 2 --tp 9 --bins 10 --range 0.3:1.5 -o $s.hdb || fail "$s"
done
"$SPECBIN" -q --spectrum issc --hs 2 --t1 7 --bins 10 --range 0.3:1.5 -o t1.hdb || fail "issc --t1"
"$HDB" ls -l t1.hdb | grep -q 'tp: 9.0700' || fail "issc: Tp from T1 = 0.7718 Tp"

# pass-through: the input's records are copied byte for byte, TMA takes env/depth
"$WAMIT2DB" -q --depth 22.68 "$DATA/wamit/mss-tanker/tanker" > in.hdb
"$SPECBIN" "${ref[@]/jonswap/tma}" in.hdb > p.hdb 2>p.err || fail "tma: $(cat p.err)"
grep -q 'depth 22.68 m' p.err || fail "tma: depth not from env/depth: $(cat p.err)"
n=$(($(wc -c < in.hdb) - 20))   # all but the 20-byte end record
cmp -s <(head -c $n in.hdb) <(head -c $n p.hdb) || fail "pass-through is not byte for byte"
"$HDB" ls p.hdb | grep -q '^history/1 ' || fail "history index after the input's"
"$SPECBIN" "${ref[@]}" p.hdb > p2.hdb 2>p2.err
grep -q 'replaced 6 waves/ records' p2.err || fail "re-run does not replace waves/"
[ "$("$HDB" ls p2.hdb | grep -c '^waves/omega ')" = 1 ] || fail "duplicate waves/omega"

# a tabulated spectrum
printf '# w [rad/s]  S [m^2 s/rad]\n0.3 0\n0.6 1  # peak\n0.9 0\n' > tab.txt
"$SPECBIN" --spectrum tab.txt --bins 6 --range 0.3:0.9 -o tab.hdb 2>tab.err || fail "table"
grep -q 'm0 0.3 m^2' tab.err || fail "table m0: $(cat tab.err)"

bad() {   # bad CODE PATTERN ARGS...
    code=$1 pat=$2
    shift 2
    rm -f bad.hdb
    "$SPECBIN" "$@" -o bad.hdb 2>bad.err
    rc=$?
    [ $rc -eq "$code" ] || fail "$*: exit $rc, expected $code"
    grep -q "^spec-bin: .*$pat" bad.err || fail "$*: message: $(cat bad.err)"
    [ -e bad.hdb ] && fail "$*: output file left behind"
    ls | grep -q 'bad.hdb.tmp' && fail "$*: temporary file left behind"
}
bad 2 "--hs: '0' is not a positive" --spectrum jonswap --hs 0 --tp 10 --bins 5 --range 0.3:1
bad 2 "--hs: '-1' is not a positive" --spectrum jonswap --hs -1 --tp 10 --bins 5 --range 0.3:1
bad 2 "--tp: '0' is not a positive" --spectrum jonswap --hs 1 --tp 0 --bins 5 --range 0.3:1
bad 2 "--range 1:0.3: need 0 <= W1 < W2" --spectrum pm --hs 1 --tp 10 --bins 5 --range 1:0.3
bad 2 "--range 1:1: need" --spectrum pm --hs 1 --tp 10 --bins 5 --range 1:1
bad 2 "--bins: '0' must be between 1" --spectrum pm --hs 1 --tp 10 --bins 0 --range 0.3:1
bad 2 "--bins is required" --spectrum pm --hs 1 --tp 10 --range 0.3:1
bad 2 "--hs is required" --spectrum pm --tp 10 --bins 4 --range 0.3:1
bad 2 "unknown option '--bogus'" --bogus
bad 2 "--directions needs --spreading" "${ref[@]}" --directions 3
bad 2 "--seed needs a non-negative integer" "${ref[@]}" --seed -3
bad 2 "--hs: 'nan'" --spectrum pm --hs nan --tp 10 --bins 4 --range 0.3:1
bad 1 "tma needs the water depth" --spectrum tma --hs 1 --tp 10 --bins 4 --range 0.3:1
bad 1 "no energy there" --spectrum pm --hs 1 --tp 10 --bins 4 --range 0.01:0.02
printf '0.3 0\n0.2 1\n' > unsorted.txt
bad 1 "unsorted.txt:2: frequency 0.2 rad/s is not above" --spectrum unsorted.txt --bins 4 --range 0.3:1
printf '0.3 0\n0.4 -1\n' > negative.txt
bad 1 "negative.txt:2: negative spectral density" --spectrum negative.txt --bins 4 --range 0.3:1
printf '0.3 0\n0.4 abc\n' > text.txt
bad 1 "text.txt:2: expected two numbers" --spectrum text.txt --bins 4 --range 0.3:1
bad 1 "nothing.txt: No such file" --spectrum nothing.txt --bins 4 --range 0.3:1
printf 'not an hdb stream at all' > junk.hdb
bad 1 "junk.hdb" "${ref[@]}" junk.hdb
"$SPECBIN" --help | grep -q '^Usage: spec-bin' || fail "--help"
"$SPECBIN" --version | grep -q '^spec-bin (hydrokit)' || fail "--version"

[ $fails -eq 0 ] && echo "spec-bin.sh: all passed"
exit $((fails > 0))
