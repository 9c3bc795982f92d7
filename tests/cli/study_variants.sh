#!/usr/bin/env bash
# Issue 20: a study with [variants]. A collision variant collides the baseline's spheres (no
# preparation of its own), a relaxation variant cuts its own spheres from the baseline's cells;
# each variant's results are collected under variants/NAME and compared in sensitivity.json/.csv;
# a rerun runs nothing; a bad variant is a one-line error with exit status 2 and nothing written.
set -euo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
cat "$src/studies/tiny.toml" - >"$w/v.toml" <<'TOML'

[variants.c_end_short]
collision.end_coefficient = 100
[variants.relax_ke]
preparation.relax_ke = 1e-4
TOML
"$bin" study run "$w/v.toml" -o "$w/s" --jobs 2 -q >"$w/run.log" 2>&1 || { echo "variant study failed: $(tail -3 "$w/run.log")"; exit 1; }
grep -q "sensitivity (masses in g" "$w/run.log" || { echo "collect printed no sensitivity table: $(cat "$w/run.log")"; exit 1; }
python3 - "$w/s" <<'PY' || exit 1
import csv, glob, json, os, sys
d = sys.argv[1]
v = os.path.join(d, "variants")
assert not glob.glob(os.path.join(v, "c_end_short", "prep", "*.agg")), "the collision variant prepared aggregates of its own"
assert glob.glob(os.path.join(v, "relax_ke", "prep", "sphere_*.agg")), "the relaxation variant has no spheres of its own"
assert not glob.glob(os.path.join(v, "relax_ke", "prep", "cell_*.agg")) and not glob.glob(os.path.join(v, "relax_ke", "prep", "bcca_*")), \
    "the relaxation variant compressed cells of its own"
base = sorted(os.path.basename(p) for p in glob.glob(os.path.join(d, "runs", "*")))
for name in ("c_end_short", "relax_ke"):
    runs = sorted(os.path.basename(p) for p in glob.glob(os.path.join(v, name, "runs", "*")))
    assert runs == base, f"{name}: runs {runs} differ from the baseline's {base}"
    assert os.path.exists(os.path.join(v, name, "results.json")), f"{name}: no results.json"
# The collision variant ran the baseline's sphere file with its own C_end.
s = json.load(open(glob.glob(os.path.join(v, "c_end_short", "runs", "*", "summary.json"))[0]))
txt = json.dumps(s)
assert os.path.join(d, "prep", "sphere_") in txt, "the collision variant did not collide the baseline's sphere"
sens = json.load(open(os.path.join(d, "sensitivity.json")))
names = [st["name"] for st in sens["studies"]]
assert names == ["baseline", "c_end_short", "relax_ke"], names
assert sens["studies"][1]["paired"] and not sens["studies"][2]["paired"]
for st in sens["studies"]:
    assert st["collisions"] == 8, (st["name"], st["collisions"])
    assert {r["quantity"] for r in st["rows"]} == {"m_crit", "m_v1"}, st["rows"]
rows = list(csv.DictReader(open(os.path.join(d, "sensitivity.csv"))))
assert {r["study"] for r in rows} == set(names) and all(r["estimator"] in ("logistic", "interpolation") for r in rows)
PY
# The report's forest plot and table from the comparison (python/report_sensitivity.py).
/usr/bin/python3 - "$src/python" "$w/s" <<'PY' || exit 1
import os, sys
sys.path.insert(0, sys.argv[1])
import report_sensitivity as rs
s = rs.load(sys.argv[2])
name = rs.fig_forest(s, sys.argv[2])
assert os.path.getsize(os.path.join(sys.argv[2], name)) > 10000, "forest plot too small"
t = rs.html_table(s)
assert t.count("<tr>") == 1 + 3 * 3, t  # header + 3 studies x (m_crit at 2 velocities, m_v1)
PY
"$bin" study run "$w/v.toml" -o "$w/s" -q >"$w/again.log" 2>&1
grep -q " 0 run now" "$w/again.log" || { echo "rerun ran tasks again: $(grep 'run now' "$w/again.log")"; exit 1; }

bad() {  # name, pattern, TOML lines appended to tiny.toml
  local name=$1 pattern=$2; shift 2
  printf '%s\n' "$(cat "$src/studies/tiny.toml")" "$@" >"$w/$name.toml"
  set +e
  out=$("$bin" study run "$w/$name.toml" -o "$w/$name" 2>&1); rc=$?
  set -e
  [[ $rc -eq 2 ]] || { echo "FAIL $name: exit $rc ($out)"; exit 1; }
  grep -qE "^dustagg: error: .*$pattern" <<<"$out" || { echo "FAIL $name: message '$out' lacks /$pattern/"; exit 1; }
  [[ $(grep -c . <<<"$out") -eq 1 ]] || { echo "FAIL $name: more than one line: $out"; exit 1; }
  [[ ! -e $w/$name ]] || { echo "FAIL $name: wrote $w/$name"; exit 1; }
}
bad unknown-key "variant x.*unknown key 'dtt'" "[variants.x]" "collision.dtt = 0.05"
bad bad-value "variant x.*\[collision\]\.dt.*positive" "[variants.x]" "collision.dt = -0.05"
bad grid "grid.filling_factors: cannot be varied: a variant may only narrow grid.velocities_m_per_s" "[variants.x]" "collision.dt = 0.05" "grid.filling_factors = [0.4]"
bad grid-velocity "grid.velocities_m_per_s: 3 is not one of the baseline's velocities" "[variants.x]" "collision.dt = 0.05" "grid.velocities_m_per_s = [3.0]"
bad analysis "cannot change \[analysis\]" "[variants.x]" "analysis.bootstrap = 3"
bad bad-material "variant x.*young" "[variants.x]" "material.young_Pa = 0"
echo "study variants: shared cells and spheres as stated, per-variant results, sensitivity table, rerun idle, bad variants refused"
