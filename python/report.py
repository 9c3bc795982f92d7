#!/usr/bin/python3
"""dustagg report: figures and an index.html for a study directory (run by `dustagg report DIR`).

Reads DIR/results.sqlite, results.json, prep/ (cells' compression logs, spheres), runs/ (time
series) and report/disk.json (written by `dustagg report` from `dustagg disk`). Each figure says
so on its face when the study's own data cannot fill it (e.g. no bouncing threshold inside the
grid), rather than showing borrowed numbers.
"""
import csv
import glob
import html
import json
import math
import os
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dustagg_io  # noqa: E402
import report_pictures  # noqa: E402
import report_sensitivity  # noqa: E402
from dustagg.report import page, viewer  # noqa: E402



def note(ax, text):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", fontsize=10,
            bbox=dict(boxstyle="round", fc="#fff3cd", ec="#c9a227"))


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return name


def rows(db, sql, args=()):
    cur = db.execute(sql, args)
    cols = [c[0] for c in cur.description]
    return [dict(zip(cols, r)) for r in cur.fetchall()]


def fig_coordination(d, out, study):
    spheres = sorted(glob.glob(os.path.join(d, "prep", "sphere_*.agg")))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    if not spheres:
        note(axes[0], "no relaxed spheres in this study")
        return save(fig, out, "coordination.png"), {}
    by_phi = {}
    for p in spheres:
        a = dustagg_io.read(p)
        phi = float(os.path.basename(p).split("_phi")[1].split("_")[0])
        R = float(os.path.basename(p).split("_R")[1].split("_")[0])
        by_phi.setdefault(phi, []).append((R, p, a))
    table = {}
    ax = axes[0]
    for phi in sorted(by_phi):
        rmax = max(r for r, _, _ in by_phi[phi])
        hists = []
        for R, p, a in by_phi[phi]:
            if R != rmax:
                continue
            z = a.coordination()
            h = np.bincount(z, minlength=16)[:16] / len(z)
            hists.append(h)
        hists = np.array(hists)
        mean, std = hists.mean(0), hists.std(0)
        n = np.arange(16)
        ax.errorbar(n, mean, yerr=std, fmt="o", capsize=3, label=f"phi={phi} (R={rmax:g} r1, {len(hists)} samples)")
        mu = float((n * mean).sum())
        s = math.sqrt(max(1e-9, float(((n - mu) ** 2 * mean).sum())))
        grid = np.linspace(0, 15, 200)
        ax.plot(grid, mean.max() * np.exp(-(grid - mu) ** 2 / (2 * s * s)), "-", alpha=0.6)
        table[phi] = (mu, s, rmax, len(hists))
    ax.set_xlabel("coordination number n_c")
    ax.set_ylabel("fraction of monomers")
    ax.set_title("Coordination in the relaxed spheres (mean ± sd over samples; Gaussian)")
    ax.legend(fontsize=8)
    # Cross-section of the largest sphere of the densest phi, coloured by coordination.
    phi = max(by_phi)
    R, p, a = max(by_phi[phi], key=lambda t: t[0])
    x = a["x"] / a.header["units"]["length_m"] * a.header["units"]["length_m"]
    r1 = a.header["material"]["r1_m"] / a.header["units"]["length_m"]
    c = x.mean(0)
    z = a.coordination()
    sl = np.abs(x[:, 2] - c[2]) < r1
    ax = axes[1]
    sc = ax.scatter((x[sl, 0] - c[0]) / r1, (x[sl, 1] - c[1]) / r1, c=z[sl], cmap="viridis", s=18, vmin=0, vmax=10)
    ax.set_aspect("equal")
    ax.set_xlabel("x / r1")
    ax.set_ylabel("y / r1")
    ax.set_title(f"Cross-section |z - z_c| < r1, phi={phi}, R={R:g} r1")
    fig.colorbar(sc, ax=ax, label="n_c")
    return save(fig, out, "coordination.png"), table


