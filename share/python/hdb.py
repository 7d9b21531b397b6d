"""Reader for hydrokit databases (HDB), the format of share/doc/hdb-format.md.

    import hdb
    db = hdb.read("tanker.hdb")            # dict: name -> Record, stream order
    A = db["hydro/added_mass"].data         # numpy array [nw][6][6]
    for rec in hdb.records(open("x.hdb", "rb")):
        print(rec.name, rec.type, rec.dims, rec.attrs.get("units"))

Needs numpy.  Checksums (XXH64) are verified with the `xxhash` module when it
is installed, else with the pure-Python implementation below (slower, about
a few MB/s); pass verify=False to skip them.  Any damage raises HDBError.

Run as a program, `python3 hdb.py FILE` lists the records like `hdb ls`.
"""
import struct
import sys
from collections import namedtuple

import numpy as np

__all__ = ["HDBError", "Record", "read", "records", "xxh64"]

MAGIC = b"\x89HDB\r\n\x1a\n"
VERSION_MAJOR = 1
MAX_DIMS = 6
TYPES = {1: ("f64", "<f8", 8), 2: ("c128", "<c16", 16), 3: ("i64", "<i8", 8),
         4: ("text", None, 1)}


class HDBError(ValueError):
    """The bytes are not a valid HDB stream (damaged, truncated, too new)."""


Record = namedtuple("Record", "name type dims attrs data")
Record.__doc__ = """One record: name (str), type ('f64', 'c128', 'i64', 'text'),
dims (tuple of int, () for a scalar), attrs (dict str -> str), data (numpy
array of float64, complex128 or int64 with shape dims, or str for text)."""

# ---- XXH64 (from the xxHash specification, doc/xxhash_spec.md) --------------

_M64 = 0xFFFFFFFFFFFFFFFF
_P1 = 0x9E3779B185EBCA87
_P2 = 0xC2B2AE3D27D4EB4F
_P3 = 0x165667B19E3779F9
_P4 = 0x85EBCA77C2B2AE63
_P5 = 0x27D4EB2F165667C5


def _rotl(x, r):
    return ((x << r) | (x >> (64 - r))) & _M64


def _round(acc, lane):
    acc = (acc + lane * _P2) & _M64
    return (_rotl(acc, 31) * _P1) & _M64


def _merge(acc, val):
    acc ^= _round(0, val)
    return (acc * _P1 + _P4) & _M64


def xxh64_pure(data, seed=0):
    """XXH64 of bytes in pure Python."""
    data = bytes(data)
    n = len(data)
    pos = 0
    if n >= 32:
        v1 = (seed + _P1 + _P2) & _M64
        v2 = (seed + _P2) & _M64
        v3 = seed & _M64
        v4 = (seed - _P1) & _M64
        end = n - n % 32
        for a, b, c, d in struct.iter_unpack("<4Q", data[:end]):
            v1 = _round(v1, a)
            v2 = _round(v2, b)
            v3 = _round(v3, c)
            v4 = _round(v4, d)
        pos = end
        acc = (_rotl(v1, 1) + _rotl(v2, 7) + _rotl(v3, 12) + _rotl(v4, 18)) & _M64
        for v in (v1, v2, v3, v4):
            acc = _merge(acc, v)
    else:
        acc = (seed + _P5) & _M64
    acc = (acc + n) & _M64
    while pos + 8 <= n:
        (lane,) = struct.unpack_from("<Q", data, pos)
        acc ^= _round(0, lane)
        acc = (_rotl(acc, 27) * _P1 + _P4) & _M64
        pos += 8
    if pos + 4 <= n:
        (lane,) = struct.unpack_from("<I", data, pos)
        acc ^= (lane * _P1) & _M64
        acc = (_rotl(acc, 23) * _P2 + _P3) & _M64
        pos += 4
    while pos < n:
        acc ^= (data[pos] * _P5) & _M64
        acc = (_rotl(acc, 11) * _P1) & _M64
        pos += 1
    acc ^= acc >> 33
    acc = (acc * _P2) & _M64
    acc ^= acc >> 29
    acc = (acc * _P3) & _M64
    acc ^= acc >> 32
    return acc


try:
    import xxhash as _xxhash

    def xxh64(data):
        """XXH64 of bytes with seed 0 (the xxhash module)."""
        return _xxhash.xxh64(bytes(data), seed=0).intdigest()
except ImportError:  # pragma: no cover - depends on the installation
    def xxh64(data):
        """XXH64 of bytes with seed 0 (pure Python)."""
        return xxh64_pure(data)

# ---- the stream -----------------------------------------------------------------


class _Input:
    """Reads exact byte counts from a file object, for messages."""

    def __init__(self, f, label):
        self.f, self.label, self.offset = f, label, 0

    def take(self, n, what):
        b = self.f.read(n)
        self.offset += len(b)
        if len(b) != n:
            raise HDBError("%s: truncated: stream ends inside %s at byte %d"
                           % (self.label, what, self.offset))
        return b


def _check_hash(inp, hashed, stored, what, verify):
    if verify and xxh64(hashed) != struct.unpack("<Q", stored)[0]:
        raise HDBError("%s: %s checksum mismatch" % (inp.label, what))


