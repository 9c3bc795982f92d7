#!/usr/bin/env bash
# The threshold search against the full grid on the same cells (issue 16; docs/studies.md,
# "Threshold search"): runs GRID_STUDY as a full grid (or reuses its finished directory), then
# the same study with [grid] mode = "search" and early_end = "on", whose preparation (BCCAs,
# cells and the spheres both need) is hard-linked from the grid's, so that both see the same
# cells and the search cuts only the radii it adds. Prints m_v1 per filling factor (the search's
# against the grid's with its bootstrap interval) and the particle-steps each spent (as counted
# by `study collect`). Not part of the test suite.
#
#   validation/search_vs_grid.sh GRID_STUDY.toml [DIR]      (environment: JOBS=2, BIN=PATH)
#
# DIR (search-vs-grid): DIR/grid is the grid study, DIR/search the search. Restartable (both are
# studies). With the small campaign: validation/search_vs_grid.sh studies/early_end_small.toml DIR,
# where DIR/grid may be (a copy of) the directory validation/early_end_campaign.sh made.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$here/build/bin/dustagg}
grid=${1:-}
out=${2:-search-vs-grid}
jobs=${JOBS:-2}
[[ $grid == -h || $grid == --help ]] && { sed -n '2,15p' "$0"; exit 0; }
[[ -n $grid && -f $grid ]] || { echo "search_vs_grid.sh: error: give the grid's study file" >&2; exit 2; }
grep -q '^mode *=' "$grid" && { echo "search_vs_grid.sh: error: $grid: sets [grid] mode already" >&2; exit 2; }
mkdir -p "$out"
search=$out/search.toml
# The same study, searched: [grid] mode = "search", early ends on, another name.
sed -e 's/^\[grid\]$/[grid]\nmode = "search"/' -e 's/^early_end *=.*$/early_end = "on"/' \
    -e 's/^name *= *"\(.*\)"$/name = "\1_search"/' "$grid" >"$search"
grep -q '^early_end' "$search" || sed -i 's/^\[collision\]$/[collision]\nearly_end = "on"/' "$search"
t0=$(date +%s)
"$bin" study run "$grid" -o "$out/grid" --jobs "$jobs" --quiet
t1=$(date +%s)
mkdir -p "$out/search/prep"
cp -aln "$out/grid/prep/." "$out/search/prep/"
"$bin" study run "$search" -o "$out/search" --jobs "$jobs" --quiet
t2=$(date +%s)
echo "wall (this machine): grid $((t1 - t0)) s (0 if it was already done), search $((t2 - t1)) s"
python3 - "$out/grid/results.json" "$out/search/results.json" <<'PY'
import json, sys
g, s = (json.load(open(p)) for p in sys.argv[1:3])
boot = {b["phi"]: b["m_v1_g"] for b in g.get("bootstrap", {}).get("m_v1", [])}
print("| phi | m_v1 grid (g) | grid bootstrap 16-84% (g) | m_v1 search (g) | inside |")
print("|---|---|---|---|---|")
for phi in sorted(set(g["m_v1_g"]) | set(s["m_v1_g"]), key=float):
    mg, ms = g["m_v1_g"].get(phi), s["m_v1_g"].get(phi)
    b = boot.get(float(phi), {})
    lo, hi = b.get("lo"), b.get("hi")
    inside = "-" if None in (ms, lo, hi) else ("yes" if lo <= ms <= hi else "no")
    f = lambda x: "-" if x is None else f"{x:.3e}"
    print(f"| {phi} | {f(mg)} | {f(lo)} - {f(hi)} | {f(ms)} | {inside} |")
for name, r in (("grid", g), ("search", s)):
    print(f"{name}: lower bounds {r.get('m_v1_lower_g')}, upper bounds {r.get('m_v1_upper_g')}")
pg, ps = g["particle_steps"], s["particle_steps"]
early = g.get("shadow_early_end", {}).get("particle_steps_with_early_ends")
print(f"particle-steps: grid {pg:.4g}" + (f" (to t_end; {early:.4g} had it used early ends)" if early else "")
      + f", search {ps:.4g}: {pg / ps:.2f}x fewer" + (f" ({early / ps:.2f}x fewer than the grid with early ends)" if early else ""))
print(f"collisions: grid {g['collisions_collected']}, search {s['collisions_collected']}")
PY
