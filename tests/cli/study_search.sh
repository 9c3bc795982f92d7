#!/usr/bin/env bash
# Issue 16: the threshold-search mode of a study. Each (phi, v) column visits a prefix of its radius
# ladder (nothing above the first rung whose sample mean bounces) and bisects only inside the
# bracket; every run has early ends on; the results feed collect unchanged (m_v1 or its bounds,
# particle-steps); a rerun runs nothing; the MPI farm (replanned on rank 0, tasks sent to the
# ranks by id) gives the local pool's results; `study slurm` and `study task --index` refuse a search (its tasks are named by --id).
set -euo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
# At 2 m/s every rung sticks (the ladder's top is reached); at 70 m/s the spheres of this study stick
# at 4 r1 and lose more than half a body's mass at 6 r1 (mean f_gro 0.78 and 0.43 when written): a
# bracket, bisected. Far above the paper's grid, but what the search decides on is the same mean
# f_gro < 0.5, and these small fast runs are short.
sed -e 's/^\[grid\]$/[grid]\nmode = "search"\nsearch_tolerance = 0.2/' -e 's/^"0.5" = .*$/"0.5" = [4, 6, 9]/' \
    -e 's/^velocities_m_per_s = .*$/velocities_m_per_s = [2.0, 70.0]/' \
    -e 's/^name = .*$/name = "tiny_search"/' "$src/studies/tiny.toml" >"$w/search.toml"
grep -q '^velocities_m_per_s = \[2.0, 70.0\]' "$w/search.toml" || { echo "test set-up: velocities not replaced"; exit 1; }
grep -q '^mode = "search"' "$w/search.toml" || { echo "test set-up: no search mode in the study file"; exit 1; }

"$bin" study run "$w/search.toml" -o "$w/s" --jobs 2 -q >"$w/run.log" 2>&1 || { echo "search study failed: $(tail -3 "$w/run.log")"; exit 1; }
grep -q "particle-steps of the collisions" "$w/run.log" || { echo "collect printed no particle-steps"; exit 1; }
python3 - "$w/s" <<'PY' || exit 1
import glob, json, os, sqlite3, sys
d = sys.argv[1]
ladder = [4.0, 6.0, 9.0]
rows = sqlite3.connect(os.path.join(d, "results.sqlite")).execute(
    "SELECT v_m_per_s, radius_r1, AVG(f_gro), COUNT(*) FROM collisions GROUP BY v_m_per_s, radius_r1").fetchall()
cols = {}
bracketed = bisected = 0  # columns where the conditional checks below apply: they must happen
for v, R, f, n in rows:
    assert n == 2, f"v {v} R {R}: {n} samples, want 2"
    cols.setdefault(v, {})[R] = f
for v, pts in cols.items():
    rungs = [R for R in ladder if R in pts]
    assert rungs == ladder[:len(rungs)], f"v {v}: rungs {rungs} are not a prefix of the ladder"
    bounced = [R for R in rungs if pts[R] < 0.5]
    assert all(R < bounced[0] for R in rungs[:-1]) if bounced else True
    if bounced:
        assert rungs[-1] == bounced[0], f"v {v}: ran rungs above the first that bounced"
        bracketed += len(rungs) >= 2
    extra = sorted(R for R in pts if R not in ladder)
    if extra:
        assert bounced and len(rungs) >= 2, f"v {v}: bisected without a bracket"
        assert all(rungs[-2] < R < rungs[-1] for R in extra), f"v {v}: bisection radii {extra} outside the bracket"
        bisected += 1
    print(f"v {v}: visited {sorted(pts)} (means {[round(pts[R], 3) for R in sorted(pts)]})")
# The study must exercise what is checked above: a column that stuck on a rung and bounced on the
# next (a bracket), and a bisection inside it.
assert bracketed >= 1, f"no column has a bracket (stuck, then bounced): the ladder checks tested nothing: {cols}"
assert bisected >= 1, f"no column was bisected: the bisection checks tested nothing: {cols}"
runs = glob.glob(os.path.join(d, "runs", "*", "summary.json"))
assert runs and all(json.load(open(f))["early_end"]["mode"] == "on" for f in runs), "runs without early ends"
r = json.load(open(os.path.join(d, "results.json")))
assert r["particle_steps"] > 0
assert r["per_phi"] and r["per_phi"][0]["thresholds"], "no threshold entries"
PY

"$bin" study run "$w/search.toml" -o "$w/s" --jobs 1 -q >"$w/again.log" 2>&1
grep -q " 0 run now" "$w/again.log" || { echo "rerun ran tasks again: $(grep 'run now' "$w/again.log")"; exit 1; }

mpirun --allow-run-as-root --oversubscribe -np 3 "$bin" study run "$w/search.toml" -o "$w/mpi" --mpi -q >"$w/mpi.log" 2>&1 \
  || { echo "MPI search failed: $(tail -3 "$w/mpi.log")"; exit 1; }
physics() { cut -d, -f1-14 "$1/results.csv" | sort; }
diff <(physics "$w/s") <(physics "$w/mpi") || { echo "MPI search differs from the local one"; exit 1; }

set +e
"$bin" study slurm "$w/search.toml" -o "$w/slurm" >"$w/slurm.log" 2>&1
rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "^dustagg: error: .*mode" "$w/slurm.log" || { echo "study slurm accepted a search (exit $rc)"; exit 1; }
# Its tasks are named by id (positions within a stage change as the plan grows between rounds).
set +e
"$bin" study task "$w/search.toml" -o "$w/s" --stage collide --index 0 >"$w/task.log" 2>&1
rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "^dustagg: error: --index: .*--id" "$w/task.log" || { echo "study task --index accepted a search (exit $rc)"; exit 1; }
"$bin" study task "$w/search.toml" -o "$w/s" --id collide_phi0.5_R4_s1_v2.000 | grep -q "already done" \
  || { echo "study task --id did not find a finished task of the search"; exit 1; }
echo "study search: ladder prefixes, bisection inside the bracket, early ends on, rerun idle, MPI = local, slurm and --index refused"
