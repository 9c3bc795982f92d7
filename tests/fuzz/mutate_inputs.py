#!/usr/bin/env python3
"""Seeded mutation test of every input dustagg reads (docs/reliability.md): .agg files (aimed
header mutations with a valid checksum, so that each reaches its own check; random flips,
truncations and insertions), files of the previous format version, material and study TOML, and
command-line values. Each case must end with exit 0 and a valid result, or exit 2, one line
`dustagg: error: ...` and no output left behind. Usage: mutate_inputs.py BIN WORKDIR [SEED]."""
import json
import math
import os
import random
import shutil
import struct
import subprocess
import sys
import warnings

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import records  # noqa: E402

BIN, W = sys.argv[1], sys.argv[2]
SEED = int(sys.argv[3]) if len(sys.argv) > 3 else 17
SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
rng = random.Random(SEED)
failures, counts = [], {}


def run(args, timeout=60):
    p = subprocess.run([BIN] + args, capture_output=True, text=True, timeout=timeout, errors="replace")
    return p.returncode, p.stdout, p.stderr


def leftovers(out):
    left = [f for f in os.listdir(W) if ".tmp." in f]
    if out and os.path.exists(out):
        left.append(os.path.basename(out))
    return left


def check(kind, name, args, out=None, want=(0, 2), valid=None, warnings_ok=False):
    """One case: the exit status is in `want`; 2 comes with one error line and no output."""
    counts[kind] = counts.get(kind, 0) + 1
    try:
        rc, so, se = run(args)
    except subprocess.TimeoutExpired:
        failures.append(f"{kind}/{name}: timed out")
        return None
    lines = [l for l in se.splitlines() if l.strip()]
    if warnings_ok:
        lines = [l for l in lines if not l.startswith("dustagg: warning: ")]
    if rc not in want:
        failures.append(f"{kind}/{name}: exit {rc}, want {want}: {se.strip()[-300:]}")
    elif rc == 2:
        if len(lines) != 1 or not lines[0].startswith("dustagg: error: "):
            failures.append(f"{kind}/{name}: stderr is not one error line: {se.strip()[-300:]}")
        elif leftovers(out):
            failures.append(f"{kind}/{name}: left output {leftovers(out)}")
    elif rc == 0 and valid is not None and not valid(so):
        failures.append(f"{kind}/{name}: exit 0 without a valid result")
    if out and os.path.isdir(out):
        shutil.rmtree(out)
    elif out and os.path.exists(out):
        os.remove(out)
    return rc, se


def valid_json(so):
    try:
        json.loads(so)
        return True
    except ValueError:
        return False


def write(name, raw):
    p = os.path.join(W, name)
    with open(p, "wb") as f:
        f.write(raw)
    return p


# --- inputs -------------------------------------------------------------------------------
agg = os.path.join(W, "b.agg")
rc, _, se = run(["bcca", "--monomers", "32", "--seed", "3", "-o", agg])
assert rc == 0, se
raw = open(agg, "rb").read()
magic, header, data = records.split(raw)
n, nc = header["monomers"], header["contacts"]
assert nc > 0


def agg_case(kind, name, blob, want=(2,)):
    p = write("m.agg", blob)
    # The Python reader makes the same checks: it refuses what dustagg refuses.
    try:
        records.dustagg_io.read(p)
        if want == (2,):
            failures.append(f"{kind}/{name}: python/dustagg_io.py accepted it")
    except records.dustagg_io.FileError:
        pass
    except Exception as e:  # noqa: BLE001 - anything else is a reader bug
        failures.append(f"{kind}/{name}: python/dustagg_io.py raised {type(e).__name__}: {e}")
    if counts.get(kind, 0) % 2:
        check(kind, name, ["export", p, "-o", os.path.join(W, "m.vtp")], out=os.path.join(W, "m.vtp"), want=want)
    else:
        check(kind, name, ["info", p, "--json"], want=want, valid=valid_json)


def with_header(**changes):
    h = json.loads(json.dumps(header))
    for k, v in changes.items():
        if v is None:
            h.pop(k, None)
        else:
            h[k] = v
    return h


