"""The report's 3-D view of one collision: its data (collision_3d.js) and the viewer script.

The page loads two classic scripts from the report folder, so it works opened from disk
(file://, where Chromium refuses ES modules and fetch): collision_3d.js, written here from the
run's snapshots, and dustagg-viewer.js, three.js and web/src/viewer.js bundled by `make deps`
(npm in web/). Positions are float32 in units of r1, centred on the initial centre of mass,
base64-encoded: about 16 bytes per monomer and frame.
"""
import base64
import json
import os
import shutil

import numpy as np

from .. import files

WEB = os.path.join(os.path.dirname(os.path.abspath(__file__)), "web")
BUNDLE = os.path.join(WEB, "dist", "dustagg-viewer.js")
DATA_NAME = "collision_3d.js"
BUNDLE_NAME = "dustagg-viewer.js"
MAX_FRAMES = 60
# Positions of all frames together, in monomer-frames: about 16 bytes each in the page's data
# (some 30 MB at most, which a browser parses in seconds); a large run gets fewer frames.
MAX_MONOMER_FRAMES = 2_000_000
# The per-monomer energy dissipated up to the snapshot's time, where the snapshots carry it (a
# point array); otherwise the run's final per-monomer dissipation colours every frame.
SNAPSHOT_DISSIPATION = "dis_total_J"
LABELS = {"initial": "initial", "max_compression": "maximum compression", "final": "final"}


class ViewerUnavailable(RuntimeError):
    """The viewer's script is not built (`make deps` builds it)."""


def _b64(array, dtype):
    return base64.b64encode(np.ascontiguousarray(array, dtype=dtype).tobytes()).decode("ascii")


def chosen_frames(times, limit=MAX_FRAMES):
    """Snapshot names in time order, thinned evenly to at most `limit`, always keeping the named
    ones (initial, maximum compression, final)."""
    names = sorted(times, key=times.get)  # stable: ties keep the order of collision.pvd
    if len(names) <= limit:
        return names
    keep = {k for k in names if k in LABELS}
    rest = [k for k in names if k not in keep]
    picks = np.linspace(0, len(rest) - 1, max(0, limit - len(keep))).round().astype(int)
    keep |= {rest[i] for i in picks}
    return [k for k in names if k in keep]


def _final_dissipation(run, ids):
    """Total per-monomer dissipation of the run (both phases, all channels), in snapshot order."""
    if not run.has_dissipation():
        return None
    d = run.dissipation()
    cols = [c for c in d.columns if c.startswith("dis_") and c.endswith("_J")]
    by_id = dict(zip(d["id"].astype(int), d[cols].sum(axis=1).to_numpy()))
    return np.array([by_id.get(int(i), 0.0) for i in ids])


def collision_data(run, title):
    """The viewer's data for `run` (a files.Run) as a dict."""
    times = run.snapshot_times()
    if not times:
        raise ValueError(f"{run.path}: no snapshots")
    r1 = files.read_summary(run.path)["material"]["r1_m"]
    first_name = min(times, key=times.get)
    n = len(run.snapshot(first_name))
    names = chosen_frames(times, max(len(LABELS), min(MAX_FRAMES, MAX_MONOMER_FRAMES // max(1, n))))
    snaps = [run.snapshot(k) for k in names]
    first = snaps[0]
    centre = first.points.mean(axis=0)
    ids = first["id"] if "id" in first.arrays else np.arange(n)
    data = {"title": title, "run": run.path, "n": n, "body": _b64(first.body, np.uint8), "frames": []}
    radius = first["radius"] / r1 if "radius" in first.arrays else np.ones(n)
    if not np.allclose(radius, 1.0):
        data["radius"] = _b64(radius, np.float32)
    for k, s in zip(names, snaps):
        if len(s) != n:
            raise ValueError(f"{s.path}: {len(s)} monomers, the first snapshot has {n}")
        frame = {"name": k, "label": LABELS.get(k, k.replace("_", " ")), "t_s": times[k],
                 "positions": _b64((s.points - centre) / r1, np.float32)}
        if SNAPSHOT_DISSIPATION in s.arrays:
            frame["dissipation"] = _b64(s[SNAPSHOT_DISSIPATION], np.float32)
        data["frames"].append(frame)
    if not any("dissipation" in f for f in data["frames"]):
        final = _final_dissipation(run, ids)
        if final is not None:
            data["dissipation"] = {"values": _b64(final, np.float32),
                                   "label": "dissipated by the end of the run (monomer_dissipation.csv)"}
    return data


def write(out, run, title):
    """Writes collision_3d.js and the viewer script into the report folder `out`; returns the
    HTML that shows the view (a container and the two scripts, relative to index.html's folder,
    which is out's parent). Raises ViewerUnavailable when the script is not built."""
    if not os.path.isfile(BUNDLE):
        raise ViewerUnavailable(f"{BUNDLE} is missing: `make deps` builds it (npm in web/ of the source tree)")
    data = collision_data(run, title)
    path = os.path.join(out, DATA_NAME)
    with open(path + ".tmp", "w") as f:
        f.write("window.DUSTAGG_COLLISION = " + json.dumps(data, separators=(",", ":")) + ";\n")
    os.replace(path + ".tmp", path)
    shutil.copyfile(BUNDLE, os.path.join(out, BUNDLE_NAME + ".tmp"))
    os.replace(os.path.join(out, BUNDLE_NAME + ".tmp"), os.path.join(out, BUNDLE_NAME))
    rel = os.path.basename(out)
    return (f"<div id='collision-3d' class='viewer'>The 3-D view needs JavaScript and WebGL.</div>\n"
            f"<script src='{rel}/{DATA_NAME}'></script>\n<script src='{rel}/{BUNDLE_NAME}'></script>")
