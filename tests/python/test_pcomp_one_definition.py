"""P_comp (Tatsuuma et al. 2023, docs/physics.md 6.4) has one definition, prepare/compress.cpp
compressive_strength, which `dustagg compress` writes into each log row (P_comp_Pa). The Python
that shows P_comp (python/pressure_vs_pcomp.py's table, python/report.py's pressure figure) reads
that column and computes nothing: here the column holds values that follow no law, so a script
that evaluated a formula of its own would print or plot other numbers."""
import csv
import math
import os
import subprocess
import sys

import pytest

SRC = os.environ.get("DUSTAGG_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
HEADER = ("step,t_tc,t_s,phi,L_r1,L_m,pressure_Pa,pressure_contacts_Pa,P_comp_Pa,mean_coordination,contacts,"
          "E_kin_J,E_elastic_J,E_dis_damp_J,E_dis_total_J,wall_s").split(",")


def sentinel(k):
    return 1000.0 + 37.0 * k * k  # not (1/phi - 1/phi_max)^-3 times any scale


def write_log(path, phis):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=HEADER)
        w.writeheader()
        for k, phi in enumerate(phis):
            row = {h: 0 for h in HEADER}
            row.update(step=k, phi=phi, pressure_Pa=2.0e4 + k, P_comp_Pa=sentinel(k), mean_coordination=3.0)
            w.writerow(row)


def table(log, phis):
    out = subprocess.run([sys.executable, os.path.join(SRC, "python", "pressure_vs_pcomp.py"), log, "--phi",
                          ",".join(str(p) for p in phis)], check=True, capture_output=True, text=True).stdout
    rows = [line.strip("|").split("|") for line in out.splitlines()[2:]]
    return {float(r[0]): float(r[2]) for r in rows}


def test_pressure_table_reads_the_logs_pcomp(tmp_path):
    phis = [0.195 + 0.001 * k for k in range(11)]  # one bin of +-0.01 around 0.2 holds them all
    log = str(tmp_path / "cell.csv")
    write_log(log, phis)
    got = table(log, [0.2])
    want = sum(sentinel(k) for k in range(len(phis))) / len(phis)
    assert got[0.2] == pytest.approx(want, rel=1e-3)  # the table prints 4 significant digits


def test_pressure_table_on_a_real_log():
    # The program's own log: the table's P_comp is the mean of its column over the bin's rows.
    log = os.path.join(SRC, "docs", "data", "compress_bcca16384_s1_rate3e-5.csv")
    with open(log, newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    got = table(log, [0.3, 0.45])
    for phi, pc in got.items():
        sel = [r["P_comp_Pa"] for r in rows if abs(r["phi"] - phi) < 0.01 and math.isfinite(r["pressure_Pa"])]
        assert pc == pytest.approx(sum(sel) / len(sel), rel=1e-3)


def test_report_pressure_figure_plots_the_logs_pcomp(tmp_path, monkeypatch):
    sys.path.insert(0, os.path.join(SRC, "python"))
    import matplotlib.axes
    import report

    phis = [0.1 + 0.01 * k for k in range(20)]
    (tmp_path / "prep").mkdir()
    write_log(str(tmp_path / "prep" / "cell_s1.csv"), phis)
    plotted = []
    real_plot = matplotlib.axes.Axes.plot

    def spy(self, *args, **kw):
        plotted.append((kw.get("label"), list(args[0]), list(args[1])))
        return real_plot(self, *args, **kw)

    monkeypatch.setattr(matplotlib.axes.Axes, "plot", spy)
    report.fig_pressure(str(tmp_path), str(tmp_path))  # the figure takes no pressure scale of its own
    curves = [(x, y) for label, x, y in plotted if label and label.startswith("P_comp")]
    assert len(curves) == 1
    x, y = curves[0]
    assert x == pytest.approx(phis)
    assert y == pytest.approx([sentinel(k) for k in range(len(phis))])
