#!/usr/bin/env bash
# Looks for bouncing in single collisions of large spheres cut from one real compressed cell
# (issue 5): each (R, v) pair is one head-on collision of two copies of one sphere, and the table
# prints the outcome with the phase energetics of docs/physics.md 8.6 (compression efficiency
# Delta U_max / K_ini, transition efficiency K_pull,max / Delta U_max, stretching dissipation
# ratio E_dis,pull / Delta U_max, and K_pull,max / U_bind). A pair bounces only if the energy given
# back after maximum compression outlasts what the stretching dissipates. Not part of the test
# suite: R = 50 r1 at 20 m/s is ~7 min on 2 cores after a ~5 min relaxation (docs/studies.md).
#
#   validation/bounce_probe.sh CELL.agg [-o DIR] [--radii "30 40 50"] [--velocities "20 10"]
#       [--end-coefficient 1660] [--full-relax] [--threads T] [--bin PATH]
#
# CELL.agg: a compressed periodic cell, e.g. study-inputs/cell_1_phi0.5.agg from
# validation/prepare_study_inputs.sh. Restartable: finished spheres and collisions are skipped,
# whatever settings they were made with (use a new -o DIR for other --end-coefficient/--full-relax).
# Spheres are relaxed with --relax-fast unless --full-relax (the study's criterion) is given.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/bin/dustagg
out=bounce-probe
radii="30 40 50"
velocities="20 10"
cend=1660
relax=(--relax-fast)
threads=()
cell=""
while [[ $# -gt 0 ]]; do
  case $1 in
    -o) out=$2; shift 2 ;;
    --radii) radii=$2; shift 2 ;;
    --velocities) velocities=$2; shift 2 ;;
    --end-coefficient) cend=$2; shift 2 ;;
    --full-relax) relax=(); shift ;;
    --threads) threads=(--threads "$2"); shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    -*) echo "bounce_probe.sh: error: unknown option $1" >&2; exit 2 ;;
    *) cell=$1; shift ;;
  esac
done
[[ -n $cell ]] || { echo "bounce_probe.sh: error: give a compressed cell file (CELL.agg)" >&2; exit 2; }
[[ -f $cell ]] || { echo "bounce_probe.sh: error: $cell: no such file" >&2; exit 2; }
mkdir -p "$out"
for R in $radii; do
  s=$out/sphere_R$R.agg
  [[ -f $s ]] || "$bin" sphere "$cell" --radius "$R" --seed 1 "${relax[@]}" "${threads[@]}" -o "$s"
  for v in $velocities; do
    run=$out/collide_R${R}_v$v
    [[ -f $run/summary.json ]] || "$bin" collide "$s" --velocity "$v" --seed 1 --end-coefficient "$cend" \
      --early-end on --quiet "${threads[@]}" -o "$run"
  done
done
python3 - "$out" <<'EOF'
import glob, json, os, sys
rows = []
for f in glob.glob(os.path.join(sys.argv[1], "collide_*", "summary.json")):
    d = json.load(open(f))
    r = d.get("ratios") or {}  # empty when the bodies never touched
    def get(k):
        x = r.get(k)
        return "-" if x is None else "%.4g" % x
    kb = r.get("K_pull_max_J"), r.get("U_bind_at_max_compression_J")
    ratio = "%.1f" % (kb[0] / kb[1]) if kb[0] is not None and kb[1] else "-"
    rows.append((d["monomers"]["body1"], d["v_imp_m_per_s"], d["outcome"], "%.3f" % d["f_gro"], get("compression_efficiency"),
                 get("transition_efficiency"), get("stretching_dissipation_ratio"), ratio,
                 "%.1e" % d["energy_error_rel"], os.path.basename(os.path.dirname(f))))
print("| monomers per body | v (m/s) | outcome | f_gro | dU_max/K_ini | K_pull/dU_max | E_dis,pull/dU_max | K_pull/U_bind | energy error | run |")
print("|---|---|---|---|---|---|---|---|---|---|")
for row in sorted(rows):
    print("| %d | %g | %s | %s | %s | %s | %s | %s | %s | %s |" % row)
EOF
