#!/bin/sh
# bem.sh BUILD -- time per frequency of the panel solver bem, split into
# assembly (panel integrals and Green function) and solve (least squares or
# LU, right-hand sides, forces), against the panel count, with the CPU time
# of the whole process (the machine may be shared: CPU time is the figure to
# compare; wall time is what a user waits).
#
#   - quarter hemispheres (ISX = ISY = 1, 4 systems), deep water;
#   - the tanker half hulls of meshes/ (ISY = 1, 2 systems), deep water,
#     with the lid (irregular-frequency removal, the default) and --no-lid;
#   - the HAMS tanker (tests/data/wamit/hams-tanker: 1190 hull quads and
#     its 280 waterplane panels as the lid), depth 22.68 m, 3 headings,
#     against HAMS's own 4.87 s per frequency with 2 threads and 9.20 s with
#     1 thread on a 2-core machine (ratios HAMS / bem; target: bem under
#     1.6 s per frequency with 2 threads).
#
# Environment: HAMS=1 adds the comparison of the HAMS tanker's A, B and X
# with HAMS's across the band (HAMS_OMEGA, default 0.2:0.1:1.2 rad/s; about
# 25 s of CPU); BIG=1 adds the 2508-panel half hull (about a minute) and an
# estimate for the 8000-panel one (assembly scaled by n^2, solve by n^3 from
# the 2508-panel run; too big to run here: 4 GB of matrices); NW
# (frequencies per run, default 2).  OPENBLAS_NUM_THREADS is left as it is
# (OpenBLAS's default: all cores; the factorisations run between the
# assemblies, so its threads and OpenMP's take turns).
set -eu
build=${1:-build}
here=$(cd "$(dirname "$0")/.." && pwd)
nw=${NW:-2}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bembench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
timer=/usr/bin/time
[ -x "$timer" ] || { echo "bem.sh: needs /usr/bin/time (package time) for CPU times" >&2; exit 1; }

# quarter_hemisphere_pnl R NT NP: the tests' quarter hemisphere
. "$here/tests/tools/bem_lib.sh"

# omega list of NW values in [lo, hi]
omegas() { awk -v n="$nw" -v lo="$1" -v hi="$2" 'BEGIN { for (k = 0; k < n; k++)
    printf "%s%.4f", (k ? "," : ""), (n > 1 ? lo + (hi - lo) * k / (n - 1) : lo) }'; }

# run NAME MESH.hdb OMEGAS THREADS HEADINGS [OPTION...]: one line of the table;
# the per-frequency figures are also left in $tmp/last (assembly solve wall cpu)
run() {
    name=$1 mesh=$2 om=$3 th=$4 hd=$5
    shift 5
    # one thread: OpenBLAS's too
    ob=${OPENBLAS_NUM_THREADS:-}
    [ "$th" = 1 ] && ob=1
    env ${ob:+OPENBLAS_NUM_THREADS=$ob} "$timer" -f "%U %S %e" -o "$tmp/time" "$build/tools/bem" --threads "$th" "$@" --no-limits \
        --heading "$hd" --omega "$om" "$mesh" -o /dev/null 2> "$tmp/err" ||
        { cat "$tmp/err" >&2; exit 1; }
    awk -v name="$name" -v th="$th" -v nw="$nw" -v out="$tmp/last" '
        FNR == NR { cpu = ($1 + $2) / nw; wall = $3 / nw; next }
        /panels \(ISX/ { np = $2; sys = $8; n = $11; sub(/\),/, "", n) }
        /irregular frequencies removed/ { for (i = 2; i <= NF; i++) if ($i == "interior") lid = $(i - 1) }
        /irregular frequencies removed from/ { lidfrom = $6 }
        /assembly/ { a = $3 / nw; s = $6 / nw }
        END { printf "%-24s %6s %5d %4s %3d %9.3f %7.3f %7.3f %7.3f\n", name, np, lid, sys, th, a, s, wall, cpu
              printf "%.4f %.4f %.4f %.4f %s %s\n", a, s, wall, cpu, np, lidfrom > out }' "$tmp/time" "$tmp/err"
}

printf '%-24s %6s %5s %4s %3s %9s %7s %7s %7s\n' case panels lid sys thr assembly solve wall cpu
printf '%-24s %6s %5s %4s %3s %9s %7s %7s %7s\n' "" stored pts "" "" "s/freq" "s/freq" "s/freq" "s/freq"
for s in 8 16; do
    quarter_hemisphere_pnl 5 "$s" "$s" > "$tmp/q$s.pnl"
    "$build/tools/mesh2db" -q "$tmp/q$s.pnl" -o "$tmp/q$s.hdb"
    for t in 1 2; do run "hemisphere $((4 * s * s))" "$tmp/q$s.hdb" "$(omegas 0.8 2.0)" "$t" 180; done
