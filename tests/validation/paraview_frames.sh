#!/usr/bin/env bash
# A collision opened in Debian's ParaView (pvbatch, offscreen under xvfb-run) as a new user would
# (tests/validation/paraview_render.py): coloured by the dissipation so far, stepped through time,
# four frames rendered. Fails if a frame is blank (almost all background, or too few colours) or
# if the frames do not change over time. PARAVIEW_FRAMES_DIR keeps the frames (docs/img/).
# Needs Debian's paraview and xvfb and ParaView's Python modules: python3-paraview installed, or
# unpacked into BUILD/paraview-python (`make validation` does that: it conflicts with python3-vtk9).
set -uo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v pvbatch >/dev/null || fail "no pvbatch: apt-get install paraview xvfb (make validation installs them)"
unpacked=$(dirname "$(readlink -f "$bin")")/../paraview-python/usr/lib/python3/dist-packages
[ -d "$unpacked" ] && export PYTHONPATH=$unpacked${PYTHONPATH:+:$PYTHONPATH}
echo 'import paraview.simple' >"$w/probe.py"
xvfb-run -a pvbatch "$w/probe.py" >/dev/null 2>&1 ||
  fail "pvbatch has no paraview.simple: install python3-paraview or unpack it into $(dirname "$unpacked") (make validation)"
"$bin" bcca --monomers 256 --seed 11 -o "$w/a.agg" >/dev/null || fail "bcca"
"$bin" collide "$w/a.agg" --velocity 20 --seed 2 --end-coefficient 2000 --snapshots 24 -q -o "$w/run" >/dev/null 2>"$w/err" ||
  fail "collide: $(head -c 300 "$w/err")"
frames=${PARAVIEW_FRAMES_DIR:-$w/frames}
xvfb-run -a -s "-screen 0 1024x768x24" pvbatch "$src/tests/validation/paraview_render.py" "$w/run" "$frames" 4 \
  >"$w/pv.log" 2>&1 || fail "pvbatch: $(grep -m3 -E "ERR|FATL|Error|error" "$w/pv.log") $(tail -2 "$w/pv.log")"
/usr/bin/python3 - "$frames" <<'PY'
import sys
import matplotlib.image as mpimg
import numpy as np
d = sys.argv[1]
imgs = [mpimg.imread(f"{d}/frame_{k}.png")[..., :3] for k in range(4)]
fails = []
for k, im in enumerate(imgs):
    drawn = np.any(np.abs(im - 1.0) > 0.02, axis=-1).mean()  # not the white background
    colours = len(np.unique((im * 255).astype(np.uint8).reshape(-1, 3), axis=0))
    print(f"frame {k}: {100 * drawn:.1f}% of the pixels drawn, {colours} colours")
    if drawn < 0.01 or colours < 20:
        fails.append(f"frame {k} is blank ({100 * drawn:.2f}% drawn, {colours} colours)")
for k in range(1, 4):
    change = np.abs(imgs[k] - imgs[k - 1]).max(axis=-1)
    changed = (change > 0.05).mean()
    print(f"frames {k - 1} -> {k}: {100 * changed:.1f}% of the pixels changed")
    if changed < 0.002:
        fails.append(f"frames {k - 1} and {k} are the same ({100 * changed:.3f}% of the pixels changed)")
if fails:
    print("FAIL " + "\nFAIL ".join(fails)); sys.exit(1)
print("paraview: pvbatch rendered 4 frames of collision.pvd coloured by dis_total_J, none blank, each different")
PY
