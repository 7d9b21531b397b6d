#!/bin/bash
# irf.sh -- runs irf as a user would (environment: IRF WAMIT2DB HDB DATA
# WORK): records written, pass-through byte for byte, a rerun replaces its
# records, --excitation and --state-space, errors name the record, exit 1
# and leave no file, usage errors exit 2.
set -u
mkdir -p "$WORK" && cd "$WORK" || exit 1
rm -f ./*.hdb ./*.err
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

"$WAMIT2DB" -q "$DATA/wamit/f2t-buoya5/BuoyA5" -o buoy.hdb || fail "wamit2db"

# 1. records and shapes
"$IRF" --dt 0.02 --tmax 10 buoy.hdb -o out.hdb 2>out.err || fail "irf: $(cat out.err)"
"$HDB" ls out.hdb >ls.txt || fail "hdb ls"
for want in 'irf/time  *f64  \[501\]  *s$' 'irf/K  *f64  \[501\]\[6\]\[6\]  *kg/s^2' \
            'irf/L  *f64  \[501\]\[6\]\[6\]  *kg/s,' 'irf/L_added_mass  *f64  \[501\]\[6\]\[6\]' \
            'irf/memory  *f64  \[6\]\[6\]  *s$' 'irf/L_difference' 'irf/B_error' 'irf/A_error' \
            'irf/tail_exponent' 'history/1 '; do
    grep -q "^$want" ls.txt || fail "no record matching '$want' in: $(cat ls.txt)"
done
[ "$(tail -1 ls.txt | cut -d' ' -f1)" = history/1 ] || fail "history is not the last record"
grep -q '^irf: (3,3): max |L|' out.err || fail "no summary on stderr: $(cat out.err)"
"$HDB" check out.hdb >/dev/null 2>&1 || fail "hdb check"

# 2. pass-through byte for byte: the input minus its 20-byte end record is
# the output's prefix
n=$(( $(wc -c <buoy.hdb) - 20 ))
cmp -s <(head -c $n buoy.hdb) <(head -c $n out.hdb) || fail "pass-through not byte for byte"

# 3. a rerun (through a pipe) replaces the irf records, keeps one of each
"$IRF" -q --dt 0.05 --tmax 10 <out.hdb >again.hdb || fail "rerun"
"$HDB" ls again.hdb >ls2.txt
[ "$(grep -c '^irf/K ' ls2.txt)" = 1 ] || fail "rerun: irf/K not replaced"
grep -q '^irf/time  *f64  \[201\]' ls2.txt || fail "rerun: irf/time not recomputed"
grep -q '^history/2 ' ls2.txt || fail "rerun: no history/2"

# 4. Ogilvie estimate when A_inf is missing; a rerun estimates it again
"$HDB" rm -i buoy.hdb hydro/added_mass_inf | "$IRF" -o og.hdb 2>og.err || fail "ogilvie run"
grep -q 'hydro/added_mass_inf: missing, estimated by the Ogilvie' og.err || fail "no Ogilvie note"
grep -q '^irf: A_inf(3,3) = .*spread' og.err || fail "no spread on stderr"
"$HDB" cat --json og.hdb hydro/added_mass_inf | grep -q '"method": *"ogilvie"' ||
    fail "hydro/added_mass_inf without method ogilvie"
"$IRF" -q og.hdb | "$HDB" ls - | grep -c '^hydro/added_mass_inf ' | grep -qx 1 ||
    fail "rerun on an Ogilvie estimate keeps two A_inf"

# 5. options
"$IRF" -q --excitation --state-space 0.05 --tmax 8 buoy.hdb -o opt.hdb || fail "options run"
"$HDB" ls opt.hdb >ls3.txt
for want in 'irf/excitation_time  *f64  \[' 'irf/excitation  *f64  \[1\]\[' 'irf/ss_order  *i64  \[6\]\[6\]' \
            'irf/ss_a  *f64  \[6\]\[6\]\[' 'irf/ss_b' 'irf/ss_c' 'irf/ss_error'; do
    grep -q "^$want" ls3.txt || fail "options: no '$want'"
done
"$IRF" -q --tail cut --dt 0.02 --tmax 10 buoy.hdb -o cut.hdb || fail "--tail cut"
"$HDB" cat --json cut.hdb irf/K | grep -q 'cut off at w_max' || fail "--tail cut not in attribute"

# 6. errors: clear message naming the record, exit 1, no file
"$HDB" rm -i buoy.hdb hydro/damping -o nodamp.hdb
"$IRF" nodamp.hdb -o bad.hdb 2>bad.err
rc=$?
[ $rc = 1 ] || fail "missing record: exit $rc"
grep -q "^irf: nodamp.hdb: record 'hydro/damping': missing" bad.err || fail "message: $(cat bad.err)"
[ -e bad.hdb ] && fail "missing record: output file left"
ls | grep -q '\.tmp' && fail "temporary file left"
"$HDB" rm -i buoy.hdb hydro/damping | "$IRF" >stdout.hdb 2>/dev/null && fail "stdin: exit 0"
"$HDB" check stdout.hdb >/dev/null 2>&1 && fail "failed run wrote a complete stream"
"$IRF" "$DATA/wamit/f2t-buoya5/BuoyA5.1" -o bad.hdb 2>bad.err && fail "text input: exit 0"
[ -e bad.hdb ] && fail "text input: output file left"

# 7. usage
"$IRF" --dt -1 buoy.hdb -o x.hdb 2>/dev/null; [ $? = 2 ] || fail "--dt -1: not exit 2"
"$IRF" --tail maybe buoy.hdb 2>/dev/null; [ $? = 2 ] || fail "--tail maybe: not exit 2"
"$IRF" --bogus 2>/dev/null; [ $? = 2 ] || fail "--bogus: not exit 2"
"$IRF" --help | grep -q '^Usage: irf' || fail "--help"
"$IRF" --version | grep -q '^irf (hydrokit) ' || fail "--version"

[ $fails = 0 ] && echo "irf.sh: all passed"
exit $((fails != 0))
