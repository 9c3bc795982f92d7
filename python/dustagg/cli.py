"""The dustagg program from Python: build aggregates, relax and collide them, run a study.

Each function runs ``dustagg <command>`` with the same options as the command line (keyword
``foo_bar=1`` becomes ``--foo-bar 1``; ``True`` a bare flag), shows the program's progress line
as it goes (stderr is passed through), and returns what the command wrote (an Aggregate, a Run,
a Study). A failing command raises DustaggError with the program's one-line error.
"""
import os
import shutil
import subprocess
import sys

from . import files


class DustaggError(RuntimeError):
    """A dustagg command failed; the message is its `dustagg: error: ...` line."""


def binary():
    """The dustagg program: $DUSTAGG_BIN, else the one of the build this package was put in, else
    `dustagg` on the PATH (a package installed by pip has no build beside it)."""
    if os.environ.get("DUSTAGG_BIN"):
        return os.environ["DUSTAGG_BIN"]
    here = os.path.dirname(os.path.abspath(__file__))
    # build/python/dustagg -> build/bin/dustagg; python/dustagg (source tree) -> build/bin/dustagg.
    for rel in (("..", "..", "bin", "dustagg"), ("..", "..", "build", "bin", "dustagg")):
        p = os.path.normpath(os.path.join(here, *rel))
        if os.access(p, os.X_OK):
            return p
    found = shutil.which("dustagg")
    if found:
        return found
    raise DustaggError("the dustagg program was not found: build it (make build), put it on the PATH or set DUSTAGG_BIN")


def _options(kw):
    args = []
    for k, v in kw.items():
        if v is None or v is False:
            continue
        flag = "--" + k.replace("_", "-")
        if v is True:
            args.append(flag)
        elif isinstance(v, (list, tuple)):
            args += [flag, ",".join(str(x) for x in v)]
        else:
            args += [flag, str(v)]
    return args


def run(*args, progress=True, **options):
    """Runs `dustagg ARGS --OPTIONS`; returns its stdout. With progress, the program's stderr
    (its progress line with ETA) goes to this process's stderr as it comes; the error line is
    kept either way."""
    cmd = [binary()] + [str(a) for a in args] + _options(options)
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    err_lines = []
    for line in p.stderr:
        err_lines.append(line)
        if progress:
            sys.stderr.write(line)
            sys.stderr.flush()
    out = p.stdout.read()
    if p.wait() != 0:
        errors = [x.strip() for x in err_lines if x.startswith("dustagg: error:")]
        raise DustaggError(errors[-1] if errors else f"{' '.join(cmd)} failed (exit {p.returncode})")
    return out


def bcca(output, monomers, seed=1, **options):
    """A BCCA aggregate of `monomers` monomers written to `output`."""
    run("bcca", monomers=monomers, seed=seed, output=output, **options)
    return files.read_agg(output)


def cpe(output, radius, phi, seed=1, **options):
    """A relaxed CPE sphere of radius `radius` r1 and filling factor `phi`."""
    run("cpe", radius=radius, phi=phi, seed=seed, output=output, **options)
    return files.read_agg(output)


def compress(cell, phi, output, **options):
    """Compresses `cell` (a BCCA .agg) to each filling factor in `phi`; returns {phi: Aggregate}."""
    phis = list(phi) if isinstance(phi, (list, tuple)) else [phi]
    run("compress", cell, phi=phis, output=output, **options)
    return {p: files.read_agg(f"{output}_phi{p}.agg") for p in phis}


def sphere(cell, radius, output, seed=1, **options):
    """Tiles a compressed cell, cuts a sphere of `radius` r1 and relaxes it."""
    run("sphere", cell, radius=radius, seed=seed, output=output, **options)
    return files.read_agg(output)


def relax(aggregate, output, **options):
    run("relax", aggregate, output=output, **options)
    return files.read_agg(output)


def collide(a, output, velocity, b=None, seed=1, **options):
    """One collision through the command line (dustagg collide); returns the Run."""
    args = ["collide", a] + ([b] if b else [])
    run(*args, velocity=velocity, seed=seed, output=output, **options)
    return files.Run(output)


def study(study_file, output, jobs=None, collect=True, **options):
    """Runs a whole study (resuming what is done), collects it and returns the Study."""
    run("study", "run", study_file, output=output, jobs=jobs, **options)
    if collect:
        run("study", "collect", output, progress=False)
    return files.Study(output)
