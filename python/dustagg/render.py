"""`dustagg render` (cli/cmd_render.cpp runs this): one picture of a collision run or an aggregate.

    python3 -m dustagg.render RUN_DIR -o fig.png     # snapshots, sphere views, where the energy goes
    python3 -m dustagg.render FILE.agg -o fig.png    # cross-section and view by coordination

The PNG's text chunks record what it was drawn from (the run's or file's parameters, seed,
material and code version).
"""
import argparse
import json
import os
import sys

import numpy as np

from . import figures, files, spheres
from .figures import plt


def _metadata(source, record):
    return {"Software": "dustagg render", "Source": os.path.abspath(source), "Description": json.dumps(record)}


def render_run(path, out):
    run = files.Run(path)
    s = run.summary
    fig, axes = plt.subplots(3, 3, figsize=(15, 13))
    figures.collision_snapshots(run, axes[0], axes[1])
    figures.body_legend(axes[0][0])
    if run.has_dissipation():
        dis = run.dissipation()
        for ax, phase in zip(axes[2][:2], files.PHASES):
            figures.channel_map(ax, run, phase, dis)
        figures.channel_legend(axes[2][0])
        figures.pull_dissipation(axes[2][2], run)
        axes[2][2].legend(fontsize=7)
        axes[2][2].set_title("cumulative dissipation after maximum compression, by channel", fontsize=9)
    else:
        for ax in axes[2]:
            ax.text(0.5, 0.5, "the bodies never touched: no dissipation maps", transform=ax.transAxes, ha="center")
            ax.set_axis_off()
    m = s["monomers"]
    fig.suptitle(f"{path}: {m['body1']} + {m['body2']} monomers, v = {s['v_imp_m_per_s']:g} m/s, seed {s['seed']}, "
                 f"{s['material']['name']}: {s['outcome']} (f_gro = {s['f_gro']:.3f}), energy error {s['energy_error_rel']:.1e}",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    record = {"kind": "collision run", "config": s.get("config"), "seed": s.get("seed"), "material": s.get("material"),
              "code": s.get("code")}
    figures.save(fig, out, dpi=100, metadata=_metadata(path, record))


def render_aggregate(path, out):
    agg = files.read_agg(path)
    h = agg.header
    r1 = h["material"]["r1_m"] / h["units"]["length_m"]
    z = agg.coordination()
    fig, axes = plt.subplots(1, 3, figsize=(16, 5.4), gridspec_kw={"width_ratios": [1.1, 1.1, 0.8]})
    figures.coordination_slab(axes[0], agg, "cross-section |z - z_c| < r1, coloured by coordination")
    figures.coordination_colourbar(fig, axes[0])
    rgb = plt.get_cmap("viridis")(np.clip(z, 0, 10) / 10)[:, :3]
    (image,) = spheres.render([figures.scene(agg["x"], rgb, r1, view="iso", size=(640, 560))])
    figures.show_image(axes[1], image, "rendered (VTK), coloured by coordination")
    n = np.arange(z.max() + 2 if len(z) else 2)
    axes[2].bar(n[:-1], np.bincount(z, minlength=len(n) - 1)[: len(n) - 1] / max(1, len(z)), color="#4c72b0")
    axes[2].set_xlabel("coordination number n_c")
    axes[2].set_ylabel("fraction of monomers")
    axes[2].set_title(f"mean n_c = {z.mean():.3f}" if len(z) else "no monomers", fontsize=9)
    steps = " -> ".join(p["step"] for p in h.get("provenance", []))
    fig.suptitle(f"{path}: {h['kind']}, {agg.n} monomers, {h['contacts']} contacts, {h['material']['name']} "
                 f"({steps})", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    record = {"kind": h["kind"], "properties": h.get("properties"), "provenance": h.get("provenance"),
              "material": h.get("material")}
    figures.save(fig, out, dpi=100, metadata=_metadata(path, record))


def main(argv):
    p = argparse.ArgumentParser(prog="dustagg render", description=__doc__.splitlines()[0])
    p.add_argument("input", help="a collision run directory or an .agg file")
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    a = p.parse_args(argv)
    try:
        if os.path.isdir(a.input):
            render_run(a.input, a.output)
        else:
            render_aggregate(a.input, a.output)
    except (OSError, ValueError, KeyError, RuntimeError) as e:
        print(f"dustagg: error: {a.input}: {e}", file=sys.stderr)
        return 2
    print(a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
