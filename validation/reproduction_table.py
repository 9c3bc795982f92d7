#!/usr/bin/env python3
"""The rate ladder's table of docs/reproduction.md from a collected study directory (after
`dustagg study collect DIR`): one row per study (the baseline and each [variants] entry) with its
compression rate, the cells' P(phi) / P_comp at the final filling factor, the spheres' mean
coordination after relaxation (and its 1/R extrapolation), m_v1 with its 1-sigma interval
(the hull of the profile interval and the bootstrap over cells, as the protocol fixes), the
between-cell scatter, the particle-steps spent, and the verdict rule applied to successive rates.

    python3 validation/reproduction_table.py DIR
"""
import json
import math
import os
import sqlite3
import sys


def cell_pressure(prep, phi):
    """Mean P / P_comp over the log rows within 0.01 below the final filling factor, per cell."""
    ratios = []
    if not os.path.isdir(prep):
        return ratios
    for name in sorted(os.listdir(prep)):
        if not (name.startswith("cell_s") and name.endswith(".csv")):
            continue
        rows = []
        with open(os.path.join(prep, name)) as f:
            head = f.readline().strip().split(",")
            i_phi, i_p, i_pc = head.index("phi"), head.index("pressure_Pa"), head.index("P_comp_Pa")
            for line in f:
                v = line.strip().split(",")
                try:
                    x, p, pc = float(v[i_phi]), float(v[i_p]), float(v[i_pc])
                except (ValueError, IndexError):
                    continue
                if phi - 0.01 <= x <= phi + 1e-9 and math.isfinite(p) and pc > 0:
                    rows.append(p / pc)
        if rows:
            ratios.append(sum(rows) / len(rows))
    return ratios


def coordination(db):
    """Mean coordination of the spheres, and z_inf of the fit z = z_inf + a / R (the surface's share)."""
    if not os.path.exists(db):
        return None, None, 0
    con = sqlite3.connect(db)
    rows = con.execute("SELECT radius_r1, mean_coordination FROM spheres").fetchall()
    con.close()
    if not rows:
        return None, None, 0
    mean = sum(z for _, z in rows) / len(rows)
    xs = [1 / r for r, _ in rows]
    if len(set(xs)) < 2:
        return mean, None, len(rows)
    mx, mz = sum(xs) / len(xs), mean
    sxx = sum((x - mx) ** 2 for x in xs)
    a = sum((x - mx) * (z - mz) for x, (_, z) in zip(xs, rows)) / sxx
    return mean, mz - a * mx, len(rows)


def mean_sd(v):
    if not v:
        return "pending"
    m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
    return f"{m:.3f} +- {sd:.3f} ({len(v)} cells)"


def interval(block):
    """(value, lo, hi) in g: the hull of the profile interval and the bootstrap over cells."""
    if "m_v1_g" not in block:
        return None
    lo = [x for x in (block.get("profile_lo_g"), block.get("cell_bootstrap_g", {}).get("lo")) if x is not None]
    hi = [x for x in (block.get("profile_hi_g"), block.get("cell_bootstrap_g", {}).get("hi")) if x is not None]
    return block["m_v1_g"], (min(lo) if lo else None), (max(hi) if hi else None)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: reproduction_table.py DIR")
    d = sys.argv[1]
    spec = json.load(open(os.path.join(d, "study.json")))
    phi = max(spec["filling_factors"])
    studies = [("baseline", spec["strain_rate"], d, os.path.join(d, "prep"))]
    for name, v in spec.get("variants", {}).items():
        vd = os.path.join(d, "variants", name)
        prep = os.path.join(vd, "prep") if v["shares"] in ("nothing", "bcca") else os.path.join(d, "prep")
        studies.append((name, v["spec"]["strain_rate"], vd, prep))
    studies.sort(key=lambda s: -s[1])  # fastest first
    print(f"| study | C_v (1/t_c) | P({phi})/P_comp | coordination after relaxation (mean; z_inf of z = z_inf + a/R) | "
          "m_v1 (g) [1-sigma] | factor | between cells (tau, rho) | runs | particle-steps: compression, spheres, collisions |")
    print("|---|---|---|---|---|---|---|---|---|")
    est = []
    for name, rate, sd, prep in studies:
        res_path = os.path.join(sd, "results.json")
        res = json.load(open(res_path)) if os.path.exists(res_path) else {}
        ppc = res.get("precision_per_cost", {})
        block = next((b for b in ppc.get("per_phi", []) if abs(b["phi"] - phi) < 1e-12), {})
        iv = interval(block)
        z, zinf, nsph = coordination(os.path.join(sd, "results.sqlite"))
        zs = "pending" if z is None else f"{z:.3f} ({nsph} spheres)" + ("" if zinf is None else f"; z_inf {zinf:.3f}")
        if iv:
            v, lo, hi = iv
            ms = f"{v:.3e} [{lo:.2e}, {hi:.2e}]" if lo and hi else f"{v:.3e} [open]"
            fac = f"x/{math.exp(max(math.log(hi / v), math.log(v / lo))):.2f}" if lo and hi else "-"
        elif "m_v1_lower_bound_g" in block:
            ms, fac = f"> {block['m_v1_lower_bound_g']:.3e} (all stuck)", "-"
        else:
            ms, fac = "pending: campaign running", "-"
        cv = block.get("cell_variance")
        cvs = f"{cv['tau']:.2f}, {cv['rho']:.2f}" if cv else "-"
        steps = (f"{ppc.get('compression_particle_steps', 0):.2e}, {ppc.get('sphere_particle_steps', 0):.2e}, "
                 f"{ppc.get('collision_particle_steps', 0):.2e}") if ppc else "pending"
        print(f"| {name} | {rate:.3g} | {mean_sd(cell_pressure(prep, phi))} | {zs} | {ms} | {fac} | {cvs} | "
              f"{block.get('runs', 0)} | {steps} |")
        est.append((name, rate, iv))
    print()
    # The verdict rule (docs/reproduction.md): m_v1 has stopped moving between two successive
    # rates when each estimate lies inside the other's 1-sigma interval.
    for (n1, r1, a), (n2, r2, b) in zip(est, est[1:]):
        if not (a and b and a[1] and a[2] and b[1] and b[2]):
            print(f"- {r1:.3g} -> {r2:.3g}: pending")
            continue
        same = b[1] <= a[0] <= b[2] and a[1] <= b[0] <= a[2]
        print(f"- {r1:.3g} -> {r2:.3g}: m_v1 x{b[0] / a[0]:.2f}; " +
              ("within each other's 1-sigma interval: converged at this step" if same else "moved: not converged"))


if __name__ == "__main__":
    main()