def fig_fgro(db, out):
    """f_gro of each collision against what the study varies: impact velocity for the (phi, R)
    whose outcomes vary most where the grid has several velocities; else (one velocity, as a
    threshold search in mass) against aggregate mass, one line per phi. None when the study has
    one velocity and one mass (nothing to draw a curve over)."""
    r = rows(db, "SELECT phi, radius_r1, v_m_per_s, sample, mass_g, f_gro FROM collisions")
    if not r:
        fig, ax = plt.subplots(figsize=(6, 4.2))
        note(ax, "no collisions collected")
        return save(fig, out, "fgro.png"), "Growth efficiency: no collisions collected."
    velocities = sorted({d["v_m_per_s"] for d in r})
    fig, ax = plt.subplots(figsize=(6, 4.2))
    if len(velocities) > 1:
        # The (phi, R) whose outcomes vary most (where sticking turns to bouncing); ties go to the
        # largest phi and R.
        groups = {}
        for d in r:
            groups.setdefault((d["phi"], d["radius_r1"]), []).append(d["f_gro"])
        phi, R = max(groups, key=lambda k: (float(np.var(groups[k])), k[0], k[1]))
        data = sorted((d for d in r if d["phi"] == phi and d["radius_r1"] == R), key=lambda d: d["v_m_per_s"])
        vs = sorted({d["v_m_per_s"] for d in data})
        for smp in sorted({d["sample"] for d in data}):
            pts = [(d["v_m_per_s"], d["f_gro"]) for d in data if d["sample"] == smp]
            ax.plot(*zip(*pts), "o", alpha=0.5, label=f"sample {smp}")
        ax.plot(vs, [np.mean([d["f_gro"] for d in data if d["v_m_per_s"] == v]) for v in vs], "k-", lw=2, label="mean")
        ax.set_xscale("log")
        ax.set_xlabel("impact velocity (m/s)")
        ax.set_title(f"phi={phi}, R={R:g} r1")
        caption = f"Growth efficiency against impact velocity for phi = {phi}, R = {R:g} r1: samples and mean."
    else:
        if len({(d["phi"], d["radius_r1"]) for d in r}) < 2:
            plt.close(fig)
            return None, None
        v = velocities[0]
        for phi in sorted({d["phi"] for d in r}):
            data = [d for d in r if d["phi"] == phi]
            line = ax.plot([d["mass_g"] for d in data], [d["f_gro"] for d in data], "o", alpha=0.45,
                           label=f"phi={phi}: collisions")[0]
            # The samples of one radius differ a little in mass: the mean is taken per radius.
            radii = sorted({d["radius_r1"] for d in data})
            per_r = [[d for d in data if d["radius_r1"] == R] for R in radii]
            ax.plot([np.mean([d["mass_g"] for d in g]) for g in per_r], [np.mean([d["f_gro"] for d in g]) for g in per_r],
                    "-", color=line.get_color(), lw=2, label=f"phi={phi}: mean per radius")
        ax.set_xscale("log")
        ax.set_xlabel("aggregate mass (g)")
        ax.set_title(f"v = {v:.4g} m/s (the study's one velocity)")
        caption = (f"Growth efficiency against aggregate mass at the study's one impact velocity, {v:.4g} m/s: "
                   "each collision and the mean per radius, one colour per filling factor.")
    ax.axhline(0.5, color="r", ls="--", lw=1)
    ax.set_ylabel("growth efficiency f_gro")
    ax.legend(fontsize=8)
    return save(fig, out, "fgro.png"), caption