def table_change(name, **changes):
    h = with_header()
    e = records.array(h, name)
    e.update(changes)
    return h


def value_change(name, index, fmt, value):
    d = bytearray(data)
    e = records.array(header, name)
    size = struct.calcsize(fmt)
    d[e["offset"] + index * size:e["offset"] + (index + 1) * size] = struct.pack(fmt, value)
    return bytes(d)


x, v, pair = (records.array(header, k) for k in ("x", "v", "contact_pair"))
aimed = {
    "x as <f4": (table_change("x", dtype="<f4"), data),
    "x as >f8": (table_change("x", dtype=">f8"), data),
    "contact_pair as <i8": (table_change("contact_pair", dtype="<i8"), data),
    "unknown dtype": (table_change("v", dtype="float128"), data),
    "dtype not a string": (table_change("v", dtype=8), data),
    "x one row more": (table_change("x", shape=[n + 1, 3]), data),
    "x one row less": (table_change("x", shape=[n - 1, 3]), data),
    "x as (N, 2)": (table_change("x", shape=[n, 2]), data),
    "shape of rank 1": (table_change("x", shape=[3 * n]), data),
    "negative shape": (table_change("x", shape=[-n, 3]), data),
    "v offset +8": (table_change("v", offset=v["offset"] + 8), data),
    "v overlapping x": (table_change("v", offset=x["offset"]), data),
    "offset past the data": (table_change("body", offset=header["data_bytes"] + 1), data),
    "negative offset": (table_change("x", offset=-8), data),
    "x missing": ({**with_header(), "arrays": [a for a in header["arrays"] if a["name"] != "x"]}, data),
    "x twice": ({**with_header(), "arrays": header["arrays"] + [x]}, data),
    "arrays not a list": (with_header(arrays={"x": 1}), data),
    "10^12 monomers": (with_header(monomers=10**12), data),
    "10^12 rows in the table": (table_change("x", shape=[10**12, 3]), data),
    "2^64 rows": (table_change("x", shape=[2**64 - 1, 3]), data),
    "monomers + 1": (with_header(monomers=n + 1), data),
    "contacts + 1": (with_header(contacts=nc + 1), data),
    "negative contacts": (with_header(contacts=-1), data),
    "monomers as text": (with_header(monomers=str(n)), data),
    "data_bytes + 1": (with_header(data_bytes=header["data_bytes"] + 1), data),
    "data_bytes - 1": (with_header(data_bytes=header["data_bytes"] - 1), data),
    "trailing bytes": (with_header(), data + b"\0" * 8),
    "missing data byte": (with_header(), data[:-1]),
    "format_version 0": (with_header(format_version=0), data),
    "format_version -1": (with_header(format_version=-1), data),
    "format_version 3": (with_header(format_version=3), data),
    "format_version 1.5": (with_header(format_version=1.5), data),
    "format_version text": (with_header(format_version="2"), data),
    "format other": (with_header(format="dustagg-cell"), data),
    "format missing": (with_header(format=None), data),
    "kind periodic_cell on an open box": (with_header(kind="periodic_cell"), data),
    "kind unknown": (with_header(kind="blob"), data),
    "periodic box without a side": (with_header(box={"periodic": True, "L": 0, "Ldot": 0}), data),
    "box periodic as text": (with_header(box={"periodic": "yes", "L": 0, "Ldot": 0}), data),
    "material r1 negative": (with_header(material={**header["material"], "r1_m": -1e-7}), data),
    "material poisson 0.7": (with_header(material={**header["material"], "poisson": 0.7}), data),
    "material twist unknown": (with_header(material={**header["material"], "twist_stiffness": "stiff"}), data),
    "material missing": (with_header(material=None), data),
    "NaN position": (with_header(), value_change("x", 0, "<d", math.nan)),
    "inf velocity": (with_header(), value_change("v", 4, "<d", math.inf)),
    "NaN contact state": (with_header(), value_change("contact_state", 3, "<d", math.nan)),
    "-inf contact books": (with_header(), value_change("contact_dissipated", 0, "<d", -math.inf)),
    "contact to monomer N": (with_header(), value_change("contact_pair", 1, "<i", n)),
    "contact to monomer -1": (with_header(), value_change("contact_pair", 0, "<i", -1)),
    "self contact": (with_header(), value_change("contact_pair", 1, "<i", struct.unpack_from(
        "<i", data, pair["offset"])[0])),
    "image shift in an open box": (with_header(), value_change("contact_shift", 0, "<i", 1)),
}
# A contact given twice: the second contact becomes a copy of the first.
d = bytearray(data)
d[pair["offset"] + 8:pair["offset"] + 16] = d[pair["offset"]:pair["offset"] + 8]
aimed["duplicate contact"] = (with_header(), bytes(d))
for name, (h, d) in aimed.items():
    agg_case("agg-aimed", name, records.join(magic, h, d))
