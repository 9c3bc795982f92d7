#!/usr/bin/env bash
# `dustagg export --format gsd|xyz` read back by real clients: the gsd package (Debian's
# python3-gsd, the reader HOOMD-blue and OVITO users script with) and numpy for extended XYZ,
# every field compared with the .agg (python/dustagg_io.py) and `dustagg info --json`; then a
# collision run's snapshots, one frame each, against VTK's own reader of the snapshots; bad input.
set -uo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
py=/usr/bin/python3
fail() { echo "FAIL: $*"; exit 1; }
"$bin" bcca --monomers 512 --seed 3 -o "$w/s.agg" >/dev/null || fail "bcca"
# The same aggregate in motion (a BCCA is at rest): seeded random v and omega, re-signed.
$py - "$src" "$w" <<'PY' || fail "moving copy"
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(sys.argv[1], "tests", "fuzz"))
import records
w = sys.argv[2]
magic, h, data = records.split(open(os.path.join(w, "s.agg"), "rb").read())
data = bytearray(data)
rng = np.random.default_rng(5)
for name in ("v", "omega"):
    a = records.array(h, name)
    n = a["shape"][0] * a["shape"][1]
    data[a["offset"]:a["offset"] + 8 * n] = (rng.standard_normal(n) * 1e-3).astype("<f8").tobytes()
open(os.path.join(w, "m.agg"), "wb").write(records.join(magic, h, bytes(data)))
PY
for agg in s m; do
  "$bin" export "$w/$agg.agg" --format gsd -o "$w/$agg.gsd" >/dev/null || fail "export $agg --format gsd"
  "$bin" export "$w/$agg.agg" --format xyz -o "$w/$agg.xyz" >/dev/null || fail "export $agg --format xyz"
  "$bin" info "$w/$agg.agg" --json >"$w/$agg.json" || fail "info $agg"
done
$py - "$src" "$w" <<'PY' || exit 1
import json, os, sys
import numpy as np
import gsd.hoomd
sys.path.insert(0, os.path.join(sys.argv[1], "python"))
import dustagg_io
w = sys.argv[2]
fails = []
def check(what, ok):
    if not ok:
        fails.append(what)
for name in ("s", "m"):
    agg = dustagg_io.read(os.path.join(w, name + ".agg"))
    info = json.load(open(os.path.join(w, name + ".json")))
    u = agg.header["units"]
    r1 = agg.header["material"]["r1_m"]
    x = agg["x"] * u["length_m"]
    v = agg["v"] * (u["length_m"] / u["time_s"])
    omega = agg["omega"] / u["time_s"]
    body = agg["body"].reshape(-1)
    pairs = agg["contact_pair"]
    # Debian's gsd 2.7 opens with "rb" (newer versions also take "r").
    with gsd.hoomd.open(os.path.join(w, name + ".gsd"), "rb") as t:
        check(f"{name}.gsd: {len(t)} frames, want 1", len(t) == 1)
        f = t[0]
    p, b, log = f.particles, f.bonds, f.log
    check(f"{name}.gsd: N {p.N}, info says {info['monomers']}", p.N == info["monomers"] == agg.n)
    check(f"{name}.gsd: bonds {b.N}, info says {info['contacts']}", b.N == info["contacts"] == len(pairs))
    check(f"{name}.gsd: positions", np.array_equal(p.position, x.astype(np.float32)))
    check(f"{name}.gsd: diameter", np.array_equal(p.diameter, np.full(agg.n, 2 * r1, dtype=np.float32)))
    check(f"{name}.gsd: velocity", np.array_equal(p.velocity, v.astype(np.float32)))
    check(f"{name}.gsd: types {p.types} / typeid",
          [p.types[k] for k in p.typeid] == [f"body{int(k)}" for k in body])
    check(f"{name}.gsd: bonds/group", np.array_equal(b.group, pairs))
    check(f"{name}.gsd: bond types {b.types}", b.types == ["elastic", "new", "rolling", "sliding", "twisting"])
    check(f"{name}.gsd: box does not hold the monomers",
          np.all(np.abs(x) <= np.asarray(f.configuration.box[:3]) / 2))
    exact = {"particles/id": agg["id"].reshape(-1), "particles/radius": np.full(agg.n, r1),
             "particles/type": body, "particles/coordination": agg.coordination(),
             "particles/aggregate_id": np.zeros(agg.n), "particles/v": v, "particles/omega": omega,
             "bonds/dissipated_J": agg["contact_dissipated"].sum(axis=1) * u["energy_J"]}
    for key, want in exact.items():
        got = log.get(key)
        check(f"{name}.gsd: log/{key} missing", got is not None)
        if got is not None:
            check(f"{name}.gsd: log/{key} differs", np.array_equal(np.asarray(got).reshape(want.shape), want))
    # A relaxed BCCA's contacts are within their limits and none is new (no run).
    check(f"{name}.gsd: contact states {np.unique(b.typeid)}", np.all(b.typeid == 0))
    for load in ("slide_load", "roll_load", "twist_load"):
        got = log[f"bonds/{load}"]
        check(f"{name}.gsd: log/bonds/{load} outside [0, 1)", got.shape == (len(pairs),) and np.all((got >= 0) & (got < 1)))

    # Extended XYZ: one block; the columns Properties names, values to every bit.
    lines = open(os.path.join(w, name + ".xyz")).read().splitlines()
    check(f"{name}.xyz: {lines[0]} monomers", int(lines[0]) == agg.n and len(lines) == agg.n + 2)
    props = lines[1].split("Properties=")[1].split()[0].split(":")
    cols, at = {}, 0
    for k in range(0, len(props), 3):
        cols[props[k]] = (at, int(props[k + 2]))
        at += int(props[k + 2])
    rows = [ln.split() for ln in lines[2:]]
    def column(key):
        a, m = cols[key]
        return np.array([[float(r[j]) for j in range(a, a + m)] for r in rows]).reshape(agg.n, m).squeeze()
    check(f"{name}.xyz: species", [r[0] for r in rows] == [f"body{int(k)}" for k in body])
    for key, want in (("pos", x), ("velo", v), ("omega", omega), ("radius", np.full(agg.n, r1)), ("id", agg["id"].reshape(-1)),
                      ("coordination", agg.coordination())):
        check(f"{name}.xyz: {key} differs", np.array_equal(column(key), want.astype(float)))
