#!/usr/bin/env python3
"""Read dustagg files (.agg format versions 1-2, checkpoints) with numpy alone; see docs/formats.md.

    import dustagg_io
    agg = dustagg_io.read("sphere.agg")
    agg.header["kind"]            # "aggregate" or "periodic_cell"
    x = agg["x"]                  # (N, 3) float64 positions, code units (delta_c)
    x_m = x * agg.header["units"]["length_m"]
    pairs = agg["contact_pair"]   # (Nc, 2) int32 monomer indices
    z = agg.coordination()        # contacts per monomer

Run as a script for a summary: python3 python/dustagg_io.py FILE.agg

The reader makes the checks of the C++ one (src/dustagg/io/record.cpp, aggregate_file.cpp):
framing, format and version, the XXH64 checksum of the whole file, the arrays table against the
file's size (name, dtype, shape, offset), the dtype and shape of each array against the header's
counts, finite values and valid contacts. Any problem raises FileError (a ValueError) naming the
file and the array; a version 1 file (no checksum) reads with a warning.
"""
import json
import math
import struct
import sys
import warnings

import numpy as np

AGGREGATE = (b"DUSTAGG-AGGREGATE\n", "dustagg-aggregate", 2, 2)  # magic, format, version, checksum since
CHECKPOINT = (b"DUSTAGG-CHECKPOINT\n", "dustagg-checkpoint", 1, 1)
SUPPORTED_VERSION = AGGREGATE[2]
DTYPES = {"<f8": 8, "<i8": 8, "<u8": 8, "<f4": 4, "<i4": 4, "<u4": 4, "|u1": 1, "|i1": 1}
CHECKSUM_KEY = b',"checksum":"xxh64:'
DIGITS = 16
INT32_MAX = 2**31 - 1
# The arrays of monomers (N rows) and contacts (N_c rows): dtype and columns.
MONOMER_ARRAYS = {"x": ("<f8", 3), "v": ("<f8", 3), "omega": ("<f8", 3), "force": ("<f8", 3), "torque": ("<f8", 3),
                  "id": ("<i4", 1), "body": ("|u1", 1)}
CONTACT_ARRAYS = {"contact_pair": ("<i4", 2), "contact_state": ("<f8", 10), "contact_shift": ("<i4", 3),
                  "contact_dissipated": ("<f8", 5)}


class FileError(ValueError):
    """A file that is not what it claims: the message names the file and what is wrong."""


try:
    import xxhash  # Debian: python3-xxhash

    def xxh64(data):
        return xxhash.xxh64_intdigest(data)
except ImportError:  # the same function in plain Python (slower): the check never depends on an extra
    _P1, _P2, _P3, _P4, _P5 = (11400714785074694791, 14029467366897019727, 1609587929392839161,
                               9650029242287828579, 2870177450012600261)
    _M = (1 << 64) - 1

    def _rotl(x, r):
        return ((x << r) | (x >> (64 - r))) & _M

    def _round(acc, lane):
        return (_rotl((acc + lane * _P2) & _M, 31) * _P1) & _M

    def xxh64(data):
        data = bytes(data)
        n, i = len(data), 0
        if n >= 32:
            v = [(_P1 + _P2) & _M, _P2, 0, (-_P1) & _M]
            stripes = n // 32
            lanes = struct.unpack_from(f"<{4 * stripes}Q", data)
            for s in range(stripes):
                for k in range(4):
                    v[k] = _round(v[k], lanes[4 * s + k])
            i = 32 * stripes
            h = (_rotl(v[0], 1) + _rotl(v[1], 7) + _rotl(v[2], 12) + _rotl(v[3], 18)) & _M
            for k in range(4):
                h = (((h ^ _round(0, v[k])) * _P1) + _P4) & _M
        else:
            h = _P5
        h = (h + n) & _M
        while i + 8 <= n:
            h ^= _round(0, struct.unpack_from("<Q", data, i)[0])
            h = (_rotl(h, 27) * _P1 + _P4) & _M
            i += 8
        if i + 4 <= n:
            h ^= (struct.unpack_from("<I", data, i)[0] * _P1) & _M
            h = (_rotl(h, 23) * _P2 + _P3) & _M
            i += 4
        while i < n:
            h ^= (data[i] * _P5) & _M
            h = (_rotl(h, 11) * _P1) & _M
            i += 1
        h ^= h >> 33
        h = (h * _P2) & _M
        h ^= h >> 29
        h = (h * _P3) & _M
        return h ^ (h >> 32)


