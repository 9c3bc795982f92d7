#!/usr/bin/env bash
# Shared nodes: the default thread count follows the CPUs the process may run on (its affinity
# mask), OMP_NUM_THREADS, SLURM_CPUS_PER_TASK or --threads, and every output says which; the
# barrier wait policy is dustagg's unless the user set one; the team shrinks on shared cores unless
# OMP_DYNAMIC=false; `study run --jobs 2` gives each task its share of the CPUs. Not timed.
set -euo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
field() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(r$2)" "$1"; }
clean=(env -u OMP_NUM_THREADS -u SLURM_CPUS_PER_TASK -u DUSTAGG_THREADS -u DUSTAGG_THREADS_REASON)
bench() { "${clean[@]}" "$@" "$bin" bench --json --monomers 100 --steps 5 >"$w/b.json"; }
expect() {  # expect WHAT GOT WANTED
  [[ "$2" == "$3" ]] || { echo "$1: got '$2', expected '$3'"; exit 1; }
}

# One CPU of those this process may run on (CPU 0 need not be one of them: a cgroup or a batch
# system's CPU set).
cpu=$(python3 -c 'import os; print(min(os.sched_getaffinity(0)))')
bench taskset -c "$cpu"
expect "threads under taskset -c $cpu" "$(field "$w/b.json" "['threads']" )" 1
expect "reason under taskset -c $cpu" "$(field "$w/b.json" "['threads_from']")" "affinity mask: 1 CPU"
bench OMP_NUM_THREADS=3
expect "threads with OMP_NUM_THREADS=3" "$(field "$w/b.json" "['threads']")" 3
expect "reason with OMP_NUM_THREADS=3" "$(field "$w/b.json" "['threads_from']")" "OMP_NUM_THREADS=3"
bench SLURM_CPUS_PER_TASK=1
expect "threads with SLURM_CPUS_PER_TASK=1" "$(field "$w/b.json" "['threads']")" 1
expect "reason with SLURM_CPUS_PER_TASK=1" "$(field "$w/b.json" "['threads_from']")" "SLURM_CPUS_PER_TASK=1"
"${clean[@]}" "$bin" bench --json --monomers 100 --steps 5 --threads 2 >"$w/b.json"
expect "threads with --threads 2" "$(field "$w/b.json" "['threads']")" 2
expect "the code block's run record" "$(field "$w/b.json" "['code']['run']['threads_from']")" "--threads 2"

bench -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT
expect "default wait policy" "$(field "$w/b.json" "['wait_policy']")" "GOMP_SPINCOUNT=3000 (dustagg default)"
bench OMP_WAIT_POLICY=passive
expect "the user's wait policy" "$(field "$w/b.json" "['wait_policy']")" "OMP_WAIT_POLICY=passive (user)"
"${clean[@]}" -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT "$bin" bench --monomers 100 --steps 5 | grep -q "barrier wait GOMP_SPINCOUNT=3000" \
  || { echo "the bench's timing breakdown does not show the wait policy"; exit 1; }

# Shared cores: two threads held to one CPU wait on its run queue for each other; the governor
# notices and tries a smaller team (whether it keeps it is a matter of speed, not tested here),
# and the results are those of one thread. OMP_DYNAMIC=false keeps the team fixed.
team_bench() { "${clean[@]}" "$@" taskset -c "$cpu" "$bin" bench --json --monomers 3000 --steps 1500 --threads 2 >"$w/t.json"; }
"${clean[@]}" taskset -c "$cpu" "$bin" bench --json --monomers 3000 --steps 1500 --threads 1 >"$w/t1.json"
team_bench -u OMP_DYNAMIC
trials=$(field "$w/t.json" "['team']['trials']")
[[ $trials -ge 1 ]] || { echo "two threads on one CPU: the governor started no trial ($(field "$w/t.json" "['team']"))"; exit 1; }
expect "team policy" "$(field "$w/t.json" "['team']['policy']")" "adaptive (dustagg default)"
expect "the code block's team record" "$(field "$w/t.json" "['code']['run']['team']")" "adaptive (dustagg default)"
expect "state with a governed team" "$(field "$w/t.json" "['state_hash']")" "$(field "$w/t1.json" "['state_hash']")"
team_bench OMP_DYNAMIC=false
expect "trials with OMP_DYNAMIC=false" "$(field "$w/t.json" "['team']['trials']")" 0
expect "team policy with OMP_DYNAMIC=false" "$(field "$w/t.json" "['team']['policy']")" "fixed (OMP_DYNAMIC=false, user)"
"${clean[@]}" "$bin" bench --monomers 100 --steps 5 | grep -q "team adaptive (dustagg default)" \
  || { echo "the bench's timing breakdown does not show the team policy"; exit 1; }

# study run --jobs 2: each task gets max(1, CPUs / 2) threads and its outputs say so.
cpus=$(nproc)
share=$(( cpus / 2 > 0 ? cpus / 2 : 1 ))
"${clean[@]}" "$bin" study run "$src/studies/tiny.toml" -o "$w/study" --jobs 2 -q >"$w/study.log" 2>&1 \
  || { echo "study run --jobs 2 failed: $(tail -2 "$w/study.log")"; exit 1; }
summaries=$(find "$w/study" -name summary.json | wc -l)
[[ $summaries -gt 0 ]] || { echo "the study wrote no summary.json"; exit 1; }
for s in $(find "$w/study" -name summary.json); do
  expect "threads of $(basename "$(dirname "$s")")" "$(field "$s" "['code']['run']['threads']")" "$share"
  expect "reason of $(basename "$(dirname "$s")")" "$(field "$s" "['code']['run']['threads_from']")" \
    "study run --jobs 2: $share of $cpus CPUs per task"
done
echo "threads: affinity, OMP_NUM_THREADS, SLURM_CPUS_PER_TASK, --threads and study shares ($share of $cpus) recorded"
