"""The study's pictures, as functions of what the runs write (matplotlib; sphere views by VTK).

Every function draws into axes it is given (or a figure it makes) from the readers in files.py,
so `dustagg render`, `dustagg report` and a notebook draw the same pictures. Lengths are shown
in monomer radii r1, measured from the centre of mass of what is drawn.
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Patch  # noqa: E402

from . import files, spheres  # noqa: E402

BODY_COLOURS = np.array([[0.16, 0.42, 0.70], [0.93, 0.50, 0.12]])  # body 1, body 2
CHANNEL_COLOURS = {"normal": "#d62728", "slide": "#2ca02c", "roll": "#1f77b4", "twist": "#9467bd"}
NONE_COLOUR = "#d9d9d9"
SNAPSHOT_TITLES = {"initial": "initial", "max_compression": "maximum compression", "final": "final"}


def body_rgb(body):
    """Colours of monomers by body (the 'type' array of a snapshot: 1 and 2; 0 where unlabelled)."""
    b = np.asarray(body).astype(int)
    return BODY_COLOURS[np.clip(b - 1 if b.min() >= 1 else b, 0, 1)]


def _centred(points, r1):
    return (points - points.mean(axis=0)) / r1


def slab(ax, points, r1, colours, half_width=1.0, axis=2, title=None):
    """Cross-section through the centre of `points` (metres or code units, with r1 in the same
    units): each monomer within half_width r1 of the plane normal to `axis` is drawn as its
    disc of intersection with the plane (radius sqrt(r1^2 - d^2), at least 0.2 r1 so that
    monomers grazing the plane still show)."""
    x = _centred(np.asarray(points, dtype=float), r1)
    d = x[:, axis]
    sel = np.abs(d) < half_width
    u, v = [k for k in range(3) if k != axis]
    rad = np.sqrt(np.clip(1.0 - d[sel] ** 2, 0.04, None))
    discs = [Circle((a, b), r) for a, b, r in zip(x[sel, u], x[sel, v], rad)]
    ax.add_collection(PatchCollection(discs, facecolors=np.asarray(colours)[sel], edgecolors="none"))
    if len(x):
        ax.set_xlim(x[:, u].min() - 1.5, x[:, u].max() + 1.5)
        ax.set_ylim(x[:, v].min() - 1.5, x[:, v].max() + 1.5)
    ax.set_aspect("equal")
    ax.set_xlabel("xyz"[u] + " / r1")
    ax.set_ylabel("xyz"[v] + " / r1")
    if title:
        ax.set_title(title, fontsize=9)
    return int(sel.sum())


def scene(points, rgb, r1, view="z", size=(700, 560)):
    """A sphere-view scene for spheres.render, centred and in units of r1."""
    return {"points": _centred(np.asarray(points, dtype=float), r1), "rgb": rgb, "radius": 1.0, "view": view, "size": size}


def show_image(ax, image, title=None):
    ax.imshow(image)
    ax.set_axis_off()
    if title:
        ax.set_title(title, fontsize=9)


def run_r1(run):
    """r1 in metres, from the run's summary (material block)."""
    return run.summary["material"]["r1_m"]


def snapshot_label(run, name, times):
    t = times.get(name)
    return SNAPSHOT_TITLES.get(name, name) + (f", t = {t * 1e6:.3g} us" if t is not None else "")


def collision_snapshots(run, axes_slab, axes_view, names=files.Run.SNAPSHOTS):
    """Initial, maximum-compression and final snapshots of a run: cross-sections (axes_slab) and
    rendered sphere views (axes_view; None to skip), monomers coloured by body. A run whose
    bodies never touched has no maximum-compression snapshot: its panels say so."""
    times = run.snapshot_times()
    r1 = run_r1(run)
    have = [n for n in names if os.path.exists(run.snapshot_path(n))]
    snaps = {n: run.snapshot(n) for n in have}
    for ax, n in zip(axes_slab, names):
        if n not in snaps:
            ax.text(0.5, 0.5, f"no {SNAPSHOT_TITLES.get(n, n)} snapshot\n(the bodies never touched)", ha="center",
                    transform=ax.transAxes)
            continue
        slab(ax, snaps[n].points, r1, body_rgb(snaps[n].body), title=f"{snapshot_label(run, n, times)}: slab |z| < r1")
    if axes_view is not None:
        images = dict(zip(have, spheres.render([scene(snaps[n].points, body_rgb(snaps[n].body), r1) for n in have])))
        for ax, n in zip(axes_view, names):
            if n in images:
                show_image(ax, images[n], f"{snapshot_label(run, n, times)}: rendered (VTK), view along -z")
            else:
                ax.set_axis_off()


