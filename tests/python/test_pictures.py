"""The pictures: what they are drawn from (checked against the run's own books) and that they
are real pictures: PNG images of the expected size, not blank, every panel drawn."""
import os
import shutil
import subprocess

import numpy as np
import pytest

import dustagg
from dustagg import figures
from dustagg.figures import plt
from conftest import assert_picture, dustagg_bin


def test_pull_dissipation_is_the_runs_E_dis_pull(cli_run):
    run = dustagg.Run(cli_run)
    fig, ax = plt.subplots()
    ends = figures.pull_dissipation(ax, run)
    plt.close(fig)
    ts = run.timeseries()
    assert ends["total"] == pytest.approx(ts.E_dis_pull_J.iloc[-1] / run.summary["K_ini_J"], rel=1e-6)
    assert ends["total"] == pytest.approx(sum(ends[c] for c in dustagg.CHANNELS), rel=1e-6)


def test_dominant_channel(cli_run):
    dis = dustagg.Run(cli_run).dissipation()
    k = figures.dominant_channel(dis, "compression")
    e = np.stack([dis[f"dis_compression_{c}_J"] for c in dustagg.CHANNELS], axis=1)
    busy = k >= 0
    assert busy.any()
    assert np.all(e[busy, k[busy]] == e[busy].max(axis=1))


def test_slab_draws_the_monomers_cut_by_the_plane(sphere):
    agg = dustagg.read_agg(sphere)
    fig, ax = plt.subplots()
    z, n = figures.coordination_slab(ax, agg, "t")
    plt.close(fig)
    r1 = agg.header["material"]["r1_m"] / agg.header["units"]["length_m"]
    x = agg["x"]
    assert n == int(np.sum(np.abs(x[:, 2] - x[:, 2].mean()) < r1)) and n > 0


def _bad_inputs(tmp_path, run_dir, agg):
    (tmp_path / "empty").mkdir()
    (tmp_path / "partial").mkdir()
    shutil.copy(os.path.join(run_dir, "summary.json"), tmp_path / "partial")
    (tmp_path / "bad.agg").write_bytes(b"not an aggregate")
    with open(agg, "rb") as f:
        (tmp_path / "short.agg").write_bytes(f.read(100))
    png = str(tmp_path / "x.png")
    return [("missing run", [str(tmp_path / "nothing"), "-o", png], "nothing: does not exist"),
            ("folder that is not a run", [str(tmp_path / "empty"), "-o", png], "empty: is not a finished collision run"),
            ("run without snapshots", [str(tmp_path / "partial"), "-o", png], "partial: has no collision.pvd"),
            ("not an aggregate", [str(tmp_path / "bad.agg"), "-o", png], "bad.agg"),
            ("truncated aggregate", [str(tmp_path / "short.agg"), "-o", png], "short.agg"),
            ("not a png", [run_dir, "-o", str(tmp_path / "x.svg")], "x.svg: the picture is written as PNG"),
            ("no folder for the output", [run_dir, "-o", str(tmp_path / "no" / "x.png")], "its directory does not exist")]


def test_cli_render_refuses_bad_input(tmp_path, cli_run, sphere):
    """Bad input: exit status 2, one line `dustagg: error: WHAT: WHY`, nothing written."""
    for name, args, why in _bad_inputs(tmp_path, cli_run, sphere):
        r = subprocess.run([dustagg_bin(), "render"] + args, capture_output=True, text=True)
        assert r.returncode == 2, (name, r.stderr)
        assert r.stderr.startswith("dustagg: error: ") and len(r.stderr.strip().splitlines()) == 1, (name, r.stderr)
        assert why in r.stderr, (name, r.stderr)
    assert not os.path.exists(tmp_path / "x.png") and not os.path.exists(tmp_path / "x.svg")


def test_cli_render_draws_and_bad_input_keeps_a_picture(tmp_path, cli_run, sphere):
    # A run: 3 x 3 panels of 15 x 13 inches at 100 dpi; an aggregate: 3 panels of 16 x 5.4 inches
    # (python/dustagg/render.py). Each panel must hold something.
    for src, name, size, grid in ((cli_run, "run.png", (1500, 1300), (3, 3)), (sphere, "agg.png", (1600, 540), (1, 3))):
        out = str(tmp_path / name)
        r = subprocess.run([dustagg_bin(), "render", src, "-o", out], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        assert_picture(out, size=size, grid=grid)
        assert not os.path.exists(out + ".tmp.png")
    before = (tmp_path / "run.png").read_bytes()
    r = subprocess.run([dustagg_bin(), "render", str(tmp_path / "nothing"), "-o", str(tmp_path / "run.png")])
    assert r.returncode == 2 and (tmp_path / "run.png").read_bytes() == before
