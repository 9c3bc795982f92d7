#!/usr/bin/env bash
# Every table of docs/performance.md in one run (about 3 minutes on 2 cores; nothing else should
# run meanwhile): dustagg against LAMMPS on the same input (bench/compare_lammps.sh), 1 thread
# against 2 threads (alternating, medians), the size scan 10^3 .. 10^6 (dustagg bench --sizes), and
# the microbenchmarks of the contact kernel (build/bin/bench_contact).
#
#   bench/performance_tables.sh [--repeats K] [--skip-lammps] [--bin PATH]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/bin/dustagg
repeats=5 skip_lammps=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --repeats) repeats=$2; shift 2 ;;
    --skip-lammps) skip_lammps=1; shift ;;
    --bin) bin=$2; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "performance_tables.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x $bin ]] || { echo "performance_tables.sh: no dustagg at $bin (make build first)" >&2; exit 2; }
echo "# $(date -u +%FT%TZ), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), dustagg $("$bin" --version)"
echo "# load before: $(cut -d' ' -f1-3 /proc/loadavg)"

if [[ $skip_lammps -eq 0 ]]; then
  echo; echo "## Against LAMMPS (same input, 2 threads vs 2 MPI ranks)"
  "$here/bench/compare_lammps.sh" --repeats "$repeats" --bin "$bin"
fi

echo; echo "## Threads (bench collision, 2000 steps, alternating, median of $repeats)"
one=() two=()
for _ in $(seq 1 "$repeats"); do
  for t in 1 2; do
    v=$("$bin" bench --threads "$t" --steps 2000 --json | python3 -c "import json,sys; print(json.load(sys.stdin)['particle_steps_per_s'])")
    if [[ $t -eq 1 ]]; then one+=("$v"); else two+=("$v"); fi
  done
done
python3 - "${one[*]}" "${two[*]}" <<'PY'
import sys, statistics as st
o = [float(x) for x in sys.argv[1].split()]; t = [float(x) for x in sys.argv[2].split()]
print("| threads | particle-steps/s | speed-up |\n|---|---|---|")
print(f"| 1 | {st.median(o):.3e} | 1.00 |")
print(f"| 2 | {st.median(t):.3e} | {st.median(b / a for a, b in zip(o, t)):.2f} |")
PY

# What two threads can reach on this machine: the vCPUs need not run at the same speed (a shared
# host; here vCPU 0 also takes the VM's interrupts). Each runs the one-thread bench pinned, alone
# and both at once; two threads are then compared with the sum of the two concurrent rates.
if command -v taskset >/dev/null && [[ $(nproc) -ge 2 ]]; then
  echo; echo "## The two vCPUs: one-thread bench pinned to each, alone and both at once"
  rate() { python3 -c "import json,sys; print(json.load(sys.stdin)['particle_steps_per_s'])"; }
  a0=$(taskset -c 0 "$bin" bench --threads 1 --steps 2000 --json | rate)
  a1=$(taskset -c 1 "$bin" bench --threads 1 --steps 2000 --json | rate)
  tmp=$(mktemp)
  taskset -c 0 "$bin" bench --threads 1 --steps 2000 --json | rate >"$tmp" &
  c1=$(taskset -c 1 "$bin" bench --threads 1 --steps 2000 --json | rate)
  wait
  c0=$(cat "$tmp"); rm -f "$tmp"
  t2=$("$bin" bench --threads 2 --steps 2000 --json | rate)
  python3 - "$a0" "$a1" "$c0" "$c1" "$t2" <<'PY'
import sys
a0, a1, c0, c1, t2 = map(float, sys.argv[1:])
print("| vCPU | alone | both at once |\n|---|---|---|")
print(f"| 0 | {a0:.3e} | {c0:.3e} |\n| 1 | {a1:.3e} | {c1:.3e} |")
print(f"two threads right after: {t2:.3e} = {t2 / (c0 + c1):.2f} of the concurrent sum {c0 + c1:.3e}, "
      f"{t2 / max(a0, a1):.2f}x the faster vCPU alone")
PY
fi

echo; echo "## Sizes (2 threads)"
"$bin" bench --sizes --threads 2

echo; echo "## Timing breakdown of one bench run (2 threads)"
"$bin" bench --threads 2 --steps 2000 | sed -n '/time:/,/peak memory/p'

if [[ -x $here/build/bin/bench_contact ]]; then
  echo; echo "## Contact kernel microbenchmarks (Google Benchmark, one thread)"
  "$here/build/bin/bench_contact" 2>/dev/null | sed -n '/^Benchmark/,$p'
fi
