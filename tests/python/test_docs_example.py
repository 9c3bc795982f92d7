"""docs/python.md's worked example, block by block in one namespace, in a fresh folder."""
import os
import re

import pytest

from conftest import assert_picture


def blocks():
    with open(os.path.join(os.environ["DUSTAGG_SOURCE_DIR"], "docs", "python.md")) as f:
        return re.findall(r"```python\n(.*?)```", f.read(), flags=re.S)


def test_example_has_its_parts():
    text = "\n".join(blocks())
    for part in ("dustagg.collide_cli", "run.timeseries()", "figures.pull_dissipation", "dustagg.core.collide",
                 "compare_summaries"):
        assert part in text, part


def test_worked_example_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    ns = {}
    for k, code in enumerate(blocks()):
        try:
            exec(compile(code, f"docs/python.md block {k + 1}", "exec"), ns)
        except Exception as e:  # noqa: BLE001 - name the block that failed
            pytest.fail(f"docs/python.md block {k + 1} failed: {e!r}")
    assert_picture(str(tmp_path / "energy.png"))
    assert ns["run_py"].summary["f_gro"] == ns["run"].summary["f_gro"]