done
hulls="600"
[ "${BIG:-0}" = 1 ] && hulls="600 2500"
for h in $hulls; do
    "$build/tools/mesh2db" -q "$here/meshes/tanker-200kdwt-$h.gdf" -o "$tmp/t$h.hdb"
    for t in 1 2; do
        run "tanker half $h" "$tmp/t$h.hdb" "$(omegas 0.3 0.9)" "$t" 180
        run "tanker half $h no lid" "$tmp/t$h.hdb" "$(omegas 0.3 0.9)" "$t" 180 --no-lid
    done
done
if [ "${BIG:-0}" = 1 ]; then # the last run: 2508 panels, no lid, 2 threads
    awk 'BEGIN { f = 8000 / 2508 } { printf "%-24s %6s %5s %4s %3d %9.1f %7.1f %7s %7s  (estimate: n^2, n^3)\n",
        "tanker half 8000 no lid", 8000, 0, 2, 2, $1 * f * f, $2 * f * f * f, "-", "-" }' "$tmp/last"
    # the study's case: 2508 panels in 22.68 m, 3 headings: one frequency
    # below the lid's start and one above (each run alone: the first
    # frequency of a run also builds the cache of the frequency-independent
    # parts), then every 20th frequency of the study's sweep in one run,
    # whose mean time per frequency, times 500, estimates the full sweep
    echo
    echo "tanker half 2500, depth 22.68 m, headings 90, 135, 180"
    nw_band=$nw
    nw=1
    for t in 1 2; do
        run "tanker 2500 0.3 alone" "$tmp/t2500.hdb" 0.3 "$t" 90,135,180 --depth 22.68
        run "tanker 2500 1.0 alone" "$tmp/t2500.hdb" 1.0 "$t" 90,135,180 --depth 22.68
    done
    nw=25
    run "tanker 2500 sweep/20" "$tmp/t2500.hdb" 0.1:0.1:2.5 2 90,135,180 --depth 22.68
    awk '{ printf "  sweep 0.005:0.005:2.5 rad/s, 2 threads: 500 x %.2f s = %.0f s (%.1f min; target 15 min)\n", $3, 500 * $3, 500 * $3 / 60 }' "$tmp/last"
    nw=$nw_band
fi

# the HAMS tanker: hull and waterplane meshes in one .pnl (the waterplane
# panels lie in z = 0: bem takes their centroids as lid points)
hams=$here/tests/data/wamit/hams-tanker/input
cat > "$tmp/merge.awk" <<'AWK'
# -v H=HULL.pnl -v W=WATERPLANE.pnl: one .pnl, the waterplane's nodes and
# panels numbered after the hull's
function rd(f, which,   line, st, a, n) {
  st = 0
  while ((getline line < f) > 0) {
    n = split(line, a)
    if (line ~ /Number of Panels/) { st = 1; continue }
    if (st == 1 && n == 4) { np[which] = a[1]; nn[which] = a[2]; isx = a[3]; isy = a[4]; st = 2; continue }
    if (line ~ /Start Definition of Node Coord/) { st = 3; continue }
    if (line ~ /End Definition of Node Coord/) { st = 4; continue }
    if (line ~ /Start Definition of Node Rel/) { st = 5; continue }
    if (line ~ /End Definition of Node Rel/) { st = 6; continue }
    if (st == 3 && n == 4) node[which, a[1]] = a[2] " " a[3] " " a[4]
    if (st == 5 && n >= 5) { nv = a[2]; s = nv; for (k = 3; k <= 2 + nv; k++) s = s " " a[k]; pan[which, a[1]] = s }
  }
  close(f)
}
BEGIN {
  rd(H, 1); rd(W, 2)
  print "    --------------Hull Mesh File---------------"; print " "
  print "    # Number of Panels, Nodes, X-Symmetry and Y-Symmetry"
  printf "%d %d %d %d\n", np[1] + np[2], nn[1] + nn[2], isx, isy; print " "
  print "    #Start Definition of Node Coordinates     ! node_number   x   y   z"
  for (i = 1; i <= nn[1]; i++) print i, node[1, i]
  for (i = 1; i <= nn[2]; i++) print i + nn[1], node[2, i]
  print "   #End Definition of Node Coordinates"; print " "
  print "   #Start Definition of Node Relations   ! panel_number number_of_vertices   Vertex1_ID   Vertex2_ID   Vertex3_ID   (Vertex4_ID)"
  for (i = 1; i <= np[1]; i++) print i, pan[1, i]
  for (i = 1; i <= np[2]; i++) { split(pan[2, i], b); s = b[1]; for (k = 2; k <= b[1] + 1; k++) s = s " " (b[k] + nn[1]); print i + np[1], s }
  print "   #End Definition of Node Relations"; print " "
  print "    --------------End Hull Mesh File---------------"
}
AWK
awk -v H="$hams/HullMesh.pnl" -v W="$hams/WaterplaneMesh.pnl" -f "$tmp/merge.awk" > "$tmp/hams.pnl"
"$build/tools/mesh2db" -q "$tmp/hams.pnl" -o "$tmp/hams.hdb"
echo
echo "HAMS tanker, depth 22.68 m, headings 90, 135, 180 (HAMS: 4.87 s/freq with 2 threads, 9.20 s with 1)"
printf '%-24s %6s %5s %4s %3s %9s %7s %7s %7s %9s %9s\n' case panels lid sys thr assembly solve wall cpu \
    "HAMS/wall" "HAMS/cpu"
