#!/bin/bash
# qtf-newman-iea15.sh -- Newman's approximation against the full QTF of the
# IEA-15 MW UMaine semi (hydro/qtf_diff [1][46][46][6], WAMIT .12d) in a
# JONSWAP sea: the diagonals must agree; the off-diagonal differences and the
# slow-drift force statistics of both are printed.  Environment: SPECBIN,
# QTF, WAMIT2DB, HDB, DATA, WORK.
set -u
mkdir -p "$WORK" && cd "$WORK" || exit 1
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
d=$DATA/wamit/iea15-semi/IEA-15-240-RWT-UMaineSemi
"$WAMIT2DB" -q --rho 1025 "$d.1" "$d.3" "$d.12d" > semi.hdb || exit 1
"$SPECBIN" -q --spectrum jonswap --hs 6 --tp 10 --bins 100 --range 0.3:2.0 --heading 0 \
    --seed 11 semi.hdb > sea.hdb || exit 1
"$QTF" sea.hdb > newman.hdb 2> newman.err || fail "newman: $(cat newman.err)"
"$QTF" --full sea.hdb > full.hdb 2> full.err || fail "full: $(cat full.err)"
grep -q 'diagonal from hydro/qtf_diff' newman.err || fail "newman source: $(cat newman.err)"
cmp -s <("$HDB" cat newman.hdb qtf/diagonal) <("$HDB" cat full.hdb qtf/diagonal) ||
    fail "diagonals differ"
"$HDB" ls -l full.hdb | grep -q 'form: full' || fail "full: form attribute"

# |T_newman - T_full| over max |T_full|, surge, heave, pitch (columns 1, 5, 9 of 're im' x 6)
"$HDB" cat newman.hdb qtf/diff | awk NF > n.txt
"$HDB" cat full.hdb qtf/diff | awk NF > f.txt
paste -d' ' n.txt f.txt | awk '
    { for (c = 1; c <= 12; c += 2) {
          k = (c + 1) / 2; dr = $c - $(c + 12); di = $(c + 1) - $(c + 13)
          e = sqrt(dr * dr + di * di); m = sqrt($(c + 12) ^ 2 + $(c + 13) ^ 2)
          if (e > emax[k]) emax[k] = e; if (m > tmax[k]) tmax[k] = m; se[k] += e; n[k]++ } }
    END { split("surge sway heave roll pitch yaw", name, " ")
          for (k = 1; k <= 6; k += 2)
              printf "qtf-newman-iea15: %-5s max |T_newman - T_full| = %.3g (%.1f %% of max |T|), mean %.3g\n",
                     name[k], emax[k], 100 * emax[k] / tmax[k], se[k] / n[k] }'
paste <(grep -E 'surge|heave|pitch' newman.err) <(grep -E 'surge|heave|pitch' full.err) |
    awk -F'\t' '{ split($1, a, " "); split($2, b, " ")
        printf "qtf-newman-iea15: %-5s mean %.4g (both); slow-drift std Newman %.4g, full %.4g (ratio %.2f)\n",
               a[4], a[6], a[10], b[10], a[10] / b[10] }'
# the mean drift is the diagonal's business: the same for both
[ "$(grep surge newman.err | awk '{ print $6 }')" = "$(grep surge full.err | awk '{ print $6 }')" ] ||
    fail "mean surge drift differs"
[ $fails -eq 0 ] && echo "qtf-newman-iea15.sh: all passed"
exit $((fails > 0))
