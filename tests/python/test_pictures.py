"""The pictures: what they are drawn from (checked against the run's own books) and that they
are written as real PNG images."""
import os
import subprocess

import numpy as np
import pytest

import dustagg
from dustagg import figures, render
from dustagg.figures import plt
from conftest import dustagg_bin

PNG = b"\x89PNG\r\n\x1a\n"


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


@pytest.mark.parametrize("what", ["run", "agg"])
def test_render_writes_png(what, cli_run, sphere, tmp_path):
    out = str(tmp_path / f"{what}.png")
    src = cli_run if what == "run" else sphere
    assert render.main([src, "-o", out]) == 0
    with open(out, "rb") as f:
        assert f.read(8) == PNG
    assert os.path.getsize(out) > 20000
    assert not os.path.exists(out + ".tmp.png")


def test_cli_render_refuses_bad_input(tmp_path, cli_run):
    for args, what in (([str(tmp_path / "nothing")], "does not exist"),
                       ([str(tmp_path)], "not a finished collision run"),
                       ([cli_run, "--output", str(tmp_path / "x.jpg")], "PNG")):
        if "--output" not in args:
            args = args + ["-o", str(tmp_path / "x.png")]
        r = subprocess.run([dustagg_bin(), "render"] + args, capture_output=True, text=True)
        assert r.returncode == 2, r.stderr
        assert r.stderr.startswith("dustagg: error:") and len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert what in r.stderr
    assert not os.path.exists(tmp_path / "x.png")
