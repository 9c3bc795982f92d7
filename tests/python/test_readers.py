"""The readers against what the program itself says about the same files."""
import json
import subprocess

import numpy as np
import pytest

import dustagg
from conftest import COLLISION, dustagg_bin


def test_agg_matches_info(sphere):
    agg = dustagg.read_agg(sphere)
    info = json.loads(subprocess.run([dustagg_bin(), "info", sphere, "--json"], check=True, capture_output=True,
                                     text=True).stdout)
    assert agg.n == info["monomers"]
    assert agg.coordination().sum() == 2 * info["contacts"]
    assert agg["x"].shape == (agg.n, 3)


def test_run_summary_and_timeseries(cli_run):
    run = dustagg.Run(cli_run)
    s = run.summary
    assert s["seed"] == COLLISION["seed"] and s["v_imp_m_per_s"] == COLLISION["velocity"]
    ts = run.timeseries()
    assert {"t_s", "E_total_J", "E_dis_J", "E_dis_pull_J", "K_agg_J"} <= set(ts.columns)
    assert np.all(np.diff(ts.t_s.to_numpy()) > 0)
    # The summary's energy error is the drift of the time series' E_total over K_ini (printed to
    # 10 significant digits in the CSV).
    drift = abs(ts.E_total_J.iloc[-1] - ts.E_total_J.iloc[0]) / s["K_ini_J"]
    assert drift == pytest.approx(s["energy_error_rel"], rel=1e-3, abs=1e-9)


def test_snapshots_bodies(cli_run):
    run = dustagg.Run(cli_run)
    m = run.summary["monomers"]
    for name in dustagg.Run.SNAPSHOTS:
        snap = run.snapshot(name)
        assert len(snap) == m["body1"] + m["body2"]
        assert np.sum(snap.body == 1) == m["body1"] and np.sum(snap.body == 2) == m["body2"]
        assert snap.points.shape == (len(snap), 3)
    times = run.snapshot_times()
    assert times["initial"] == 0 and times["initial"] < times["max_compression"] < times["final"]
    assert times["max_compression"] == pytest.approx(run.summary["phases"]["t_max_compression_s"], rel=1e-6)


def test_dissipation_map_sums_to_the_phase_books(cli_run):
    # Each contact's dissipation is shared between its two monomers, so the map's column sums are
    # the phase's dissipation by channel that summary.json books from the time series.
    run = dustagg.Run(cli_run)
    dis = run.dissipation()
    K = run.summary["K_ini_J"]
    books = run.summary["dissipation_fractions_of_K_ini"]["compression"]
    for ch in dustagg.CHANNELS:
        assert dis[f"dis_compression_{ch}_J"].sum() / K == pytest.approx(books[ch], rel=1e-4, abs=1e-7)
