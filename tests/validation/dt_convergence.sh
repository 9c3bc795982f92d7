#!/usr/bin/env bash
# docs/physics.md 3.2: the time-step convergence check, at a reduced size this machine affords
# (phi = 0.4, R = 10 r1 from a 1024-monomer BCCA; the spec's case is R = 50 r1): dt = 0.1 and
# 0.05 t_c at 10 and 20 m/s must agree in f_gro within 0.05 and in channel energies within 5%.
set -euo pipefail
bin=$1
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
"$bin" bcca --monomers 1024 --seed 3 -o "$w/b.agg" >/dev/null 2>&1
"$bin" compress "$w/b.agg" --phi 0.4 --strain-rate 1e-4 -o "$w/c" >/dev/null 2>&1
"$bin" sphere "$w/c_phi0.4.agg" --radius 10 --seed 1 -o "$w/s.agg" >/dev/null 2>&1
for v in 10 20; do
  for dt in 0.1 0.05; do
    "$bin" collide "$w/s.agg" --velocity $v --seed 1 --dt $dt --end-coefficient 1660 -q -o "$w/v${v}_dt$dt" >/dev/null
  done
  python3 - "$w/v${v}_dt0.1/summary.json" "$w/v${v}_dt0.05/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
bad = []
if abs(a["f_gro"] - b["f_gro"]) >= 0.05: bad.append(f"f_gro {a['f_gro']:.3f} vs {b['f_gro']:.3f}")
fa, fb = a["dissipation_fractions_of_K_ini"]["whole_run"], b["dissipation_fractions_of_K_ini"]["whole_run"]
for ch in ("normal", "slide", "roll", "twist"):
    if max(fa[ch], fb[ch]) > 0.02 and abs(fa[ch] - fb[ch]) > 0.05 * max(fa[ch], fb[ch]):
        bad.append(f"{ch} {fa[ch]:.4f} vs {fb[ch]:.4f}")
print(f"v={a['v_imp_m_per_s']}: f_gro {a['f_gro']:.3f}/{b['f_gro']:.3f}; channels dt=0.1 {fa} dt=0.05 {fb}")
if bad:
    print("not converged: " + "; ".join(bad))
    sys.exit(1)
PY
done
