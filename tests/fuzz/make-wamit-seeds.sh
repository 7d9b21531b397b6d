#!/bin/sh
# make-wamit-seeds.sh -- cuts the seed corpora of the WAMIT fuzz targets
# (tests/fuzz/corpus/fuzz_wamit_<ext>/) out of the real files in
# tests/data/wamit/.  Deterministic; rerun after adding test data and commit
# the result.  Seeds are kept small (a few KB) because libFuzzer mutates
# small inputs far faster, and what matters is that each one shows a
# feature: the first rows, a header line, a sparse matrix, CR-LF line ends,
# a last line without its newline, a file cut in the middle of a row.
#
#   sh tests/fuzz/make-wamit-seeds.sh [REPO_ROOT]
set -eu

root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
data=$root/tests/data/wamit
corpus=$root/tests/fuzz/corpus

# seed TARGET NAME: stdin, capped at 4 KB, to corpus/fuzz_wamit_TARGET/NAME
seed() {
    mkdir -p "$corpus/fuzz_wamit_$1"
    head -c 4096 > "$corpus/fuzz_wamit_$1/$2"
}

# numeric TARGET TAG FILE: the usual variants of a numeric output file
numeric() {
    t=$1 tag=$2 f=$data/$3
    head -n 6 "$f" | seed "$t" "$tag-head6"
    head -n 36 "$f" | seed "$t" "$tag-head36"
    # every third row: a sparse file, as WAMIT writes for small values
    head -n 90 "$f" | awk 'NR % 3 == 1' | seed "$t" "$tag-sparse"
    # a header line in front, as with NUMHDR=1
    { echo " WAMIT Numeric Output -- Filename  x.$t       05-Dec-2016  12:18:57"
      head -n 6 "$f"; } | seed "$t" "$tag-header"
    head -n 6 "$f" | sed 's/$/\r/' | seed "$t" "$tag-crlf"
    head -n 6 "$f" | head -c -1 | seed "$t" "$tag-noeol"
    # cut inside the fourth row
    head -n 4 "$f" | head -c -20 | seed "$t" "$tag-cut"
}

numeric 1 mss-tanker mss-tanker/tanker.1
numeric 1 sphere wecsim-sphere/sphere.1
numeric 1 buoya5 f2t-buoya5/BuoyA5.1
numeric 1 buoya5-ir f2t-buoya5/BuoyA5_IR.1
numeric 1 hams-cylinder hams-cylinder/Buoy.1
numeric 1 iea15 iea15-semi/IEA-15-240-RWT-UMaineSemi.1
numeric 3 mss-tanker mss-tanker/tanker.3
numeric 3 sphere wecsim-sphere/sphere.3
numeric 3 buoya5-jr f2t-buoya5/BuoyA5_JR.3
numeric 3 hams-cylinder hams-cylinder/Buoy.3
numeric 3 iea15 iea15-semi/IEA-15-240-RWT-UMaineSemi.3
numeric 4 mss-tanker mss-tanker/tanker.4
numeric 4 hams-cylinder hams-cylinder/Buoy.4
numeric 9 mss-tanker mss-tanker/tanker.9
numeric hst mss-tanker mss-tanker/tanker.hst
numeric hst sphere wecsim-sphere/sphere.hst
numeric hst hams-tanker hams-tanker/full-scale/Buoy.hst
numeric 12d iea15 iea15-semi/IEA-15-240-RWT-UMaineSemi.12d
numeric 12s iea15 iea15-semi/IEA-15-240-RWT-UMaineSemi.12s

# whole .hst files (36 rows, about 1 KB)
seed hst mss-tanker-whole < "$data/mss-tanker/tanker.hst"
seed hst sphere-whole < "$data/wecsim-sphere/sphere.hst"

# the small control files, whole and cut
for ext in frc pot cfg; do
    for run in mss-tanker/tanker wecsim-sphere/sphere; do
        tag=${run%%/*}
        seed "$ext" "$tag-whole" < "$data/$run.$ext"
        head -n 3 "$data/$run.$ext" | seed "$ext" "$tag-head3"
        sed 's/$/\r/' "$data/$run.$ext" | seed "$ext" "$tag-crlf"
    done
done

# .out: the parts a reader takes scales and body data from
out_part() { # TAG FILE FIRST LAST
    sed -n "$3,$4p" "$data/$2" | seed out "$1"
}
out_part mss-tanker-head mss-tanker/tanker.out 1 60
out_part mss-tanker-scales mss-tanker/tanker.out 90 121
out_part mss-tanker-period mss-tanker/tanker.out 186 230
s=$(grep -n 'Gravity:' "$data/wecsim-sphere/sphere.out" | head -n 1 | cut -d: -f1)
out_part sphere-scales wecsim-sphere/sphere.out $((s - 5)) $((s + 26))
out_part sphere-head wecsim-sphere/sphere.out 1 60
