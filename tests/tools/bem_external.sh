#!/bin/bash
# bem_external.sh -- bem with the external springs and dampers of a WAMIT
# .frc (body/external_stiffness, body/external_damping as wamit2db writes
# them): the RAOs of its output against numpy's solve of
# [-w^2 (M + A) + i w (B + Be) + C + Ke] xi = X from the output's own
# records, every heading and frequency.  Environment: BEM, MESH2DB, HDB,
# WAMIT2DB, PYTHON, PYLIB (share/python), WORK.  Exit 77 without numpy.
set -u
mkdir -p "$WORK" && cd "$WORK" || exit 1
rm -f ./*.hdb ./*.err ./*.pnl ./*.frc
. "$(dirname "$0")/bem_lib.sh"
"$PYTHON" -c 'import numpy' 2>/dev/null || { echo "bem_external: no numpy, skipped"; exit 77; }

quarter_hemisphere_pnl 5 4 4 > quarter.pnl
"$MESH2DB" -q quarter.pnl --cog 0,0,-0.5 --gyradius 2,2,2 -o mesh.hdb 2> m.err ||
    fail "mesh2db: $(cat m.err)"
# a .frc (IALTFRC = 2) with springs and dampers, couplings included; its
# mass matrix is left out (mesh.hdb has the hemisphere's)
{
    printf 'springs and dampers\n1 0 1 1 0 0 0 0 1\n1025\n0 0 -0.5\n1\n'
    for i in 1 2 3 4 5 6; do echo "1 0 0 0 0 0"; done
    printf '1\n'
    printf '%s\n' "2e4 0 0 0 0 0" "0 1e4 0 0 0 0" "0 0 5e4 0 0 0" "0 0 0 0 0 0" \
        "0 0 0 0 0 0" "0 0 0 0 0 0"
    printf '1\n'
    printf '%s\n' "2e5 0 0 0 3e4 0" "0 1e5 0 0 0 0" "0 0 0 0 0 0" "0 0 0 0 0 0" \
        "3e4 0 0 0 4e6 0" "0 0 0 0 0 0"
    printf '0\n0\n'
} > ext.frc
"$WAMIT2DB" -q ext > frc.hdb 2> w.err || fail "wamit2db ext.frc: $(cat w.err)"
"$HDB" rm -i frc.hdb -o springs.hdb 'env/*' 'wamit/*' 'history/*' body/reference body/cog \
    body/mass_matrix 2> m.err || fail "hdb rm: $(cat m.err)"
"$HDB" merge mesh.hdb springs.hdb -o moored.hdb 2> m.err || fail "hdb merge: $(cat m.err)"
"$BEM" -q --omega 0.5,0.9,1.4 --heading 0,45 moored.hdb -o out.hdb 2> e.err || fail "bem: $(cat e.err)"
"$BEM" -q --omega 0.5,0.9,1.4 --heading 0,45 mesh.hdb -o free.hdb 2> e.err || fail "bem: $(cat e.err)"

"$PYTHON" - "$PYLIB" out.hdb free.hdb <<'PY' || fail "RAOs with the external springs and dampers"
import sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import hdb
db, free = hdb.read(sys.argv[2]), hdb.read(sys.argv[3])
w, A, B = db["hydro/omega"].data, db["hydro/added_mass"].data, db["hydro/damping"].data
X, rao = db["hydro/excitation"].data, db["hydro/rao"].data
M, C = db["body/mass_matrix"].data, db["hydro/stiffness"].data
Ke, Be = db["body/external_stiffness"].data, db["body/external_damping"].data
assert abs(Ke[0, 4] - 3e4) < 1e-9 and abs(Be[2, 2] - 5e4) < 1e-9, "the .frc's matrices"
worst = 0.0
for k, om in enumerate(w):
    Z = -om**2 * (M + A[k]) + 1j * om * (B[k] + Be) + C + Ke
    keep = [j for j in range(6) if abs(Z[j, j]) > 1e-9 * abs(Z[2, 2])]
    for b in range(X.shape[0]):
        xi = np.zeros(6, complex)
        xi[keep] = np.linalg.solve(Z[np.ix_(keep, keep)], X[b, k, keep])
        worst = max(worst, np.max(np.abs(rao[b, k] - xi)) / np.max(np.abs(xi)))
change = np.max(np.abs(free["hydro/rao"].data[:, :, 0] - rao[:, :, 0]) /
                np.abs(free["hydro/rao"].data[:, :, 0]))
print("bem_external: RAOs against numpy %.1e, surge changed by the springs up to %.0f %%"
      % (worst, 100 * change))
assert worst < 1e-9, worst
assert change > 0.2, change
PY

[ "$fails" = 0 ] && echo "bem_external: all passed"
exit $((fails > 0))
