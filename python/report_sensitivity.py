"""The sensitivity study's forest plot (docs/sensitivity.md): m_crit per variant with intervals.

Reads DIR/sensitivity.json (written by `dustagg study collect` for a study with [variants]). One
panel per quantity (m_crit at each (phi, v), m_v1 per phi); one row per study, the baseline on
top: the logistic MLE with its profile-likelihood 68% interval (filled circle), the paper's
interpolation with its bootstrap 16-84% interval (open square), and arrows for bounds where every
run of the study had one outcome. The baseline's logistic interval is shaded across the panel,
so a variant whose interval leaves the band has moved the threshold beyond the baseline's scatter.
"""
import html
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402


def load(d):
    p = os.path.join(d, "sensitivity.json")
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return json.load(f)


def quantity_label(row):
    if row["quantity"] == "m_v1":
        return f"m_v1, phi = {row['phi']:g}"
    return f"m_crit, phi = {row['phi']:g}, v = {row['v_m_per_s']:.3g} m/s"


def _key(row):
    return (row["phi"], row["quantity"], row.get("v_m_per_s") or 0.0)


def fig_forest(s, out):
    studies = s["studies"]
    keys = []
    for st in studies:
        for row in st["rows"]:
            if _key(row) not in keys:
                keys.append(_key(row))
    keys.sort()
    fig, axes = plt.subplots(1, len(keys), figsize=(4.2 * len(keys) + 1.5, 0.45 * len(studies) + 1.8), squeeze=False,
                             sharey=True)
    names = [st["name"] for st in studies]
    for ax, key in zip(axes[0], keys):
        label = None
        for i, st in enumerate(studies):
            y = len(studies) - 1 - i
            row = next((r for r in st["rows"] if _key(r) == key), None)
            if row is None:
                continue
            label = quantity_label(row)
            lg, ip = row["logistic"], row["interpolation"]
            if lg.get("value_g"):
                lo, hi = lg.get("profile_lo_g"), lg.get("profile_hi_g")
                v = lg["value_g"]
                xerr = [[v - lo if lo else 0], [hi - v if hi else 0]]
                ax.errorbar([v], [y + 0.12], xerr=xerr, fmt="o", color="C0", capsize=3,
                            label="logistic MLE, profile 68%" if i == 0 else None)
                # An interval open on one side (the profile never falls by 0.5 there): an arrow.
                if not hi:
                    ax.annotate("", xy=(v * 2, y + 0.12), xytext=(v, y + 0.12), arrowprops=dict(arrowstyle="->", color="C0"))
                if not lo:
                    ax.annotate("", xy=(v / 2, y + 0.12), xytext=(v, y + 0.12), arrowprops=dict(arrowstyle="->", color="C0"))
                if i == 0 and lo and hi:
                    ax.axvspan(lo, hi, color="C0", alpha=0.12)
            elif lg.get("lower_bound_g"):
                ax.annotate("", xy=(lg["lower_bound_g"] * 3, y + 0.12), xytext=(lg["lower_bound_g"], y + 0.12),
                            arrowprops=dict(arrowstyle="->", color="C0"))
            elif lg.get("upper_bound_g"):
                ax.annotate("", xy=(lg["upper_bound_g"] / 3, y + 0.12), xytext=(lg["upper_bound_g"], y + 0.12),
                            arrowprops=dict(arrowstyle="->", color="C0"))
            if ip.get("value_g"):
                b = ip["bootstrap_g"]
                v = ip["value_g"]
                lo, hi = b.get("lo"), b.get("hi")
                xerr = [[max(v - lo, 0) if lo else 0], [max(hi - v, 0) if hi else 0]]
                ax.errorbar([v], [y - 0.12], xerr=xerr, fmt="s", mfc="white", color="C3", capsize=3,
                            label="interpolation, bootstrap 16-84%" if i == 0 else None)
        ax.set_xscale("log")
        x0, x1 = ax.get_xlim()
        ax.set_xlim(x0 / 2.5, x1 * 2.5)  # room for the arrows of open intervals and bounds
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_xlabel("mass (g)")
        ax.set_title(label or "", fontsize=10)
        ax.grid(True, axis="x", alpha=0.3)
    axes[0][0].set_yticks(range(len(studies)))
    axes[0][0].set_yticklabels(list(reversed(names)))
    axes[0][0].legend(fontsize=8, loc="best")
    fig.suptitle("Threshold per variant (shaded: the baseline's logistic 68% interval)", fontsize=11)
    path = os.path.join(out, "sensitivity.png")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return "sensitivity.png"


def html_table(s):
    """The shifts as an HTML table (variant / baseline, bootstrap 16-84%)."""
    h = ["<table><tr><th>variant</th><th>changed</th><th>shares</th><th>quantity</th><th>logistic m (g) [68%]</th>"
         "<th>shift logistic [16-84%]</th><th>interpolation m (g) [16-84%]</th><th>shift interpolation [16-84%]</th></tr>"]

    def iv(v, lo, hi):
        if not v:
            return "-"
        f = lambda x: "%.2e" % x if x else "open"  # noqa: E731
        return f"{v:.3e} [{f(lo)}, {f(hi)}]"

    def sh(x):
        if not x or not x.get("ratio"):
            return "-"
        b = x["bootstrap"]
        f = lambda y: "%.2f" % y if y else "?"  # noqa: E731
        return f"x{x['ratio']:.2f} [{f(b.get('lo'))}, {f(b.get('hi'))}]"

    for st in s["studies"]:
        changed = "; ".join(f"{k} = {v}" for k, v in st["changed"].items()) or "(baseline)"
        for row in st["rows"]:
            lg, ip = row["logistic"], row["interpolation"]
            lgt = iv(lg.get("value_g"), lg.get("profile_lo_g"), lg.get("profile_hi_g"))
            if lg.get("lower_bound_g"):
                lgt = "&gt; %.3e" % lg["lower_bound_g"]
            if lg.get("separable"):
                lgt += " (separable)"
            shift = row.get("shift", {})
            h.append(f"<tr><td>{html.escape(st['name'])}</td><td>{html.escape(changed)}</td><td>{st['shares']}</td>"
                     f"<td>{html.escape(quantity_label(row))}</td><td>{lgt}</td><td>{sh(shift.get('logistic'))}</td>"
                     f"<td>{iv(ip.get('value_g'), ip['bootstrap_g'].get('lo'), ip['bootstrap_g'].get('hi'))}</td>"
                     f"<td>{sh(shift.get('interpolation'))}</td></tr>")
    h.append("</table>")
    return "\n".join(h)
