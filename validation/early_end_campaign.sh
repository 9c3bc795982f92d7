#!/usr/bin/env bash
# Validation campaign of the early ends (issue 16; docs/collisions.md, "Early ends"): a study of
# collisions near the bouncing threshold run in shadow mode (each run goes to t_end and records
# where each settle rule would have stopped it and what it would have concluded), then a table of
# every run: the early outcome against the outcome at t_end, the fraction of t_end the early end
# needed, and the particle-steps it saves. Exits 1 if any early outcome differs from t_end's.
# Not part of the test suite.
#
#   validation/early_end_campaign.sh [--study FILE] [-o DIR] [--jobs N] [--table-only] [--bin PATH]
#
# --study: the campaign's study file. The default, studies/early_end_campaign.toml, is the full
# campaign (16384-monomer BCCA cells at phi 0.45 and 0.5, 96 collisions at 3.2-20 m/s, 4 samples):
# its preparation alone takes days on 2 cores (docs/preparation.md); on a cluster prepare it with
# `dustagg study slurm` first. studies/early_end_small.toml is the small campaign of
# docs/collisions.md (1024-monomer cells, ~20 min on 2 cores).
# Restartable: the study skips finished tasks and resumes interrupted collisions; --table-only
# prints the table of what has finished.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/bin/dustagg
study=$here/studies/early_end_campaign.toml
out=early-end-campaign
jobs=2
table_only=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --study) study=$2; shift 2 ;;
    -o) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --table-only) table_only=1; shift ;;
    --bin) bin=$2; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "early_end_campaign.sh: error: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x $bin ]] || { echo "early_end_campaign.sh: error: no dustagg at $bin (build first)" >&2; exit 2; }
grep -Eq '^early_end *= *"shadow"' "$study" || { echo "early_end_campaign.sh: error: $study: the campaign needs [collision] early_end = \"shadow\"" >&2; exit 2; }
if [[ $table_only -eq 0 ]]; then
  start=$(date +%s)
  "$bin" study run "$study" -o "$out" --jobs "$jobs" --quiet
  echo "campaign study finished in $(( $(date +%s) - start )) s (wall, this machine)"
fi
python3 "$here/validation/early_end_table.py" "$out"