# The checksum itself: absent from a version 2 file, malformed, wrong.
agg_case("agg-aimed", "checksum removed", records.join(magic, with_header(), data, sign=False))
signed = records.join(magic, with_header(), data)
agg_case("agg-aimed", "checksum in capitals", signed.replace(signed[signed.index(b"xxh64:"):][:22],
                                                             signed[signed.index(b"xxh64:"):][:22].upper()))
agg_case("agg-aimed", "header a JSON list", magic + struct.pack("<Q", 2) + b"[]" + data)
agg_case("agg-aimed", "header length past the end", magic + struct.pack("<Q", 2**62) + raw[len(magic) + 8:])
agg_case("agg-aimed", "empty file", b"")
agg_case("agg-aimed", "magic only", magic)

# Random damage, checksum left as written: every one must be refused.
for k in range(100):
    b = bytearray(raw)
    what = rng.choice(["flip", "flip", "flip", "byte", "truncate", "insert", "delete"])
    pos = rng.randrange(len(b))
    if what == "flip":
        for _ in range(rng.randint(1, 4)):
            q = rng.randrange(len(b))
            b[q] ^= 1 << rng.randrange(8)
    elif what == "byte":
        old = b[pos]
        b[pos] = rng.choice([c for c in range(256) if c != old])
    elif what == "truncate":
        del b[pos:]
    elif what == "insert":
        b[pos:pos] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 16)))
    else:
        del b[pos:pos + rng.randint(1, 16)]
    agg_case("agg-random", f"{what}@{pos}", bytes(b))

# The previous format (version 1, no checksum) still reads, with a warning.
legacy = records.join(magic, with_header(format_version=1), data, sign=False)
try:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        records.dustagg_io.read(write("v1.agg", legacy))
    if not caught:
        failures.append("agg-v1: python/dustagg_io.py gave no warning for a file without checksum")
except records.dustagg_io.FileError as e:
    failures.append(f"agg-v1: python/dustagg_io.py refused a version 1 file: {e}")
r = check("agg-v1", "version 1 file", ["info", write("v1.agg", legacy), "--json"], want=(0,), valid=valid_json,
          warnings_ok=True)
if r and "warning" not in r[1]:
    failures.append("agg-v1: no warning that the file has no checksum")

# --- material and study TOML -------------------------------------------------------------
def mutate_toml(lines, i, ops, values):
    """One mutation of line i (or of the whole text): (what was done, the text)."""
    ls = list(lines)
    op = rng.choice(ops)
    if op == "value":
        ls[i] = ls[i].split("=")[0] + "= " + rng.choice(values)
    elif op == "drop":
        del ls[i]
    elif op == "dup":
        ls.insert(i, ls[i])
    elif op == "key":
        ls[i] = ls[i].replace("_", "__", 1)
    text = "\n".join(ls) + "\n"
    if op == "truncate":
        text = text[:rng.randrange(len(text))]
    if op == "garbage":
        text = text[:rng.randrange(len(text))] + "\x00\xff[[" + text
    return op, text


