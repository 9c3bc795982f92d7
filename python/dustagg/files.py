"""Readers of everything dustagg writes, into numpy arrays and pandas data frames.

A run directory (``dustagg collide ... -o RUN``) holds summary.json, timeseries.csv,
monomer_dissipation.csv (when the bodies touched) and snapshots/*.vtp; a study directory
(``dustagg study run`` then ``study collect``) holds results.json, results.sqlite and runs/.
The .agg reader is python/dustagg_io.py (docs/formats.md); this module wraps it.
"""
import json
import os
import sqlite3
import xml.etree.ElementTree as ET

import numpy as np

import dustagg_io

CHANNELS = ("normal", "slide", "roll", "twist")
PHASES = ("compression", "stretching")


def _pandas():
    # pandas is imported on first use: the figures and the CLI's render need numpy alone.
    import pandas
    return pandas


def read_agg(path):
    """An aggregate file (.agg): dustagg_io.Aggregate (header dict, arrays, coordination())."""
    return dustagg_io.read(path)


def read_summary(path):
    """summary.json of a run (a run directory or the file itself) as a dict."""
    if os.path.isdir(path):
        path = os.path.join(path, "summary.json")
    with open(path) as f:
        return json.load(f)


def read_timeseries(run_dir):
    """timeseries.csv of a run as a DataFrame (SI columns: t_s, delta_agg_m, K_agg_J, E_dis_*_J, ...)."""
    return _pandas().read_csv(os.path.join(run_dir, "timeseries.csv"))


def read_dissipation(run_dir):
    """monomer_dissipation.csv of a run as a DataFrame: one row per monomer, its body, its initial
    position (x0_m, y0_m, z0_m) and the energy its contacts dissipated by channel in the
    compression and the stretching phase (dis_<phase>_<channel>_J)."""
    return _pandas().read_csv(os.path.join(run_dir, "monomer_dissipation.csv"))


class Snapshot:
    """One .vtp snapshot: positions (N, 3) in metres and the point arrays by name (id, radius,
    type = body, aggregate_id, coordination, v, omega, and the dissipation maps of final.vtp)."""

    def __init__(self, points, arrays, path):
        self.points = points
        self.arrays = arrays
        self.path = path

    def __getitem__(self, name):
        return self.arrays[name]

    def __len__(self):
        return len(self.points)

    @property
    def body(self):
        return self.arrays["type"]


_VTK_DTYPES = {"Float64": np.float64, "Float32": np.float32, "Int32": np.int32, "Int64": np.int64,
               "UInt8": np.uint8}


def _ascii_array(node):
    if node.get("format") != "ascii":
        raise ValueError(f"array '{node.get('Name')}' is not ascii (dustagg writes ascii snapshots)")
    data = np.array(node.text.split(), dtype=_VTK_DTYPES[node.get("type")])
    k = int(node.get("NumberOfComponents", "1"))
    return data.reshape(-1, k) if k > 1 else data


