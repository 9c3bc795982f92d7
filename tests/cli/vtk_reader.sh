#!/usr/bin/env bash
# Snapshots read back by VTK's own reader (vtkXMLPolyDataReader, Debian's python3-vtk9): point
# count, array names and values against the .agg they come from, for --encoding ascii, base64
# and zlib (= --binary: VTK's compressed blocks), the binary ones exact.
set -uo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
"$bin" bcca --monomers 128 --seed 4 -o "$w/b.agg" >/dev/null || { echo "FAIL: bcca"; exit 1; }
# The same aggregate in motion: seeded random v and omega (a BCCA is at rest), re-signed.
/usr/bin/python3 - "$src" "$w" <<'PY' || { echo "FAIL: moving copy"; exit 1; }
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(sys.argv[1], "tests", "fuzz"))
import records
w = sys.argv[2]
magic, h, data = records.split(open(os.path.join(w, "b.agg"), "rb").read())
data = bytearray(data)
rng = np.random.default_rng(17)
for name in ("v", "omega"):
    a = records.array(h, name)
    n = a["shape"][0] * a["shape"][1]
    data[a["offset"]:a["offset"] + 8 * n] = (rng.standard_normal(n) * 1e-3).astype("<f8").tobytes()
open(os.path.join(w, "m.agg"), "wb").write(records.join(magic, h, bytes(data)))
PY
for agg in b m; do
  "$bin" export "$w/$agg.agg" -o "$w/$agg-ascii.vtp" >/dev/null || { echo "FAIL: export $agg"; exit 1; }
  "$bin" export "$w/$agg.agg" -o "$w/$agg-base64.vtp" --encoding base64 >/dev/null || { echo "FAIL: export --encoding base64"; exit 1; }
  "$bin" export "$w/$agg.agg" -o "$w/$agg-zlib.vtp" --binary >/dev/null || { echo "FAIL: export --binary"; exit 1; }
done
/usr/bin/python3 - "$src" "$w" <<'PY'
import os, sys
import numpy as np
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy
sys.path.insert(0, os.path.join(sys.argv[1], "python"))
import dustagg_io
w = sys.argv[2]
fails, sizes = [], {}
for aggname in ("b", "m"):
    agg = dustagg_io.read(os.path.join(w, aggname + ".agg"))
    u = agg.header["units"]
    n = agg.n
    want = {"id": agg["id"], "type": agg["body"], "coordination": agg.coordination(),
            "v": agg["v"] * (u["length_m"] / u["time_s"]), "omega": agg["omega"] / u["time_s"]}
    r1_m = agg.header["material"]["r1_m"]
    for enc, exact in (("ascii", False), ("base64", True), ("zlib", True)):
        name = f"{aggname}-{enc}.vtp"
        sizes[aggname, enc] = os.path.getsize(os.path.join(w, name))
        rd = vtkXMLPolyDataReader()
        rd.SetFileName(os.path.join(w, name))
        rd.Update()
        if rd.GetErrorCode() != 0:
            fails.append(f"{name}: reader error {rd.GetErrorCode()}")
            continue
        pd = rd.GetOutput()
        if pd.GetNumberOfPoints() != n or pd.GetNumberOfVerts() != n:
            fails.append(f"{name}: {pd.GetNumberOfPoints()} points, {pd.GetNumberOfVerts()} vertices, want {n}")
            continue
        names = sorted(pd.GetPointData().GetArrayName(k) for k in range(pd.GetPointData().GetNumberOfArrays()))
        if names != sorted(["id", "radius", "type", "aggregate_id", "coordination", "v", "omega"]):
            fails.append(f"{name}: arrays {names}")
        x = vtk_to_numpy(pd.GetPoints().GetData())
        ref_x = agg["x"] * u["length_m"]
        if not (np.array_equal(x, ref_x) if exact else np.allclose(x, ref_x, rtol=1e-10, atol=0)):
            fails.append(f"{name}: positions differ from the .agg's")
        for key, ref in want.items():
            got = vtk_to_numpy(pd.GetPointData().GetArray(key))
            if got.shape[0] != n:
                fails.append(f"{name}: array {key} has {got.shape[0]} rows")
                continue
            got, ref = got.reshape(ref.shape).astype(float), ref.astype(float)
            # ascii keeps 11 significant digits of positions, 7 of the rest; binary every bit
            same = np.array_equal(got, ref) if exact else np.allclose(got, ref, rtol=1e-6, atol=1e-6 * np.abs(ref).max())
            if not same:
                fails.append(f"{name}: array {key} differs")
        radius = vtk_to_numpy(pd.GetPointData().GetArray("radius"))
        if not (np.array_equal(radius, np.full(n, r1_m)) if exact else np.allclose(radius, r1_m, rtol=1e-6)):
            fails.append(f"{name}: radius is not r1")
        comps = vtk_to_numpy(pd.GetPointData().GetArray("aggregate_id"))
        if set(np.unique(comps)) != {0}:
            fails.append(f"{name}: a BCCA is one aggregate, got ids {np.unique(comps)}")
    z = open(os.path.join(w, aggname + "-zlib.vtp")).read()
    if 'compressor="vtkZLibDataCompressor"' not in z or z.count('format="binary"') != 17 or 'format="ascii"' in z:
        fails.append(f"{aggname}-zlib.vtp: not 17 binary arrays (points, 7 point arrays, 5 contact arrays, vertex and line cells) under vtkZLibDataCompressor")
    # base64 and ascii come out nearly even (docs/formats.md): only zlib's gain is a property.
    if not sizes[aggname, "zlib"] < min(sizes[aggname, "base64"], sizes[aggname, "ascii"]):
        fails.append(f"{aggname}: zlib not the smallest: {sizes}")
if fails:
    print("FAIL " + "\nFAIL ".join(fails)); sys.exit(1)
r = {k: sizes[k[0], "ascii"] / v for k, v in sizes.items()}
print(f"vtk: vtkXMLPolyDataReader reads {n} points and 7 arrays of ascii, base64 and zlib snapshots, values as the "
      f".agg's (binary exact); ascii/base64 {r['b', 'base64']:.2f}x, ascii/zlib {r['b', 'zlib']:.2f}x at rest, "
      f"{r['m', 'base64']:.2f}x and {r['m', 'zlib']:.2f}x moving (sizes {sizes})")
PY