def fig_maps(results, out):
    """Mean f_gro over (v, m) per phi, with the threshold and the fit; a study of one velocity
    gets lines of mean f_gro against mass instead (a map of one column shows nothing a line
    does not), and one of one mass lines against velocity."""
    per = results.get("per_phi", [])
    means = results.get("mean_growth_efficiency", [])
    velocities = {m["v_m_per_s"] for m in means}
    masses = {m["mass_g"] for m in means}
    if per and (len(velocities) == 1 or len(masses) == 1):
        return fig_mean_lines(results, out, over_mass=len(velocities) == 1)
    n = max(1, len(per))
    fig, axes = plt.subplots(1, n, figsize=(5.2 * n, 4.3), squeeze=False)
    for ax, pa in zip(axes[0], per):
        phi = pa["phi"]
        pts = [m for m in means if m["phi"] == phi]
        sc = ax.scatter([m["v_m_per_s"] for m in pts], [m["mass_g"] for m in pts], c=[m["f_gro_mean"] for m in pts],
                        cmap="RdBu", vmin=-0.2, vmax=1.2, s=120, marker="s", edgecolors="0.35", linewidths=0.6)
        # A mean near 0.5 is white on this map: the edges keep it visible, the margins keep every
        # cell off the frame (the threshold's marker may sit on the rung it crosses at).
        ax.margins(x=0.15, y=0.12)
        th = [(t["v_m_per_s"], t["m_crit_g"]) for t in pa["thresholds"] if t["m_crit_g"]]
        if th:
            ax.plot(*zip(*th), "k^-", label="m_crit (f=0.5)")
        m1 = pa["fit"]["m_v1_g"]
        if m1:
            v = np.logspace(np.log10(min(m["v_m_per_s"] for m in pts)), np.log10(max(m["v_m_per_s"] for m in pts)), 50)
            ax.plot(v, m1 * v ** (-4.0 / 3.0), "k--", label=f"fit m_v1={m1:.2e} g")
        else:
            above = all(t["above_grid"] for t in pa["thresholds"])
            lo = pa["fit"].get("m_v1_lower_g")
            if lo:
                v = np.logspace(np.log10(min(m["v_m_per_s"] for m in pts)), np.log10(max(m["v_m_per_s"] for m in pts)), 50)
                ax.plot(v, lo * v ** (-4.0 / 3.0), color="gray", ls=":", label=f"m_bounce > {lo:.2e} g (v/1 m/s)^-4/3")
                ax.legend(fontsize=8)
            ax.text(0.03, 0.05, "no threshold in the grid: " + ("all stick" if above else "undefined")
                    + ("\nbound from the largest sticking mass" if lo else ""),
                    transform=ax.transAxes, fontsize=8, bbox=dict(fc="#fff3cd"))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("impact velocity (m/s)")
        ax.set_ylabel("aggregate mass (g)")
        ax.set_title(f"mean f_gro, phi={phi}")
        if th or m1:
            ax.legend(fontsize=8)
        fig.colorbar(sc, ax=ax, label="mean f_gro")
    if not per:
        note(axes[0][0], "no collisions collected")
    return (save(fig, out, "fgro_maps.png"),
            "Mean growth efficiency over (v, m) with the threshold m_crit and the fixed-slope fit.")


def fig_mean_lines(results, out, over_mass):
    """Mean f_gro against mass (the study's one velocity) or velocity (its one mass), one line
    per phi, with the threshold f_gro = 0.5 and the m_crit found at it."""
    means = results.get("mean_growth_efficiency", [])
    if len({m["mass_g"] for m in means}) < 2 and len({m["v_m_per_s"] for m in means}) < 2:
        return None, None
    fig, ax = plt.subplots(figsize=(6.5, 4.4))
    x_key, fixed_key = ("mass_g", "v_m_per_s") if over_mass else ("v_m_per_s", "mass_g")
    for pa in results["per_phi"]:
        pts = sorted((m[x_key], m["f_gro_mean"]) for m in means if m["phi"] == pa["phi"])
        if not pts:
            continue
        line = ax.plot(*zip(*pts), "s-", label=f"phi={pa['phi']}")[0]
        if over_mass:
            for t in pa["thresholds"]:
                if t["m_crit_g"]:
                    ax.axvline(t["m_crit_g"], color=line.get_color(), ls=":", lw=1.2)
                    ax.annotate(f"m_crit = {t['m_crit_g']:.3g} g", (t["m_crit_g"], 0.5), xytext=(4, 6),
                                textcoords="offset points", fontsize=8, color=line.get_color())
    fixed = means[0][fixed_key]
    ax.axhline(0.5, color="r", ls="--", lw=1)
    ax.set_xscale("log")
    ax.set_xlabel("aggregate mass (g)" if over_mass else "impact velocity (m/s)")
    ax.set_ylabel("mean growth efficiency f_gro")
    what = f"v = {fixed:.4g} m/s" if over_mass else f"m = {fixed:.4g} g"
    ax.set_title(f"mean f_gro at the study's one {'velocity' if over_mass else 'mass'}, {what}", fontsize=10)
    ax.legend(fontsize=8)
    caption = ("Mean growth efficiency against aggregate mass at the study's one velocity, with the threshold "
               "f_gro = 0.5 and the m_crit found at it (dotted)." if over_mass else
               "Mean growth efficiency against impact velocity at the study's one mass.")
    return save(fig, out, "fgro_maps.png"), caption


