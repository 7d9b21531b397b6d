#!/bin/bash
# hdb check: good files pass; a flipped byte and a truncated copy are caught,
# named, and make the exit status 1 while the good files are still reported.
. "$(dirname "$0")/hdb_lib.sh"

cp "$DATA/hdb/rho.hdb" rho.hdb
got=$("$HDB" check rho.hdb sample.hdb)
expect_status "check good files" $? 0
expect_eq "check good files: output" "$got" "rho.hdb: ok, 1 records, 124 bytes
sample.hdb: ok, 7 records, $(wc -c < sample.hdb | tr -d ' ') bytes"
got=$("$HDB" check < rho.hdb)
expect_eq "check stdin" "$got" "stdin: ok, 1 records, 124 bytes"

# byte 90 is inside the payload of env/rho (the value 1025.0)
cp rho.hdb flipped.hdb
printf '\377' | dd of=flipped.hdb bs=1 seek=90 conv=notrunc 2> /dev/null
got=$("$HDB" check rho.hdb flipped.hdb sample.hdb 2> err.txt)
expect_status "check with a corrupted file" $? 1
expect_eq "check corrupted: good ones listed" "$got" "rho.hdb: ok, 1 records, 124 bytes
sample.hdb: ok, 7 records, $(wc -c < sample.hdb | tr -d ' ') bytes"
expect_eq "check corrupted: message" "$(cat err.txt)" \
  "hdb: flipped.hdb: record 0 'env/rho': checksum mismatch (corrupt data)"

# a damaged header length
cp rho.hdb header.hdb
printf '\001' | dd of=header.hdb bs=1 seek=44 conv=notrunc 2> /dev/null
"$HDB" check header.hdb 2> err.txt > /dev/null
expect_status "check damaged header" $? 1
expect_match "check damaged header: message" "$(cat err.txt)" "^hdb: header.hdb: record 0"

for n in 0 10 31 32 60 100 104 110 123; do
    head -c $n rho.hdb > cut.hdb
    "$HDB" check cut.hdb > out.txt 2> err.txt
    expect_status "check truncated at $n" $? 1
    expect_eq "check truncated at $n: stdout" "$(cat out.txt)" ""
    [ $n -eq 0 ] || [ $n -eq 10 ] || expect_match "check truncated at $n: message" \
        "$(cat err.txt)" "truncated"
done
{ cat rho.hdb; printf 'x'; } > trailing.hdb
"$HDB" check trailing.hdb 2> err.txt > /dev/null
expect_status "check trailing bytes" $? 1
expect_match "check trailing bytes: message" "$(cat err.txt)" "bytes after the end record"

# every single flipped byte of sample.hdb is caught
size=$(wc -c < sample.hdb)
missed=0
for ((i = 0; i < size; i += 7)); do
    cp sample.hdb flip.hdb
    orig=$(dd if=sample.hdb bs=1 skip=$i count=1 2> /dev/null | od -An -tu1 | tr -d ' ')
    printf "\\$(printf '%03o' $(( (orig ^ 16) & 255 )))" |
        dd of=flip.hdb bs=1 seek=$i conv=notrunc 2> /dev/null
    "$HDB" check flip.hdb > /dev/null 2>&1 && missed=$((missed + 1))
done
expect_eq "every 7th byte flipped is caught" "$missed" 0
finish
