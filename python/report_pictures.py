"""The study's pictures in the report (issue 18): collision snapshots, where the energy goes, a
BCCA sphere beside a CPE sphere, E_dis,pull by channel, m_v1 against P_comp.

Each function takes the study directory and the report folder, draws one PNG from the study's
own files (through the dustagg package) and returns (file name, caption); the caption names the
runs it was drawn from, or says what the study lacks for it.
"""
import os
import sqlite3
import subprocess

from dustagg import figures, files
from dustagg.figures import plt


def _rel(d, p):
    return os.path.relpath(p, d)


def showcase_runs(d):
    """One (phi, R) and up to three of its velocities (sample 1): the (phi, R) whose outcomes
    differ between velocities where there is one (the threshold inside the grid), else the
    largest phi and R; three velocities spread over the grid (lowest, middle, highest)."""
    with sqlite3.connect(os.path.join(d, "results.sqlite")) as db:
        r = db.execute("SELECT phi, radius_r1, v_m_per_s, outcome, run_dir FROM collisions WHERE sample=1 "
                       "ORDER BY phi, radius_r1, v_m_per_s").fetchall()
    groups = {}
    for phi, R, v, outcome, run_dir in r:
        groups.setdefault((phi, R), []).append((v, outcome, run_dir))
    if not groups:
        return None, []
    key = max(groups, key=lambda k: (len({o for _, o, _ in groups[k]}) > 1, k[0], k[1]))
    runs = groups[key]
    if len(runs) > 3:
        runs = [runs[0], runs[len(runs) // 2], runs[-1]]
    return key, [(v, outcome, files.Run(rd)) for v, outcome, rd in runs]


def _no_runs(out, name, why):
    fig, ax = plt.subplots(figsize=(6, 2))
    ax.text(0.5, 0.5, why, ha="center", va="center")
    ax.set_axis_off()
    figures.save(fig, os.path.join(out, name))
    return name, why


def _snapshot_grid(out, name, runs, rendered):
    """Rows: the runs; columns: initial, maximum compression, final (cross-sections or views)."""
    fig, axes = plt.subplots(len(runs), 3, figsize=(15, 3.9 * len(runs)), squeeze=False)
    for row, (v, outcome, run) in zip(axes, runs):
        figures.collision_snapshots(run, [] if rendered else row, row if rendered else None)
        for ax in row:
            ax.set_title(f"v = {v:.3g} m/s ({outcome}): " + ax.get_title().split(": ")[0], fontsize=9)
    if not rendered:
        figures.body_legend(axes[0][0])
    fig.tight_layout()
    figures.save(fig, os.path.join(out, name))


def _runs_named(d, runs):
    return ", ".join(_rel(d, r.path) for _, _, r in runs)


def fig_snapshots(d, out, key, runs):
    name = "snapshots.png"
    if not runs:
        return _no_runs(out, name, "no collisions collected: no snapshots")
    _snapshot_grid(out, name, runs, rendered=False)
    return name, (f"Collision snapshots (initial, maximum compression, final) of phi = {key[0]}, R = {key[1]:g} r1 at "
                  f"{len(runs)} velocities, sample 1, as cross-sections: every monomer within r1 of the plane z = z_c "
                  f"through the centres is drawn as its disc of intersection with the plane, coloured by body. "
                  f"Runs: {_runs_named(d, runs)}.")


def fig_views(d, out, key, runs):
    name = "snapshot_views.png"
    if not runs:
        return _no_runs(out, name, "no collisions collected: no snapshots")
    _snapshot_grid(out, name, runs, rendered=True)
    return name, (f"Rendered views of the same snapshots (VTK offscreen rendering, monomers as lit spheres "
                  f"coloured by body, viewed along -z with the collision axis x to the right): phi = {key[0]}, "
                  f"R = {key[1]:g} r1. Runs: {_runs_named(d, runs)}.")


def fig_channels(d, out, key, runs):
    name = "dissipation_channels.png"
    touched = [(v, o, r) for v, o, r in runs if r.has_dissipation()]
    if not touched:
        return _no_runs(out, name, "no collision in this study touched: no dissipation maps")
    n = len(touched)
    fig, axes = plt.subplots(n, 2, figsize=(11, 4 * n), squeeze=False)
    shares = []
    for row, (v, outcome, run) in zip(axes, touched):
        dis = run.dissipation()
        frac = [figures.channel_map(ax, run, ph, dis) for ax, ph in zip(row, files.PHASES)]
        row[0].set_ylabel(f"v = {v:.3g} m/s ({outcome})\ny / r1")
        shares.append((v, frac))
    figures.channel_legend(axes[0][0])
    fig.tight_layout()
    figures.save(fig, os.path.join(out, name))
    said = "; ".join(f"{v:.3g} m/s: " + ", ".join(f"{ph} mostly {max(f, key=f.get)}" for ph, f in zip(files.PHASES, fr))
                     for v, fr in shares)
    return name, ("Where the energy goes: the monomers of a cross-section through the centres at their initial "
                  "positions, coloured by the channel (normal, sliding, rolling, twisting) in which their contacts "
                  "dissipated most, in the compression phase (first contact to maximum compression) and the stretching "
                  f"phase (from the maximum kinetic energy after it to the end); phi = {key[0]}, R = {key[1]:g} r1 "
                  f"({said}). Runs: {_runs_named(d, touched)}.")


def fig_pull(d, out, key, runs):
    name = "dissipation_pull.png"
    if not runs:
        return _no_runs(out, name, "no collisions collected")
    n = len(runs)
    fig, axes = plt.subplots(1, n, figsize=(5.2 * n, 4.2), squeeze=False, sharey=True)
    ends = []
    for ax, (v, outcome, run) in zip(axes[0], runs):
        e = figures.pull_dissipation(ax, run)
        ax.set_title(f"v = {v:.3g} m/s ({outcome})", fontsize=9)
        if e:
            ends.append(f"{v:.3g} m/s: {e['total']:.3f} K_ini ({max((c for c in e if c != 'total'), key=e.get)} largest)")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    figures.save(fig, os.path.join(out, name))
    return name, ("Cumulative dissipation after maximum compression, E_dis,pull(t) = E_dis(t) - E_dis(t_max_compression), "
                  f"by channel and in total, in units of the initial kinetic energy K_ini; phi = {key[0]}, R = {key[1]:g} r1 "
                  f"(at the end: {'; '.join(ends)}). Runs: {_runs_named(d, runs)}.")


def _cpe_sphere(d, out, phi, R, seed, relax_fast):
    """The CPE sphere of the same phi and R, built by `dustagg cpe` into the report folder once."""
    path = os.path.join(out, f"cpe_phi{phi:g}_R{R:g}_s{seed}.agg")
    if not os.path.exists(path):
        cmd = [os.environ.get("DUSTAGG_BIN", "dustagg"), "cpe", "--radius", f"{R:g}", "--phi", f"{phi:g}",
               "--seed", str(seed), "-o", path] + (["--relax-fast"] if relax_fast else [])
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return path


def fig_bcca_cpe(d, out, study):
    name = "bcca_vs_cpe.png"
    with sqlite3.connect(os.path.join(d, "results.sqlite")) as db:
        r = db.execute("SELECT phi, radius_r1, path FROM spheres WHERE sample=1 ORDER BY phi DESC, radius_r1 ASC").fetchall()
    if not r:
        return _no_runs(out, name, "no relaxed BCCA spheres in this study")
    phi, R, bcca_path = r[0]
    seed = int(study.get("seed", 1))
    try:
        cpe_path = _cpe_sphere(d, out, phi, R, seed, bool(study.get("relax_fast")))
    except (OSError, subprocess.CalledProcessError) as e:
        return _no_runs(out, name, f"the CPE sphere could not be built: {e}")
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.4))
    stats = []
    for ax, p, what in zip(axes, (bcca_path, cpe_path), ("BCCA (compressed, tiled, cut, relaxed)", "CPE (fcc thinned at random, relaxed)")):
        agg = files.read_agg(p)
        z, _ = figures.coordination_slab(ax, agg, f"{what}: {agg.n} monomers, mean n_c {z_mean(agg):.2f}")
        stats.append((agg.n, float(z.mean())))
    figures.coordination_colourbar(fig, axes[1])
    fig.tight_layout()
    figures.save(fig, os.path.join(out, name))
    return name, (f"A relaxed BCCA sphere of the study (phi = {phi}, R = {R:g} r1, sample 1: {_rel(d, bcca_path)}; "
                  f"{stats[0][0]} monomers, mean coordination {stats[0][1]:.2f}) beside a CPE sphere of the same phi and R "
                  f"({stats[1][0]} monomers, mean coordination {stats[1][1]:.2f}); cross-sections |z - z_c| < r1 coloured by "
                  f"coordination. The study has no CPE spheres: this one was built for the report by `dustagg cpe "
                  f"--radius {R:g} --phi {phi:g} --seed {seed}{' --relax-fast' if study.get('relax_fast') else ''}` "
                  f"({_rel(d, cpe_path)}).")


def z_mean(agg):
    return float(agg.coordination().mean()) if agg.n else 0.0


def fig_mv1_pcomp(d, out, results):
    name = "m_v1_vs_P_comp.png"
    if len(results.get("per_phi", [])) < 2:
        # One filling factor is one point against P_comp: its m_v1 is in the page's table.
        return None, None
    fig, ax = plt.subplots(figsize=(6.5, 4.6))
    said = figures.mv1_vs_pcomp(ax, results)
    fig.tight_layout()
    figures.save(fig, os.path.join(out, name))
    phis = ", ".join(str(p["phi"]) for p in results.get("per_phi", []))
    return name, (f"m_v1 against the compressive strength P_comp(phi) of Tatsuuma et al. (2023), from results.json of "
                  f"this study (filling factors {phis}): {said}.")


def all_pictures(d, out, study, results):
    """(file, caption) of every picture of this module, in the order the report shows them."""
    key, runs = showcase_runs(d)
    return [fig_snapshots(d, out, key, runs), fig_views(d, out, key, runs), fig_channels(d, out, key, runs),
            fig_pull(d, out, key, runs), fig_bcca_cpe(d, out, study), fig_mv1_pcomp(d, out, results)]