def fig_mv1(results, out):
    # Against phi and P_comp: a study of one filling factor has one point (its value is in the
    # table), so no figure.
    if len(results.get("per_phi", [])) < 2:
        return None
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    pts = [(pa["phi"], pa["P_comp_Pa"], pa["fit"]["m_v1_g"]) for pa in results.get("per_phi", []) if pa["fit"]["m_v1_g"]]
    bounds = [(pa["phi"], pa["P_comp_Pa"], pa["fit"]["m_v1_lower_g"]) for pa in results.get("per_phi", [])
              if not pa["fit"]["m_v1_g"] and pa["fit"].get("m_v1_lower_g")]
    if bounds:
        bphi, bP, bm = zip(*bounds)
        for ax, x in zip(axes, (bphi, bP)):
            ax.errorbar(x, bm, yerr=[[0] * len(bm), [1.5 * b for b in bm]], lolims=True, fmt="_", ms=16, mew=2,
                        color="gray", capsize=0, label="m_v1 lower bound (all stick in the grid)")
            ax.margins(x=0.25, y=0.3)
            ax.legend(fontsize=8)
    if not pts:
        for ax, lab in zip(axes, ["filling factor phi", "P_comp(phi) (Pa)"]):
            if bounds:
                ax.set_yscale("log")
                ax.set_xlabel(lab)
                ax.set_ylabel("m_v1 (g)")
                ax.set_title("no threshold inside the grid: lower bounds only", fontsize=9)
            else:
                note(ax, "no m_v1: no bouncing threshold inside this study's grid")
        if bounds:
            axes[1].set_xscale("log")
        return save(fig, out, "m_v1.png")
    phi, P, m = zip(*pts)
    boot = {b["phi"]: b["m_v1_g"] for b in results.get("bootstrap", {}).get("m_v1", [])}
    err = [[max(0, mm - (boot.get(p, {}).get("lo") or mm)) for p, mm in zip(phi, m)],
           [max(0, (boot.get(p, {}).get("hi") or mm) - mm) for p, mm in zip(phi, m)]]
    nused = {pa["phi"]: pa["fit"].get("n_used") for pa in results.get("per_phi", [])}
    # The per-phi velocity counts go in the titles: in the legend they squeezed the axes.
    fit_label = "m_v1 fit (bars: bootstrap over samples)"
    used = "velocities in each fit: " + ", ".join(f"phi {p}: {nused.get(p)}" for p in phi)
    axes[0].errorbar(phi, m, yerr=err, fmt="o", capsize=3, label=fit_label)
    axes[1].errorbar(P, m, yerr=err, fmt="o", capsize=3, label=fit_label)
    for ax in axes:
        ax.set_title(used, fontsize=8)
    # A fit below its own grid's lower bound: some velocity column sticks above the mass at which
    # another bounces (outcomes near the threshold are not monotonic in mass with few samples).
    clash = [(pa["phi"], pa["P_comp_Pa"], pa["fit"]["m_v1_lower_g"]) for pa in results.get("per_phi", [])
             if pa["fit"]["m_v1_g"] and (pa["fit"].get("m_v1_lower_g") or 0) > pa["fit"]["m_v1_g"]]
    if clash:
        cphi, cP, cm = zip(*clash)
        for ax, x in zip(axes, (cphi, cP)):
            ax.plot(x, cm, "v", color="tab:red", label="lower bound from a column that sticks throughout:\n"
                    "outcomes not monotonic in mass (few samples)")
    for ax in axes:
        ax.legend(fontsize=7)
    law = results.get("m_v1_vs_phi", {})
    if law.get("k") is not None:
        g = np.linspace(min(phi) * 0.95, max(phi) * 1.05, 30)
        axes[0].plot(g, 10 ** law["c_log10_g"] * g ** law["k"], "k--", label=f"m_v1 ~ phi^k, k = {law['k']:.2f} ({law.get('n')} filling factors)")
        axes[0].legend(fontsize=7)
    lp = results.get("m_v1_vs_P_comp", {})
    if lp.get("k_prime") is not None:
        g = np.logspace(np.log10(min(P) * 0.9), np.log10(max(P) * 1.1), 30)
        axes[1].plot(g, lp["A_g"] * (g / 1e5) ** lp["k_prime"], "k--", label=f"m_v1 ~ P_comp^k', k' = {lp['k_prime']:.2f}")
        axes[1].legend(fontsize=7)
    for ax, lab in zip(axes, ["filling factor phi", "P_comp(phi) (Pa)"]):
        ax.set_yscale("log")
        ax.set_xlabel(lab)
        ax.set_ylabel("m_v1 (g)")
    axes[1].set_xscale("log")
    if len(pts) < 2:
        axes[0].set_title("one filling factor only: no phi law")
    return save(fig, out, "m_v1.png")


