"""The study's statistics from Python, computed by the C++ code `dustagg study collect` runs
(bound in dustagg._core, python/bindings/stats_bindings.cpp): nothing is fitted in Python, so the
same rows, settings and seed give collect's numbers.

    import dustagg.stats as st
    fits = st.fit_threshold("study-out")            # {phi: ThresholdFit}, the study's own settings
    fits = st.fit_threshold(df, fit_v_max=13)        # a DataFrame of results rows, other settings
    st.fit_threshold_per_velocity("study-out")       # {(phi, v): LogisticFit} in ln m
    st.analyse("study-out")                          # everything results.json holds, as a dict

A table is a collected study directory (its results.sqlite, and its study.toml for the
settings), a dustagg.Study, a path to results.sqlite or results.csv, a pandas DataFrame of those
columns, or an iterable of row dicts (phi, radius_r1, v_m_per_s, sample, cut, mass_g, f_gro; and
monomers_1, monomers_2, steps for the particle-steps). Rows count in the table's order: collect's
order (results.sqlite's rowid order, results.csv's line order) gives its numbers bit for bit; any
other order the same to rounding. results.csv prints mass_g to 7 digits and f_gro to 6: with the
study's settings the masses are made again from monomers_1 as collect makes them, and f_gro is
as printed.
"""
import csv
import math
import os
import sqlite3
from dataclasses import dataclass, field

from . import _core

fit_logistic = _core.fit_logistic
fit_logistic_point = _core.fit_logistic_point
logistic_loglik = _core.logistic_loglik
critical_mass = _core.critical_mass
percentile = _core.percentile
precision_table = _core.precision_table
LogisticFit = _core.LogisticFit
BOUNCE_SLOPE = _core.BOUNCE_SLOPE


def _study_dir(table):
    path = getattr(table, "path", table)  # a dustagg.Study
    if isinstance(path, (str, os.PathLike)) and os.path.isdir(path):
        return os.fspath(path)
    return None


def study_spec(study=None, fit_v_max=None, threshold=None, bootstrap=None, seed=None, cuts_per_cell=None):
    """The settings of the analysis: a study directory's (its study.toml, as collect reads it), a
    study file's, or the defaults of a study file without [analysis] (ice); then the overrides."""
    if study is None:
        spec = _core.StudySpec()
    else:
        path = getattr(study, "path", study)
        if os.path.isdir(path):
            path = os.path.join(path, "study.toml")
        spec = _core.read_study_file(os.fspath(path))
    for name, value in (("fit_v_max_m_s", fit_v_max), ("threshold", threshold), ("bootstrap", bootstrap), ("seed", seed),
                        ("cuts_per_cell", cuts_per_cell)):
        if value is not None:
            setattr(spec, name, value)
    return spec


def _rows(table):
    d = _study_dir(table)
    if d is not None:
        table = os.path.join(d, "results.sqlite")
    if isinstance(table, (str, os.PathLike)):
        path = os.fspath(table)
        if path.endswith(".sqlite"):
            with sqlite3.connect(path) as db:
                db.row_factory = sqlite3.Row
                return [dict(r) for r in db.execute("SELECT * FROM collisions ORDER BY rowid")], False
        with open(path, newline="") as f:
            return list(csv.DictReader(f)), True
    if hasattr(table, "to_dict"):  # a pandas DataFrame
        return table.to_dict("records"), False
    return list(table), False


def records(table, spec=None):
    """The table's collisions as the analysis takes them (dustagg._core.CollisionRecord)."""
    rows, printed = _rows(table)
    out = []
    for r in rows:
        mass_g = float(r["mass_g"])
        if printed and spec is not None and r.get("monomers_1") not in (None, ""):
            mass_g = int(r["monomers_1"]) * spec.m1_kg * 1e3  # as collect.cpp makes it, not the 7 printed digits
        steps = r.get("steps")
        ps = (float(int(r["monomers_1"]) + int(r["monomers_2"])) * float(steps)
              if steps not in (None, "") and "monomers_2" in r else 0.0)
        out.append(_core.CollisionRecord(phi=float(r["phi"]), radius_r1=float(r["radius_r1"]), v_m_s=float(r["v_m_per_s"]),
                                         sample=int(r["sample"]), cut=int(r.get("cut") or 1), mass_g=mass_g,
                                         f_gro=float(r["f_gro"]), monomers=float(r.get("monomers_1") or 0),
                                         particle_steps=ps))
    return out


