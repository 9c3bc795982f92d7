#!/usr/bin/env bash
# The phi = 0.5 reproduction campaign of issue 28 (docs/reproduction.md): the rate ladder's
# baseline and variants, run where they stopped, collected, tabulated, and their records copied
# into a committed data folder. The single command that continues the campaign:
#
#   validation/reproduction_campaign.sh [STUDY.toml [DIR [DATA]]]   (environment: JOBS=2, NICE=19, BIN=PATH, MPI=N, RECORDS_ONLY=1)
#
# STUDY.toml: studies/reproduction_phi05.toml. DIR: the study directory (out/reproduction_phi05 in this checkout, git-ignored; restored from DATA where absent).
# DATA: the committed copy (data/reproduction_phi05 in this checkout). Resumable: finished tasks
# are skipped, interrupted compressions, relaxations and collisions resume from their checkpoints,
# and the sequential design plans its next collisions from what has finished. Niced: it runs
# beside development. Not part of the test suite.
#
# The directory may have been prepared from an earlier version of the study file (the BCCAs and
# compressions were started before the design keys existed): the script then checks that the
# recorded study has the same [study], preparation and variants' keys as the file (so the cells
# are the file's) and goes on with --force, which keeps every finished task whose output exists.
# Start it only when no other process works in DIR (a compression started by hand with `study
# task` would otherwise be started a second time: stop it first, it resumes from its checkpoint).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$here/build/bin/dustagg}
study=${1:-$here/studies/reproduction_phi05.toml}
dir=$(realpath -m "${2:-$here/out/reproduction_phi05}")
data=$(realpath -m "${3:-$here/data/reproduction_phi05}")  # absolute: the copy runs from inside DIR
jobs=${JOBS:-2}
nice_level=${NICE:-19}
[[ $study == -h || $study == --help ]] && { sed -n '2,19p' "$0"; exit 0; }
[[ -x $bin ]] || { echo "reproduction_campaign.sh: error: no dustagg at $bin (build first)" >&2; exit 2; }
[[ -f $study ]] || { echo "reproduction_campaign.sh: error: no study file $study" >&2; exit 2; }

# On a new machine the study directory starts from the committed records (the cells, the
# checkpoints of unfinished compressions, the finished collisions' summaries): nothing finished is run again.
if [[ ! -e $dir && -f $data/study.json ]]; then
  mkdir -p "$dir" && cp -a "$data/." "$dir/"
  echo "reproduction campaign: $dir restored from the records in $data"
fi

force=()
if [[ -f $dir/study.json ]]; then
  # Same cells? The fields that decide the BCCAs and compressions must match the file's.
  python3 - "$study" "$dir/study.json" <<'EOF' || exit 2
import json, sys, tomllib
study = tomllib.load(open(sys.argv[1], "rb"))
rec = json.load(open(sys.argv[2]))
st, prep = study["study"], study.get("preparation", {})
want = {"name": st["name"], "seed": st.get("seed", 1), "samples": st.get("samples", 4),
        "bcca_monomers": st.get("bcca_monomers", 16384), "strain_rate": prep.get("strain_rate", 1e-5),
        "filling_factors": study["grid"]["filling_factors"]}
bad = [k for k, v in want.items() if rec.get(k) != v]
for name, keys in study.get("variants", {}).items():
    mine = {f"{t}.{k}": v for t, kv in keys.items() if t != "grid" for k, v in kv.items()}
    theirs = rec.get("variants", {}).get(name, {}).get("spec", {})
    for key, v in mine.items():
        if key == "preparation.strain_rate" and abs(theirs.get("strain_rate", -1) - v) > 1e-12 * v:
            bad.append(f"variants.{name}.{key}")
if bad:
    print(f"reproduction_campaign.sh: error: {sys.argv[2]} holds other cells than {sys.argv[1]} ({', '.join(bad)} differ): "
          "use another directory", file=sys.stderr)
    sys.exit(1)
EOF
  force=(--force)
fi

# RECORDS_ONLY=1: no study run, only the collection and the records of what has finished (for a
# campaign stopped with SIGTERM, whose tasks checkpointed, before its machine goes away).
if [[ -z ${RECORDS_ONLY:-} ]]; then
  start=$(date +%s)
  if [[ -n ${MPI:-} ]]; then
    nice -n "$nice_level" mpirun -np "$MPI" "$bin" study run "$study" -o "$dir" --mpi --quiet "${force[@]}"
  else
    nice -n "$nice_level" "$bin" study run "$study" -o "$dir" --jobs "$jobs" --quiet "${force[@]}"
  fi
  echo "reproduction campaign: study run finished in $(( $(date +%s) - start )) s (wall, this machine)"
fi
nice -n "$nice_level" "$bin" study collect "$dir" | tee "$dir/collect.txt"
python3 "$here/validation/reproduction_table.py" "$dir" | tee "$dir/ladder.md"

# The records: small enough to commit (cells of 4096 monomers ~2 MB each; spheres are left out,
# they are cut again from the cells by the same seeds, the same bits).
mkdir -p "$data"
copy() { mkdir -p "$data/$(dirname "$1")"; cp -p "$dir/$1" "$data/$1"; }
cd "$dir"
for f in study.toml study.json material.toml results.json results.csv results.sqlite sensitivity.json sensitivity.csv \
         collect.txt ladder.md; do
  [[ -f $f ]] && copy "$f"
done
while IFS= read -r f; do copy "$f"; done < <(find . -path '*/prep/*' \( -name 'cell_s*.agg' -o -name 'cell_s*.csv' \
  -o -name 'cell_s*.csv.part' -o -name 'cell_s*.checkpoint' -o -name 'bcca_s*.agg' \) -printf '%P\n' | sort)
while IFS= read -r f; do copy "$f"; done < <(find . -name summary.json -path '*runs/*' -printf '%P\n' | sort)
while IFS= read -r f; do copy "$f"; done < <(find . -path '*variants/*' \( -name 'results.json' -o -name 'results.csv' \
  -o -name 'material.toml' \) -printf '%P\n' | sort)
echo "records copied to $data ($(du -sh "$data" | cut -f1)): commit them"
