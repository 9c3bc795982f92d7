"""Shared inputs of the Python tests: one small CPE sphere and one collision of it made with the
command line (the package comes from build/python, the program from $DUSTAGG_BIN; CTest sets both)."""
import os
import subprocess

import pytest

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
