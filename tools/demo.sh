#!/usr/bin/env bash
# The main job on its embedded default. Until the study pipeline lands this runs the
# two-monomer calibration and the benchmark collision.
set -euo pipefail
bin=build/bin/dustagg
echo "== two monomers of ice: sticking below 5.95 m/s, v_out = sqrt(v^2 - v_stick^2) above"
for v in 4.0 8.0 12.0; do
  $bin pair --velocity $v | python3 -c 'import json,sys; d=json.load(sys.stdin); print(f"  v_in {d["v_in_m_per_s"]:5.1f} m/s -> {d["outcome"]:6s} v_out {d["v_out_m_per_s"]:.4f} m/s (model v_stick {d["v_stick_model_m_per_s"]:.4f})")'
done
echo "== benchmark collision of two ~10^4-monomer aggregates"
$bin bench --threads 2 --steps 300
