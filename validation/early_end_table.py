"""The early-end campaign's table (validation/early_end_campaign.sh): one row per shadow-mode run
of a study directory, then the totals. Exit status 1 if an early outcome differs from t_end's."""
import glob
import json
import os
import sys


def main(study_dir):
    rows = []
    for f in glob.glob(os.path.join(study_dir, "runs", "*", "summary.json")):
        s = json.load(open(f))
        e = s.get("early_end") or {}
        if e.get("mode") != "shadow":
            continue
        cfg = s["config"]
        n = s["monomers"]["body1"] + s["monomers"]["body2"]
        ps_end = e["particle_steps_at_t_end"]
        stopped = e["rule"] is not None
        rows.append(dict(
            run=os.path.basename(os.path.dirname(f)), n=s["monomers"]["body1"], v=cfg["v_imp_m_s"],
            rule=e["rule"] or "-", frac=e["fraction_of_t_end"],
            early=e["outcome_at_stop"] if stopped else "-", end=e["outcome_at_t_end"],
            f_stop=e["f_gro_at_stop"], f_end=e["f_gro_at_t_end"],
            ps_end=ps_end, ps_early=e["particle_steps_at_stop"] if stopped else ps_end,
            agree=(not stopped) or e["outcome_at_stop"] == e["outcome_at_t_end"]))
    if not rows:
        print(f"no shadow-mode runs in {study_dir}/runs")
        return 1
    rows.sort(key=lambda r: r["run"])
    print("| run (phi, R, sample, v) | monomers per body | rule | t_stop / t_end | outcome early | outcome at t_end | f_gro early | f_gro at t_end |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        fs = "-" if r["f_stop"] is None else f"{r['f_stop']:.3f}"
        print(f"| {r['run']} | {r['n']} | {r['rule']} | {r['frac']:.3f} | {r['early']} | {r['end']} | {fs} | {r['f_end']:.3f} |"
              + ("" if r["agree"] else " **differs**"))
    total_end = sum(r["ps_end"] for r in rows)
    total_early = sum(r["ps_early"] for r in rows)
    stopped = [r for r in rows if r["rule"] != "-"]
    bad = [r for r in rows if not r["agree"]]
    by_rule = {}
    for r in stopped:
        by_rule.setdefault(r["rule"], []).append(r["frac"])
    print()
    print(f"runs: {len(rows)}; stopped early by a rule: {len(stopped)} "
          + ", ".join(f"({k}: {len(v)}, t_stop/t_end {min(v):.3f}-{max(v):.3f})" for k, v in sorted(by_rule.items())))
    print(f"early outcome differs from the outcome at t_end: {len(bad)}")
    print(f"particle-steps: to t_end {total_end:.4g}, with early ends {total_early:.4g}: "
          f"{total_end / total_early:.2f}x fewer ({100 * (1 - total_early / total_end):.0f}% saved)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "early-end-campaign"))
