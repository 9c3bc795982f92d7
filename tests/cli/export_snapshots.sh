#!/usr/bin/env bash
# What a collision's snapshots carry: each monomer's dissipation so far by channel and in total,
# and the contacts as VTK lines with their state; read by VTK's own reader. Oracles: the monomers'
# dissipation sums to the run's books (summary.json) in the final snapshot; contacts between the
# two bodies formed during the run, so none is "elastic" (0); the snapshots do not change the run
# (timeseries.csv and summary.json's results the same with --snapshots 0); a snapshot converted
# with `export --binary` reads back the same, by VTK and by dustagg.
set -uo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$bin" bcca --monomers 64 --seed 2 -o "$w/c.agg" >/dev/null || fail "bcca"
for n in 0 6; do
  "$bin" collide "$w/c.agg" --velocity 5 --end-coefficient 50 --snapshots $n -q -o "$w/run$n" >/dev/null 2>"$w/err" ||
    fail "collide --snapshots $n: $(head -c 300 "$w/err")"
done
cmp -s "$w/run0/timeseries.csv" "$w/run6/timeseries.csv" || fail "the snapshots changed the time series"
step=$(ls "$w/run6/snapshots" | grep '^step_' | head -1)
[ -n "$step" ] || fail "--snapshots 6 wrote no step snapshot: $(ls "$w/run6/snapshots")"
"$bin" export "$w/run6/snapshots/$step" --binary -o "$w/step-zlib.vtp" >/dev/null || fail "export SNAPSHOT --binary"
"$bin" export "$w/run6/snapshots/$step" --encoding base64 -o "$w/step-base64.vtp" >/dev/null || fail "export SNAPSHOT --encoding base64"
# dustagg's reader of its own snapshots: the same frame from every encoding, so the same GSD bytes.
for e in zlib base64; do
  "$bin" export "$w/step-$e.vtp" --format gsd -o "$w/step-$e.gsd" >/dev/null || fail "export $e snapshot --format gsd"
done
"$bin" export "$w/run6/snapshots/$step" --format gsd -o "$w/step-ascii.gsd" >/dev/null || fail "export snapshot --format gsd"
cmp -s "$w/step-zlib.gsd" "$w/step-base64.gsd" && cmp -s "$w/step-zlib.gsd" "$w/step-ascii.gsd" ||
  fail "the zlib, base64 and ascii copies of a snapshot read back differently"
/usr/bin/python3 - "$w" "$step" <<'PY'
import json, os, sys
import numpy as np
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy
w, step = sys.argv[1], sys.argv[2]
fails = []
def read(path):
    rd = vtkXMLPolyDataReader()
    rd.SetFileName(path)
    rd.Update()
    if rd.GetErrorCode() != 0:
        fails.append(f"{path}: reader error")
    return rd.GetOutput()
def arrays(data):
    return {data.GetArrayName(k): vtk_to_numpy(data.GetArray(k)) for k in range(data.GetNumberOfArrays())}
s0, s6 = (json.load(open(os.path.join(w, f"run{n}", "summary.json"))) for n in (0, 6))
for key in ("outcome", "f_gro", "steps", "energy_final_J", "energy_error_rel", "phases", "n_clusters"):
    if s0[key] != s6[key]:
        fails.append(f"summary.json {key} differs with snapshots: {s0[key]} vs {s6[key]}")
run = os.path.join(w, "run6", "snapshots")
channels = ("normal", "slide", "roll", "twist")
for name in ("initial.vtp", step, "max_compression.vtp", "final.vtp"):
    pd = read(os.path.join(run, name))
    n, nl = pd.GetNumberOfPoints(), pd.GetNumberOfLines()
    p, c = arrays(pd.GetPointData()), arrays(pd.GetCellData())
    missing = [k for k in [f"dis_{ch}_J" for ch in channels] + ["dis_total_J"] if k not in p]
    missing += [k for k in ("contact_state", "slide_load", "roll_load", "twist_load", "dissipated_J") if k not in c]
    if missing:
        fails.append(f"{name}: no arrays {missing}")
        continue
    total = sum(p[f"dis_{ch}_J"] for ch in channels)
    if not np.allclose(p["dis_total_J"], total, rtol=1e-6, atol=1e-30):
        fails.append(f"{name}: dis_total_J is not the sum of the channels")
    if nl == 0 or pd.GetNumberOfCells() != n + nl:
        fails.append(f"{name}: {nl} contact lines, {pd.GetNumberOfCells()} cells for {n} monomers")
        continue
    state = c["contact_state"]
    if not (np.all(state[:n] == -1) and np.all((state[n:] >= 0) & (state[n:] <= 4))):
        fails.append(f"{name}: contact_state not -1 on the monomers' cells and 0..4 on the contacts'")
    ends = vtk_to_numpy(pd.GetLines().GetConnectivityArray()).reshape(-1, 2)
    body = p["type"]
    between = body[ends[:, 0]] != body[ends[:, 1]]
    if np.any(state[n:][between] == 0):
        fails.append(f"{name}: {int(np.sum(state[n:][between] == 0))} contacts between the bodies are marked elastic, not new")
    if name == "initial.vtp" and (np.any(between) or np.any(state[n:] == 1) or np.any(p["dis_total_J"] != 0)):
        fails.append("initial.vtp: contacts between the bodies, new contacts or dissipation at the start")
    if name == "final.vtp":
        books = s6["energy_final_J"]
        for ch in channels:
            want = books[f"dissipated_{ch}"]
            got = p[f"dis_{ch}_J"].sum()
            if not np.isclose(got, want, rtol=1e-6, atol=1e-9 * abs(s6["K_ini_J"])):
                fails.append(f"final.vtp: the monomers' dis_{ch}_J sum to {got:.6e} J, the run's books say {want:.6e} J")
        final_between = int(between.sum())
        final_new = int(np.sum(state[n:] == 1))
        final_dis = p["dis_total_J"].sum()
zlib = read(os.path.join(w, "step-zlib.vtp"))
ascii_ = read(os.path.join(run, step))
for kind in ("GetPointData", "GetCellData"):
    a, b = arrays(getattr(ascii_, kind)()), arrays(getattr(zlib, kind)())
    if a.keys() != b.keys() or any(not np.array_equal(a[k], b[k]) for k in a):
        fails.append(f"{step}: the --binary copy's {kind[3:]} differs")
if fails:
    print("FAIL " + "\nFAIL ".join(fails)); sys.exit(1)
print(f"snapshots: dissipation by channel and contact lines in every snapshot; the final one's monomers hold the "
      f"run's {final_dis:.4e} J dissipated; {final_between} contacts between the bodies, {final_new} new ones marked; "
      f"the run the same without snapshots; --binary reads back the same")
PY