def body_legend(ax):
    ax.legend(handles=[Patch(color=BODY_COLOURS[0], label="body 1"), Patch(color=BODY_COLOURS[1], label="body 2")],
              fontsize=7, loc="upper right")


def dominant_channel(dis, phase, floor_fraction=1e-3):
    """Per monomer: index into files.CHANNELS of the channel that dissipated most in `phase`, or
    -1 where the monomer dissipated less than floor_fraction of the largest monomer's total."""
    e = np.stack([dis[f"dis_{phase}_{c}_J"].to_numpy() for c in files.CHANNELS], axis=1)
    tot = e.sum(axis=1)
    k = e.argmax(axis=1)
    k[tot <= floor_fraction * max(tot.max(), 1e-300)] = -1
    return k


def channel_map(ax, run, phase, dis=None):
    """Cross-section at the initial positions, coloured by each monomer's dominant dissipation
    channel in the phase (compression: contact to maximum compression; stretching: from the
    maximum kinetic energy after it to the end). Returns the fraction of monomers per channel."""
    dis = run.dissipation() if dis is None else dis
    k = dominant_channel(dis, phase)
    palette = np.array([matplotlib.colors.to_rgb(CHANNEL_COLOURS[c]) for c in files.CHANNELS] + [matplotlib.colors.to_rgb(NONE_COLOUR)])
    x = dis[["x0_m", "y0_m", "z0_m"]].to_numpy()
    slab(ax, x, run_r1(run), palette[k], title=f"dominant channel, {phase} phase (initial positions)")
    return {c: float(np.mean(k == i)) for i, c in enumerate(files.CHANNELS)}


def channel_legend(ax):
    h = [Patch(color=CHANNEL_COLOURS[c], label=c) for c in files.CHANNELS] + [Patch(color=NONE_COLOUR, label="< 1e-3 of max")]
    ax.legend(handles=h, fontsize=7, loc="upper right", ncol=1)


def pull_dissipation(ax, run, label_prefix="", linestyle="-"):
    """Cumulative dissipation after maximum compression, E_dis,pull(t) = E_dis(t) - E_dis(t_mc),
    by channel and in total, in units of K_ini, against t - t_mc."""
    ts = run.timeseries()
    s = run.summary
    t_mc = (s.get("phases") or {}).get("t_max_compression_s")
    if t_mc is None:
        ax.text(0.5, 0.5, "the bodies never touched", transform=ax.transAxes, ha="center")
        return None
    K = s["K_ini_J"]
    i0 = int(np.argmin(np.abs(ts.t_s.to_numpy() - t_mc)))
    after = ts.iloc[i0:]
    t = (after.t_s.to_numpy() - after.t_s.iloc[0]) * 1e6
    out = {}
    for c in files.CHANNELS + ("total",):
        col = "E_dis_J" if c == "total" else f"E_dis_{c}_J"
        e = (after[col].to_numpy() - after[col].iloc[0]) / K
        ax.plot(t, e, linestyle, color=CHANNEL_COLOURS.get(c, "k"), lw=2 if c == "total" else 1.2,
                label=f"{label_prefix}{c}")
        out[c] = float(e[-1])
    ax.set_xlabel("t - t_max_compression (us)")
    ax.set_ylabel("E_dis,pull / K_ini")
    return out


def coordination_slab(ax, agg, title, vmax=10):
    """Cross-section of an aggregate coloured by coordination number."""
    x = agg["x"]
    r1 = agg.header["material"]["r1_m"] / agg.header["units"]["length_m"]
    z = agg.coordination()
    cmap = plt.get_cmap("viridis")
    n = slab(ax, x, r1, cmap(np.clip(z, 0, vmax) / vmax), title=title)
    return z, n


