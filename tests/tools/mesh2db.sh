#!/bin/bash
# mesh2db.sh -- mesh2db run as a user would.  Environment: MESH2DB, HDB, DATA,
# WORK.  Checks the records, the summary against WAMIT's hydrostatics of the
# WEC-Sim hemisphere, the options, and bad input (file:line, exit 1).
set -u
mkdir -p "$WORK" && cd "$WORK" || exit 1
rm -f ./*.hdb ./*.err ./*.gdf ./*.txt
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
sphere="$DATA/wamit/wecsim-sphere/sphere.gdf"

"$MESH2DB" --translate 0,0,-2 --cog 0,0,-2 --gyradius 1,2,3 "$sphere" -o s.hdb 2>s.err \
    || fail "hemisphere: $(cat s.err)"
"$HDB" ls s.hdb > ls.txt
for r in "mesh/vertices +f64 +\[4902\]\[3\] +m" "mesh/panels +i64 +\[5000\]\[4\]" \
         "mesh/symmetry +i64 +\[2\]" "body/volume +f64 +\[1\] +m\^3" "body/cob +f64 +\[1\]\[3\]" \
         "body/cog +f64 +\[1\]\[3\]" "body/reference +f64 +\[1\]\[3\]" "body/gyradius" \
         "body/mass_matrix +f64 +\[6\]\[6\]" "hydro/stiffness +f64 +\[6\]\[6\]" \
         "mesh/hydrostatics +f64 +\[9\]" "env/rho" "env/g" "history/0"; do
    grep -Eq "^$r" ls.txt || fail "record missing: $r"
done
grep -q 'volume 261.364 m^3' s.err || fail "hemisphere volume: $(cat s.err)"
grep -q '2500 in z = 0 left out' s.err || fail "lid panels: $(cat s.err)"
# C33 = rho g pi R^2 within 0.5 % (GRAV 9.81 from the file)
"$HDB" cat s.hdb hydro/stiffness | awk 'NR == 3 { c = $3 / (1025 * 9.81) / (3.14159265 * 25);
    exit !(c > 0.995 && c < 1.005) }' || fail "C33 is not rho g pi R^2"
"$HDB" cat s.hdb body/mass_matrix | awk -v m=267898 'NR == 1 { exit !($1 > m * 0.999 && $1 < m * 1.001) }' \
    || fail "mass is not rho V"

# options: --draught puts the keel at -T; --scale
"$MESH2DB" -q --draught 5 "$sphere" > d.hdb 2>d.err || fail "--draught: $(cat d.err)"
[ -s d.err ] && fail "-q printed: $(cat d.err)"
"$MESH2DB" --scale 2 --draught 10 "$sphere" -o k.hdb 2>k.err || fail "--scale: $(cat k.err)"
grep -q 'volume 2090.9' k.err || fail "--scale 2: volume 8 times: $(cat k.err)"
"$MESH2DB" --draught 5 --kg 3 "$sphere" -o g.hdb 2>g.err || fail "--kg: $(cat g.err)"
grep -q 'CoG [-0-9.e]* [-0-9.e]* -2 m' g.err || fail "--kg 3 with keel at -5: $(cat g.err)"
"$MESH2DB" "$DATA/wamit/hams-tanker/input/HullMesh.pnl" -o p.hdb 2>p.err || fail "pnl: $(cat p.err)"
grep -q 'ISY 1' p.err || fail "pnl symmetry: $(cat p.err)"
"$MESH2DB" --version | grep -q '^mesh2db (hydrokit)' || fail "--version"
"$MESH2DB" --help | grep -q -- '--gyradius' || fail "--help"

# bad input: file:line, exit 1; usage errors exit 2
expect() {   # expect CODE TEXT ARGS...
    local code=$1 text=$2; shift 2
    "$MESH2DB" "$@" > out.hdb 2> bad.err
    local rc=$?
    [ "$rc" = "$code" ] || fail "$*: exit $rc, expected $code"
    grep -qF -- "$text" bad.err || fail "$*: message '$(cat bad.err)' lacks '$text'"
}
printf 't\n1 9.81\n0 0\n1\n0 0 -1\n1 0 -1\n1 1 -1\nnan 1 -1\n' > nan.gdf
expect 1 "mesh2db: nan.gdf:8: 'nan' is not a finite number" nan.gdf
printf 't\n1 9.81\n0 0\n3\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n' > count.gdf
expect 1 "mesh2db: count.gdf:8: the file ends in panel 2 of NPAN = 3" count.gdf
head -c 3000 "$sphere" > trunc.gdf
expect 1 "mesh2db: trunc.gdf:" trunc.gdf
expect 1 "the file ends in panel" trunc.gdf
expect 1 "entirely above water" --translate 0,0,100 "$sphere"
expect 1 "unknown mesh format" "$DATA/wamit/mss-tanker/tanker.out"
expect 2 "--kg and --cog exclude each other" --kg 1 --cog 0,0,0 "$sphere"
expect 2 "--cog: '1,2' is not three numbers" --cog 1,2 "$sphere"
expect 2 "no mesh file given"
[ -e out.hdb ] && [ -s out.hdb ] && fail "a failed run left output"

[ "$fails" = 0 ] && echo "mesh2db: all passed"
exit $((fails > 0))
