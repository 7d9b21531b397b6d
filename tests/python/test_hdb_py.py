"""Tests of share/python/hdb.py: the worked example of the format spec, the
databases written by the C library (tests/unit/hdb_testsets.c), compared
value for value with the formulas there, XXH64, and damage raising HDBError.

usage: test_hdb_py.py RHO_HDB HDB_TESTSETS WORKDIR
Exits 77 (skipped) when numpy is missing.
"""
import io
import math
import os
import subprocess
import sys

try:
    import numpy as np
except ImportError:
    print("numpy is not installed: skipped")
    sys.exit(77)

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "share", "python"))
import hdb  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def raises(fn, what):
    try:
        fn()
    except hdb.HDBError:
        return
    failures.append(what)
    print("FAIL: no HDBError:", what)


def test_xxh64():
    check(hdb.xxh64_pure(b"") == 0xEF46DB3751D8E999, "XXH64 of nothing")
    # the stream header of the spec's worked example: 24 bytes, hash 5FE62413E2E1C44D
    head = bytes.fromhex("89484442 0D0A1A0A 01000000 01020304 0000000000 2877C0")
    check(hdb.xxh64_pure(head) == 0x5FE62413E2E1C44D, "XXH64 of the example header")
    data = bytes(range(256)) * 5
    for n in (0, 1, 3, 4, 7, 8, 31, 32, 33, 63, 64, 100, 1280):
        check(hdb.xxh64_pure(data[:n]) == hdb.xxh64(data[:n]), "XXH64 of %d bytes" % n)


def test_rho(path):
    db = hdb.read(path)
    check(list(db) == ["env/rho"], "rho.hdb names")
    r = db["env/rho"]
    check(r.type == "f64" and r.dims == () and r.attrs == {"units": "kg/m^3"}, "rho record")
    check(r.data.shape == () and float(r.data) == 1025.0, "rho value")
    with open(path, "rb") as f:
        check([x.name for x in hdb.records(f)] == ["env/rho"], "records() iterator")


def test_sample(path):
    db = hdb.read(path)
    check(list(db) == ["env/rho", "hydro/added_mass", "hydro/excitation", "body/index",
                       "note", "empty", "special"], "sample names in order")
    am = db["hydro/added_mass"]
    want = np.array([(k * 0.5 - 3.25) / 7.0 for k in range(24)]).reshape(2, 3, 4)
    check(am.dims == (2, 3, 4) and am.data.dtype == np.float64 and
          np.array_equal(am.data, want), "added_mass values exact")
    check(am.attrs["units"] == "kg", "units attribute")
    ex = db["hydro/excitation"]
    parts = [1.0 / (k + 1) if k != 3 else -0.0 for k in range(8)]
    want = np.array([complex(parts[2 * i], parts[2 * i + 1]) for i in range(4)]).reshape(2, 2)
    check(ex.data.dtype == np.complex128 and np.array_equal(ex.data, want), "c128 values")
    check(math.copysign(1, ex.data[0, 1].imag) < 0, "negative zero kept")
    idx = db["body/index"]
    check(idx.data.dtype == np.int64 and idx.data.tolist() == [-2**63, 42, 2**63 - 1], "i64")
    note = db["note"]
    check(note.type == "text" and note.data == 'caf\u00e9 "quoted" back\\slash\ttab\nline 2',
          "text")
    check(note.attrs["description"] == 'a "text" record', "text attribute")
    check(db["empty"].data.shape == (0, 6), "empty array")
    sp = db["special"].data
    check(math.isnan(sp[0]) and sp[1] == math.inf and sp[2] == -math.inf and sp[3] == 0.1,
          "nonfinite values")


def test_hydro(path, keep):
    db = hdb.read(path)
    omega = [0.2, 0.4, 0.6, 0.8, 1.0]
    check(db["hydro/omega"].data.tolist() == [omega[q] for q in keep], "omega")
    a = db["hydro/added_mass"].data
    check(a.shape == (len(keep), 6, 6), "added_mass shape")
    want = np.array([[(1 * 1000 + w * 100 + k) / 7.0 for k in range(36)] for w in keep])
    check(np.array_equal(a.reshape(len(keep), 36), want), "added_mass values")
    x = db["hydro/excitation"].data
    ok = all(x[o, q, i] == complex((1000 * (3 + o) + 100 * w + 2 * i) / 7.0,
                                   (1000 * (3 + o) + 100 * w + 2 * i + 1) / 7.0)
             for o in range(2) for q, w in enumerate(keep) for i in range(6))
    check(ok, "excitation values")
    check(db["env/depth"].data == math.inf, "infinite depth")


def test_damage(path, work):
    raw = open(path, "rb").read()
    check(len(hdb.read(io.BytesIO(raw))) == 7, "read from a file object")
    for pos in (0, 9, 30, 40, 60, 200, len(raw) // 2, len(raw) - 30, len(raw) - 3):
        bad = bytearray(raw)
        bad[pos] ^= 0x10
        raises(lambda: hdb.read(io.BytesIO(bytes(bad))), "flipped byte %d" % pos)
    for n in (0, 5, 31, 33, 100, len(raw) - 20, len(raw) - 1):
        raises(lambda: hdb.read(io.BytesIO(raw[:n])), "truncated to %d bytes" % n)
    raises(lambda: hdb.read(io.BytesIO(raw + b"x")), "trailing byte")
    newer = bytearray(raw)
    newer[8] = 2
    try:
        hdb.read(io.BytesIO(bytes(newer)))
        check(False, "newer major version refused")
    except hdb.HDBError as e:
        check("newer" in str(e), "newer major version message")
    # a newer minor version is accepted (the header hash must be redone)
    minor = bytearray(raw[:32])
    minor[10] = 7
    minor[24:32] = hdb.xxh64_pure(bytes(minor[:24])).to_bytes(8, "little")
    check(len(hdb.read(io.BytesIO(bytes(minor) + raw[32:]))) == 7, "newer minor accepted")
    # a damaged payload goes unnoticed only without verification
    pos = raw.index(b"hydro/added_mass") + 40
    bad = bytearray(raw)
    bad[pos] ^= 1
    check(len(hdb.read(io.BytesIO(bytes(bad)), verify=False)) == 7, "verify=False skips hashes")


def main():
    rho, testsets, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    subprocess.run([testsets, work], check=True)
    test_xxh64()
    # the pure implementation verifies every record of the C-written files
    hdb_xxh64 = hdb.xxh64
    hdb.xxh64 = hdb.xxh64_pure
    test_rho(rho)
    test_sample(os.path.join(work, "sample.hdb"))
    test_hydro(os.path.join(work, "whole.hdb"), [0, 1, 2, 3, 4])
    test_hydro(os.path.join(work, "lo.hdb"), [1, 3])
    test_damage(os.path.join(work, "sample.hdb"), work)
    hdb.xxh64 = hdb_xxh64
    test_sample(os.path.join(work, "sample.hdb"))
    out = subprocess.run([sys.executable, os.path.join(os.path.dirname(hdb.__file__), "hdb.py"),
                          rho], capture_output=True, text=True)
    check(out.returncode == 0 and out.stdout.split() == ["env/rho", "f64", "scalar", "kg/m^3"],
          "hdb.py as a program: %r" % out.stdout)
    print("%d failure(s)" % len(failures) if failures else "ok")
    return 1 if failures else 0


sys.exit(main())
