#!/usr/bin/env bash
# The early-end rules of this checkout replayed over a finished shadow-mode campaign (no run again):
#   validation/replay/replay_early_ends.sh DIR...   (study directories; their runs/* and variants/*/runs/*)
# Builds validation/replay/replay_early_ends.cpp against build/ (make build first). Prints each
# run's first rule, t_stop / t_end and the outcome at t_end, then the particle-steps saved; exits 1
# if an early outcome differs from the outcome at t_end.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
exe=$here/build/replay_early_ends
lib=$here/build/src/dustagg/libdustagg_core.a
[[ -f $lib ]] || { echo "replay_early_ends.sh: no $lib (make build first)" >&2; exit 2; }
if [[ ! -x $exe || $exe -ot $lib || $exe -ot $here/validation/replay/replay_early_ends.cpp ]]; then
  g++ -O2 -std=c++20 -fopenmp -I"$here/src" -I"$here/build/generated" "$here/validation/replay/replay_early_ends.cpp" \
    "$lib" $(pkg-config --libs tomlplusplus libxxhash zlib 2>/dev/null) -lfmt -o "$exe"
fi
dirs=()
for d in "$@"; do
  for r in "$d"/runs/*/ "$d"/variants/*/runs/*/; do [[ -f $r/summary.json ]] && dirs+=("${r%/}"); done
done
"$exe" "${dirs[@]}"
