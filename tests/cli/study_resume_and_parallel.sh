#!/usr/bin/env bash
# Issue 5: an interrupted study resumes to the same results with no duplicate rows; --jobs 2 and
# the MPI farm with 2 ranks give the same results as a serial run.
set -euo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
study=$src/studies/tiny.toml
physics() { cut -d, -f1-14 "$1/results.csv"; }   # everything but the run directory

"$bin" study run "$study" -o "$w/serial" --jobs 1 -q >"$w/serial.log" 2>&1

# Interrupt part-way (SIGINT, as Ctrl-C would) once the first collision has finished, however long
# that takes: the interrupt lands inside the study on any machine. Then rerun the same command.
"$bin" study run "$study" -o "$w/cut" --jobs 1 -q >"$w/cut1.log" 2>&1 & pid=$!
until compgen -G "$w/cut/runs/*/summary.json" >/dev/null; do kill -0 $pid 2>/dev/null || break; sleep 0.05; done
kill -INT $pid 2>/dev/null || true
rc=0; wait $pid || rc=$?
done_before=$(find "$w/cut/runs" -name summary.json | wc -l)
[[ $rc -eq 130 ]] && grep -q "^interrupted: rerun the same command to resume" "$w/cut1.log" \
  || { echo "the study was not interrupted (exit $rc, want 130): $(tail -2 "$w/cut1.log")"; exit 1; }
[[ $done_before -ge 1 && $done_before -lt 8 && ! -e $w/cut/results.csv ]] \
  || { echo "the interrupt did not land inside the study: $done_before of 8 collisions done"; exit 1; }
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
