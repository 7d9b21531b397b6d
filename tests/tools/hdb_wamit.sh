#!/bin/bash
# The WAMIT round trip: import a real run with wamit2db, export it with
# `hdb wamit --digits 7`, import the export again.  The two databases' hydro
# records must agree within the printed precision, and the exported .1 .3 (and
# .4 .9 .hst where present) must hold the original files' numbers for the same
# (period, heading, i, j) keys.  Argument: the case, e.g. mss-tanker/tanker.
. "$(dirname "$0")/hdb_lib.sh"
case_path=$1
src="$DATA/wamit/$case_path"
name=$(basename "$case_path")
PATH="$(dirname "$WAMIT2DB"):$PATH"

wamit2db "$src" -o a.hdb 2> import.txt
expect_status "wamit2db $case_path" $? 0
# history after two tools: wamit2db, then hdb
"$HDB" rm -f nothing < a.hdb > a2.hdb
got=$("$HDB" history a2.hdb | awk '{print $1, $3}')
expect_eq "history after wamit2db and hdb rm" "$got" "0 wamit2db
1 hdb"
expect_match "summary of an import" "$("$HDB" summary a.hdb)" "^bodies  *1 (6 modes)$"
mkdir out
"$HDB" wamit --digits 7 a.hdb "out/$name" 2> export.txt
expect_status "hdb wamit" $? 0
expect_match "hdb wamit lists the files" "$(cat export.txt)" "wrote out/$name.1"
# the scales and body data come from the run's input files, as before
for ext in cfg pot frc gdf out; do
    [ -e "$src.$ext" ] && cp "$src.$ext" out/
done
wamit2db "out/$name" -o b.hdb 2> reimport.txt
expect_status "wamit2db of the export" $? 0

got=$(/usr/bin/python3 "$HERE/hdb_wamit_compare.py" a.hdb b.hdb "$src" "out/$name" 2>&1)
expect_status "comparison" $? 0
expect_eq "comparison result" "$(printf '%s\n' "$got" | tail -1)" "same"
[ "$failures" -eq 0 ] || printf '%s\n' "$got" | head -20 >&2
finish
