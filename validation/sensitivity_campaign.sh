#!/usr/bin/env bash
# The sensitivity campaign of issue 20 (docs/sensitivity.md): the baseline and every [variants]
# entry of a study file, then the comparison `study collect` writes (DIR/sensitivity.json and
# .csv, the table on stdout) and the report's forest plot (DIR/report/sensitivity.png).
# Not part of the test suite.
#
#   validation/sensitivity_campaign.sh [STUDY.toml [DIR]]      (environment: JOBS=2, BIN=PATH, MPI=N)
#
# STUDY.toml: studies/sensitivity_campaign.toml (default: the whole campaign, 16384-monomer cells,
# phi 0.45 and 0.5, 12 variants; weeks on 2 cores, see docs/sensitivity.md) or
# studies/sensitivity_small.toml (the part run on 2 cores in issue 20's session). DIR: the study
# directory (sensitivity-campaign). Resumable: rerun the same command; finished tasks are skipped,
# interrupted ones resume from their checkpoints. MPI=N runs it as an MPI task farm of N ranks
# (a cluster allocation: every rank but rank 0 runs one task at a time).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$here/build/bin/dustagg}
study=${1:-$here/studies/sensitivity_campaign.toml}
out=${2:-sensitivity-campaign}
jobs=${JOBS:-2}
[[ $study == -h || $study == --help ]] && { sed -n '2,15p' "$0"; exit 0; }
[[ -x $bin ]] || { echo "sensitivity_campaign.sh: error: no dustagg at $bin (build first)" >&2; exit 2; }
grep -q '^\[variants\.' "$study" || { echo "sensitivity_campaign.sh: error: $study has no [variants] entries" >&2; exit 2; }
start=$(date +%s)
if [[ -n ${MPI:-} ]]; then
  mpirun -np "$MPI" "$bin" study run "$study" -o "$out" --mpi --quiet
else
  "$bin" study run "$study" -o "$out" --jobs "$jobs" --quiet
fi
echo "sensitivity campaign: study run finished in $(( $(date +%s) - start )) s (wall, this machine)"
"$bin" report "$out" >/dev/null && echo "report: $out/index.html, forest plot $out/report/sensitivity.png"
