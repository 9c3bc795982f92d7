#!/usr/bin/env bash
# The per-phase profile of docs/performance.md ("Many cores"): dustagg bench on a large collision at
# 1 and 2 threads (more where the machine has them), each phase's time, the serial part of the step
# (what runs on one thread while a team would wait: event handling, merges, balance, the neighbour
# list's binning) and the Amdahl projection of the speed-up to 16, 64 and 128 threads.
#
#   bench/many_cores_profile.sh [--monomers-per-body 500000] [--steps 200] [--threads "1 2"] [--bin PATH]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/bin/dustagg
per_body=500000 steps=200 threads="1 2"
while [[ $# -gt 0 ]]; do
  case $1 in
    --monomers-per-body) per_body=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "many_cores_profile.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
echo "# $(date -u +%FT%TZ), $(nproc) CPUs, dustagg $("$bin" --version), load $(cut -d' ' -f1-3 /proc/loadavg)"
for t in $threads; do
  "$bin" bench --monomers "$per_body" --steps "$steps" --threads "$t" --json >"$w/t$t.json"
done
python3 - "$w" $threads <<'PY'
import json, sys
w, ts = sys.argv[1], sys.argv[2:]
rs = {t: json.load(open(f"{w}/t{t}.json")) for t in ts}
r0 = rs[ts[0]]
print(f"\n{r0['monomers']} monomers, {r0['steps']} steps, neighbour builds {r0['neighbor_builds']}, "
      f"contacts made {r0['contacts_made']}, broken {r0['contacts_broken']}\n")
print("| threads | wall s | neighbour | contacts | integration | other | serial part | serial fraction | speed-up |")
print("|---|---|---|---|---|---|---|---|---|")
for t in ts:
    r = rs[t]; tm = r["timing_s"]
    print(f"| {t} | {r['wall_s']:.2f} | {tm['neighbor']:.2f} | {tm['contacts']:.2f} | {tm['integration']:.2f} | "
          f"{tm['other']:.3f} | {tm['serial']:.3f} | {100 * r['serial_fraction']:.2f}% | {r0['wall_s'] / r['wall_s']:.2f}x |")
# The serial work grows with the team (merges, balance, border offsets): the largest team's
# fraction is the conservative one for the projection.
r_last = rs[ts[-1]]
s = r_last["serial_fraction"]
print(f"\nAmdahl, from the serial fraction at {ts[-1]} threads, s = {100 * s:.3f}%: " +
      ", ".join(f"{p} threads {1 / (s + (1 - s) / p):.1f}x" for p in (16, 64, 128)))
PY
