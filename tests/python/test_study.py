"""A small study (studies/tiny.toml) run from Python, read back, and its report's pictures."""
import os
import re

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


def test_report_has_the_pictures(study):
    dustagg.run("report", study.path, progress=False)
    with open(os.path.join(study.path, "index.html")) as f:
        page = f.read()
    for name in ("snapshots", "snapshot_views", "dissipation_channels", "dissipation_pull", "bcca_vs_cpe", "m_v1_vs_P_comp"):
        p = os.path.join(study.path, "report", name + ".png")
        assert_picture(p, grid=(2, 2))
        caption = re.search(rf"<img src='report/{name}.png'[^>]*><figcaption>(.*?)</figcaption>", page, flags=re.S)
        assert caption, name
        if name.startswith(("snapshot", "dissipation")):
            assert "runs/" in caption.group(1), (name, caption.group(1))   # names the runs drawn
    assert "built for the report by `dustagg cpe" in page