def _stream_header(inp, verify):
    h = inp.f.read(32)
    inp.offset += len(h)
    if len(h) == 0:
        raise HDBError("%s: empty input, expected an HDB stream" % inp.label)
    if h[:8] != MAGIC[:len(h[:8])] or len(h) < 8:
        raise HDBError("%s: not an HDB stream (wrong magic bytes)" % inp.label)
    if len(h) < 32:
        raise HDBError("%s: truncated stream header" % inp.label)
    major, minor, order = struct.unpack_from("<HHI", h, 8)
    if major > VERSION_MAJOR:
        raise HDBError("%s: written in HDB format %d.%d, newer than this reader's %d.x"
                       % (inp.label, major, minor, VERSION_MAJOR))
    _check_hash(inp, h[:24], h[24:32], "stream header", verify)
    if major < 1:
        raise HDBError("%s: invalid format version 0" % inp.label)
    if order != 0x04030201 or struct.unpack_from("<d", h, 16)[0] != -370.5:
        raise HDBError("%s: byte-order or float sentinel wrong" % inp.label)


def _parse_attrs(inp, hdr, pos, nattrs, name):
    attrs = {}
    try:
        for _ in range(nattrs):
            (klen,) = struct.unpack_from("<H", hdr, pos)
            key = hdr[pos + 2:pos + 2 + klen].decode("ascii")
            pos += 2 + klen
            (vlen,) = struct.unpack_from("<I", hdr, pos)
            if klen == 0 or pos + 4 + vlen > len(hdr) or key in attrs:
                raise HDBError("%s: record '%s': bad attribute" % (inp.label, name))
            attrs[key] = hdr[pos + 4:pos + 4 + vlen].decode("utf-8")
            pos += 4 + vlen
    except (struct.error, UnicodeDecodeError):
        raise HDBError("%s: record '%s': attributes run past the header or are not UTF-8"
                       % (inp.label, name))
    if pos != len(hdr):
        raise HDBError("%s: record '%s': %d unexplained bytes in the header"
                       % (inp.label, name, len(hdr) - pos))
    return attrs


def _payload(inp, code, dims, p, name, raw):
    tname, dtype, size = TYPES[code]
    count = 1
    for d in dims:
        count *= d
    if p != count * size or (code == 4 and len(dims) != 1):
        raise HDBError("%s: record '%s': payload of %d bytes does not match its dimensions"
                       % (inp.label, name, p))
    if code == 4:
        try:
            return raw.decode("utf-8")
        except UnicodeDecodeError:
            raise HDBError("%s: record '%s': text is not valid UTF-8" % (inp.label, name))
    return np.frombuffer(raw, dtype=dtype).astype(dtype[1:]).reshape(dims)


def _record(inp, fixed, index, names, verify):
    code, ndims, nlen, nattrs, reserved, hlen, p = struct.unpack_from("<BBHHHIQ", fixed, 4)
    if code not in TYPES or ndims > MAX_DIMS or nlen == 0 or reserved != 0 or \
            hlen < 24 + 8 * ndims + nlen or hlen > 24 + 8 * ndims + nlen + 64 * (6 + 255 + 65535):
        raise HDBError("%s: record %d: corrupt record header" % (inp.label, index))
    hdr = fixed + inp.take(hlen - 24, "a record header")
    _check_hash(inp, hdr, inp.take(8, "a record header"), "record %d header" % index, verify)
    dims = struct.unpack_from("<%dQ" % ndims, hdr, 24)
    pos = 24 + 8 * ndims
    try:
        name = hdr[pos:pos + nlen].decode("ascii")
    except UnicodeDecodeError:
        raise HDBError("%s: record %d: invalid record name" % (inp.label, index))
    if name in names:
        raise HDBError("%s: record %d '%s': name appears twice" % (inp.label, index, name))
    names.add(name)
    attrs = _parse_attrs(inp, hdr, pos + nlen, nattrs, name)
    raw = inp.take(p, "a record payload")
    _check_hash(inp, hdr + raw, inp.take(8, "a record checksum"),
                "record %d '%s'" % (index, name), verify)
    data = _payload(inp, code, dims, p, name, raw)
    return Record(name, TYPES[code][0], tuple(dims), attrs, data)


def records(f, verify=True, label=None):
    """Yields the Records of the stream in file object f (opened in binary),
    checking the structure and, with verify, every checksum."""
    inp = _Input(f, label or getattr(f, "name", "stream"))
    _stream_header(inp, verify)
    names = set()
    index = 0
    while True:
        tag = inp.take(4, "the next record (no end record)")
        if tag == b"HEND":
            rest = inp.take(16, "the end record")
            _check_hash(inp, tag + rest[:8], rest[8:], "end record", verify)
            if struct.unpack_from("<Q", rest)[0] != index:
                raise HDBError("%s: end record counts %d records, stream had %d"
                               % (inp.label, struct.unpack_from("<Q", rest)[0], index))
            if f.read(1):
                raise HDBError("%s: bytes after the end record" % inp.label)
            return
        if tag != b"HREC":
            raise HDBError("%s: record %d: no record tag at byte %d (corrupt stream)"
                           % (inp.label, index, inp.offset - 4))
        yield _record(inp, tag + inp.take(20, "a record header"), index, names, verify)
        index += 1


def read(source, verify=True):
    """Reads a whole stream from a path or a binary file object into a dict
    name -> Record, in stream order."""
    if hasattr(source, "read"):
        return {r.name: r for r in records(source, verify)}
    with open(source, "rb") as f:
        return {r.name: r for r in records(f, verify, label=str(source))}


def _shape(dims):
    return "".join("[%d]" % d for d in dims) if dims else "scalar"


def main(argv):
    if len(argv) != 2:
        print("usage: python3 hdb.py FILE", file=sys.stderr)
        return 2
    try:
        src = sys.stdin.buffer if argv[1] == "-" else open(argv[1], "rb")
        with src:
            for r in records(src, label="stdin" if argv[1] == "-" else argv[1]):
                print("%-32s %-4s %-16s %s" % (r.name, r.type, _shape(r.dims),
                                               r.attrs.get("units") or "-"))
    except (OSError, HDBError) as e:
        print("hdb.py: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
