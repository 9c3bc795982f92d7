"""The collision in this process, through the pybind11 bindings (dustagg._core) of the library
function that `dustagg collide` calls: the same inputs and seed give the same summary.

    run = dustagg.core.collide("s.agg", "RUN", velocity=10, seed=1)   # a dustagg.Run

Progress is the library's own line on stderr; Ctrl-C checkpoints the run (call again to resume).
"""
import os

from . import _core, files

version = _core.version
git_revision = _core.git_revision


def collide(a, output, velocity, b=None, seed=1, dt=0.1, end_coefficient=6.4e3, impact_parameter=0.0, gap=1.0,
            radius=0.0, sample_every=0, snapshot_every=0, snapshots=None, checkpoint_every=600.0, early_end="off",
            progress=True, threads=None, force=False):
    """One collision of aggregate file `a` with `b` (default: a second, independently rotated
    copy of `a`) at relative speed `velocity` (m/s); the options are those of `dustagg collide`
    (--end-coefficient, --gap, ...). Writes `output` as the command does and returns its Run."""
    for name, v in (("velocity", velocity), ("dt", dt), ("end_coefficient", end_coefficient), ("gap", gap)):
        if not v > 0:
            raise ValueError(f"{name}: must be positive")
    summary = os.path.join(output, "summary.json")
    if os.path.exists(summary):
        if not force:
            raise FileExistsError(f"{output}: holds a finished run (summary.json); force=True overwrites")
        os.remove(summary)
    if force and os.path.exists(os.path.join(output, "checkpoint.bin")):
        os.remove(os.path.join(output, "checkpoint.bin"))
    if threads:
        _core.set_threads(int(threads))
    cfg = _core.CollisionConfig()
    cfg.v_imp_m_s, cfg.seed, cfg.dt, cfg.end_coefficient = float(velocity), int(seed), float(dt), float(end_coefficient)
    cfg.impact_parameter_r1, cfg.gap_r1, cfg.radius_r1 = float(impact_parameter), float(gap), float(radius)
    cfg.sample_every, cfg.snapshot_every = int(sample_every), int(snapshot_every)
    # None: the command's default (a movie's worth, docs/howto-paraview.md), so the run is the command's.
    cfg.snapshots = _core.COLLIDE_SNAPSHOTS if snapshots is None else int(snapshots)
    cfg.checkpoint_every_s, cfg.early_end, cfg.progress = float(checkpoint_every), str(early_end), bool(progress)
    command = f"python: dustagg.core.collide({a!r}, {output!r}, velocity={velocity!r}, b={b!r}, seed={seed!r})"
    _core.collide(a, b or "", output, cfg, command)
    return files.Run(output)
