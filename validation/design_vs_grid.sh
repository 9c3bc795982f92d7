#!/usr/bin/env bash
# The sequential design against a fixed four-sample grid on the same cells (issue 28; docs/studies.md,
# "Sequential design"): runs DESIGN_STUDY.toml (a search with search_precision) first as a full
# grid (mode "full", no cuts, the radii RADII, all samples at every radius and velocity), takes the
# grid's logistic m_v1 interval (results.json precision_per_cost: its factor at 1 sigma), then runs
# the design on the grid's cells (DIR/grid/prep hard-linked: the same BCCAs, cells and, at the
# radii both use, the same spheres) asked for that factor. Prints both intervals and the
# particle-steps each spent on collisions and spheres. Not part of the test suite.
#
#   validation/design_vs_grid.sh DESIGN_STUDY.toml [DIR]   (environment: RADII="16, 20, 24, 28", JOBS=2, NICE=19, BIN=PATH)
#
# Restartable (both are studies). The grid's radii default to the design's ladder rungs.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$here/build/bin/dustagg}
design=${1:-}
out=${2:-design-vs-grid}
jobs=${JOBS:-2}
nice_level=${NICE:-19}
[[ $design == -h || $design == --help ]] && { sed -n '2,12p' "$0"; exit 0; }
[[ -n $design && -f $design ]] || { echo "design_vs_grid.sh: error: give the design's study file" >&2; exit 2; }
grep -q '^search_precision' "$design" || { echo "design_vs_grid.sh: error: $design has no search_precision" >&2; exit 2; }
mkdir -p "$out"
# The grid: no design keys, mode full, one cut, RADII for every filling factor, no variants.
python3 - "$design" "$out/grid.toml" "${RADII:-}" <<'PY'
import re, sys
src, dst, radii = sys.argv[1], sys.argv[2], sys.argv[3]
lines, table = [], ""
for line in open(src):
    m = re.match(r"^\[([^\]]+)\]", line)
    if m:
        table = m.group(1)
    if table.startswith("variants"):
        continue
    if table == "grid" and re.match(r"^(mode|search_precision|search_batch|search_budget|cuts_per_cell)\s*=", line):
        continue
    if table == "study" and line.startswith("name"):
        line = re.sub(r'"(.*)"', r'"\1_grid"', line)
    if table == "grid.radii_r1" and radii and re.match(r'^"[0-9.]+"\s*=', line):
        line = re.sub(r"=.*", f"= [{radii}]", line)
    lines.append(line)
open(dst, "w").write("".join(lines))
PY
t0=$(date +%s)
nice -n "$nice_level" "$bin" study run "$out/grid.toml" -o "$out/grid" --jobs "$jobs" --quiet
t1=$(date +%s)
factor=$(python3 -c "
import json, sys
b = json.load(open('$out/grid/results.json'))['precision_per_cost']['per_phi'][0]
f = b.get('factor_1sigma')
if not f: sys.exit('design_vs_grid.sh: error: the grid has no closed logistic interval (' + str(b) + ')')
print(f)")
sed -e "s/^search_precision *=.*/search_precision = $factor/" -e 's/^name *= *"\(.*\)"$/name = "\1_design"/' "$design" |
  sed '/^\[variants/,$d' >"$out/design.toml"
mkdir -p "$out/design/prep"
cp -aln "$out/grid/prep/." "$out/design/prep/"
nice -n "$nice_level" "$bin" study run "$out/design.toml" -o "$out/design" --jobs "$jobs" --quiet
t2=$(date +%s)
echo "wall (this machine): grid $((t1 - t0)) s (0 if it was already done), design $((t2 - t1)) s; design asked for x/$factor"
python3 - "$out/grid/results.json" "$out/design/results.json" <<'PY'
import json, sys
print("| | m_v1 (g) [profile 68%] | factor | bootstrap over cells | runs | collision particle-steps | sphere particle-steps |")
print("|---|---|---|---|---|---|---|")
tot = {}
for name, path in (("grid", sys.argv[1]), ("design", sys.argv[2])):
    r = json.load(open(path))
    p = r["precision_per_cost"]
    b = p["per_phi"][0]
    f = lambda x: "open" if x is None else f"{x:.3e}"
    cb = b.get("cell_bootstrap_g", {})
    print(f"| {name} | {f(b.get('m_v1_g'))} [{f(b.get('profile_lo_g'))}, {f(b.get('profile_hi_g'))}] | {b.get('factor_1sigma')} | "
          f"[{f(cb.get('lo'))}, {f(cb.get('hi'))}] | {b['runs']} | {p['collision_particle_steps']:.3e} | {p['sphere_particle_steps']:.3e} |")
    tot[name] = p["collision_particle_steps"] + p["sphere_particle_steps"]
print(f"particle-steps of collisions and spheres: design / grid = {tot['design'] / tot['grid']:.2f}")
PY