def coordination_colourbar(fig, ax, vmax=10):
    sm = plt.cm.ScalarMappable(cmap="viridis", norm=matplotlib.colors.Normalize(0, vmax))
    fig.colorbar(sm, ax=ax, label="coordination n_c", shrink=0.85)


def mv1_vs_pcomp(ax, results):
    """m_v1 against the compressive strength P_comp(phi), with the power-law fit
    m_v1 = A (P_comp / 1e5 Pa)^k' of the study where it has one, and the lower bounds of the
    filling factors whose grid only stuck. Returns a sentence on what was drawn."""
    per = results.get("per_phi", [])
    pts = [(p["P_comp_Pa"], p["fit"]["m_v1_g"], p["phi"]) for p in per if p["fit"]["m_v1_g"]]
    bounds = [(p["P_comp_Pa"], p["fit"]["m_v1_lower_g"], p["phi"]) for p in per
              if not p["fit"]["m_v1_g"] and p["fit"].get("m_v1_lower_g")]
    boot = {b["phi"]: b["m_v1_g"] for b in results.get("bootstrap", {}).get("m_v1", [])}
    for P, m, phi in pts:
        lo, hi = (boot.get(phi) or {}).get("lo"), (boot.get(phi) or {}).get("hi")
        err = [[m - lo if lo else 0], [hi - m if hi else 0]]
        ax.errorbar([P], [m], yerr=err, fmt="o", color="k", capsize=3)
        ax.annotate(f"phi={phi}", (P, m), textcoords="offset points", xytext=(6, 4), fontsize=8)
    for P, m, phi in bounds:
        ax.errorbar([P], [m], yerr=[[0], [1.5 * m]], lolims=True, fmt="_", ms=14, mew=2, color="gray")
        ax.annotate(f"phi={phi} (lower bound)", (P, m), textcoords="offset points", xytext=(6, -10), fontsize=8)
    fit = results.get("m_v1_vs_P_comp", {})
    allP = [P for P, _, _ in pts + bounds]
    if fit.get("k_prime") is not None and pts:
        g = np.logspace(math.log10(min(allP) * 0.7), math.log10(max(allP) * 1.4), 40)
        ax.plot(g, fit["A_g"] * (g / 1e5) ** fit["k_prime"], "k--",
                label=f"fit m_v1 = {fit['A_g']:.2e} g (P_comp/1e5 Pa)^{fit['k_prime']:.2f}")
        ax.legend(fontsize=8)
        said = f"power-law fit k' = {fit['k_prime']:.2f} over {len(pts)} filling factors"
    elif pts:
        said = f"m_v1 at {len(pts)} filling factor(s) only: no power-law fit (it needs two)"
    else:
        said = "no m_v1 inside this study's grid: lower bounds only" if bounds else "no m_v1 and no bound"
    if not pts and not bounds:
        ax.text(0.5, 0.5, said, transform=ax.transAxes, ha="center")
    handles = [Line2D([], [], marker="o", color="k", ls="", label="m_v1 fit (bars: bootstrap over samples)")] if pts else []
    if bounds:
        handles.append(Line2D([], [], marker="_", color="gray", ls="", ms=12, mew=2, label="lower bound (all stick)"))
    if fit.get("k_prime") is not None and pts:
        handles.append(Line2D([], [], color="k", ls="--", label=f"m_v1 = {fit['A_g']:.2e} g (P/1e5 Pa)^{fit['k_prime']:.2f}"))
    if handles:
        ax.legend(handles=handles, fontsize=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.margins(x=0.35, y=0.35)
    ax.set_xlabel("compressive strength P_comp(phi) (Pa)")
    ax.set_ylabel("m_v1 (g)")
    ax.set_title("m_v1 against P_comp: " + said, fontsize=9)
    return said


def save(fig, path, dpi=110, metadata=None):
    """Writes the figure to path through a temporary beside it (never a half-written PNG)."""
    tmp = path + ".tmp.png"
    try:
        fig.savefig(tmp, dpi=dpi, metadata=metadata)
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.remove(tmp)
    return path
