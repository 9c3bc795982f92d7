#!/usr/bin/env bash
# Issue 32 (the Slurm scripts without a cluster; tests/validation/slurm_cluster.sh runs them on one):
# the array tasks read the study directory's copy of the study file, so a moved or edited
# original changes nothing submitted; after the last stage one job collects and reports.
set -euo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cp "$src/studies/tiny.toml" "$w/tiny.toml"
"$bin" study slurm "$w/tiny.toml" -o "$w/sl" >/dev/null
d=$w/sl
for st in bcca compress sphere collide; do
  grep -q "study task \"$d/study.toml\" -o \"$d\" --stage $st " "$d/slurm/$st.sbatch" \
    || fail "$st.sbatch does not run the directory's study.toml: $(grep 'study task' "$d/slurm/$st.sbatch")"
done
grep -q "study collect \"$d\"" "$d/slurm/collect.sbatch" && grep -q " report \"$d\"" "$d/slurm/collect.sbatch" \
  || fail "collect.sbatch neither collects nor reports: $(cat "$d/slurm/collect.sbatch")"
# submit.sh: the stages in order, each after the previous one, the collect job last, after the collide array.
order=$(sed -n 's/.*--dependency=afterok:$prev} \([a-z]*\)\.sbatch.*/\1/p' "$d/slurm/submit.sh" | tr '\n' ' ')
[[ $order == "bcca compress sphere collide collect " ]] || fail "submit.sh submits in the order: $order"
# The original moved away, and another study put in its place: a task still runs the submitted one.
cp "$d/study.json" "$w/study.json.before"
mv "$w/tiny.toml" "$w/moved.toml"
sed 's/seed = 11/seed = 12/' "$w/moved.toml" >"$w/tiny.toml"
( export SLURM_ARRAY_TASK_ID=0; bash "$d/slurm/bcca.sbatch" ) >"$w/task.out" 2>&1 || fail "bcca task 0: $(tail -2 "$w/task.out")"
# (Reading the edited original, the task would refuse: the directory holds a different study.)
cmp -s "$w/study.json.before" "$d/study.json" || fail "the task changed the directory's study.json"
[[ -s $d/prep/bcca_s1.agg ]] || fail "bcca task 0 wrote no prep/bcca_s1.agg: $(tail -2 "$w/task.out")"
echo "ok: study slurm: tasks read $d/study.toml; stages then collect-and-report in order; a moved original changes nothing"