if fails:
    print("FAIL " + "\nFAIL ".join(fails)); sys.exit(1)
print(f"gsd: gsd.hoomd reads {agg.n} monomers and {len(pairs)} contacts of each export, every field equal to the "
      f".agg's (positions, velocities and diameters float32, the log/ fields every bit); extended XYZ every bit")
PY

# A run's snapshots, one GSD frame each, against VTK's reader of the same snapshots.
"$bin" bcca --monomers 64 --seed 2 -o "$w/c.agg" >/dev/null || fail "bcca 64"
"$bin" collide "$w/c.agg" --velocity 5 --end-coefficient 50 --snapshots 4 -q -o "$w/run" >/dev/null 2>"$w/err" ||
  fail "collide: $(head -c 300 "$w/err")"
"$bin" export "$w/run" --format gsd -o "$w/run.gsd" >/dev/null || fail "export RUN --format gsd"
"$bin" export "$w/run" --format xyz -o "$w/run.xyz" >/dev/null || fail "export RUN --format xyz"
$py - "$w" <<'PY' || exit 1
import os, sys
import xml.etree.ElementTree as ET
import numpy as np
import gsd.hoomd
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy
w = sys.argv[1]
run = os.path.join(w, "run")
entries = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(os.path.join(run, "collision.pvd")).getroot().iter("DataSet")]
fails = []
with gsd.hoomd.open(os.path.join(w, "run.gsd"), "rb") as t:
    frames = [t[k] for k in range(len(t))]
if len(frames) != len(entries) or len(entries) < 6:
    print(f"FAIL run.gsd: {len(frames)} frames, collision.pvd lists {len(entries)} (want the initial, 4 or 5 extra, "
          "maximum-compression and final snapshots)"); sys.exit(1)
