#!/usr/bin/env bash
# Issue 5: an interrupted study resumes to the same results with no duplicate rows; --jobs 2 and
# the MPI farm with 2 ranks give the same results as a serial run.
set -euo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
study=$src/studies/tiny.toml
physics() { cut -d, -f1-14 "$1/results.csv"; }   # everything but the run directory

"$bin" study run "$study" -o "$w/serial" --jobs 1 -q >"$w/serial.log" 2>&1

# Interrupt part-way (SIGINT, as Ctrl-C would), then rerun the same command.
set +e
timeout -s INT 6 "$bin" study run "$study" -o "$w/cut" --jobs 1 -q >"$w/cut1.log" 2>&1
set -e
"$bin" study run "$study" -o "$w/cut" --jobs 1 -q >"$w/cut2.log" 2>&1
"$bin" study collect "$w/cut" >/dev/null   # collecting again must not duplicate rows
diff <(physics "$w/serial") <(physics "$w/cut") || { echo "resumed study differs from the serial run"; exit 1; }
rows=$(sqlite3 "$w/cut/results.sqlite" 'SELECT COUNT(*) FROM collisions')
distinct=$(sqlite3 "$w/cut/results.sqlite" 'SELECT COUNT(*) FROM (SELECT DISTINCT phi, radius_r1, v_m_per_s, sample FROM collisions)')
[[ $rows -eq 8 && $distinct -eq 8 ]] || { echo "expected 8 distinct collision rows, got $rows ($distinct distinct)"; exit 1; }

"$bin" study run "$study" -o "$w/jobs2" --jobs 2 -q >"$w/jobs2.log" 2>&1
diff <(physics "$w/serial") <(physics "$w/jobs2") || { echo "--jobs 2 differs from the serial run"; exit 1; }

mpirun --allow-run-as-root --oversubscribe -np 2 "$bin" study run "$study" -o "$w/mpi" --mpi -q >"$w/mpi.log" 2>&1 \
  || { echo "MPI study failed: $(tail -3 "$w/mpi.log")"; exit 1; }
diff <(physics "$w/serial") <(physics "$w/mpi") || { echo "MPI farm differs from the serial run"; exit 1; }
echo "study: resume, --jobs 2 and MPI (2 ranks) all match the serial run"
