"""The report's rules for numbers, the code record's table and the 3-D view's choice of frames."""
import base64
import json
import os
import subprocess

import numpy as np
import pytest

import dustagg
from dustagg.report import page, viewer


def test_numbers_at_four_significant_digits():
    assert page.number(81.30460469729302) == "81.3"          # the disk table printed all 16 digits
    assert page.number(0.123456) == "0.1235"
    assert page.number(1.7291e6) == "1.729&times;10<sup>6</sup>"
    assert page.number(3.1261e-5) == "3.126&times;10<sup>-5</sup>"
    assert page.number(12) == "12" and page.number(None) == "-" and page.number(0.0) == "0"


def test_code_record_is_a_table_in_a_fixed_order():
    code = {"name": "dustagg", "version": "0.1.0", "git": "abc123", "build": {"march": "x86-64-v3", "compiler": "12.2.0",
            "vector_options": ""}, "run": {"threads": 2}}
    t = page.code_table(code)
    assert "{" not in t and "vector options" not in t          # no raw JSON; empty fields left out
    order = [t.index(x) for x in ("program", "version", "git revision", "built for", "compiler", "threads")]
    assert order == sorted(order), t


def test_frames_thinned_keep_the_named_snapshots():
    times = {f"step_{i:09d}": float(i) for i in range(1, 200)}
    times.update(initial=0.0, max_compression=57.5, final=200.0)
    names = viewer.chosen_frames(times, 10)
    assert len(names) == 10 and {"initial", "max_compression", "final"} <= set(names)
    assert names == sorted(names, key=times.get)
    assert viewer.chosen_frames({"initial": 0.0, "max_compression": 1.0, "final": 1.0}) == ["initial", "max_compression", "final"]


def test_viewer_without_its_script_says_how_to_build_it(tmp_path, monkeypatch):
    monkeypatch.setattr(viewer, "BUNDLE", str(tmp_path / "missing.js"))
    with pytest.raises(viewer.ViewerUnavailable, match="make deps"):
        viewer.write(str(tmp_path), run=None, title="t")
    assert list(tmp_path.iterdir()) == []    # nothing written


def _fake_run(d, frames):
    """A run directory of 4 monomers (2 per body) with snapshots carrying dis_total_J."""
    (d / "snapshots").mkdir(parents=True)
    (d / "summary.json").write_text(json.dumps({"material": {"r1_m": 1e-7}}))
    entries = []
    for name, t, x, dis in frames:
        pts = "\n".join(f"{a:.6e} 0 0" for a in x)
        arr = lambda n, typ, v: f'<DataArray type="{typ}" Name="{n}" format="ascii">{" ".join(map(str, v))}</DataArray>'  # noqa: E731
        (d / "snapshots" / f"{name}.vtp").write_text(
            '<?xml version="1.0"?><VTKFile type="PolyData"><PolyData><Piece NumberOfPoints="4">'
            f'<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">{pts}</DataArray></Points>'
            f'<PointData>{arr("id", "Int64", range(4))}{arr("type", "Int32", [1, 1, 2, 2])}'
            f'{arr("radius", "Float64", [1e-7] * 4)}{arr("dis_total_J", "Float64", dis)}</PointData></Piece></PolyData></VTKFile>')
        entries.append(f'<DataSet timestep="{t}" file="snapshots/{name}.vtp"/>')
    (d / "collision.pvd").write_text(f'<VTKFile type="Collection"><Collection>{"".join(entries)}</Collection></VTKFile>')
    return dustagg.Run(str(d))


def test_viewer_data_per_snapshot(tmp_path):
    run = _fake_run(tmp_path / "run", [("initial", 0.0, [-3e-7, -1e-7, 1e-7, 3e-7], [0, 0, 0, 0]),
                                       ("max_compression", 2e-8, [-2e-7, -0.5e-7, 0.5e-7, 2e-7], [1e-18, 2e-18, 0, 4e-18]),
                                       ("final", 4e-8, [-2.5e-7, -1e-7, 1e-7, 2.5e-7], [2e-18, 2e-18, 1e-18, 5e-18])])
    d = viewer.collision_data(run, "t")
    assert [f["name"] for f in d["frames"]] == ["initial", "max_compression", "final"] and d["n"] == 4
    assert "radius" not in d and "dissipation" not in d        # all r1; per-frame dissipation instead of the CSV's
    decode = lambda s: np.frombuffer(base64.b64decode(s), dtype=np.float32)  # noqa: E731
    x = decode(d["frames"][1]["positions"]).reshape(-1, 3)
    assert np.allclose(x[:, 0], [-2, -0.5, 0.5, 2], atol=1e-6)   # centred on the initial centre, in r1
    assert np.allclose(decode(d["frames"][2]["dissipation"]), [2e-18, 2e-18, 1e-18, 5e-18])
    assert list(np.frombuffer(base64.b64decode(d["body"]), dtype=np.uint8)) == [1, 1, 2, 2]


def test_viewer_colours_each_snapshot_by_its_own_dissipation(tmp_path):
    """In the browser (tests/python/test_study.py has the study's page): snapshots that carry
    dis_total_J are coloured by it, the legend says "dissipated so far"."""
    import matplotlib.image
    run = _fake_run(tmp_path / "run", [("initial", 0.0, [-3e-7, -1e-7, 1e-7, 3e-7], [0, 0, 0, 0]),
                                       ("final", 4e-8, [-2.5e-7, -1e-7, 1e-7, 2.5e-7], [2e-18, 2e-18, 1e-18, 5e-18])])
    (tmp_path / "report").mkdir()
    view = viewer.write(str(tmp_path / "report"), run, "fake")
    (tmp_path / "index.html").write_text(f"<!DOCTYPE html><html><body>{view}</body></html>")
    script = os.path.join(os.environ["DUSTAGG_SOURCE_DIR"], "web", "test", "screenshots.mjs")
    p = subprocess.run(["node", script, str(tmp_path / "index.html"), str(tmp_path)], capture_output=True, text=True,
                       timeout=240)
    assert p.returncode == 0, p.stderr[-2000:]
    res = json.loads(p.stdout.strip().splitlines()[-1])
    assert res["errors"] == [] and res["frames"] == 2, res
    assert res["legend"].startswith("energy dissipated so far: 5.0e-21 J (light) to 5.0e-18 J"), res["legend"]
    last, heat = (matplotlib.image.imread(res["shots"][k])[..., :3] for k in ("last", "dissipation"))
    assert float((abs(last - heat).max(axis=-1) > 0.1).mean()) > 0.005
