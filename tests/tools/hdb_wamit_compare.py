"""Compares a WAMIT import, its export and its re-import (tests/tools/hdb_wamit.sh).

usage: hdb_wamit_compare.py A.hdb B.hdb ORIGINAL_BASE EXPORTED_BASE

1. Every env/ and hydro/ record of A is in B with the same type and shape and
   values equal within the 7 printed digits (relative 1e-6).
2. For each numeric file the original run has (.1 .3 .4 .9 .hst), every row
   of the original has a row with the same key in the export, holding the same
   printed numbers (Re/Im and A/B exactly; Mod/Pha within print precision
   where the original's Mod/Pha agree with its own Re/Im); rows only in the
   export hold zeros.  Rows of body-fixed drift moments (modes -4..-6) are
   not imported and so not compared; mean drift is compared on Re only.
Prints "same" when all holds, else the differences.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "share", "python"))
import hdb  # noqa: E402

problems = []


def close(a, b, rel=1e-6):
    return a == b or abs(a - b) <= rel * max(abs(a), abs(b))


def compare_databases(a_path, b_path):
    a, b = hdb.read(a_path), hdb.read(b_path)
    for name, ra in a.items():
        if not (name.startswith("hydro/") or name.startswith("env/")):
            continue
        rb = b.get(name)
        if rb is None:
            problems.append("%s: not in the re-import" % name)
            continue
        if ra.type != rb.type or ra.dims != rb.dims:
            problems.append("%s: %s%s vs %s%s" % (name, ra.type, ra.dims, rb.type, rb.dims))
            continue
        if ra.type == "text":
            continue
        xa, xb = ra.data.ravel(), rb.data.ravel()
        if ra.type == "c128":
            xa = [v for z in xa for v in (z.real, z.imag)]
            xb = [v for z in xb for v in (z.real, z.imag)]
        bad = [(i, p, q) for i, (p, q) in enumerate(zip(xa, xb))
               if not (math.isinf(p) and p == q) and not close(p, q)]
        if bad:
            problems.append("%s: %d values differ, first at %d: %r vs %r"
                            % (name, len(bad), bad[0][0], bad[0][1], bad[0][2]))


def numbers(path):
    """The rows of a WAMIT numeric file (header lines skipped)."""
    rows = []
    with open(path) as f:
        for line in f:
            try:
                rows.append([float(t.replace("D", "E")) for t in line.split()])
            except ValueError:
                continue
    return rows


# per extension: number of key columns, columns compared exactly, Mod/Pha columns
LAYOUT = {".1": (3, None, None), ".3": (3, (5, 6), (3, 4)), ".4": (3, (5, 6), (3, 4)),
          ".9": (4, (6,), None), ".hst": (2, None, None)}
# (mean drift is real in a database: .9 is compared on Re only, its Im, and so
# Mod and Pha, being dropped on import as numerical noise)


def consistent(row, modpha):
    """Whether a row's Mod and Pha agree with its own Re and Im.  WAMIT prints
    some values of numerical noise (|x| ~ 1e-13) with a phase that does not
    match; those rows are compared on Re and Im only."""
    mod, pha, re, im = row[modpha[0]:modpha[0] + 4]
    diff = abs((math.degrees(math.atan2(im, re)) - pha + 180) % 360 - 180)
    return mod > 0 and close(math.hypot(re, im), mod, 2e-6) and diff < 1e-3


def compare_file(orig_path, exp_path, ext):
    nkey, exact, modpha = LAYOUT[ext]
    exp = {tuple(r[:nkey]): r[nkey:] for r in numbers(exp_path)}
    orig = numbers(orig_path)
    seen = set()
    for r in orig:
        key = tuple(r[:nkey])
        if r[nkey - 1] < 0:
            continue  # .7 .8 .9 body-fixed moments (mode -4, -5, -6) are not imported
        seen.add(key)
        got = exp.get(key)
        if got is None:
            problems.append("%s: row %r missing in the export" % (ext, key))
            continue
        want = r[nkey:]
        cols = range(len(want)) if exact is None else [c - nkey for c in exact]
        for c in cols:
            if c >= len(got) or got[c] != want[c]:
                problems.append("%s: row %r column %d: %r, original %r"
                                % (ext, key, c + nkey + 1, got[c] if c < len(got) else None,
                                   want[c]))
                break
        if modpha and consistent(r, modpha):
            m, p = modpha[0] - nkey, modpha[1] - nkey
            if not close(got[m], want[m], 2e-6) and abs(got[m] - want[m]) > 2e-6 * abs(want[m]) + 1e-12:
                problems.append("%s: row %r Mod %r, original %r" % (ext, key, got[m], want[m]))
            phase_diff = abs((got[p] - want[p] + 180) % 360 - 180)
            if want[m] > 0 and phase_diff > 1e-3 and phase_diff > 2e-6 * 180:
                problems.append("%s: row %r Pha %r, original %r" % (ext, key, got[p], want[p]))
    for key, vals in exp.items():
        if key not in seen and any(v != 0 for v in vals[:2 if ext == ".1" else len(vals)]):
            problems.append("%s: row %r only in the export is not zero: %r" % (ext, key, vals))


def main():
    a_path, b_path, orig_base, exp_base = sys.argv[1:5]
    compare_databases(a_path, b_path)
    for ext in LAYOUT:
        if os.path.exists(orig_base + ext):
            if not os.path.exists(exp_base + ext):
                problems.append("%s: not exported" % ext)
            else:
                compare_file(orig_base + ext, exp_base + ext, ext)
    for p in problems[:40]:
        print(p)
    if len(problems) > 40:
        print("... %d more" % (len(problems) - 40))
    print("same" if not problems else "%d differences" % len(problems))
    return 0 if not problems else 1


sys.exit(main())