def read_snapshot(path):
    """A .vtp snapshot written by dustagg (VTK XML PolyData, ascii arrays)."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    if piece is None:
        raise ValueError(f"{path}: not a VTK PolyData file")
    points = _ascii_array(piece.find("Points/DataArray"))
    arrays = {a.get("Name"): _ascii_array(a) for a in piece.findall("PointData/DataArray")}
    return Snapshot(points, arrays, path)


class Run:
    """A collision run directory: its summary, time series, dissipation map and snapshots."""

    SNAPSHOTS = ("initial", "max_compression", "final")

    def __init__(self, path):
        if not os.path.isfile(os.path.join(path, "summary.json")):
            raise FileNotFoundError(f"{path}: not a collision run (no summary.json)")
        self.path = path
        self.summary = read_summary(path)

    def __repr__(self):
        s = self.summary
        return (f"Run({self.path!r}: {s['monomers']['body1']}+{s['monomers']['body2']} monomers, "
                f"v={s['v_imp_m_per_s']} m/s, {s['outcome']}, f_gro={s['f_gro']:.3f})")

    def timeseries(self):
        return read_timeseries(self.path)

    def dissipation(self):
        return read_dissipation(self.path)

    def has_dissipation(self):
        return os.path.isfile(os.path.join(self.path, "monomer_dissipation.csv"))

    def snapshot_path(self, name):
        return os.path.join(self.path, "snapshots", name + ".vtp")

    def snapshot(self, name):
        """'initial', 'max_compression', 'final' or a step_NNNNNNNNN snapshot."""
        return read_snapshot(self.snapshot_path(name))

    def snapshot_times(self):
        """{name: t_s} for the snapshots the run wrote (from collision.pvd)."""
        root = ET.parse(os.path.join(self.path, "collision.pvd")).getroot()
        return {os.path.basename(d.get("file"))[:-4]: float(d.get("timestep")) for d in root.iter("DataSet")}


class Study:
    """A collected study directory: results.json (thresholds, fits), results.sqlite (one row per
    collision, one per sphere) and the runs."""

    def __init__(self, path):
        if not os.path.isfile(os.path.join(path, "results.sqlite")):
            raise FileNotFoundError(f"{path}: not a collected study (no results.sqlite; run `dustagg study collect`)")
        self.path = path
        with open(os.path.join(path, "results.json")) as f:
            self.results = json.load(f)

    def _table(self, name):
        with sqlite3.connect(os.path.join(self.path, "results.sqlite")) as db:
            return _pandas().read_sql_query(f"SELECT * FROM {name}", db)

    def collisions(self):
        """DataFrame: phi, radius_r1, v_m_per_s, sample, masses, f_gro, outcome, efficiencies, run_dir, ..."""
        return self._table("collisions")

    def spheres(self):
        """DataFrame: phi, radius_r1, sample, monomers, contacts, mean_coordination, path."""
        return self._table("spheres")

    def run(self, phi, radius_r1, v_m_per_s, sample=1):
        c = self.collisions()
        sel = c[(c.phi == phi) & (c.radius_r1 == radius_r1) & (np.isclose(c.v_m_per_s, v_m_per_s)) & (c["sample"] == sample)]
        if sel.empty:
            raise KeyError(f"no collision phi={phi} R={radius_r1} v={v_m_per_s} sample={sample} in {self.path}")
        return Run(sel.run_dir.iloc[0])

    def per_phi(self):
        """DataFrame of the fits per filling factor: phi, P_comp_Pa, m_v1_g, m_v1_lower_g, sigma_log_dex."""
        rows = [{"phi": p["phi"], "P_comp_Pa": p["P_comp_Pa"], "m_v1_g": p["fit"]["m_v1_g"],
                 "m_v1_lower_g": p["fit"].get("m_v1_lower_g"), "sigma_log_dex": p["fit"]["sigma_log_dex"]}
                for p in self.results.get("per_phi", [])]
        return _pandas().DataFrame(rows)


# Fields of summary.json that say how fast, where (backend) or how a run was called, not what it computed.
RUN_SPECIFIC = ("wall_s", "particle_steps_per_s", "timing_s", "team", "command", "resumed", "backend")


def _code_without_run(code):
    # code.run says how many threads ran and how they waited: not what the run computed (the
    # results do not depend on it).
    return {k: v for k, v in code.items() if k != "run"} if isinstance(code, dict) else code


def compare_summaries(a, b, ignore=RUN_SPECIFIC):
    """Top-level keys of two summaries (dicts) whose values differ, the run-specific ones aside:
    [] for the same collision (same inputs, options, seed and code)."""
    def value(s, k):
        return _code_without_run(s.get(k)) if k == "code" else s.get(k)
    return sorted(k for k in set(a) | set(b) if k not in ignore and value(a, k) != value(b, k))
