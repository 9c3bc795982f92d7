#!/usr/bin/env bash
# A study's task runs its stage's typed request in-process (`study task --id`, what `study run`
# launches); here each stage's output is compared with the same command typed by hand with the
# study's values, so a study value that does not reach its stage (a request field dropped, or one
# filled into the wrong field) fails. Also: the log names what ran, and its "the same as" command
# line, run by hand, gives the same run.
set -euo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
py=/usr/bin/python3
fail=0
note() { echo "FAIL: $*"; fail=1; }

# One of everything, and the values that have no default in the study put to other values than
# the commands' defaults (damping 0.02, relax_ke, relax_stable, snapshot_every).
cat >"$w/s.toml" <<'EOF'
[study]
name = "byhand"
seed = 5
samples = 1
bcca_monomers = 128
material_preset = "ice"
[grid]
filling_factors = [0.35]
velocities_m_per_s = [3.0]
[grid.radii_r1]
"0.35" = [4]
[preparation]
strain_rate = 2e-3
damping = 0.02
relax_fast = true
relax_ke = 5e-3
relax_stable = 300
[collision]
dt = 0.08
end_coefficient = 150
early_end = "shadow"
snapshot_every = 400
[analysis]
bootstrap = 10
EOF
"$bin" study run "$w/s.toml" -o "$w/d" --jobs 1 -q >"$w/run.log" 2>&1 || { echo "FAIL: study run: $(tail -3 "$w/run.log")"; exit 1; }

# The request a task ran, from the first line of its log ("task ID: {json}").
field() { head -1 "$w/d/logs/$1.log" | sed "s/^task $1: //" | $py -c "import json,sys; print(json.load(sys.stdin)['$2'])"; }
for id in bcca_s1 compress_s1 sphere_phi0.35_R4_s1 collide_phi0.35_R4_s1_v3.000; do
  head -1 "$w/d/logs/$id.log" | grep -q "^task $id: {\"" || note "logs/$id.log does not start with the task's request: $(head -1 "$w/d/logs/$id.log")"
  sed -n 2p "$w/d/logs/$id.log" | grep -q "^  the same as: .*dustagg ${id%%_*} " || note "logs/$id.log: no equivalent command line"
done

# An aggregate file's data block and the parameters of each step of its provenance.
data() { $py - "$1" <<'PY'
import hashlib, json, struct, sys
raw = open(sys.argv[1], "rb").read(); n = struct.unpack_from("<Q", raw, 18)[0]
head = json.loads(raw[26:26 + n])
print(hashlib.sha256(raw[26 + n:]).hexdigest(), json.dumps([p["parameters"] for p in head["provenance"]], sort_keys=True))
PY
}
same_agg() { [[ "$(data "$1")" == "$(data "$2")" ]] || note "$3: by hand differs from the study's task"; }

h=$w/hand; mkdir -p "$h"
p=$w/d/prep
"$bin" bcca --file "$w/d/material.toml" --monomers 128 --seed "$(field bcca_s1 seed)" -o "$h/b.agg" >/dev/null
same_agg "$p/bcca_s1.agg" "$h/b.agg" bcca
"$bin" compress "$p/bcca_s1.agg" --phi 0.35 --strain-rate 2e-3 --damping 0.02 -o "$h/c" >/dev/null 2>&1
same_agg "$p/cell_s1_phi0.35.agg" "$h/c_phi0.35.agg" compress
cmp -s <(cut -d, -f1-15 "$p/cell_s1.csv") <(cut -d, -f1-15 "$h/c.csv") || note "compress: the log differs"
"$bin" sphere "$p/cell_s1_phi0.35.agg" --radius 4 --seed "$(field sphere_phi0.35_R4_s1 seed)" --relax-fast --relax-ke 5e-3 \
  --relax-stable 300 --relax-damping 0.02 -o "$h/s.agg" >/dev/null 2>&1
same_agg "$p/sphere_phi0.35_R4_s1.agg" "$h/s.agg" sphere

# A collision's physics: summary.json without what depends on the machine or the directory.
physics() { $py - "$1/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for k in ("timing_s", "team", "code", "command", "wall_s", "particle_steps_per_s"): s.pop(k, None)
print(json.dumps(s, sort_keys=True))
PY
}
run=$w/d/runs/phi0.35_R4_s1_v3.000
"$bin" collide "$p/sphere_phi0.35_R4_s1.agg" --velocity 3 --seed "$(field collide_phi0.35_R4_s1_v3.000 seed)" --dt 0.08 \
  --end-coefficient 150 --early-end shadow --snapshot-every 400 -q -o "$h/r" >/dev/null 2>&1
[[ "$(physics "$run")" == "$(physics "$h/r")" ]] || note "collide: by hand differs from the study's task"
compgen -G "$run/snapshots/step_*.vtp" >/dev/null || note "collide: snapshot_every = 400 wrote no step snapshot: $(ls "$run/snapshots")"

# The log's equivalent command, run by hand into another directory, is the same run.
cmd=$(sed -n 2p "$w/d/logs/collide_phi0.35_R4_s1_v3.000.log" | sed 's/^  the same as: //')
eval "$(sed "s| -o [^ ]* | -o $h/again |" <<<"$cmd")" >/dev/null 2>&1 || note "the logged command failed: $cmd"
[[ "$(physics "$run")" == "$(physics "$h/again")" ]] || note "the logged command gives another run: $cmd"

# Records are those of the stage's command: the task's outputs name the equivalent command.
$py - "$run/summary.json" <<'PY' || note "summary.json does not record the collide command"
import json, sys
c = json.load(open(sys.argv[1]))["command"]
sys.exit(0 if " collide " in c and " study task " not in c else 1)
PY

# A task is named by its id; a wrong id, or a directory of another study, is refused.
"$bin" study task "$w/s.toml" -o "$w/d" --id nosuch >/dev/null 2>"$w/err" && note "an unknown --id was accepted"
grep -q "^dustagg: error: --id: .*no task 'nosuch'" "$w/err" || note "unknown --id: $(cat "$w/err")"
sed 's/^seed = 5/seed = 6/' "$w/s.toml" >"$w/other.toml"
"$bin" study task "$w/other.toml" -o "$w/d" --id bcca_s1 >/dev/null 2>"$w/err" && note "a task of another study was run in this directory"
grep -q "^dustagg: error: .*does not hold the study" "$w/err" || note "other study: $(cat "$w/err")"
"$bin" study task "$w/s.toml" -o "$w/d" --id bcca_s1 | grep -q "already done" || note "a finished task did not say it is done"
[[ $fail -eq 0 ]] && echo "study task: every stage's output matches the command run by hand"
exit $fail
