#!/bin/bash
# hdb history after two tools ran in a pipe; hdb summary of a known set.
. "$(dirname "$0")/hdb_lib.sh"

"$HDB" rm -f x < sample.hdb | "$HDB" rm note > two.hdb
got=$("$HDB" history two.hdb)
expect_eq "history of two tools" "$got" \
"0  1970-01-01T00:00:00Z  hdb  $("$HDB" --version | cut -d' ' -f3)  hdb rm -f x
1  1970-01-01T00:00:00Z  hdb  $("$HDB" --version | cut -d' ' -f3)  hdb rm note"
got=$("$HDB" history < sample.hdb)
expect_eq "history of a file without history" "$got" ""
"$HDB" rm -f 'it'"'"'s' < sample.hdb > q.hdb
expect_eq "history quoting" "$("$HDB" history q.hdb | cut -d" " -f9-)" "hdb rm -f 'it'\\''s'"

got=$("$HDB" summary whole.hdb)
expect_status "summary" $? 0
expect_match "summary rho" "$got" "^rho  *1025 kg/m^3$"
expect_match "summary depth" "$got" "^depth  *inf m (infinite)$"
expect_match "summary bodies" "$got" "^bodies  *1 (6 modes)$"
expect_match "summary frequencies" "$got" "^frequencies  *5, 0.2 to 1 rad/s"
expect_match "summary headings" "$got" "^headings  *2: 0 90 deg$"
expect_match "summary present" "$got" "^present .* hydro/rao .*hydro/stiffness"
expect_match "summary missing" "$got" "^missing .*hydro/qtf_diff"
# heave: C_33 = 1e6 * 15, A_33(w_min) = (1000 + 14) / 7, A_33(inf) = 14.5
expect_match "summary heave line" "$got" "^1 heave  *1.5e+07  *144.857  *14.5$"
"$HDB" summary "$DATA/hdb/rho.hdb" > /dev/null
expect_status "summary of a file without hydro records" $? 0
finish
