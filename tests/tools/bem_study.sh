#!/bin/bash
# bem_study.sh -- share/validation/bem.mk in its cheap setting (CI=1: the
# 600-panel tanker in 22.68 m, four radiation frequencies in two chunks and
# the limits, two wave-load frequencies at five headings): the products are
# whole databases with the records and shapes the study needs, the chunks
# joined by hdb merge equal one bem run over the same frequencies, and a
# second make has nothing to do.
# Environment: MAKE, MAKEFILE (bem.mk), BIN (the tools' folder), WORK.
set -u
mkdir -p "$WORK" && cd "$WORK" || exit 1
out=$WORK/out
rm -rf "$out" ./*.hdb ./*.txt ./*.err
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
hdb=$BIN/hdb
mk() { "$MAKE" --no-print-directory -f "$MAKEFILE" CI=1 OUT="$out" BIN="$BIN" "$@"; }

mk -j2 all > make.txt 2>&1 || { cat make.txt; fail "make CI=1 failed"; exit 1; }
for f in mesh radiation radiation-irf loads; do
    "$hdb" check "$out/$f.hdb" > /dev/null 2> c.err || fail "$f.hdb: $(cat c.err)"
done
ls "$out" | grep -q '\.tmp$' && fail "a temporary file was left behind"

# record "name type shape" in the listing of a file
has() {
    "$hdb" ls "$out/$1" | grep -Eq "^$2 +$3 +$4( |$)" || fail "$1: no $2 $3 $4"
}
has radiation.hdb hydro/omega f64 '\[4\]'
has radiation.hdb hydro/heading f64 '\[3\]'
for r in added_mass damping; do has radiation.hdb hydro/$r f64 '\[4\]\[6\]\[6\]'; done
for r in excitation excitation_haskind rao; do has radiation.hdb hydro/$r c128 '\[3\]\[4\]\[6\]'; done
for r in drift drift_pressure drift_momentum; do has radiation.hdb hydro/$r f64 '\[3\]\[4\]\[6\]'; done
for r in added_mass_zero added_mass_inf; do has radiation.hdb hydro/$r f64 '\[6\]\[6\]'; done
has radiation.hdb env/depth f64 scalar
has radiation-irf.hdb irf/K f64 '\[[0-9]+\]\[6\]\[6\]'
has loads.hdb hydro/omega f64 '\[2\]'
has loads.hdb hydro/heading f64 '\[5\]'
for r in excitation rao; do has loads.hdb hydro/$r c128 '\[5\]\[2\]\[6\]'; done
has loads.hdb hydro/drift f64 '\[5\]\[2\]\[6\]'
"$hdb" ls "$out/loads.hdb" | grep -q added_mass_zero && fail "loads.hdb has the limits"

[ "$("$hdb" cat "$out/radiation.hdb" env/depth)" = 22.68 ] || fail "depth is not 22.68 m"
[ "$("$hdb" cat "$out/radiation.hdb" hydro/omega | tr '\n' ' ')" = "0.29999999999999999 0.59999999999999998 0.90000000000000002 1.2 " ] ||
    fail "radiation frequencies: $("$hdb" cat "$out/radiation.hdb" hydro/omega | tr '\n' ' ')"
[ "$("$hdb" cat "$out/loads.hdb" hydro/heading | tr '\n' ' ')" = "90 135 180 225 270 " ] ||
    fail "wave-load headings: $("$hdb" cat "$out/loads.hdb" hydro/heading | tr '\n' ' ')"
# finite depth: the heave added mass at zero frequency is infinite, at
# infinite frequency positive and finite
a0=$("$hdb" cat "$out/radiation.hdb" hydro/added_mass_zero | awk 'NR == 3 { print $3 }')
ainf=$("$hdb" cat "$out/radiation.hdb" hydro/added_mass_inf | awk 'NR == 3 { print $3 }')
[ "$a0" = inf ] || fail "A33(0) = $a0, not inf"
awk -v a="$ainf" 'BEGIN { exit !(a > 1e8 && a < 1e10) }' || fail "A33(inf) = $ainf"

# The chunks merged against one run over the same frequencies: the same
# numbers, to the last bit (each frequency is solved on its own).
omegas=$(mk omegas) || fail "make omegas"
[ "$omegas" = "0.3,0.6,0.9,1.2" ] || fail "make omegas: $omegas"
OMP_NUM_THREADS=1 "$BIN/bem" -q --threads 1 --depth 22.68 --no-limits --omega "$omegas" \
    --heading 90,135,180 "$out/mesh.hdb" -o one.hdb 2> b.err || fail "bem: $(cat b.err)"
for r in omega added_mass damping excitation excitation_haskind rao drift drift_pressure drift_momentum; do
    "$hdb" cat one.hdb hydro/$r > one.txt && "$hdb" cat "$out/radiation.hdb" hydro/$r > merged.txt ||
        fail "hdb cat hydro/$r"
    [ -s one.txt ] || fail "hydro/$r: empty"
    cmp -s one.txt merged.txt || fail "hydro/$r: the merged chunks differ from one run"
done

# nothing to redo; a chunk count beyond the grid is refused
mk -q all || fail "make would redo an up-to-date product"
mk CHUNKS=5 -n all > chunks.txt 2>&1 && fail "CHUNKS=5 with 4 frequencies accepted"
grep -q 'CHUNKS=5 must be' chunks.txt || fail "CHUNKS=5: $(cat chunks.txt)"

# bem's own hydrodynamics through spec-bin, qtf-newman and moorstep at the
# study's berth, as the imported WAMIT data go (runs.mk with HYDRO): motions
# finite and of a sensible size, the lines loaded beyond their pretension
mk moored > moored.txt 2>&1 || { cat moored.txt; fail "make CI=1 moored failed"; }
run=$out/runs/h180-s1.hdb
"$hdb" check "$run" > /dev/null 2> c.err || fail "moored run: $(cat c.err)"
for r in ts/time ts/motion ts/line_tension ts/fender_force stats/motion stats/line_tension; do
    "$hdb" ls "$run" | grep -Eq "^$r " || fail "moored run: no $r"
done
"$hdb" cat "$run" ts/motion | awk 'NF == 6 { for (i = 1; i <= 6; i++) { if ($i !~ /^-?[0-9.]+(e[-+][0-9]+)?$/) bad++;
        a = $i < 0 ? -$i : $i; if (a > m[i]) m[i] = a } n++ }
    END { exit !(n == 4001 && !bad && m[1] < 5 && m[2] < 5 && m[3] < 5 && m[4] < 0.2 && m[5] < 0.2 && m[6] < 0.2) }' ||
    fail "moored run: motions not finite or too large"
"$hdb" cat "$run" ts/line_tension | awk 'NF == 4 { for (i = 1; i <= 4; i++) if ($i > m) m = $i }
    END { exit !(m > 1.01 * 196133 && m < 1e8) }' || fail "moored run: line tensions out of range"
mk moored 2>&1 | grep -q "Nothing to be done" || fail "a second make moored did something"

[ "$fails" -eq 0 ] && echo "bem_study.sh: ok"
exit $((fails > 0))
