#!/usr/bin/env bash
# Validation campaign of the early ends (issue 16; docs/collisions.md, "Early ends"): a study of
# collisions near the bouncing threshold run in shadow mode (each run goes to t_end and records
# where each settle rule would have stopped it and what it would have concluded), then a table of
# every run: the early outcome against the outcome at t_end, the fraction of t_end the early end
# needed, and the particle-steps it saves. Exits 1 if any early outcome differs from t_end's.
# Not part of the test suite.
#
#   validation/early_end_campaign.sh [STUDY.toml [DIR]]      (environment: JOBS=2, TABLE_ONLY=1, BIN=PATH)
#
# STUDY.toml: the campaign's study file. The default, studies/early_end_campaign.toml, is the full
# campaign (16384-monomer BCCA cells at phi 0.45 and 0.5 compressed at C_v = 1e-4, 2 samples,
# R = 18 and 22 r1, 40 collisions at 3.2-20 m/s): hours on 2 cores; on a cluster run it with
# `dustagg study slurm`. studies/early_end_small.toml is the small campaign of docs/collisions.md
# (1024-monomer cells). DIR: the study directory (early-end-campaign).
# Restartable: the study skips finished tasks and resumes interrupted collisions; TABLE_ONLY=1
# prints the table of what has finished.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$here/build/bin/dustagg}
study=${1:-$here/studies/early_end_campaign.toml}
out=${2:-early-end-campaign}
jobs=${JOBS:-2}
table_only=${TABLE_ONLY:-0}
[[ $study == -h || $study == --help ]] && { sed -n '2,18p' "$0"; exit 0; }
[[ -x $bin ]] || { echo "early_end_campaign.sh: error: no dustagg at $bin (build first)" >&2; exit 2; }
grep -Eq '^early_end *= *"shadow"' "$study" || { echo "early_end_campaign.sh: error: $study: the campaign needs [collision] early_end = \"shadow\"" >&2; exit 2; }
if [[ $table_only -eq 0 ]]; then
  start=$(date +%s)
  "$bin" study run "$study" -o "$out" --jobs "$jobs" --quiet
  echo "campaign study finished in $(( $(date +%s) - start )) s (wall, this machine)"
fi
python3 "$here/validation/early_end_table.py" "$out"