# HAMS removes the irregular frequencies at every frequency: --lid always
# is the like-for-like comparison; the default uses the lid from 0.9 times
# the bound on the first irregular frequency only (0.4 rad/s is below it)
for t in 1 2; do
    run "hams tanker" "$tmp/hams.hdb" "$(omegas 0.4 1.0)" "$t" 90,135,180 --depth 22.68 |
        awk -v t="$t" '{ hams = t == 1 ? 9.20 : 4.87; printf "%s %9.2f %9.2f\n", $0, hams / $(NF - 1), hams / $NF }'
    run "hams tanker lid always" "$tmp/hams.hdb" "$(omegas 0.4 1.0)" "$t" 90,135,180 --depth 22.68 --lid always |
        awk -v t="$t" '{ hams = t == 1 ? 9.20 : 4.87; printf "%s %9.2f %9.2f\n", $0, hams / $(NF - 1), hams / $NF }'
done
echo "(assembly and solve: bem's own wall clock; cpu: user + system of the process, per frequency;"
echo " the factorisations are OpenBLAS's, OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-unset: all cores};"
echo " with no more threads than symmetry classes bem solves the classes side by side, OpenBLAS in one thread each)"

# HAMS=1: the HAMS tanker across the band against HAMS's results run at 10x
# scale and rescaled by Froude's law (tests/data/wamit/hams-tanker/README.md:
# the full-scale run has a branch switch of HAMS's Green function above
# 0.443 rad/s; its zero- and infinite-frequency rows ignore the sea bed and
# are not compared), through the WAMIT files hdb writes.
[ "${HAMS:-0}" = 1 ] || exit 0
ref=$here/tests/data/wamit/hams-tanker/froude-x10-rescaled
"$build/tools/bem" -q --no-limits --depth 22.68 --omega "${HAMS_OMEGA:-0.2:0.1:1.2}" \
    --heading 90,135,180 "$tmp/hams.hdb" -o "$tmp/band.hdb"
"$build/tools/hdb" wamit "$tmp/band.hdb" "$tmp/band" 2> /dev/null
cat > "$tmp/cmp.awk" <<'AWK'
# awk -f cmpt.awk HAMS.1 HAMS.3 BEM.1 BEM.3: per frequency, (bem - HAMS) / HAMS in %
function key(p) { return sprintf("%.3f", 2 * atan2(0, -1) / p) }
FILENAME == ARGV[1] && $1 > 0 { hA[key($1), $2, $3] = $4; hB[key($1), $2, $3] = $5; next }
FILENAME == ARGV[2] && $1 > 0 { hX[key($1), $2 + 0, $3 + 0] = $4; next }
FILENAME == ARGV[3] && $1 > 0 { k = key($1); bA[k, $2, $3] = $4; bB[k, $2, $3] = $5; w[k] = 1; next }
FILENAME == ARGV[4] && $1 > 0 { bX[key($1), $2 + 0, $3 + 0] = $4; next }
function pc(b, h) { return (h == 0 ? 0 : 100 * (b - h) / h) }
END {
    printf "%6s %6s %6s %6s %6s %6s %6s | %6s %6s %6s %6s | %6s %6s %6s %6s %6s\n", "omega", "A11", "A22", "A33", "A44", "A55", "A66",
        "B22", "B33", "B44", "B55", "X1@180", "X3@180", "X5@180", "X2@90", "X4@90"
    n = 0; for (k in w) ks[++n] = k
    for (a = 1; a <= n; a++) for (b = a + 1; b <= n; b++) if (ks[b] + 0 < ks[a] + 0) { t = ks[a]; ks[a] = ks[b]; ks[b] = t }
    for (a = 1; a <= n; a++) { k = ks[a]; if (!((k, 1, 1) in hA)) continue
        printf "%6s", k
        for (i = 1; i <= 6; i++) printf " %+6.1f", pc(bA[k, i, i], hA[k, i, i])
        printf " |"; for (i = 2; i <= 5; i++) printf " %+6.1f", pc(bB[k, i, i], hB[k, i, i])
        printf " |"; printf " %+6.1f %+6.1f %+6.1f", pc(bX[k, 180, 1], hX[k, 180, 1]), pc(bX[k, 180, 3], hX[k, 180, 3]), pc(bX[k, 180, 5], hX[k, 180, 5])
        printf " %+6.1f %+6.1f\n", pc(bX[k, 90, 2], hX[k, 90, 2]), pc(bX[k, 90, 4], hX[k, 90, 4]) } }
AWK
echo
echo "HAMS tanker: (bem - HAMS) / HAMS in %, diagonal A and B, |X| at 180 and 90 deg"
awk -f "$tmp/cmp.awk" "$ref/Buoy.1" "$ref/Buoy.3" "$tmp/band.1" "$tmp/band.3"
