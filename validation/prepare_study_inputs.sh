#!/usr/bin/env bash
# Prepares the study's real inputs (issue 3; docs/physics.md 5.1, 6.1-6.6): four BCCA samples of
# 16384 monomers, each compressed to phi = 0.4, 0.45 and 0.5 in one pass, and relaxed spheres cut
# from each cell. Not part of the test suite: the full run takes days on a 2-core machine (see
# docs/preparation.md for the measured rates and the estimate).
#
#   validation/prepare_study_inputs.sh [-o DIR] [--samples 4] [--monomers 16384] [--radius 30]
#       [--study-radii] [--strain-rate C_v] [--threads T] [--bin PATH]
#   validation/prepare_study_inputs.sh --estimate SECONDS [-o DIR] ...
#
# Restartable: a step whose output exists is skipped, and an interrupted compression continues
# from its checkpoint. Every step's wall time goes to DIR/timings.csv.
# --study-radii cuts the paper's grid (phi 0.4: R = 30..120 r1; 0.45: 30..70; 0.5: 20..70, step 10)
# instead of the single --radius. --estimate times one BCCA, runs one compression for SECONDS of
# wall time, and projects the time of the full preparation from the measured rates.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/bin/dustagg
out=study-inputs
samples=4
monomers=16384
radius=30
study_radii=0
rate=""
threads=0
estimate=0
while [[ $# -gt 0 ]]; do
  case $1 in
    -o) out=$2; shift 2 ;;
    --samples) samples=$2; shift 2 ;;
    --monomers) monomers=$2; shift 2 ;;
    --radius) radius=$2; shift 2 ;;
    --study-radii) study_radii=1; shift ;;
    --strain-rate) rate=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --estimate) estimate=$2; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x $bin ]] || { echo "no dustagg at $bin (build first: cmake --preset release && cmake --build build -j2)" >&2; exit 2; }
mkdir -p "$out"
timings=$out/timings.csv
[[ -f $timings ]] || echo "step,sample,phi,radius_r1,monomers,wall_s" >"$timings"
rate_opt=(); [[ -n $rate ]] && rate_opt=(--strain-rate "$rate")
thr_opt=(); [[ $threads -gt 0 ]] && thr_opt=(--threads "$threads")

now() { date +%s.%N; }
record() { echo "$1,$2,$3,$4,$5,$(python3 -c "print(f'{$7 - $6:.1f}')")" >>"$timings"; }
radii_for() {  # the paper's radii (docs/physics.md 7) or the single --radius
  if [[ $study_radii -eq 0 ]]; then echo "$radius"; return; fi
  case $1 in
    0.4) seq 30 10 120 ;;
    0.45) seq 30 10 70 ;;
    0.5) seq 20 10 70 ;;
  esac
}

if [[ $estimate != 0 ]]; then
  t0=$(now)
  "$bin" bcca --monomers "$monomers" --seed 1 -o "$out/est_bcca.agg"
  t1=$(now)
  record bcca 1 "" "" "$monomers" "$t0" "$t1"
  rm -f "$out"/est_cell*
  timeout "$estimate" "$bin" compress "$out/est_bcca.agg" --phi 0.5 "${rate_opt[@]}" "${thr_opt[@]}" \
    --checkpoint-every 0 --log-every 100 -o "$out/est_cell" 2>"$out/est_compress.log" || true
  python3 - "$out/est_cell.csv.part" "$monomers" "$samples" "$(python3 -c "print($t1 - $t0)")" <<'PY'
import csv, math, sys
path, n, samples, t_bcca = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
rows = list(csv.DictReader(open(path)))
if len(rows) < 3:
    sys.exit("compression ran too briefly to estimate; give --estimate more seconds")
first, last = rows[1], rows[-1]   # rows[0] is written before the first step
dt_sim = float(last["t_tc"]) - float(first["t_tc"])
dt_wall = float(last["wall_s"]) - float(first["wall_s"])
L0, L, Lf = float(rows[0]["L_r1"]), float(last["L_r1"]), float(rows[0]["L_r1"]) * (float(rows[0]["phi"]) / 0.5) ** (1 / 3)
rate = math.log(float(first["L_r1"]) / float(last["L_r1"])) / dt_sim   # C_v, 1/t_c
t_total = math.log(L0 / Lf) / rate
# Per step the cost grows with the contact count: from the engine's own timers (`dustagg bench`:
# ~6.4 units per monomer-step for integration and neighbours, ~10.7 per contact-step) with
# N_c / N = z / 2 and z from Arakawa et al. (2019), 2 + 9.38 phi^1.62 (>= the measured z at
# low phi), averaged over the run (uniform in ln phi, as L shrinks exponentially).
def cost(phi):
    return 6.4 + 10.7 * (1 + 4.69 * phi ** 1.62)
phi_now, phi0 = float(last["phi"]), float(rows[0]["phi"])
grid = [math.exp(math.log(phi0) + (math.log(0.5) - math.log(phi0)) * (k + 0.5) / 200) for k in range(200)]
dense = sum(cost(p) for p in grid) / len(grid) / cost(math.sqrt(phi0 * phi_now))
per_tc = dt_wall / dt_sim
est = t_total * per_tc * dense
print(f"bcca of {n}: {t_bcca:.2f} s")
print(f"compression: phi {rows[0]['phi']} -> {last['phi']} in {dt_wall:.0f} s wall ({dt_sim:.0f} t_c, "
      f"{n * dt_sim / 0.1 / dt_wall:.3g} monomer-steps/s); C_v = {rate:.3g}/t_c needs {t_total:.3g} t_c to phi 0.5")
print(f"estimated compression of one sample: {est / 3600:.1f} h; {samples} samples: {samples * est / 3600:.1f} h")
PY
  exit 0
fi

for s in $(seq 1 "$samples"); do
  b=$out/bcca_$s.agg
  if [[ ! -f $b ]]; then
    t0=$(now); "$bin" bcca --monomers "$monomers" --seed "$s" -o "$b"; t1=$(now)
    record bcca "$s" "" "" "$monomers" "$t0" "$t1"
  fi
  c=$out/cell_$s
  if [[ ! -f ${c}_phi0.5.agg ]]; then
    input=$b
    [[ -f ${c}_checkpoint.agg ]] && input=${c}_checkpoint.agg
    t0=$(now)
    "$bin" compress "$input" --phi 0.4,0.45,0.5 "${rate_opt[@]}" "${thr_opt[@]}" -o "$c"
    t1=$(now)
    record compress "$s" "0.4/0.45/0.5" "" "$monomers" "$t0" "$t1"
  fi
  for phi in 0.4 0.45 0.5; do
    for R in $(radii_for $phi); do
      o=$out/sphere_phi${phi}_R${R}_s$s.agg
      [[ -f $o ]] && continue
      t0=$(now)
      "$bin" sphere "${c}_phi$phi.agg" --radius "$R" --seed "$s" "${thr_opt[@]}" -o "$o"
      t1=$(now)
      n=$("$bin" info "$o" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["monomers"])')
      record sphere "$s" "$phi" "$R" "$n" "$t0" "$t1"
    done
  done
done
echo "done: $(ls "$out"/*.agg | wc -l) files in $out; timings in $timings"
