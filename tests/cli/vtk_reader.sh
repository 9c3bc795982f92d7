#!/usr/bin/env bash
# Snapshots read back by VTK's own reader (vtkXMLPolyDataReader, Debian's python3-vtk9): point
# count, array names and values against the .agg they come from, ascii and --binary (base64).
set -uo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
"$bin" bcca --monomers 128 --seed 4 -o "$w/b.agg" >/dev/null || { echo "FAIL: bcca"; exit 1; }
"$bin" export "$w/b.agg" -o "$w/a.vtp" >/dev/null || { echo "FAIL: export"; exit 1; }
"$bin" export "$w/b.agg" -o "$w/b.vtp" --binary >/dev/null || { echo "FAIL: export --binary"; exit 1; }
/usr/bin/python3 - "$src" "$w" <<'PY'
import os, sys
import numpy as np
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy
sys.path.insert(0, os.path.join(sys.argv[1], "python"))
import dustagg_io
w = sys.argv[2]
agg = dustagg_io.read(os.path.join(w, "b.agg"))
u = agg.header["units"]
n = agg.n
want = {"id": agg["id"], "type": agg["body"], "coordination": agg.coordination(),
        "v": agg["v"] * u["length_m"] / u["time_s"], "omega": agg["omega"] / u["time_s"]}
r1_m = agg.header["material"]["r1_m"]
fails = []
for name, exact in (("a.vtp", False), ("b.vtp", True)):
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
    rtol = 0 if exact else 1e-10   # ascii keeps 11 significant digits of positions, 7 of the rest
    if not np.allclose(x, agg["x"] * u["length_m"], rtol=rtol, atol=0):
        fails.append(f"{name}: positions differ from the .agg's (rtol {rtol})")
    for key, ref in want.items():
        got = vtk_to_numpy(pd.GetPointData().GetArray(key))
        tol = 0 if exact else 1e-6
        if got.shape[0] != n or not np.allclose(got.reshape(ref.shape).astype(float), ref.astype(float),
                                                 rtol=tol, atol=tol * np.abs(ref).max()):
            fails.append(f"{name}: array {key} differs")
    radius = vtk_to_numpy(pd.GetPointData().GetArray("radius"))
    if not np.allclose(radius, r1_m, rtol=1e-6):
        fails.append(f"{name}: radius is not r1")
    comps = vtk_to_numpy(pd.GetPointData().GetArray("aggregate_id"))
    if set(np.unique(comps)) != {0}:
        fails.append(f"{name}: a BCCA is one aggregate, got ids {np.unique(comps)}")
sa, sb = os.path.getsize(os.path.join(w, "a.vtp")), os.path.getsize(os.path.join(w, "b.vtp"))
if not sb < sa:
    fails.append(f"binary ({sb} B) is not smaller than ascii ({sa} B)")
if fails:
    print("FAIL " + "\nFAIL ".join(fails)); sys.exit(1)
print(f"vtk: vtkXMLPolyDataReader reads {n} points and 7 arrays from ascii ({sa} B) and base64 ({sb} B, "
      f"{sa / sb:.2f}x smaller, exact) snapshots; values match the .agg")
PY
