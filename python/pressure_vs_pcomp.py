#!/usr/bin/env python3
"""Pressure curve of a compression log against Tatsuuma et al. (2023)'s P_comp (docs/physics.md 6.4).

    python3 python/pressure_vs_pcomp.py PREFIX.csv [--compare OTHER.csv] [--phi 0.2,0.25,...]

Reads the CSV written by `dustagg compress` (standard library only), averages the virial
pressure over the rows with |phi - phi_k| < half the bin width around each phi_k (the
instantaneous virial fluctuates; docs/physics.md 6.4 asks for time averages), and prints a markdown
table: phi, P (Pa), P_comp (Pa), P / P_comp, mean coordination and the Arakawa et al. (2019)
value 2 + 9.38 phi^1.62. P_comp is the log's own P_comp_Pa column (the program's one definition,
prepare/compress.cpp compressive_strength, at each row's phi), averaged over the same rows as P. With --compare, a second log (e.g. the same sample at a third of the
strain rate: the quasi-static check of 6.2) is averaged the same way and the relative
difference of the pressures is printed.
"""
import argparse
import csv
import math
import sys


def load(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def binned(rows, phis, half):
    # Rows whose pressure is not finite are left out and counted: logs written before commit
    # "Pointer corrections do nothing at the threshold itself" carry a NaN virial pressure now
    # and then (a diagnostic-only defect; the dynamics was unaffected).
    out = []
    for p in phis:
        sel = [r for r in rows if abs(r["phi"] - p) < half and math.isfinite(r["pressure_Pa"])]
        if not sel:
            out.append(None)
            continue
        out.append({
            "P": sum(r["pressure_Pa"] for r in sel) / len(sel),
            "Pcomp": sum(r["P_comp_Pa"] for r in sel) / len(sel),
            "z": sum(r["mean_coordination"] for r in sel) / len(sel),
            "n": len(sel),
        })
    return out


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("log")
    ap.add_argument("--compare", help="second log to compare (quasi-static check)")
    ap.add_argument("--phi", default="0.1,0.15,0.2,0.25,0.3,0.35,0.4,0.45,0.5")
    ap.add_argument("--half-width", type=float, default=0.01, help="phi half-width of each averaging bin")
    a = ap.parse_args(argv)
    phis = [float(x) for x in a.phi.split(",")]
    rows = load(a.log)
    bad = sum(1 for r in rows if not math.isfinite(r["pressure_Pa"]))
    if bad:
        print(f"# {bad} of {len(rows)} rows with a non-finite pressure left out", file=sys.stderr)
    res = binned(rows, phis, a.half_width)
    other = binned(load(a.compare), phis, a.half_width) if a.compare else None
    head = "| phi | P (Pa) | P_comp (Pa) | P/P_comp | z | 2+9.38 phi^1.62 |"
    line = "|---|---|---|---|---|---|"
    if other:
        head += " P other (Pa) | (P - P_other)/P_other | z other |"
        line += "---|---|---|"
    print(head)
    print(line)
    for p, r, i in zip(phis, res, range(len(phis))):
        if r is None:
            continue
        s = f"| {p:.3f} | {r['P']:.4g} | {r['Pcomp']:.4g} | {r['P'] / r['Pcomp']:.3f} | {r['z']:.3f} | {2 + 9.38 * p ** 1.62:.3f} |"
        if other:
            o = other[i]
            if o is None:
                s += " | | |"
            else:
                s += f" {o['P']:.4g} | {r['P'] / o['P'] - 1:+.3f} | {o['z']:.3f} |"
        print(s)


if __name__ == "__main__":
    main(sys.argv[1:])