material = open(os.path.join(SRC, "tests", "fuzz", "ice.toml")).read().splitlines()
values = ["nan", "inf", "-inf", "-1", "0", "1e400", "\"x\"", "[1, 2]", "true", "1e-300", "0.49", "", "{}"]
for k in range(30):
    op, text = mutate_toml(material, rng.randrange(1, len(material)),
                           ["value", "value", "drop", "dup", "key", "truncate", "garbage"], values)
    p = write("m.toml", text.encode("utf-8", "surrogateescape"))
    check("material-toml", f"{op}:{k}", ["material", "--file", p, "--json"], valid=valid_json)

study = open(os.path.join(SRC, "studies", "tiny.toml")).read().splitlines()
svalues = ["nan", "-1", "0", "1e400", "\"x\"", "[]", "[0.5, 0.5]", "[-2.0]", "true", "1e9", "{}"]
settings = [j for j, line in enumerate(study) if "=" in line and not line.startswith("#")]
for k in range(24):
    op, text = mutate_toml(study, rng.choice(settings), ["value", "value", "drop", "dup", "truncate"], svalues)
    p = write("s.toml", text.encode())
    out = os.path.join(W, f"study{k}")
    check("study-toml", f"{op}:{k}", ["study", "slurm", p, "-o", out], out=out)

# Whole-number keys beyond their integer range or fractional: refused (exit 2), not cast (the
# libFuzzer harness found `bcca_monomers = 2E56`, an undefined conversion).
for key in ("seed", "samples", "bcca_monomers", "bootstrap"):
    for bad in ("2E56", "2.5", "-3"):
        lines = [l.split("=")[0] + "= " + bad if l.split("=")[0].strip() == key else l for l in study]
        if not any(l.split("=")[0].strip() == key for l in study):
            table = "[analysis]" if key == "bootstrap" else "[study]"
            at = lines.index(table) + 1 if table in lines else len(lines)
            if table not in lines:
                lines.append(table); at = len(lines)
            lines.insert(at, f"{key} = {bad}")
        out = os.path.join(W, "study-whole")
        check("study-toml", f"whole:{key}={bad}", ["study", "slurm", write("s.toml", ("\n".join(lines) + "\n").encode()), "-o", out],
              out=out, want=(2,))

# --- command-line values --------------------------------------------------------------------
cli_values = ["nan", "inf", "-inf", "-1", "0", "1e400", "abc", "", "1,2", "0x10", "--", "2", "-0", "1e-320"]
commands = [
    lambda val: ["pair", "--velocity", val],
    lambda val: ["pair", "--velocity", "4", "--dt", val],
    lambda val: ["pair", "--velocity", "4", "--impact-parameter", val],
    lambda val: ["material", "--preset", val],
    lambda val: ["bcca", "--monomers", val, "--seed", "1", "-o", os.path.join(W, "c.agg")],
    lambda val: ["bcca", "--monomers", "8", "--seed", val, "-o", os.path.join(W, "c.agg")],
    lambda val: ["cpe", "--radius", val, "--phi", "0.3", "--seed", "1", "--no-relax", "-o", os.path.join(W, "c.agg")],
    lambda val: ["cpe", "--radius", "3", "--phi", val, "--seed", "1", "--no-relax", "-o", os.path.join(W, "c.agg")],
    lambda val: ["info", agg, "--json", val],
    lambda val: ["export", val, "-o", os.path.join(W, "c.agg")],
    lambda val: ["disk", "--m-v1", val],
    lambda val: ["report", val],
    lambda val: [val],
]
for k in range(60):
    make = rng.choice(commands)
    val = rng.choice(cli_values)
    args = make(val)
    out = os.path.join(W, "c.agg") if os.path.join(W, "c.agg") in args else None
    check("command-line", " ".join(args[:4]), args, out=out)

print("; ".join(f"{k} {v}" for k, v in counts.items()))
if failures:
    print("\n".join("FAIL " + f for f in failures))
    sys.exit(1)
print(f"fuzz: {sum(counts.values())} mutated inputs, every one exit 0 with a valid result or exit 2 with one error line")
