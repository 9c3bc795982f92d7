#!/usr/bin/env bash
# The early ends on offset impacts (issue 16; docs/collisions.md, "Early ends"): collisions of two
# copies of each given sphere with the second body shifted sideways by a fraction of the bodies'
# diameter (b / 2R), run in shadow mode (to t_end, recording where each settle rule would have
# stopped and what it would have concluded), then the early-end table of
# validation/early_end_table.py. The validation campaigns are head-on; an offset pair rotates as
# it sticks or separates, which is where the rules' stated failure modes lie. Exits 1 if an early
# outcome differs from the outcome at t_end. Not part of the test suite (minutes on 2 cores for
# the demo's 2000-4000-monomer spheres).
#
#   validation/offset_shadow.sh -o DIR [--offsets "0.25 0.5 0.75"] [--velocity 10.024]
#       [--end-coefficient 1660] [--jobs 2] [--bin PATH] SPHERE.agg...
#
# SPHERE.agg: relaxed spheres, e.g. the demo's demo-out/prep/sphere_phi0.5_R20_s*.agg (their names
# give the runs' names). Restartable: finished runs are skipped.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/bin/dustagg
out=""
offsets="0.25 0.5 0.75"
velocity=10.024
cend=1660
jobs=2
spheres=()
while [[ $# -gt 0 ]]; do
  case $1 in
    -o) out=$2; shift 2 ;;
    --offsets) offsets=$2; shift 2 ;;
    --velocity) velocity=$2; shift 2 ;;
    --end-coefficient) cend=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    -*) echo "offset_shadow.sh: error: $1: unknown option" >&2; exit 2 ;;
    *) spheres+=("$1"); shift ;;
  esac
done
[[ -n $out ]] || { echo "offset_shadow.sh: error: -o DIR: required" >&2; exit 2; }
[[ ${#spheres[@]} -gt 0 ]] || { echo "offset_shadow.sh: error: no SPHERE.agg given" >&2; exit 2; }
[[ -x $bin ]] || { echo "offset_shadow.sh: error: no dustagg at $bin (build first)" >&2; exit 2; }
for s in "${spheres[@]}"; do [[ -f $s ]] || { echo "offset_shadow.sh: error: $s: no such file" >&2; exit 2; }; done
mkdir -p "$out/runs"
# One run per sphere and offset: b = f 2R in r1, where R is the radius the sphere was cut at
# (`dustagg info`: properties.radius_r1, the R of the collision's t_end). The run's name holds
# what sets it (sphere, offset, velocity, C_end), so a rerun with other settings runs anew.
start=$(date +%s)
rc=0
running=0
for s in "${spheres[@]}"; do
  R=$("$bin" info "$s" --json | python3 -c 'import json, sys; print(json.load(sys.stdin)["properties"]["radius_r1"])')
  for f in $offsets; do
    b=$(awk -v R="$R" -v f="$f" 'BEGIN { printf "%.3f", 2 * R * f }')
    dir=$out/runs/$(basename "$s" .agg)_b${f}_v${velocity}_c${cend}
    [[ -f $dir/summary.json ]] && continue
    # Each run on one thread, --jobs at a time; the seed is fixed, so a rerun gives the same bits.
    "$bin" collide "$s" --velocity "$velocity" --seed 1 --impact-parameter "$b" --end-coefficient "$cend" \
      --early-end shadow --threads 1 -o "$dir" >>"$dir.log" 2>&1 &
    running=$((running + 1))
    if [[ $running -ge $jobs ]]; then wait -n || rc=1; running=$((running - 1)); fi
  done
done
while [[ $running -gt 0 ]]; do wait -n || rc=1; running=$((running - 1)); done
[[ $rc -eq 0 ]] || echo "offset_shadow.sh: some runs failed (their logs: $out/runs/*.log); the table holds the rest" >&2
echo "offset shadow runs finished in $(( $(date +%s) - start )) s (wall, this machine)"
python3 "$here/validation/early_end_table.py" "$out" || rc=1
exit $rc
