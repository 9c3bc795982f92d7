#!/usr/bin/env python3
"""Fits m_v1 from a collected study's results with the study's own estimators (dustagg.stats,
the C++ code `dustagg study collect` runs) and sets it beside what collect wrote to results.json.

    PYTHONPATH=build/python python3 python/examples/fit_m_v1.py demo-out
    PYTHONPATH=build/python python3 python/examples/fit_m_v1.py demo-out --fit-v-max 13 --seed 7

With the study's own settings the two agree bit for bit (exit status 1 if not); other settings
(fit_v_max, the threshold, the bootstrap's replicates and seed) give the fit collect would give
with them."""
import argparse
import json
import os
import sys

import dustagg.stats as st


def g(x):
    return "open" if x is None else f"{x:.3e}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", help="a collected study directory (results.sqlite, study.toml)")
    ap.add_argument("--table", help="fit these rows instead (results.csv or results.sqlite)")
    ap.add_argument("--fit-v-max", type=float, help="m/s; the joint fit uses the runs below it")
    ap.add_argument("--threshold", type=float, help="a run bounces where f_gro < threshold")
    ap.add_argument("--bootstrap", type=int, help="replicates of the bootstrap over cells")
    ap.add_argument("--seed", type=int, help="the bootstrap's seed (the study's seed by default)")
    a = ap.parse_args()
    settings = dict(fit_v_max=a.fit_v_max, threshold=a.threshold, bootstrap=a.bootstrap, seed=a.seed)
    mine = st.analyse(a.table or a.study, study=a.study, **settings)  # what results.json holds
    with open(os.path.join(a.study, "results.json")) as f:
        results = json.load(f)
    collected = {b["phi"]: b for b in results["precision_per_cost"]["per_phi"]}
    same = mine["m_v1_g"] == results["m_v1_g"]
    # The paper's estimator (interpolated m_crit per velocity, the fixed-slope fit), as collect prints it.
    for phi, m in mine["m_v1_g"].items():
        print(f"phi {phi}: paper's fixed-slope m_v1 = {m:.3e} g (collect: {g(results['m_v1_g'].get(phi))} g)")
    for b in mine["precision_per_cost"]["per_phi"]:
        phi, fit = b["phi"], st.ThresholdFit.from_block(b)
        if fit.m_v1_g is None:
            print(f"phi {phi:g}: no fit ({fit.bound or 'no trend'}; {fit.runs} runs)")
        else:
            print(f"phi {phi:g}: m_v1 = {fit.m_v1_g:.3e} g, 68.3% profile [{g(fit.profile_lo_g)}, {g(fit.profile_hi_g)}], "
                  f"bootstrap over cells 16-84% [{g(fit.bootstrap_lo_g)}, {g(fit.bootstrap_hi_g)}]; "
                  f"{fit.runs} runs ({fit.bounces} bounces) on {fit.cells} cells")
        theirs = collected.get(phi, {})
        boot = theirs.get("cell_bootstrap_g", {})
        differ = [name for name, ok in (
            ("m_v1", fit.m_v1_g == theirs.get("m_v1_g")),
            ("profile interval", (fit.profile_lo_g, fit.profile_hi_g) == (theirs.get("profile_lo_g"), theirs.get("profile_hi_g"))),
            ("bootstrap", (fit.bootstrap_lo_g, fit.bootstrap_hi_g) == (boot.get("lo"), boot.get("hi")))) if not ok]
        print(f"  study collect (results.json): m_v1 = {g(theirs.get('m_v1_g'))} g: "
              f"{'the same, bit for bit' if not differ else 'differs in ' + ', '.join(differ)}")
        same = same and not differ
    if all(v is None for v in settings.values()) and not same:
        sys.exit(1)


if __name__ == "__main__":
    main()
