#!/usr/bin/env bash
# Issue 32: `dustagg study slurm` on a real Slurm (Debian's slurm-wlm 22.05 and munge): a one-node
# cluster on this machine (munged, slurmctld, slurmd, all in a private directory on free ports),
# the study submitted as a new user would (bash DIR/slurm/submit.sh), its arrays run in stage
# order and the final job collects and reports; the results are those of `study run`. The
# original study file is moved away once submitted: the tasks read the directory's copy.
# Needs root (slurmd starts the jobs; munged's key). Packages: SLURM_PACKAGES in the Makefile.
set -euo pipefail
bin=$(readlink -f "$1"); src=$(readlink -f "$2")
w=$(mktemp -d)
pids=()
stop() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$w"
}
trap stop EXIT
fail() { echo "FAIL: $*"; for f in "$w"/slurmctld.log "$w"/slurmd.log; do [[ -f $f ]] && tail -5 "$f"; done; exit 1; }
for c in munged slurmctld slurmd sbatch squeue sinfo; do command -v "$c" >/dev/null || fail "$c not found (make validation-deps)"; done
[[ $(id -u) -eq 0 ]] || fail "needs root (slurmd runs the jobs, munged reads its key)"
start=$(date +%s)

# munge: its own key, socket and state.
mkdir -m 700 "$w/munge"
dd if=/dev/urandom of="$w/munge/key" bs=1024 count=1 status=none
chmod 400 "$w/munge/key"
munged --force --key-file="$w/munge/key" --socket="$w/munge/sock" --pid-file="$w/munge/pid" \
       --log-file="$w/munge/log" --seed-file="$w/munge/seed" --foreground >"$w/munged.out" 2>&1 &
pids+=($!)

ports=$(/usr/bin/python3 -c 'import socket
s=[socket.socket() for _ in range(2)]
[x.bind(("127.0.0.1", 0)) for x in s]
print(*[x.getsockname()[1] for x in s])')
read -r ctld_port slurmd_port <<<"$ports"
host=$(hostname -s)
mkdir -p "$w/state" "$w/spool"
cat >"$w/slurm.conf" <<CONF
ClusterName=dustaggtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$w/munge/sock
StateSaveLocation=$w/state
SlurmdSpoolDir=$w/spool
SlurmctldPidFile=$w/slurmctld.pid
SlurmdPidFile=$w/slurmd.pid
SlurmctldLogFile=$w/slurmctld.log
SlurmdLogFile=$w/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$w/slurm.conf
# (The client commands below find the munge socket through SLURM_CONF's AuthInfo.)
slurmctld -D -c -f "$SLURM_CONF" >"$w/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$w/slurmd.out" 2>&1 &
pids+=($!)
# Up when the node answers idle (sinfo waits on the controller; bounded, no fixed sleep).
for _ in $(seq 300); do
  [[ $(sinfo -h -N -o %t 2>/dev/null) == idle ]] && break
  sleep 0.1
done
[[ $(sinfo -h -N -o %t 2>/dev/null) == idle ]] || fail "the one-node cluster did not come up: $(sinfo 2>&1 | tail -2)"
up=$(date +%s)

# The study, from a copy of studies/tiny.toml that is moved away once the scripts are written.
cp "$src/studies/tiny.toml" "$w/tiny.toml"
"$bin" study slurm "$w/tiny.toml" -o "$w/sl" --cpus 1 --time 00:20:00 >"$w/slurm.out" || fail "study slurm: $(cat "$w/slurm.out")"
mv "$w/tiny.toml" "$w/tiny-moved.toml"
bash "$w/sl/slurm/submit.sh" >"$w/submit.out" || fail "submit.sh: $(cat "$w/submit.out")"
collect_job=$(sed -n 's/^collect and report: job \([0-9]*\)$/\1/p' "$w/submit.out")
[[ -n $collect_job ]] || fail "submit.sh submitted no collect job: $(cat "$w/submit.out")"
# Waits for the collect job and everything before it (a job that waits on it, with --wait).
sbatch --wait --dependency=afterany:"$collect_job" -o /dev/null --wrap true >/dev/null || fail "waiting on the study's jobs"
ran=$(date +%s)

# Each stage ran, after the one before it: its tasks' logs started after the previous stage's ended.
for st in bcca compress sphere collide; do
  ls "$w/sl/logs/slurm-$st-"*.out >/dev/null 2>&1 || fail "no output of the $st array"
done
grep -q "collected 8 collisions (0 missing)" "$w/sl/logs/slurm-collect.out" || fail "collect job: $(tail -3 "$w/sl/logs/slurm-collect.out")"
[[ -s $w/sl/index.html && -s $w/sl/report/collision_3d.js ]] || fail "the collect job wrote no report: $(tail -3 "$w/sl/logs/slurm-collect.out")"
# (Slurm opens a task's output when the task starts: its birth time; its last write is the end.)
prev_end=0
for st in bcca compress sphere collide; do
  first=$(stat -c %.9W "$w/sl/logs/slurm-$st-"*.out | sort -g | head -1)
  last=$(stat -c %.9Y "$w/sl/logs/slurm-$st-"*.out | sort -g | tail -1)
  awk -v a="$first" -v b="$prev_end" 'BEGIN { exit !(a > 0 && a >= b) }' \
    || fail "the $st array started ($first) before the previous stage had finished ($prev_end)"
  prev_end=$last
done

# The same study by `study run`: the same results (everything but the run directory).
cp "$src/studies/tiny.toml" "$w/tiny.toml"
"$bin" study run "$w/tiny.toml" -o "$w/local" --jobs 2 -q >"$w/local.log" 2>&1 || fail "study run: $(tail -3 "$w/local.log")"
physics() { cut -d, -f1-14 "$1/results.csv"; }
diff <(physics "$w/local") <(physics "$w/sl") >"$w/diff" || fail "Slurm results differ from study run: $(head -5 "$w/diff")"
echo "slurm: $(grep -c . "$w/submit.out") jobs submitted, $(($(wc -l <"$w/sl/results.csv") - 1)) collisions collected and reported, same as study run;" \
     "cluster up in $((up - start)) s, study on Slurm $((ran - up)) s, all $(( $(date +%s) - start )) s"
