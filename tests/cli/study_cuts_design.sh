#!/usr/bin/env bash
# Issue 28: a search with the sequential design and two cuts per cell on the tiny study. The design
# places its collisions below fit_v_max (at most search_budget), the column above it is bisected
# on every cut; the runs of cut 2 have spheres and seeds of their own, cut 1 the names of a study
# without cuts; collect writes the cut column, the logistic m_v1 (or its bound) and the
# particle-steps spent; a rerun runs nothing and plans the
# same; the preparation of a search runs by --stage/--index.
set -euo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
sed -e 's/^\[grid\]$/[grid]\nmode = "search"\nsearch_precision = 1.3\nsearch_budget = 6\ncuts_per_cell = 2/' \
    -e 's/^name = .*$/name = "tiny_design"/' -e 's/^bootstrap = .*$/bootstrap = 20\nfit_v_max_m_per_s = 10/' \
    "$src/studies/tiny.toml" >"$w/design.toml"
grep -q '^cuts_per_cell = 2' "$w/design.toml" && grep -q '^fit_v_max_m_per_s = 10' "$w/design.toml" ||
  { echo "test set-up: the study file lacks the design keys"; exit 1; }

{ "$bin" study task "$w/design.toml" -o "$w/d" --stage bcca --index 1 &&
  "$bin" study task "$w/design.toml" -o "$w/d" --stage compress --index 1; } >"$w/task.log" 2>&1 ||
  { echo "a search's compression by --stage/--index failed: $(tail -2 "$w/task.log")"; exit 1; }
"$bin" study run "$w/design.toml" -o "$w/d" --jobs 2 -q >"$w/run.log" 2>&1 || { echo "design study failed: $(tail -3 "$w/run.log")"; exit 1; }
grep -q "logistic m_v1" "$w/run.log" && grep -q "particle-steps: collisions" "$w/run.log" ||
  { echo "collect printed no precision per cost: $(cat "$w/run.log")"; exit 1; }
python3 - "$w/d" <<'PY' || exit 1
import csv, json, os, sqlite3, sys
d = sys.argv[1]
con = sqlite3.connect(os.path.join(d, "results.sqlite"))
rows = con.execute("SELECT v_m_per_s, radius_r1, sample, cut FROM collisions").fetchall()
low = [r for r in rows if r[0] < 10]
high = [r for r in rows if r[0] >= 10]
assert 1 <= len(low) <= 6, f"{len(low)} design collisions below fit_v_max, want 1-6 (the budget)"
assert {r[3] for r in high} == {1, 2}, "the bisected column did not run both cuts"
for v, R, k, c in rows:
    name = f"phi0.5_R{R:g}_s{k}" + ("" if c == 1 else f"_c{c}") + f"_v{v:.3f}"
    assert os.path.exists(os.path.join(d, "runs", name, "summary.json")), f"no run {name}"
seeds = {}
for f in os.listdir(os.path.join(d, "logs")):
    if f.startswith("sphere_"):
        seeds[f] = open(os.path.join(d, "logs", f)).read().split('"seed":')[1].split(",")[0]
assert len(set(seeds.values())) == len(seeds), f"spheres share seeds: {seeds}"
with open(os.path.join(d, "results.csv")) as f:
    assert "cut" in next(csv.reader(f)), "results.csv has no cut column"
r = json.load(open(os.path.join(d, "results.json")))
p = r["precision_per_cost"]
b = p["per_phi"][0]
assert b["runs"] == len(low) and b["collision_particle_steps"] > 0 and p["sphere_particle_steps"] > 0
assert p["compression_particle_steps"] > 0
assert "m_v1_g" in b or "m_v1_lower_bound_g" in b or "m_v1_upper_bound_g" in b, "no logistic m_v1 or bound"
# The design's grid points have unequal sample counts: the paper's bootstrap resamples each on its own.
assert r["bootstrap"]["resampling"] == "each cell", r["bootstrap"]["resampling"]
print(f"{len(low)} design runs, {len(high)} bisection runs; precision_per_cost: {json.dumps(b)[:160]}")
PY
"$bin" study run "$w/design.toml" -o "$w/d" --jobs 2 -q >"$w/rerun.log" 2>&1
grep -q " 0 run now" "$w/rerun.log" || { echo "a rerun ran tasks again: $(head -1 "$w/rerun.log")"; exit 1; }
echo "study cuts and design: budget kept, both cuts run, distinct seeds, cut column, precision per cost, rerun idle"
