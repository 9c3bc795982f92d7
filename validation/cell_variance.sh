#!/usr/bin/env bash
# Are more runs on one compressed cell (its cuts, radii, orientations) as informative as runs on
# new cells? The between-cell and within-cell variance of the outcome near the threshold, on the
# runs of one study (docs/studies.md, "Samples beyond cells"): `dustagg study collect` fits the
# logistic law with a random shift per cell (study/logistic_random_effect.hpp) and writes, per
# filling factor, results.json precision_per_cost.per_phi[].cell_variance: tau (the cells' shift,
# latent scale) with its profile interval, rho = tau^2 / (tau^2 + pi^2/3), the cells' threshold
# scatter in ln m against the single runs', and the cuts per cell that the costs then favour.
#
#   validation/cell_variance.sh DIR                     a collected (or collectable) study directory
#   validation/cell_variance.sh --reduced-campaign OUT  the reduced sensitivity campaign's baseline
#       (docs/sensitivity.md, session 9: 4 cells x 4 radii x 2 velocities, outcomes as tabulated
#       there; masses at the tabulated monomer counts) rebuilt as run summaries in OUT, then collected
#
# (environment: BIN=PATH). Seconds; not part of the test suite.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$here/build/bin/dustagg}
[[ $# -ge 1 && $1 != -h && $1 != --help ]] || { sed -n '2,16p' "$0"; exit 0; }
[[ -x $bin ]] || { echo "cell_variance.sh: error: no dustagg at $bin (build first)" >&2; exit 2; }
if [[ $1 == --reduced-campaign ]]; then
  out=${2:?cell_variance.sh: error: --reduced-campaign needs an output directory}
  mkdir -p "$out"
  # The baseline of studies/sensitivity_small.toml (its [variants] left out).
  sed -n '/^\[study\]/,/^\[variants/p' "$here/studies/sensitivity_small.toml" | sed '/^\[variants/d' > "$out/study.toml"
  python3 - "$out" <<'EOF'
import json, os, sys
out = sys.argv[1]
# docs/records/2026-12-17-sensitivity-reduced-campaign.md, "Continued (2026-12-17, session 9)": outcomes per sample 1-4 (S stick, B bounce).
table = {10.0: {16: "SSSS", 20: "SSSB", 25: "SSBB", 30: "BBSB"},
         7.9621: {16: "SBSS", 20: "SSBB", 25: "BSBB", 30: "BBSB"}}
monomers = {16: 2046, 20: 3996, 25: 7810, 30: 13500}  # midpoints of the monomer counts tabulated there
for v, col in table.items():
    for R, outcomes in col.items():
        for k, o in enumerate(outcomes, start=1):
            d = os.path.join(out, "runs", f"phi0.5_R{R}_s{k}_v{v:.3f}")
            os.makedirs(d, exist_ok=True)
            s = {"monomers": {"body1": monomers[R], "body2": monomers[R]}, "f_gro": 1.0 if o == "S" else 0.001,
                 "outcome": "stick" if o == "S" else "bounce", "n_largest": 2 * monomers[R] if o == "S" else monomers[R],
                 "n_clusters": 1 if o == "S" else 2, "steps": 0,
                 "note": "rebuilt from the outcome table of docs/sensitivity.md by validation/cell_variance.sh"}
            json.dump(s, open(os.path.join(d, "summary.json"), "w"), indent=1)
EOF
  dir=$out
else
  dir=$1
fi
"$bin" study collect "$dir" > "$dir/collect.txt"
python3 - "$dir/results.json" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
for b in r["precision_per_cost"]["per_phi"]:
    print(f"phi {b['phi']}: {b['runs']} runs on {b['cells']} cells ({b['spheres']} spheres) below fit_v_max")
    if "m_v1_g" in b:
        print(f"  logistic m_v1 = {b['m_v1_g']:.3e} g, profile [{b['profile_lo_g']}, {b['profile_hi_g']}], w = {b['w_ln_m']:.3f}")
    if "cell_bootstrap_g" in b:
        cb = b["cell_bootstrap_g"]
        print(f"  bootstrap over cells 16-84%: [{cb['lo']}, {cb['hi']}] ({cb['n_valid']} of {cb['replicates']})")
    v = b.get("cell_variance")
    if not v:
        print("  no random-cell fit (no logistic fit, or fewer than two cells)")
        continue
    print(f"  tau = {v['tau']:.2f} [{v['tau_lo']}, {v['tau_hi']}] (latent), rho = {v['rho']:.3f} [{v['rho_lo']}, {v['rho_hi']}], "
          f"likelihood ratio against tau = 0: {v['likelihood_ratio']:.2f}")
    print(f"  cells' threshold scatter {v['cell_sd_ln_m']:.3f} in ln m, single runs' {v['run_sd_ln_m']:.3f}; "
          f"{v['runs_per_cell_now']:.1f} runs per cell now")
    if "runs_per_cell_optimal" in v:
        print(f"  cost per cell {v['cost_per_cell']:.3g}, per run {v['cost_per_run']:.3g} particle-steps: optimal runs per cell "
              f"{v['runs_per_cell_optimal']} ({v['runs_per_cell_optimal_at_rho_hi']} at rho_hi): cuts_per_cell = {v['cuts_per_cell_suggested']}")
EOF
