# hdb_lib.sh -- sourced by the hdb_*.sh tests.  The caller's environment:
#   HDB       the hdb executable
#   TESTSETS  the hdb_testsets helper (writes sample/whole/lo/hi/big.hdb)
#   DATA      tests/data
#   WORK      an empty scratch folder for this test
# and it sets HERE, the folder of the scripts.
# A test prints what failed and exits 1 at the end if anything did.
set -u
export SOURCE_DATE_EPOCH=0
failures=0

fail() {
    echo "FAIL: $*" >&2
    failures=$((failures + 1))
}

# expect_eq WHAT GOT WANT
expect_eq() {
    if [ "$2" != "$3" ]; then
        fail "$1"
        printf '  got:  %s\n  want: %s\n' "$2" "$3" >&2
    fi
}

# expect_status WHAT GOT WANT
expect_status() {
    [ "$2" -eq "$3" ] || fail "$1: exit status $2, expected $3"
}

# expect_match WHAT TEXT GREP-PATTERN
expect_match() {
    printf '%s\n' "$2" | grep -q -- "$3" || fail "$1: '$3' not in: $2"
}

finish() {
    if [ "$failures" -ne 0 ]; then
        echo "$failures failure(s)" >&2
        exit 1
    fi
    echo ok
    exit 0
}

# the folder of the test scripts, before changing into WORK
HERE=$(cd "$(dirname "$0")" && pwd)

# run the tool by its name, as a user would, so history records read "hdb ..."
PATH="$(dirname "$HDB"):$PATH"
HDB=$(basename "$HDB")

rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK" || exit 1
"$TESTSETS" "$WORK" || { echo "hdb_testsets failed" >&2; exit 1; }
