#!/bin/bash
# hdb rm: exact names, groups, globs, stdin/stdout and -i/-o, pass-through
# byte for byte, unknown names, no partial output file, history numbering.
. "$(dirname "$0")/hdb_lib.sh"

names() { "$HDB" ls "$1" | awk '{print $1}' | tr '\n' ' '; }

"$HDB" rm note < sample.hdb > a.hdb
expect_status "rm note" $? 0
expect_eq "rm note: names" "$(names a.hdb)" \
  "env/rho hydro/added_mass hydro/excitation body/index empty special history/0 "
"$HDB" check a.hdb > /dev/null
expect_status "rm output checks" $? 0
got=$("$HDB" cat a.hdb history/0)
expect_eq "rm history text" "$got" "hdb rm note"

# pass-through is byte for byte: the kept records equal the input's bytes
"$HDB" rm -i sample.hdb -o b.hdb hydro/ 'body/*' empty special note
expect_status "rm -i -o" $? 0
expect_eq "rm group and glob: names" "$(names b.hdb)" "env/rho history/0 "
expect_eq "rm pass-through bytes" "$(head -c 134 b.hdb | od -An -tx1)" \
  "$(head -c 134 sample.hdb | od -An -tx1)"

"$HDB" rm 'hydro/*_mass' < sample.hdb > c.hdb
expect_eq "rm glob" "$(names c.hdb)" \
  "env/rho hydro/excitation body/index note empty special history/0 "

"$HDB" rm -o d.hdb nothing < sample.hdb 2> err.txt
expect_status "rm unknown name" $? 1
expect_eq "rm unknown name: message" "$(cat err.txt)" \
  "hdb: stdin: record 'nothing': not found (use -f to ignore)"
[ -e d.hdb ] && fail "rm failure left d.hdb"
[ -z "$(ls | grep 'd.hdb.tmp')" ] || fail "rm failure left a temporary file"
"$HDB" rm -f -o d.hdb nothing < sample.hdb
expect_status "rm -f unknown name" $? 0
expect_eq "rm -f keeps all" "$(names d.hdb)" \
  "env/rho hydro/added_mass hydro/excitation body/index note empty special history/0 "

# a damaged input: error, and no output file
cp sample.hdb bad.hdb
printf '\377' | dd of=bad.hdb bs=1 seek=300 conv=notrunc 2> /dev/null
"$HDB" rm -i bad.hdb -o e.hdb note 2> err.txt
expect_status "rm of a damaged input" $? 1
[ -e e.hdb ] && fail "rm of a damaged input left e.hdb"
# writing to stdout: the stream has no end record, so the next tool sees it
"$HDB" rm note < bad.hdb 2> /dev/null | "$HDB" check > /dev/null 2> err.txt
expect_status "rm failure on stdout is truncated downstream" "${PIPESTATUS[1]}" 1

# the history index follows the copied history records
"$HDB" rm -f x < a.hdb > f.hdb
expect_eq "second history index" "$(names f.hdb)" \
  "env/rho hydro/added_mass hydro/excitation body/index empty special history/0 history/1 "
"$HDB" rm history/0 < f.hdb > g.hdb
expect_eq "history index after removing history/0" "$(names g.hdb)" \
  "env/rho hydro/added_mass hydro/excitation body/index empty special history/1 history/2 "

"$HDB" rm < sample.hdb > /dev/null 2>&1
expect_status "rm without NAME" $? 2
finish