class Aggregate:
    """Header (dict) and named arrays (numpy, in file order)."""

    def __init__(self, header, arrays):
        self.header = header
        self.arrays = arrays

    def __getitem__(self, name):
        return self.arrays[name]

    @property
    def n(self):
        return self.header["monomers"]

    def coordination(self):
        z = np.zeros(self.n, dtype=np.int64)
        pairs = self.arrays["contact_pair"]
        np.add.at(z, pairs[:, 0], 1)
        np.add.at(z, pairs[:, 1], 1)
        return z

    def radius_of_gyration(self):
        x = self.arrays["x"]
        return float(np.sqrt(((x - x.mean(axis=0)) ** 2).sum(axis=1).mean()))


def _is_int(v):
    return isinstance(v, int) and not isinstance(v, bool)


def read_record(path, kind=AGGREGATE):
    """The header and the arrays table's arrays of a record (.agg or checkpoint), all checks made."""
    magic, fmt, version, checksum_since = kind

    def fail(what):
        raise FileError(f"{path}: {what}")

    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError as e:
        fail(f"cannot open ({e.strerror})")
    if not raw.startswith(magic):
        fail(f"not a {fmt} file (bad magic)")
    pos = len(magic)
    if len(raw) < pos + 8:
        fail("truncated before the header length")
    (hlen,) = struct.unpack_from("<Q", raw, pos)
    pos += 8
    if hlen > len(raw) - pos:
        fail(f"truncated header (claims {hlen} bytes)")
    text = raw[pos:pos + hlen]
    try:
        header = json.loads(text.decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        fail("corrupt header (not a JSON object)")
    if not isinstance(header, dict):
        fail("corrupt header (not a JSON object)")
    data_begin = pos + hlen
    if header.get("format") != fmt:
        fail(f"header's format is {json.dumps(header.get('format'))}, expected \"{fmt}\"")
    ver = header.get("format_version")
    if not _is_int(ver):
        fail("format_version is not an integer")
    if ver > version:
        fail(f"format version {ver} is newer than this reader supports ({version}); upgrade dustagg")
    if ver < 1:
        fail(f"invalid format_version {ver}")
    if "checksum" in header:
        suffix = len(CHECKSUM_KEY) + DIGITS + 2
        digits = text[-DIGITS - 2:-2]
        if (len(text) < suffix or text[-suffix:-DIGITS - 2] != CHECKSUM_KEY or text[-2:] != b'"}'
                or header["checksum"] != "xxh64:" + digits.decode("latin-1")):
            fail('checksum field is malformed (not the header\'s last key "xxh64:<16 hex digits>")')
        at = data_begin - DIGITS - 2
        computed = "%016x" % xxh64(raw[:at] + b"0" * DIGITS + raw[at + DIGITS:])
        if digits.decode("latin-1") != computed:
            fail(f"checksum mismatch (stored {digits.decode('latin-1')}, computed {computed}): "
                 "the file was changed or damaged after it was written")
    elif ver >= checksum_since:
        fail(f"has no checksum, which format version {ver} requires (damaged header?)")
    else:
        warnings.warn(f"{path}: no checksum (format version {ver}, written before checksums): "
                      "corruption cannot be detected", stacklevel=2)
    data_bytes = header.get("data_bytes")
    if not _is_int(data_bytes) or data_bytes < 0:
        fail("header field 'data_bytes' is not a non-negative integer")
    have = len(raw) - data_begin
    if data_bytes < have:
        fail(f"{have - data_bytes} trailing bytes after the data block of {data_bytes} bytes")
    if data_bytes > have:
        fail(f"truncated: the data block has {have} of its {data_bytes} bytes")
    table = header.get("arrays")
    if not isinstance(table, list):
        fail("the arrays table is not a list")
    arrays, spans = {}, []
    for e in table:
        if not isinstance(e, dict) or not isinstance(e.get("name"), str) or not e["name"]:
            fail("an entry of the arrays table has no name")
        name = e["name"]
        where = f"array '{name}'"
        if name in arrays:
            fail(f"{where} appears twice in the arrays table")
        dtype = e.get("dtype")
        if not isinstance(dtype, str) or dtype not in DTYPES:
            fail(f"{where}: unknown dtype {json.dumps(dtype)}")
        shape = e.get("shape")
        if not (isinstance(shape, list) and len(shape) == 2 and all(_is_int(s) and s >= 0 for s in shape)):
            fail(f"{where}: shape {json.dumps(shape)} is not [rows, cols]")
        off = e.get("offset")
        if not _is_int(off) or off < 0 or off > data_bytes:
            fail(f"{where}: offset {json.dumps(off)} outside the data block")
        nbytes = shape[0] * shape[1] * DTYPES[dtype]
        if nbytes > data_bytes - off:
            fail(f"{where}: shape {shape} at offset {off} does not fit in the data block of {data_bytes} bytes")
        if nbytes:
            spans.append((off, nbytes, name))
        arrays[name] = np.frombuffer(raw, dtype=np.dtype(dtype), count=shape[0] * shape[1],
                                     offset=data_begin + off).reshape(shape)
    spans.sort()
    for (o1, n1, a), (o2, _, b) in zip(spans, spans[1:]):
        if o2 < o1 + n1:
            fail(f"arrays '{a}' and '{b}' overlap")
    return header, arrays


def check_state_arrays(path, arrays, n, nc, periodic, L):
    """The monomer and contact arrays: dtype and shape for n and nc, values finite, contacts valid."""
    def fail(what):
        raise FileError(f"{path}: {what}")

    for table, rows in ((MONOMER_ARRAYS, n), (CONTACT_ARRAYS, nc)):
        for name, (dtype, cols) in table.items():
            if name not in arrays:
                fail(f"lacks the array '{name}'")
            a = arrays[name]
            if a.dtype.str != np.dtype(dtype).str:
                fail(f"array '{name}' has dtype {a.dtype.str}; this reader needs {dtype}")
            if a.shape != (rows, cols):
                fail(f"array '{name}' has shape [{a.shape[0]}, {a.shape[1]}]; the header's counts need [{rows}, {cols}]")
    for name in ("x", "v", "omega", "force", "torque", "contact_state", "contact_dissipated"):
        if not np.isfinite(arrays[name]).all():
            fail(f"array '{name}' holds a non-finite value")
    if periodic and ((arrays["x"] < -L) | (arrays["x"] > 2 * L)).any():
        fail(f"a monomer lies far outside the periodic cell [0, {L})")
    p = arrays["contact_pair"].astype(np.int64)
    if nc:
        bad = (p < 0) | (p >= n)
        if bad.any():
            k = int(np.nonzero(bad.any(axis=1))[0][0])
            fail(f"contact {k} refers to a monomer that does not exist ({p[k, 0]}, {p[k, 1]})")
        if (p[:, 0] == p[:, 1]).any():
            k = int(np.nonzero(p[:, 0] == p[:, 1])[0][0])
            fail(f"contact {k} joins monomer {p[k, 0]} to itself")
        if not periodic and (arrays["contact_shift"] != 0).any():
            fail("a contact has a periodic image shift in an open box")
        keys = np.sort(np.stack([p.min(axis=1), p.max(axis=1)], axis=1).view([("a", "<i8"), ("b", "<i8")]).ravel())
        if (keys[1:] == keys[:-1]).any():
            fail("two monomers are in contact twice")


def _count(path, obj, key):
    v = obj.get(key) if isinstance(obj, dict) else None
    if not _is_int(v) or not 0 <= v <= INT32_MAX:
        raise FileError(f"{path}: header field '{key}' is not an integer in [0, {INT32_MAX}]")
    return v


def _box(path, h):
    b = h.get("box")
    if not isinstance(b, dict) or not isinstance(b.get("periodic"), bool):
        raise FileError(f"{path}: box periodic is not true or false")
    for k in ("L", "Ldot"):
        if not isinstance(b.get(k), (int, float)) or isinstance(b.get(k), bool) or not math.isfinite(b[k]):
            raise FileError(f"{path}: header field '{k}' of box is not a number")
    if b["periodic"] and not b["L"] > 0:
        raise FileError(f"{path}: periodic cell with a non-positive side")
    if b["L"] < 0:
        raise FileError(f"{path}: box side is negative")
    return b["periodic"], float(b["L"])


def read(path):
    """An aggregate file (.agg), every check made; FileError on any problem."""
    header, arrays = read_record(path, AGGREGATE)

    def fail(what):
        raise FileError(f"{path}: {what}")

    kind = header.get("kind")
    if kind not in ("aggregate", "periodic_cell"):
        fail(f"kind {json.dumps(kind)} is unknown (aggregate, periodic_cell)")
    m = header.get("material")
    if not isinstance(m, dict) or not isinstance(m.get("name"), str):
        fail("header lacks material field 'name'")
    for k in ("r1_m", "rho_kg_m3", "gamma_J_m2", "young_Pa", "xi_crit_m"):
        v = m.get(k)
        if not isinstance(v, (int, float)) or isinstance(v, bool) or not (v > 0 and math.isfinite(v)):
            fail(f"material {k} = {v} must be positive")
    p = m.get("poisson")
    if not isinstance(p, (int, float)) or isinstance(p, bool) or not -1 < p < 0.5:
        fail(f"material poisson = {p} outside (-1, 0.5)")
    if m.get("twist_stiffness") not in ("two_body", "material_shear", "seizinger"):
        fail(f"material twist_stiffness {json.dumps(m.get('twist_stiffness'))} is unknown")
    periodic, L = _box(path, header)
    if periodic != (kind == "periodic_cell"):
        fail(f"kind '{kind}' does not match the box (periodic {str(periodic).lower()})")
    n, nc = _count(path, header, "monomers"), _count(path, header, "contacts")
    check_state_arrays(path, arrays, n, nc, periodic, L)
    arrays = {k: (v.copy() if v.shape[1] > 1 else v.ravel().copy()) for k, v in arrays.items()}
    return Aggregate(header, arrays)


def read_checkpoint(path):
    """A checkpoint (collide, compress, relax): header (driver, identity, run, engine) and arrays."""
    header, arrays = read_record(path, CHECKPOINT)
    e = header.get("engine")
    if not isinstance(e, dict):
        raise FileError(f"{path}: header lacks field 'engine'")
    periodic, L = _box(path, e)
    n, nc = _count(path, e, "monomers"), _count(path, e, "contacts")
    check_state_arrays(path, arrays, n, nc, periodic, L)
    return header, arrays


def main(argv):
    if len(argv) != 1:
        print(__doc__)
        return 2
    try:
        agg = read(argv[0])
    except FileError as e:
        print(f"dustagg_io: error: {e}", file=sys.stderr)
        return 2
    h = agg.header
    r1 = h["material"]["r1_m"] / h["units"]["length_m"]
    print(f"{argv[0]}: {h['kind']}, {agg.n} monomers, {h['contacts']} contacts, material {h['material']['name']}")
    if agg.n:
        print(f"  mean coordination {2 * h['contacts'] / agg.n:.4f}, R_g {agg.radius_of_gyration() / r1:.3f} r1")
    if h["box"]["periodic"]:
        L = h["box"]["L"]
        print(f"  cell side {L / r1:.4f} r1, filling factor {agg.n * 4 * np.pi / 3 * r1 ** 3 / L ** 3:.5f}")
    print("  history: " + " -> ".join(p["step"] for p in h.get("provenance", [])))
    print("  arrays: " + ", ".join(f"{k}{tuple(v.shape)}" for k, v in agg.arrays.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