for (t_s, name), f in zip(entries, frames):
    rd = vtkXMLPolyDataReader()
    rd.SetFileName(os.path.join(run, name))
    rd.Update()
    pd = rd.GetOutput()
    n, cells = pd.GetNumberOfPoints(), pd.GetNumberOfCells()
    nl = pd.GetNumberOfLines()
    if f.particles.N != n or f.bonds.N != nl or cells != n + nl:
        fails.append(f"{name}: gsd N {f.particles.N} bonds {f.bonds.N}, vtk {n} points {nl} lines {cells} cells")
        continue
    x = vtk_to_numpy(pd.GetPoints().GetData())
    if not np.array_equal(f.particles.position, x.astype(np.float32)):
        fails.append(f"{name}: positions")
    pdata, cdata = pd.GetPointData(), pd.GetCellData()
    for k in range(pdata.GetNumberOfArrays()):
        key = pdata.GetArrayName(k)
        want = vtk_to_numpy(pdata.GetArray(k)).astype(float)
        got = np.asarray(f.log.get("particles/" + key, np.array([]))).astype(float)
        if got.size != want.size or not np.array_equal(got.reshape(want.shape), want):
            fails.append(f"{name}: log/particles/{key} differs from the snapshot's")
    lines = vtk_to_numpy(pd.GetLines().GetConnectivityArray()) if nl else np.zeros(0)
    if nl and not np.array_equal(f.bonds.group.reshape(-1), lines):
        fails.append(f"{name}: bonds/group differs from the snapshot's lines")
    for k in range(cdata.GetNumberOfArrays()):
        key = cdata.GetArrayName(k)
        want = vtk_to_numpy(cdata.GetArray(k)).astype(float)[n:]  # the monomers' vertex cells first
        got = np.asarray(f.log.get("bonds/" + key, np.array([]))).astype(float)
        if got.size != want.size or not np.array_equal(got.reshape(want.shape), want):
            fails.append(f"{name}: log/bonds/{key} differs from the snapshot's")
        if key == "contact_state" and not np.array_equal(f.bonds.typeid, want.astype(np.uint32)):
            fails.append(f"{name}: bonds/typeid is not the contact_state")
    if abs(float(f.log["time_s"][0]) - t_s) > 1e-6 * max(t_s, 1e-30):
        fails.append(f"{name}: log/time_s {f.log['time_s'][0]} but collision.pvd says {t_s}")
steps = [int(f.configuration.step) for f in frames]
if steps != sorted(steps) or steps[-1] <= 0:
    fails.append(f"steps {steps} do not run forward")
blocks = open(os.path.join(w, "run.xyz")).read().count("Properties=")
if blocks != len(entries):
    fails.append(f"run.xyz: {blocks} blocks, want {len(entries)}")
if fails:
    print("FAIL " + "\nFAIL ".join(fails)); sys.exit(1)
print(f"gsd: a run's {len(frames)} snapshots are {len(frames)} frames, every field equal to VTK's reading of them")
PY

# No contacts at all: zero-row bond chunks, not frame 0's (gsd reads a missing chunk from frame 0).
"$bin" bcca --monomers 1 --seed 1 -o "$w/one.agg" >/dev/null || fail "bcca 1"
"$bin" export "$w/one.agg" --format gsd -o "$w/one.gsd" >/dev/null || fail "export of one monomer"
$py - "$w/one.gsd" <<'PY' || exit 1
import sys
import gsd.hoomd
with gsd.hoomd.open(sys.argv[1], "rb") as t:
    f = t[0]
shapes = (f.particles.N, f.bonds.N, f.bonds.group.shape, f.log["bonds/contact_state"].shape)
if shapes != (1, 0, (0, 2), (0,)):
    print(f"FAIL one.gsd: N, bonds, group and log/bonds shapes {shapes}"); sys.exit(1)
PY

# Bad input: one line, exit 2, nothing written.
expect_bad() {
  local what=$1 out=$2; shift 2
  "$@" >"$w/o" 2>"$w/e"; rc=$?
  [ $rc -eq 2 ] || fail "$what: exit $rc, want 2"
  [ "$(wc -l <"$w/e")" -eq 1 ] && grep -q '^dustagg: error: ' "$w/e" || fail "$what: stderr is not one error line: $(cat "$w/e")"
  [ ! -e "$out" ] || fail "$what: wrote $out"
}
expect_bad "unknown format" "$w/x.pdb" "$bin" export "$w/s.agg" --format pdb -o "$w/x.pdb"
expect_bad "unreadable file" "$w/y.gsd" "$bin" export "$w/missing.agg" --format gsd -o "$w/y.gsd"
mkdir -p "$w/empty"
expect_bad "directory without collision.pvd" "$w/z.gsd" "$bin" export "$w/empty" --format gsd -o "$w/z.gsd"
printf 'not a snapshot' >"$w/bad.vtp"
expect_bad "not a snapshot" "$w/b.gsd" "$bin" export "$w/bad.vtp" --format gsd -o "$w/b.gsd"
echo "export: bad format, unreadable file, non-run directory and non-snapshot refused with one line, exit 2"
