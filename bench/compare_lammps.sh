#!/usr/bin/env bash
# dustagg against LAMMPS (pair_style granular, jkr + mindlin + rolling sds + twisting sds) on the
# very same initial configuration: the `dustagg bench` collision of two ~10^4-monomer aggregates at
# phi ~ 0.4 and 10 m/s. The two codes alternate, REPEATS times each, and the table reports medians
# and the median of the per-round ratios (rounds pair runs made moments apart, so slow drifts of a
# shared machine cancel).
#
#   bench/compare_lammps.sh [--threads T] [--ranks R] [--steps S] [--lammps-steps S] [--repeats K]
#                           [--bin PATH] [--anchor DIR] [--keep DIR]
#
# Installs Debian's lammps if `lmp` is missing (needs root). The anchor scripts come from
# ../shared/anchors/lammps (or --anchor). LAMMPS is timed by its own "Loop time" (set-up excluded);
# dustagg by its step loop (set-up excluded). Both run single-threaded ranks / OpenMP threads pinned
# by the OS; nothing else should run meanwhile (the load average is printed).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/bin/dustagg
anchor=$here/../shared/anchors/lammps
threads=2 ranks=2 steps=2000 lsteps=1000 repeats=3 keep=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --threads) threads=$2; shift 2 ;;
    --ranks) ranks=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --lammps-steps) lsteps=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --anchor) anchor=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "compare_lammps.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x $bin ]] || { echo "compare_lammps.sh: no dustagg at $bin (make build first)" >&2; exit 2; }
[[ -x $anchor/bench_lammps.sh ]] || { echo "compare_lammps.sh: no LAMMPS anchor at $anchor (--anchor DIR)" >&2; exit 2; }
if ! command -v lmp >/dev/null; then
  echo "# lmp missing: installing Debian's lammps" >&2
  { apt-get update -q && apt-get install -y -q lammps; } >/dev/null 2>&1 || { echo "compare_lammps.sh: cannot install lammps (run as root)" >&2; exit 2; }
fi
work=${keep:-$(mktemp -d)}
mkdir -p "$work"
[[ -n $keep ]] || trap 'rm -rf "$work"' EXIT

"$bin" bench --write-positions "$work/pos.txt" >/dev/null
n=$(grep -vc '^#' "$work/pos.txt")
echo "# same input: $n monomers ($work/pos.txt); $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# $(date -u +%FT%TZ) $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "# dustagg $("$bin" --version 2>/dev/null | head -1); LAMMPS $(lmp -h 2>/dev/null | grep -m1 -o "[0-9]* [A-Z][a-z]* 20[0-9]*"; true)"

ours=() theirs=()
for rep in $(seq 1 "$repeats"); do
  o=$("$bin" bench --threads "$threads" --steps "$steps" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['particle_steps_per_s'])")
  t=$(RUNS_DIR="$work/lammps" "$anchor/bench_lammps.sh" "$n" "$lsteps" "$ranks" "$work/pos.txt" 1 2>/dev/null |
      awk -F'particle_steps_per_s=' '/^MEDIAN/{print $2}')
  [[ -n $t ]] || { echo "compare_lammps.sh: LAMMPS run failed (logs in $work/lammps)" >&2; exit 1; }
  echo "# round $rep: dustagg $o, LAMMPS $t particle-steps/s"
  ours+=("$o") theirs+=("$t")
done
python3 - "$threads" "$ranks" "${ours[*]}" "${theirs[*]}" <<'PY'
import sys, statistics as st
threads, ranks = sys.argv[1], sys.argv[2]
o = [float(x) for x in sys.argv[3].split()]
t = [float(x) for x in sys.argv[4].split()]
ratio = st.median(a / b for a, b in zip(o, t))
print(f"| code | threads or ranks | particle-steps/s (median of {len(o)}) | ratio |")
print("|---|---|---|---|")
print(f"| LAMMPS granular jkr | {ranks} MPI ranks | {st.median(t):.3e} | 1.00 |")
print(f"| dustagg | {threads} OpenMP threads | {st.median(o):.3e} | {ratio:.2f} |")
PY
