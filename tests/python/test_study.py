"""A small study (studies/tiny.toml) run from Python, read back, and its report's pictures and
3-D view (in headless Chromium)."""
import json
import os
import re
import subprocess

import pytest

import dustagg
from conftest import assert_picture


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("study") / "tiny")
    return dustagg.study(os.path.join(os.environ["DUSTAGG_SOURCE_DIR"], "studies", "tiny.toml"), out, jobs=2,
                         progress=False)


def test_study_tables_match_the_runs(study):
    c = study.collisions()
    assert len(c) == 8  # 1 phi x 2 radii x 2 velocities x 2 samples
    for _, row in c.iterrows():
        s = dustagg.read_summary(row.run_dir)
        assert s["f_gro"] == pytest.approx(row.f_gro, rel=1e-12) and s["outcome"] == row.outcome
    sp = study.spheres()
    assert len(sp) == 4
    for _, row in sp.iterrows():
        assert dustagg.read_agg(row.path).n == row.monomers
    assert list(study.per_phi().phi) == [0.5]
    run = study.run(0.5, 6, 12.0, sample=2)
    assert run.summary["v_imp_m_per_s"] == 12.0


@pytest.fixture(scope="module")
def page(study):
    dustagg.run("report", study.path, progress=False)
    with open(os.path.join(study.path, "index.html")) as f:
        return f.read()


def test_report_has_the_pictures(study, page):
    # tiny.toml has one filling factor: no m_v1 against P_comp (one point), its value is in the table.
    assert not os.path.exists(os.path.join(study.path, "report", "m_v1_vs_P_comp.png"))
    for name in ("snapshots", "snapshot_views", "dissipation_channels", "dissipation_pull", "bcca_vs_cpe"):
        p = os.path.join(study.path, "report", name + ".png")
        assert_picture(p, grid=(2, 2))
        caption = re.search(rf"<img src='report/{name}.png'[^>]*><figcaption>(.*?)</figcaption>", page, flags=re.S)
        assert caption, name
        if name.startswith(("snapshot", "dissipation")):
            assert "runs/" in caption.group(1), (name, caption.group(1))   # names the runs drawn
    assert "built for the report by `dustagg cpe" in page


def _drawn(image, background=(1.0, 1.0, 1.0)):
    """Fraction of pixels that are not the background (by more than 0.1 in a channel)."""
    return float((abs(image[..., :3] - background).max(axis=-1) > 0.1).mean())


def test_report_3d_view_draws_and_moves(study, page, tmp_path):
    """The page's 3-D view in a real browser (Debian's chromium, WebGL by SwiftShader, the page
    opened from disk): the canvas draws the monomers in both body colours, and moving the time
    slider (the keyboard's End) or colouring by dissipation changes the picture."""
    import matplotlib.image
    assert "<div id='collision-3d'" in page
    script = os.path.join(os.environ["DUSTAGG_SOURCE_DIR"], "web", "test", "screenshots.mjs")
    p = subprocess.run(["node", script, os.path.join(study.path, "index.html"), str(tmp_path)], capture_output=True,
                       text=True, timeout=240)
    assert p.returncode == 0, p.stderr[-2000:]
    res = json.loads(p.stdout.strip().splitlines()[-1])
    assert res["errors"] == [], res["errors"]
    assert res["frames"] == 3 and res["colours"] == ["body", "dissipation"], res   # initial, max compression, final
    first, last, heat = (matplotlib.image.imread(res["shots"][k]) for k in ("first", "last", "dissipation"))
    assert _drawn(first) > 0.05 and _drawn(last) > 0.05, (_drawn(first), _drawn(last))
    # Both bodies' colours (dustagg.figures.BODY_COLOURS) among the drawn pixels, lit and shaded.
    rgb = first[..., :3].reshape(-1, 3)
    blue = ((rgb[:, 2] > rgb[:, 0] + 0.2) & (rgb[:, 2] > rgb[:, 1])).mean()
    orange = ((rgb[:, 0] > rgb[:, 2] + 0.3) & (rgb[:, 1] > rgb[:, 2])).mean()
    assert blue > 0.02 and orange > 0.02, (blue, orange)
    moved = float((abs(first[..., :3] - last[..., :3]).max(axis=-1) > 0.1).mean())
    recoloured = float((abs(last[..., :3] - heat[..., :3]).max(axis=-1) > 0.1).mean())
    assert moved > 0.02, f"the slider's last snapshot looks like its first ({moved:.4f} of the pixels differ)"
    assert recoloured > 0.05, f"colouring by dissipation changed {recoloured:.4f} of the pixels"
