"""Shared inputs of the Python tests: one small CPE sphere and one collision of it made with the
command line (the package comes from build/python, the program from $DUSTAGG_BIN; CTest sets both)."""
import os
import subprocess

import numpy as np
import pytest
from matplotlib import image as mpimg

SPHERE = dict(radius=6, phi=0.5, seed=3)       # ~110 monomers
COLLISION = dict(velocity=10, seed=5, end_coefficient=400)


def dustagg_bin():
    return os.environ["DUSTAGG_BIN"]


@pytest.fixture(scope="session")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("dustagg")


@pytest.fixture(scope="session")
def sphere(work):
    p = str(work / "sphere.agg")
    subprocess.run([dustagg_bin(), "cpe", "--radius", str(SPHERE["radius"]), "--phi", str(SPHERE["phi"]),
                    "--seed", str(SPHERE["seed"]), "-o", p], check=True, capture_output=True)
    return p


@pytest.fixture(scope="session")
def cli_run(work, sphere):
    d = str(work / "run-cli")
    subprocess.run([dustagg_bin(), "collide", sphere, "--velocity", str(COLLISION["velocity"]), "--seed",
                    str(COLLISION["seed"]), "--end-coefficient", str(COLLISION["end_coefficient"]), "-q", "-o", d],
                   check=True, capture_output=True)
    return d


PNG = b"\x89PNG\r\n\x1a\n"


def assert_picture(path, size=None, grid=(1, 1), min_size=(300, 200)):
    """A picture with content, not just a file: a PNG of exactly `size` (width, height) pixels when
    given (figsize x dpi), else at least `min_size`; not blank (some of it differs from the
    background, the corner's colour, and not all of it); drawn, not a flat fill (many colours: lines,
    text, shading); and ink in every cell of the figure's `grid` of panels (rows, columns)."""
    with open(path, "rb") as f:
        assert f.read(8) == PNG, f"{path}: not a PNG"
    rgb = mpimg.imread(path)[..., :3]
    h, w = rgb.shape[:2]
    if size:
        assert (w, h) == tuple(size), f"{path}: {w} x {h} pixels, want {size[0]} x {size[1]}"
    else:
        assert w >= min_size[0] and h >= min_size[1], f"{path}: only {w} x {h} pixels"
    ink = np.any(np.abs(rgb - rgb[0, 0]) > 0.05, axis=-1)
    assert 0.01 < ink.mean() < 0.95, f"{path}: {ink.mean():.1%} of the picture differs from its background"
    colours = len(np.unique((rgb * 255).astype(np.uint8).reshape(-1, 3), axis=0))
    assert colours >= 64, f"{path}: only {colours} colours"
    rows, cols = grid
    for i in range(rows):
        for j in range(cols):
            cell = ink[i * h // rows:(i + 1) * h // rows, j * w // cols:(j + 1) * w // cols]
            assert cell.mean() > 0.005, f"{path}: panel ({i}, {j}) of {rows} x {cols} is blank"
