"""dustagg from Python: read what the simulator writes, draw the study's pictures, and build,
relax and collide aggregates or run a study (docs/python.md has a worked example).

    import dustagg
    run = dustagg.Run("RUN")                 # summary dict, timeseries() / dissipation() DataFrames
    agg = dustagg.read_agg("s.agg")          # header, numpy arrays, coordination()
    study = dustagg.Study("demo-out")        # collisions() / spheres() DataFrames, results dict
    dustagg.cpe("c.agg", radius=8, phi=0.5)  # the dustagg program, progress shown
    dustagg.collide_cli("c.agg", "RUN", velocity=10)
    dustagg.core.collide(...)                # the library's collision, in this process (bindings)

The readers need numpy (and pandas for the data frames), the pictures matplotlib and, for the
rendered sphere views, VTK (python3-vtk9; xvfb-run where there is no display).
"""
from .cli import DustaggError, bcca, binary, compress, cpe, relax, run, sphere, study  # noqa: F401
from .cli import collide as collide_cli  # noqa: F401
from .files import (CHANNELS, PHASES, Run, Snapshot, Study, compare_summaries, read_agg, read_dissipation, read_snapshot,  # noqa: F401
                    read_summary, read_timeseries)

__all__ = ["DustaggError", "bcca", "binary", "compress", "cpe", "relax", "run", "sphere", "study", "collide_cli",
           "CHANNELS", "PHASES", "Run", "compare_summaries", "Snapshot", "Study", "read_agg", "read_dissipation", "read_snapshot",
           "read_summary", "read_timeseries"]
