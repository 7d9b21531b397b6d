#!/bin/bash
# qtf-newman.sh -- qtf-newman on the MSS tanker drift (hydro/drift [19][58][6],
# pressure method): the diagonal is the interpolated drift, the matrix is
# Newman's, the sources and forms, and bad input.  Environment: SPECBIN, QTF,
# WAMIT2DB, HDB, DATA, WORK.
set -u
mkdir -p "$WORK" && cd "$WORK" || exit 1
rm -f ./*.hdb ./*.err ./*.txt
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d
    m = (a < 0 ? -a : a); if (m < 1) m = 1; exit !(d <= t * m) }'; }

"$WAMIT2DB" -q "$DATA/wamit/mss-tanker/tanker" > tanker.hdb || exit 1
"$SPECBIN" -q --spectrum jonswap --hs 2.6 --tp 10 --bins 15 --range 0.425:1.125 \
    --heading 180 --seed 3 tanker.hdb > waves.hdb || exit 1
"$QTF" waves.hdb > q.hdb 2> q.err || fail "run: $(cat q.err)"
grep -q 'diagonal from hydro/drift (method pressure) at heading 180 deg; 15 frequencies' q.err ||
    fail "report: $(cat q.err)"
grep -q 'body 1 surge mean' q.err || fail "no force statistics: $(cat q.err)"
"$HDB" ls q.hdb > ls.txt
grep -Eq '^qtf/omega +f64 +\[15\] +rad/s' ls.txt || fail "qtf/omega"
grep -Eq '^qtf/diagonal +f64 +\[15\]\[6\]' ls.txt || fail "qtf/diagonal"
grep -Eq '^qtf/diff +c128 +\[15\]\[15\]\[6\]' ls.txt || fail "qtf/diff"
grep -q '^history/2 ' ls.txt || fail "history"
"$HDB" ls -l q.hdb | grep -q 'source: hydro/drift' || fail "source attribute"
"$HDB" ls -l q.hdb | grep -q 'form: arithmetic' || fail "form attribute"

# the diagonal is the drift, linearly interpolated: at the data's own
# frequencies it is the data (heading 180 is the last of 19)
"$HDB" cat tanker.hdb hydro/omega > om.txt
w5=$(sed -n 5p om.txt) w6=$(sed -n 6p om.txt) w9=$(sed -n 9p om.txt)
"$QTF" -q --omega "$w5,$w6,$w9" --heading 180 tanker.hdb > g.hdb || fail "--omega list"
drift() { "$HDB" cat tanker.hdb hydro/drift | awk -v row="$1" 'NF { n++ } NF && n == 18 * 58 + row'; }
diag() { "$HDB" cat g.hdb qtf/diagonal | sed -n "$1p"; }
[ "$(drift 5)" = "$(diag 1)" ] || fail "diagonal at w5: $(diag 1) vs drift $(drift 5)"
[ "$(drift 9)" = "$(diag 3)" ] || fail "diagonal at w9"
# half-way between w5 and w6: the mean of the two rows
mid=$(awk -v a="$w5" -v b="$w6" 'BEGIN { printf "%.17g", (a + b) / 2 }')
"$QTF" -q --omega "$mid" --heading 180 tanker.hdb > m.hdb
d5=$(drift 5 | cut -d' ' -f1) d6=$(drift 6 | cut -d' ' -f1)
got=$("$HDB" cat m.hdb qtf/diagonal | cut -d' ' -f1)
near "$got" "$(awk -v a="$d5" -v b="$d6" 'BEGIN { printf "%.17g", (a + b) / 2 }')" 1e-12 ||
    fail "linear interpolation: $got"
# between headings 170 and 180 and in frequency, against a bilinear value by hand
"$QTF" -q --omega "$w5" --heading 175 tanker.hdb > h.hdb
a=$("$HDB" cat tanker.hdb hydro/drift | awk 'NF { n++ } NF && n == 17 * 58 + 5 { print $1 }')
near "$("$HDB" cat h.hdb qtf/diagonal | cut -d' ' -f1)" \
     "$(awk -v a="$a" -v b="$d5" 'BEGIN { printf "%.17g", (a + b) / 2 }')" 1e-12 ||
    fail "heading interpolation"
# Newman arithmetic: T_ij = (T_ii + T_jj)/2, imaginary part 0
"$HDB" cat q.hdb qtf/diagonal | cut -d' ' -f1 > t.txt
t1=$(sed -n 1p t.txt) t2=$(sed -n 2p t.txt)
read -r re im < <("$HDB" cat q.hdb qtf/diff | awk 'NF { n++ } NF && n == 2 { print $1, $2 }')
near "$re" "$(awk -v a="$t1" -v b="$t2" 'BEGIN { printf "%.17g", (a + b) / 2 }')" 1e-14 ||
    fail "T_12 = $re, expected the mean of $t1 and $t2"
[ "$im" = 0 ] || fail "Im T_12 = $im"
# Standing: same-sign product, else 0
"$QTF" -q --form standing waves.hdb > s.hdb || fail "--form standing"
read -r re im < <("$HDB" cat s.hdb qtf/diff | awk 'NF { n++ } NF && n == 2 { print $1, $2 }')
near "$re" "$(awk -v a="$t1" -v b="$t2" 'BEGIN { s = a * b > 0 ? sqrt(a * b) : 0
    printf "%.17g", a < 0 ? -s : s }')" 1e-14 || fail "standing T_12 = $re"
"$HDB" ls -l s.hdb | grep -q 'form: standing' || fail "standing attribute"
"$QTF" -q --source pressure waves.hdb > /dev/null 2>e.err && fail "pressure: there is no hydro/drift_pressure"
grep -q "record 'hydro/drift_pressure' is missing" e.err || fail "pressure message: $(cat e.err)"
"$QTF" -q --no-matrix waves.hdb | "$HDB" ls - | grep -q '^qtf/diff' && fail "--no-matrix"

bad() {   # bad CODE PATTERN INPUT ARGS...
    code=$1 pat=$2 in=$3
    shift 3
    rm -f bad.hdb
    "$QTF" "$@" -o bad.hdb "$in" 2>bad.err
    rc=$?
    [ $rc -eq "$code" ] || fail "$*: exit $rc, expected $code"
    case $pat in ^*) re=$pat ;; *) re="^qtf-newman: .*$pat" ;; esac
    grep -q "$re" bad.err || fail "$*: message: $(cat bad.err)"
    [ -e bad.hdb ] && fail "$*: output file left behind"
}
bad 1 "record 'hydro/drift': heading 200 deg is outside the data range 0..180 deg" \
    waves.hdb --heading 200
bad 1 "record 'hydro/drift': frequency 9 rad/s is outside the data range" tanker.hdb \
    --omega 0.5,9 --heading 180
bad 1 "no record 'waves/omega'" tanker.hdb
bad 1 "no record 'waves/heading'" tanker.hdb --omega 0.5
bad 1 "record 'hydro/qtf_diff' is missing" waves.hdb --full
bad 2 "frequencies must ascend" tanker.hdb --omega 0.6,0.5
bad 2 "--form: expected" tanker.hdb --form cubic
bad 2 "--source: expected" tanker.hdb --source wind
# several wave directions (a single drift frequency, unsorted frequencies
# and NaN coefficients are in tests/unit/test_waves.c)
printf '0.3 0\n0.6 1\n0.9 0\n' > tab.txt
"$SPECBIN" -q --spectrum tab.txt --bins 4 --range 0.4:0.8 --spreading 2 --directions 3 \
    tanker.hdb > spread.hdb
bad 1 "waves/heading': the components travel in different directions" spread.hdb
bad 1 "no such file\|No such file" /nonexistent.hdb --heading 180 --omega 0.5

# data errors name the input: the file, or stdin
bad 1 "^qtf-newman: waves.hdb: record 'hydro/drift': heading 190 deg is outside the data range 0..180 deg" \
    waves.hdb --heading 190
"$QTF" -q --heading 190 < waves.hdb > /dev/null 2>stdin.err
grep -q "^qtf-newman: stdin: record 'hydro/drift': heading 190 deg is outside" stdin.err ||
    fail "stdin label: $(cat stdin.err)"
bad 1 "^qtf-newman: tanker.hdb: no frequencies" tanker.hdb
# headings equal modulo 360 are the same
"$QTF" -q --omega "$w5" --heading 540 tanker.hdb > h540.hdb || fail "--heading 540"
cmp -s <("$HDB" cat g.hdb qtf/diagonal | head -1) <("$HDB" cat h540.hdb qtf/diagonal) ||
    fail "--heading 540 is not 180"
# a matrix above 10^8 complex values is refused before it is allocated
bad 2 "--matrix: 900001 frequencies (--omega) make 8.1e+11 complex values per mode" \
    tanker.hdb --omega 0.3:1e-6:1.2 --matrix --heading 180
bad 1 "--matrix: 9001 frequencies x 9001 x 6 modes are 4.86e+08 complex values" \
    tanker.hdb --omega 0.3:1e-4:1.2 --matrix --heading 180
"$QTF" -q --omega 0.3:1e-4:1.2 --heading 180 tanker.hdb | "$HDB" ls - | grep -q '^qtf/diff' &&
    fail "qtf/diff written by default for 9001 frequencies"
"$QTF" --help | grep -q 'at most 10^8 complex values' || fail "--help: matrix limit"
[ $fails -eq 0 ] && echo "qtf-newman.sh: all passed"
exit $((fails > 0))