def fig_pressure(d, out):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    logs = sorted(glob.glob(os.path.join(d, "prep", "cell_s*.csv")))
    if not logs:
        note(ax, "no compression logs")
        return save(fig, out, "pressure.png")
    for p in logs:
        with open(p) as f:
            r = [x for x in csv.DictReader(f)]
        phi = np.array([float(x["phi"]) for x in r])
        P = np.array([float(x["pressure_Pa"]) for x in r])
        ok = P > 0
        ax.plot(phi[ok], P[ok], "-", lw=1, label=os.path.basename(p)[:-4])
    ax.plot(phi, [float(x["P_comp_Pa"]) for x in r], "k--", lw=2, label="P_comp (Tatsuuma+23)")
    ax.set_yscale("log")
    ax.set_xlabel("filling factor phi")
    ax.set_ylabel("pressure (Pa)")
    ax.set_title("Compression: virial pressure vs compressive strength")
    ax.legend(fontsize=8)
    return save(fig, out, "pressure.png")


def chosen_runs(db):
    r = rows(db, "SELECT phi, radius_r1 FROM collisions GROUP BY phi, radius_r1 ORDER BY phi, radius_r1 DESC")
    if not r:
        return []
    phi, R = r[0]["phi"], r[0]["radius_r1"]
    runs = rows(db, "SELECT v_m_per_s, run_dir FROM collisions WHERE phi=? AND radius_r1=? AND sample=1 ORDER BY v_m_per_s",
                (phi, R))
    if len(runs) > 3:
        runs = [runs[0], runs[len(runs) // 2], runs[-1]]
    return [(phi, R, x["v_m_per_s"], x["run_dir"]) for x in runs]


def fig_energy(db, out):
    runs = chosen_runs(db)
    n = max(1, len(runs))
    fig, axes = plt.subplots(2, n, figsize=(5 * n, 7), squeeze=False)
    if not runs:
        note(axes[0][0], "no collisions collected")
        return save(fig, out, "energy.png")
    for k, (phi, R, v, rd) in enumerate(runs):
        with open(os.path.join(rd, "timeseries.csv")) as f:
            r = list(csv.DictReader(f))
        with open(os.path.join(rd, "summary.json")) as f:
            s = json.load(f)
        t = np.array([float(x["t_s"]) for x in r]) * 1e6
        K = s["K_ini_J"]
        col = lambda c: np.array([float(x[c]) for x in r]) / K  # noqa: E731
        ax = axes[0][k]
        ax.plot(t, np.array([float(x["delta_agg_m"]) for x in r]) * 1e6, "k-")
        ax.set_ylabel("delta_agg (um)")
        ax.set_title(f"phi={phi}, R={R:g} r1, v={v:.3g} m/s: {s['outcome']}")
        ax2 = axes[1][k]
        for c, lab in [("K_agg_J", "K_agg"), ("Delta_U_J", "Delta U"), ("E_dis_J", "E_dis"), ("E_dis_normal_J", "normal"),
                       ("E_dis_slide_J", "sliding"), ("E_dis_roll_J", "rolling"), ("E_dis_twist_J", "twisting"),
                       ("U_bind_J", "U_bind")]:
            ax2.plot(t, col(c), label=lab, lw=1.2)
        ax2.set_xlabel("t (us)")
        ax2.set_ylabel("energy / K_ini")
        ax2.legend(fontsize=7)
        ph = s.get("phases") or {}
        for key in ("t_contact_s", "t_max_compression_s", "t_max_K_after_s"):
            if ph.get(key) is not None:
                for a in (ax, ax2):
                    a.axvline(ph[key] * 1e6, color="gray", ls=":", lw=1)
    return save(fig, out, "energy.png")


def fig_efficiencies(db, out):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    r = rows(db, "SELECT phi, radius_r1 FROM collisions GROUP BY phi, radius_r1 ORDER BY phi, radius_r1 DESC")
    if not r:
        note(ax, "no collisions collected")
        return save(fig, out, "efficiencies.png")
    phi, R = r[0]["phi"], r[0]["radius_r1"]
    d = rows(db, "SELECT v_m_per_s, AVG(compression_efficiency) c, AVG(transition_efficiency) t, "
                 "AVG(stretching_dissipation_ratio) s FROM collisions WHERE phi=? AND radius_r1=? GROUP BY v_m_per_s "
                 "ORDER BY v_m_per_s", (phi, R))
    v = [x["v_m_per_s"] for x in d]
    labels = ["compression  Delta U_max / K_ini", "transition  K_pull,max / Delta U_max", "stretching  E_dis,pull / Delta U_max"]
    if len(v) > 1:
        for key, marker, lab in zip("cts", "os^", labels):
            ax.plot(v, [x[key] for x in d], marker + "-", label=lab)
        ax.set_xscale("log")
        ax.set_xlabel("impact velocity (m/s)")
        ax.legend(fontsize=8)
        ax.set_title(f"Energy conversion, phi={phi}, R={R:g} r1")
    else:
        # One velocity: the three ratios side by side, not three points over a velocity axis.
        ax.bar(range(3), [d[0][key] or 0 for key in "cts"], color=["tab:blue", "tab:orange", "tab:green"])
        ax.set_xticks(range(3), [lab.split("  ")[0] for lab in labels])
        ax.set_title(f"Energy conversion, phi={phi}, R={R:g} r1, v={v[0]:.4g} m/s (mean over samples)", fontsize=9)
    ax.set_ylabel("ratio")
    return save(fig, out, "efficiencies.png")


def fig_disk(out, bound_only=False):
    fig, ax = plt.subplots(figsize=(6.5, 4.4))
    p = os.path.join(out, "disk.json")
    if not os.path.exists(p):
        note(ax, "no m_v1 from this study:\nthe disk application needs a bouncing threshold")
        return save(fig, out, "disk.png"), None
    with open(p) as f:
        d = json.load(f)
    ref = d.get("reference_curve", {})
    if ref.get("R_um"):
        ax.plot(ref["R_um"], ref["v_imp_m_s"], "k-", lw=2, label="v_imp (Brownian + OC07)")
    for entry in d.get("results", []):
        c = entry.get("curve", {})
        if c.get("R_um"):
            what = "v_bounce lower bound" if bound_only else "v_bounce"
            ax.plot(c["R_um"], c["v_bounce_m_s"], "--", label=f"{what} phi={entry['phi']}")
        if entry.get("R_max_um"):
            ax.axvline(entry["R_max_um"], ls=":", color="gray")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("aggregate radius (um)")
    ax.set_ylabel("velocity (m/s)")
    title = "Disk: collision velocity vs bouncing threshold"
    if d.get("placeholder_disk"):
        title += "\n(PLACEHOLDER disk parameters, not Ueda+24)"
    if bound_only:
        title += "\n(m_v1 lower bounds: every collision of the grid stuck; R_max is a lower bound)"
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    return save(fig, out, "disk.png"), d


def collision_3d(d, out):
    """The page's 3-D view of one collision of the study (dustagg/report/viewer.py): a run of
    the pictures' (phi, R) that bounced where one did, else its fastest."""
    key, runs = report_pictures.showcase_runs(d)
    if not runs:
        return "<h2>One collision in 3-D</h2><p>No collisions collected: nothing to show.</p>"
    v, outcome, run = next((r for r in runs if r[1] == "bounce"), runs[-1])
    title = f"phi = {key[0]}, R = {key[1]:g} r1, v = {v:.4g} m/s, sample 1 ({outcome})"
    head = f"<h2>One collision in 3-D: {html.escape(title)}</h2>"
    try:
        view = viewer.write(out, run, title)
    except (viewer.ViewerUnavailable, ValueError, OSError) as e:
        # (ValueError: snapshots the reader cannot read, e.g. --encoding zlib.)
        return head + f"<p>No 3-D view: {html.escape(str(e))}.</p>"
    return (head + f"<p>Run {html.escape(os.path.relpath(run.path, d))}: its snapshots, with a time slider; drag to "
            "turn it, scroll to zoom; colour by body or by the energy each monomer's contacts dissipated.</p>" + view)


def main(argv):
    d = argv[1]
    out = os.path.join(d, "report")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(d, "results.json")) as f:
        results = json.load(f)
    with open(os.path.join(d, "study.json")) as f:
        study = json.load(f)
    db = sqlite3.connect(os.path.join(d, "results.sqlite"))
    figs = []
    name, coord = fig_coordination(d, out, study)
    figs.append((name, "Coordination-number histograms of the relaxed spheres and a cross-section coloured by coordination."))
    figs.append(fig_fgro(db, out))
    figs.append(fig_maps(results, out))
    figs.append((fig_mv1(results, out), "m_v1 against filling factor and against compressive strength P_comp."))
    figs.append((fig_pressure(d, out), "Compression: virial pressure against P_comp(phi) of Tatsuuma et al. (2023)."))
    figs.append((fig_energy(db, out), "Energy time series of chosen collisions: delta_agg, K_agg, Delta U, dissipation by channel, U_bind."))
    figs.append((fig_efficiencies(db, out), "Conversion efficiencies (compression, transition, stretching)."))
    bound_only = not results.get("m_v1_g") and bool(results.get("m_v1_lower_g"))
    name, disk = fig_disk(out, bound_only)
    figs.append((name, "Disk application: collision velocity of equal-sized aggregates against v_bounce(R)."))
    sensitivity = report_sensitivity.load(d)
    if sensitivity:
        figs.insert(0, (report_sensitivity.fig_forest(sensitivity, out),
                        "Sensitivity: the threshold of each variant (logistic MLE with its profile 68% interval, the "
                        "paper's interpolation with its bootstrap 16-84% interval)."))
    # The pictures (report_pictures.py): a title each, and a caption naming the runs drawn.
    pictures = report_pictures.all_pictures(d, out, study, results)
    runs = rows(db, "SELECT COUNT(*) n, SUM(outcome='stick') s, SUM(outcome='bounce') b, SUM(outcome='fragment') f, "
                    "MAX(energy_error_rel) e FROM collisions")[0]
    num = page.number
    h = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>dustagg study {html.escape(study['name'])}</title>",
         "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}td,th{border:1px solid #ccc;padding:3px 8px}"
         "table{border-collapse:collapse}img{max-width:100%}figure{margin:1em 0 2em}figcaption{font-size:90%;color:#333}"
         "table.code th{text-align:left;font-weight:normal;color:#555}.viewer{border:1px solid #ccc}"
         ".dv-controls{padding:6px;display:flex;gap:12px;align-items:center;flex-wrap:wrap;font-size:90%}"
         ".dv-controls input[type=range]{flex:1;min-width:200px}</style></head><body>",
         f"<h1>Study {html.escape(study['name'])}</h1>",
         f"<p>{runs['n']} collisions: {runs['s']} stick, {runs['b']} bounce, {runs['f']} fragment; worst energy error "
         f"{num(runs['e'] or 0.0, 2)} of K_ini.</p>",
         "<details open><summary>Code</summary>" + page.code_table(results.get("code")) + "</details>",
         "<h2>Thresholds and fits</h2><table><tr><th>phi</th><th>P_comp (Pa)</th><th>m_v1 (g)</th><th>sigma_log (dex)</th>"
         "<th>thresholds found</th></tr>"]
    for pa in results.get("per_phi", []):
        nth = sum(1 for t in pa["thresholds"] if t["m_crit_g"])
        m1 = pa["fit"]["m_v1_g"]
        lo = pa["fit"].get("m_v1_lower_g")
        m1_text = num(m1) if m1 else (f"&gt; {num(lo)} (lower bound: all stick)" if lo else "none in grid")
        h.append(f"<tr><td>{num(pa['phi'])}</td><td>{num(pa['P_comp_Pa'])}</td><td>{m1_text}</td>"
                 f"<td>{num(pa['fit']['sigma_log_dex'], 2)}</td><td>{nth}/{len(pa['thresholds'])}</td></tr>")
    h.append("</table>")
    if sensitivity:
        h.append("<h2>Sensitivity to the model's choices (docs/sensitivity.md)</h2>")
        h.append(report_sensitivity.html_table(sensitivity))
    if coord:
        h.append("<h2>Coordination</h2><table><tr><th>phi</th><th>R (r1)</th><th>samples</th><th>mean n_c</th><th>sd</th>"
                 "<th>Arakawa+19 (cell)</th></tr>")
        for phi, (mu, s, R, n) in sorted(coord.items()):
            h.append(f"<tr><td>{phi}</td><td>{R:g}</td><td>{n}</td><td>{mu:.3f}</td><td>{s:.3f}</td>"
                     f"<td>{2 + 9.38 * phi ** 1.62:.3f}</td></tr>")
        h.append("</table>")
    if disk:
        h.append("<h2>Disk</h2>")
        if disk.get("placeholder_disk"):
            h.append("<p><b>Placeholder disk parameters</b>: not the Ueda et al. (2024) IM Lup model, whose values were not available; they only reproduce the paper's turbulence cut-off near R = 0.1 mm, so the maximum sizes are illustrative (docs/disk.md).</p>")
        if bound_only:
            h.append("<p><b>Lower bounds</b>: no collision of this grid bounced, so m_v1 is bounded from below by the "
                     "largest sticking mass; v_bounce and R_max below are lower bounds.</p>")
        h.append("<table><tr><th>phi</th><th>R_max (um)</th><th>v_imp(R_max) (m/s)</th></tr>")
        for e in disk.get("results", []):
            h.append(f"<tr><td>{num(e.get('phi'))}</td><td>{num(e.get('R_max_um'))}</td><td>{num(e.get('v_imp_at_R_max_m_s'))}</td></tr>")
        h.append("</table>")
    h.append(collision_3d(d, out))
    for name, cap in figs:
        if name:
            h.append(f"<h2>{html.escape(cap)}</h2><img src='report/{name}' alt='{html.escape(cap)}'>")
    h.append("<h2>Pictures of the collisions and the spheres</h2>")
    for name, cap in pictures:
        if name:
            h.append(f"<figure><img src='report/{name}' alt='{html.escape(cap)}'><figcaption>{html.escape(cap)}</figcaption></figure>")
    h.append("</body></html>")
    index = os.path.join(d, "index.html")
    tmp = index + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(h))
    os.replace(tmp, index)
    print(index)


if __name__ == "__main__":
    main(sys.argv)
