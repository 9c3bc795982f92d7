"""dustagg.stats (the study's estimators bound from C++) against `dustagg study collect` on the
same directory: the logistic m_v1, its profile interval and its bootstrap over cells come out
bit for bit, from the directory, its results.csv and a DataFrame of its results.sqlite.

The study is studies/tiny.toml at phi 0.6 with three samples and both velocities below
fit_v_max: small enough for the suite (~5 s of CPU), and its runs both stick and bounce, so the
joint fit, its two-sided interval and the bootstrap are all defined."""
import json
import math
import os
import re
import subprocess

import pytest

import dustagg
import dustagg.stats as st


def _study_file(path):
    with open(os.path.join(os.environ["DUSTAGG_SOURCE_DIR"], "studies", "tiny.toml")) as f:
        text = f.read()
    for old, new in ((r"(?m)^name = .*$", 'name = "tiny_stats"'), (r"(?m)^samples = .*$", "samples = 3"),
                     (r"(?m)^filling_factors = .*$", "filling_factors = [0.6]"), (r'(?m)^"0\.5" = ', '"0.6" = '),
                     (r"(?m)^velocities_m_per_s = .*$", "velocities_m_per_s = [12.0, 30.0]"),
                     (r"(?m)^bootstrap = .*$", "bootstrap = 50\nfit_v_max_m_per_s = 40")):
        text, n = re.subn(old, new, text)
        assert n == 1, f"test set-up: studies/tiny.toml has no line for {old}"
    with open(path, "w") as f:
        f.write(text)


@pytest.fixture(scope="module")
def collected(tmp_path_factory):
    """The study run and collected by the program; what collect printed and wrote."""
    w = tmp_path_factory.mktemp("stats")
    _study_file(w / "study.toml")
    out = str(w / "d")
    p = subprocess.run([os.environ["DUSTAGG_BIN"], "study", "run", str(w / "study.toml"), "-o", out, "--jobs", "2", "-q"],
                       capture_output=True, text=True, check=True)
    with open(os.path.join(out, "results.json")) as f:
        results = json.load(f)
    (block,) = results["precision_per_cost"]["per_phi"]
    assert 0 < block["bounces"] < block["runs"], f"test set-up: the study's runs do not both stick and bounce: {block}"
    return out, p.stdout, results, block


def _same_fit(fit, block):
    assert fit.m_v1_g == block["m_v1_g"]
    assert fit.profile_lo_g == block["profile_lo_g"] and fit.profile_hi_g == block["profile_hi_g"]
    boot = block["cell_bootstrap_g"]
    assert (fit.bootstrap_lo_g, fit.bootstrap_median_g, fit.bootstrap_hi_g) == (boot["lo"], boot["median"], boot["hi"])
    assert (fit.runs, fit.bounces, fit.cells) == (block["runs"], block["bounces"], block["cells"])


def test_fit_from_the_directory_is_collects(collected):
    out, printed, _, block = collected
    (fit,) = st.fit_threshold(out).values()
    _same_fit(fit, block)
    # A real two-sided interval around the estimate and a bootstrap that varies.
    assert fit.profile_lo_g < fit.m_v1_g < fit.profile_hi_g
    assert fit.bootstrap_lo_g < fit.bootstrap_hi_g
    # The numbers collect printed for it.
    line = f"logistic m_v1 = {fit.m_v1_g:.3e} g [{fit.profile_lo_g:.3e}, {fit.profile_hi_g:.3e}]"
    assert line in printed, printed
    assert f"bootstrap over cells (16-84%): [{fit.bootstrap_lo_g:.3e}, {fit.bootstrap_hi_g:.3e}] g" in printed, printed


def test_fit_from_the_csv_and_a_dataframe_is_collects(collected):
    out, _, _, block = collected
    (from_csv,) = st.fit_threshold(os.path.join(out, "results.csv"), study=out).values()
    _same_fit(from_csv, block)
    (from_frame,) = st.fit_threshold(dustagg.Study(out).collisions(), study=out).values()
    _same_fit(from_frame, block)


def test_settings_change_the_fit(collected):
    out, _, _, block = collected
    # Another bootstrap seed draws other cells (same point estimate and profile interval).
    (other,) = st.fit_threshold(out, seed=12345).values()
    assert other.m_v1_g == block["m_v1_g"] and other.profile_lo_g == block["profile_lo_g"]
    assert (other.bootstrap_lo_g, other.bootstrap_hi_g) != (block["cell_bootstrap_g"]["lo"], block["cell_bootstrap_g"]["hi"])
    # fit_v_max below 30 m/s keeps only the 12 m/s runs.
    (low,) = st.fit_threshold(out, fit_v_max=13).values()
    rows = dustagg.Study(out).collisions()
    assert low.runs == int((rows.v_m_per_s < 13).sum()) < block["runs"]


def test_analyse_is_results_json(collected):
    out, _, results, _ = collected
    a = st.analyse(out)
    for key in ("mean_growth_efficiency", "per_phi", "m_v1_g", "m_v1_lower_g", "m_v1_upper_g", "bootstrap", "m_v1_vs_phi"):
        assert a[key] == results[key], key
    # The logistic entries; the costs outside the collisions are not in the table.
    keep = ("m_v1_g", "profile_lo_g", "profile_hi_g", "factor_1sigma", "w_ln_m", "cell_bootstrap_g", "runs", "bounces",
            "collision_particle_steps")
    (mine,), (theirs,) = a["precision_per_cost"]["per_phi"], results["precision_per_cost"]["per_phi"]
    assert {k: mine[k] for k in keep} == {k: theirs[k] for k in keep}


def test_per_velocity_fits_count_the_columns_runs(collected):
    out, _, _, _ = collected
    rows = dustagg.Study(out).collisions()
    fits = st.fit_threshold_per_velocity(out)
    assert sorted(fits) == sorted({(r.phi, r.v_m_per_s) for r in rows.itertuples()})
    for (phi, v), f in fits.items():
        col = rows[(rows.phi == phi) & (rows.v_m_per_s == v)]
        assert (f.n, f.n_bounce) == (len(col), int((col.f_gro < 0.5).sum()))
        if f.ok:  # the maximum: the log-likelihood falls on either side of mu
            x, b = [math.log(m) for m in col.mass_g], list(col.f_gro < 0.5)
            assert st.logistic_loglik(x, b, f.mu, f.w) > st.logistic_loglik(x, b, f.mu + 0.1, f.w)
            assert st.logistic_loglik(x, b, f.mu, f.w) > st.logistic_loglik(x, b, f.mu - 0.1, f.w)


def test_bad_rows_are_refused():
    with pytest.raises(ValueError, match="differ in length"):
        st.fit_logistic([1.0, 2.0], [True])
    with pytest.raises(ValueError):
        st.critical_mass([2.0, 1.0], [1.0, 0.0])  # masses not increasing
