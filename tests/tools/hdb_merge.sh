#!/bin/bash
# hdb merge: union, equal records, conflicts (named) and --replace, history
# renumbering, and the frequency merge of two halves giving the whole.
. "$(dirname "$0")/hdb_lib.sh"

names() { "$HDB" ls "$1" | awk '{print $1}' | tr '\n' ' '; }
# a database without its history records, normalised by one more tool run
# whose command line is the same for every file
strip() { "$HDB" rm -f history/ < "$1" > "$2"; }

"$HDB" merge "$DATA/hdb/rho.hdb" sample.hdb > u.hdb
expect_status "merge union" $? 0
expect_eq "merge union: names" "$(names u.hdb)" \
  "env/rho hydro/added_mass hydro/excitation body/index note empty special history/0 "
expect_eq "merge union: history" "$("$HDB" cat u.hdb history/0)" \
  "hdb merge $DATA/hdb/rho.hdb sample.hdb"

# sample.hdb and whole.hdb both hold hydro/added_mass, with different values
"$HDB" merge -o c.hdb sample.hdb whole.hdb 2> err.txt
expect_status "merge conflict" $? 1
expect_eq "merge conflict: message" "$(cat err.txt)" \
  "hdb: record 'hydro/added_mass' is in both sample.hdb and whole.hdb with different values (use --replace to keep the later one)"
[ -e c.hdb ] && fail "merge conflict left c.hdb"
"$HDB" merge --replace -o c.hdb sample.hdb whole.hdb
expect_status "merge --replace" $? 0
expect_eq "merge --replace: later wins" \
  "$("$HDB" cat --json c.hdb hydro/added_mass | md5sum)" \
  "$("$HDB" cat --json whole.hdb hydro/added_mass | md5sum)"
expect_eq "merge --replace: order" "$(names c.hdb | cut -d' ' -f1-4)" \
  "env/rho hydro/added_mass hydro/excitation body/index"

# history: two inputs with one history record each, plus merge's own
"$HDB" rm -f x < sample.hdb > h1.hdb
"$HDB" rm -f y < whole.hdb > h2.hdb
"$HDB" merge --replace h1.hdb h2.hdb > h.hdb
got=$("$HDB" history h.hdb | cut -d" " -f1,9-)
expect_eq "merge history renumbered" "$got" "0 hdb rm -f x
1 hdb rm -f y
2 hdb merge --replace h1.hdb h2.hdb"

# frequency merge: halves with interleaved frequencies give the whole
"$HDB" merge lo.hdb hi.hdb > m.hdb
expect_status "frequency merge" $? 0
strip m.hdb m0.hdb
strip whole.hdb w0.hdb
cmp -s m0.hdb w0.hdb || fail "frequency merge lo+hi differs from whole"
"$HDB" merge hi.hdb lo.hdb | "$HDB" rm -f history/ > m1.hdb
cmp -s m1.hdb w0.hdb || fail "frequency merge hi+lo differs from whole"
expect_eq "frequency merge: omega" "$("$HDB" cat m.hdb hydro/omega | tr '\n' ' ')" \
  "0.20000000000000001 0.40000000000000002 0.59999999999999998 0.80000000000000004 1 "

# frequencies that overlap in part cannot be merged
"$HDB" merge lo.hdb whole.hdb > /dev/null 2> err.txt
expect_status "frequency overlap" $? 1
expect_match "frequency overlap: message" "$(cat err.txt)" \
  "hydro/omega': lo.hdb and whole.hdb share the frequency"
# the same frequencies: a plain union, equal records are not conflicts
"$HDB" merge whole.hdb whole.hdb | "$HDB" rm -f history/ > same.hdb
cmp -s same.hdb w0.hdb || fail "merging a file with itself changed it"
# a frequency record in one half only
"$HDB" rm hydro/rao < lo.hdb > lo-norao.hdb
"$HDB" merge lo-norao.hdb hi.hdb > /dev/null 2> err.txt
expect_status "frequency merge, record missing" $? 1
expect_eq "frequency merge, record missing: message" "$(cat err.txt)" \
  "hdb: record 'hydro/rao' is in hi.hdb but not in the inputs before it; cannot merge along frequency"

"$HDB" merge 2> /dev/null
expect_status "merge without FILE" $? 2
"$HDB" merge - - < sample.hdb 2> /dev/null
expect_status "merge - -" $? 2
finish
