"""The in-process collision (pybind11 bindings of the library's run_collision) against the
command line for the same inputs and seed: the same run, bit for bit."""
import filecmp
import os

import pytest

import dustagg
import dustagg.core
from conftest import COLLISION


def test_same_summary_as_the_cli(work, sphere, cli_run):
    py_run = dustagg.core.collide(sphere, str(work / "run-py"), progress=False, **COLLISION)
    cli = dustagg.Run(cli_run)
    assert dustagg.compare_summaries(cli.summary, py_run.summary) == []
    # Everything that is not a wall-clock or how-it-was-called field, explicitly:
    for key in ("outcome", "f_gro", "n_largest", "steps", "energy_error_rel", "energy_final_J", "phases", "ratios"):
        assert py_run.summary[key] == cli.summary[key], key
    for f in ("timeseries.csv", "monomer_dissipation.csv", "snapshots/final.vtp", "snapshots/max_compression.vtp"):
        assert filecmp.cmp(os.path.join(cli_run, f), os.path.join(py_run.path, f), shallow=False), f


def test_a_different_seed_differs(work, sphere, cli_run):
    other = dict(COLLISION, seed=COLLISION["seed"] + 1)
    run = dustagg.core.collide(sphere, str(work / "run-py-seed"), progress=False, **other)
    assert "seed" in dustagg.compare_summaries(dustagg.Run(cli_run).summary, run.summary)


def test_refuses_a_finished_run_and_bad_input(work, sphere, cli_run, tmp_path):
    with pytest.raises(FileExistsError):
        dustagg.core.collide(sphere, cli_run, **COLLISION)
    with pytest.raises(ValueError, match="velocity"):
        dustagg.core.collide(sphere, str(tmp_path / "r"), velocity=-1)
    bad = tmp_path / "bad.agg"
    bad.write_bytes(b"not an aggregate")
    with pytest.raises(ValueError, match="bad.agg"):
        dustagg.core.collide(str(bad), str(tmp_path / "r2"), velocity=1)
    assert not os.path.exists(tmp_path / "r2" / "summary.json")