def analyse(table, study=None, **settings):
    """What results.json holds for these rows (the paper's estimator and its bootstrap over
    samples, the logistic m_v1 with its profile interval and bootstrap over cells): a dict.
    `study` defaults to the table's own directory; `settings` as study_spec's keywords. Costs
    outside the collisions (sphere relaxations, compressions) are not in a table: those entries
    of precision_per_cost are 0."""
    if study is None:
        study = _study_dir(table)
    spec = study_spec(study, **settings)
    return _core.analyse_study(spec, records(table, spec))


@dataclass
class ThresholdFit:
    """The logistic m_v1 of one filling factor (the joint fit of single outcomes below fit_v_max,
    x = ln m + (4/3) ln v): masses in g; None where not defined (see `bound`)."""
    phi: float
    runs: int
    bounces: int
    cells: int
    m_v1_g: float = None
    profile_lo_g: float = None  # 68.3% profile-likelihood interval (None: open on that side)
    profile_hi_g: float = None
    factor_1sigma: float = None
    w_ln_m: float = None
    separable: bool = False
    bootstrap_lo_g: float = None  # bootstrap over cells, 16-84% (study's bootstrap replicates and seed)
    bootstrap_median_g: float = None
    bootstrap_hi_g: float = None
    bound: str = None  # "> x g" (every run stuck) or "< x g" (every run bounced) where there is no fit
    block: dict = field(default=None, repr=False)  # results.json's precision_per_cost entry

    @classmethod
    def from_block(cls, b):
        boot = b.get("cell_bootstrap_g", {})
        bound = None
        if "m_v1_lower_bound_g" in b:
            bound = f"> {b['m_v1_lower_bound_g']:.3e} g"
        elif "m_v1_upper_bound_g" in b:
            bound = f"< {b['m_v1_upper_bound_g']:.3e} g"
        return cls(phi=b["phi"], runs=b["runs"], bounces=b["bounces"], cells=b["cells"], m_v1_g=b.get("m_v1_g"),
                   profile_lo_g=b.get("profile_lo_g"), profile_hi_g=b.get("profile_hi_g"),
                   factor_1sigma=b.get("factor_1sigma"), w_ln_m=b.get("w_ln_m"), separable=b.get("separable", False),
                   bootstrap_lo_g=boot.get("lo"), bootstrap_median_g=boot.get("median"), bootstrap_hi_g=boot.get("hi"),
                   bound=bound, block=b)


def fit_threshold(table, study=None, fit_v_max=None, threshold=None, bootstrap=None, seed=None, cuts_per_cell=None):
    """The logistic m_v1 per filling factor, as `dustagg study collect` prints it: {phi: ThresholdFit}."""
    res = analyse(table, study, fit_v_max=fit_v_max, threshold=threshold, bootstrap=bootstrap, seed=seed,
                  cuts_per_cell=cuts_per_cell)
    return {b["phi"]: ThresholdFit.from_block(b) for b in res["precision_per_cost"]["per_phi"]}


def fit_threshold_per_velocity(table, study=None, threshold=None, delta_loglik=0.5):
    """The logistic threshold of each velocity column, x = ln(m / g): {(phi, v): LogisticFit}
    (exp(mu) is m_crit in g). `threshold`: a run bounces where f_gro < threshold (the study's)."""
    if study is None:
        study = _study_dir(table)
    spec = study_spec(study, threshold=threshold)
    columns = {}
    for r in records(table, spec):
        x, b = columns.setdefault((r.phi, r.v_m_s), ([], []))
        x.append(math.log(r.mass_g))
        b.append(r.f_gro < spec.threshold)
    return {k: _core.fit_logistic(x, b, delta_loglik=delta_loglik) for k, (x, b) in sorted(columns.items())}
