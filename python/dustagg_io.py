#!/usr/bin/env python3
"""Read dustagg aggregate files (.agg, format version 1) with numpy alone; see docs/formats.md.

    import dustagg_io
    agg = dustagg_io.read("sphere.agg")
    agg.header["kind"]            # "aggregate" or "periodic_cell"
    x = agg["x"]                  # (N, 3) float64 positions, code units (delta_c)
    x_m = x * agg.header["units"]["length_m"]
    pairs = agg["contact_pair"]   # (Nc, 2) int32 monomer indices
    z = agg.coordination()        # contacts per monomer

Run as a script for a summary: python3 python/dustagg_io.py FILE.agg
"""
import json
import struct
import sys

import numpy as np

MAGIC = b"DUSTAGG-AGGREGATE\n"
SUPPORTED_VERSION = 1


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


def read(path):
    with open(path, "rb") as f:
        raw = f.read()
    if not raw.startswith(MAGIC):
        raise ValueError(f"{path}: not a dustagg aggregate file (bad magic)")
    pos = len(MAGIC)
    if len(raw) < pos + 8:
        raise ValueError(f"{path}: truncated header")
    (hlen,) = struct.unpack_from("<Q", raw, pos)
    pos += 8
    if len(raw) < pos + hlen:
        raise ValueError(f"{path}: truncated header")
    header = json.loads(raw[pos:pos + hlen].decode("utf-8"))
    pos += hlen
    if header["format_version"] > SUPPORTED_VERSION:
        raise ValueError(f"{path}: format version {header['format_version']} is newer than this reader")
    arrays = {}
    for a in header["arrays"]:
        dtype = np.dtype(a["dtype"])
        rows, cols = a["shape"]
        start = pos + a["offset"]
        count = rows * cols
        if len(raw) < start + count * dtype.itemsize:
            raise ValueError(f"{path}: truncated in array '{a['name']}'")
        arr = np.frombuffer(raw, dtype=dtype, count=count, offset=start)
        arrays[a["name"]] = arr.reshape(rows, cols) if cols > 1 else arr.copy()
    return Aggregate(header, arrays)


def main(argv):
    if len(argv) != 1:
        print(__doc__)
        return 2
    agg = read(argv[0])
    h = agg.header
    r1 = h["material"]["r1_m"] / h["units"]["length_m"]
    print(f"{argv[0]}: {h['kind']}, {agg.n} monomers, {h['contacts']} contacts, material {h['material']['name']}")
    print(f"  mean coordination {2 * h['contacts'] / agg.n:.4f}, R_g {agg.radius_of_gyration() / r1:.3f} r1")
    if h["box"]["periodic"]:
        L = h["box"]["L"]
        print(f"  cell side {L / r1:.4f} r1, filling factor {agg.n * 4 * np.pi / 3 * r1 ** 3 / L ** 3:.5f}")
    print("  history: " + " -> ".join(p["step"] for p in h["provenance"]))
    print("  arrays: " + ", ".join(f"{k}{tuple(v.shape)}" for k, v in agg.arrays.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
