#!/usr/bin/env bash
# The shared-node table of docs/performance.md: dustagg bench on an idle machine and beside one
# other two-thread dustagg run on the same cores (a contender started here, running throughout):
# "shared" beside a contender that adapts its team as dustagg does by default, "shared-fixed"
# beside one that keeps its two threads (OMP_DYNAMIC=false: as an older dustagg or another
# program would). 1 and 2 threads, the adaptive team against a fixed one, this build against a
# baseline build and (optionally) other barrier spin counts, alternating round by round so that
# the host's slow and fast moments fall on every variant alike. Medians and all rounds are printed.
# About 12 minutes on 2 cores with the defaults; nothing else should run.
#
#   bench/shared_cores.sh [--repeats K] [--steps S] [--bin PATH] [--baseline PATH] [--spins "20000 300000"]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=$here/build/bin/dustagg
baseline=""
repeats=5 steps=2000 spins=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --repeats) repeats=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    --spins) spins=$2; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "shared_cores.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[[ -x $bin ]] || { echo "shared_cores.sh: no dustagg at $bin (make build first)" >&2; exit 2; }
echo "# $(date -u +%FT%TZ), $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), dustagg $("$bin" --version)"
echo "# load before: $(cut -d' ' -f1-3 /proc/loadavg)"
w=$(mktemp -d)
contender=""
stop_contender() {
  if [[ -n $contender ]]; then kill "$contender" 2>/dev/null || true; wait "$contender" 2>/dev/null || true; fi
  contender=""
}
trap 'stop_contender; rm -rf "$w"' EXIT

# variant = label|env|binary|threads
variants=()
for t in 1 2; do variants+=("dustagg default t$t||$bin|$t"); done
variants+=("fixed team (OMP_DYNAMIC=false) t2|OMP_DYNAMIC=false|$bin|2")
for s in $spins; do variants+=("GOMP_SPINCOUNT=$s fixed team t2|GOMP_SPINCOUNT=$s OMP_DYNAMIC=false|$bin|2"); done
variants+=("OMP_WAIT_POLICY=passive fixed team t2|OMP_WAIT_POLICY=passive OMP_DYNAMIC=false|$bin|2")
if [[ -n $baseline ]]; then
  for t in 1 2; do variants+=("baseline t$t|DUSTAGG_WAIT_POLICY_SET=baseline|$baseline|$t"); done
fi

measure() {  # label env bin threads -> particle-steps/s
  local envs=() ; [[ -n $2 ]] && read -r -a envs <<<"$2"
  env "${envs[@]}" "$3" bench --threads "$4" --steps "$steps" --json 2>/dev/null \
    | python3 -c "import json,sys; print(json.load(sys.stdin)['particle_steps_per_s'])"
}

modes="idle shared shared-fixed"
for mode in $modes; do
  if [[ $mode != idle ]]; then
    # The other job: a second two-thread dustagg bench, on the same two cores, for the whole phase.
    contender_env=(); [[ $mode == shared-fixed ]] && contender_env=(OMP_DYNAMIC=false)
    env "${contender_env[@]}" "$bin" bench --threads 2 --steps 100000000 --json >/dev/null 2>&1 & contender=$!
    sleep 3
  fi
  : >"$w/$mode"
  for r in $(seq 1 "$repeats"); do
    for v in "${variants[@]}"; do
      IFS='|' read -r label envs b t <<<"$v"
      echo "$label|$(measure "$label" "$envs" "$b" "$t")" >>"$w/$mode"
    done
  done
  stop_contender
done

python3 - "$w" $modes <<'PY'
import sys, statistics as st, collections
def load(p):
    d = collections.OrderedDict()
    for line in open(p):
        k, v = line.rstrip("\n").split("|"); d.setdefault(k, []).append(float(v))
    return d
w, modes = sys.argv[1], sys.argv[2:]
runs = {m: load(f"{w}/{m}") for m in modes}
idle = runs["idle"]
ref_idle = st.median(idle["dustagg default t2"])
head = "| variant | idle: particle-steps/s | idle vs default t2 |"
rule = "|---|---|---|"
for m in modes[1:]:
    head += f" {m}: particle-steps/s | {m} vs default t1 |"; rule += "---|---|"
print("\n" + head + "\n" + rule)
for k in idle:
    mi = st.median(idle[k])
    row = f"| {k} | {mi:.3e} | {mi / ref_idle:.3f} |"
    for m in modes[1:]:
        ms = st.median(runs[m][k]); row += f" {ms:.3e} | {ms / st.median(runs[m]['dustagg default t1']):.3f} |"
    print(row)
for m in modes:
    print(f"\nall rounds ({m}):")
    for k, v in runs[m].items(): print(f"  {k}: " + " ".join(f"{x:.3e}" for x in v))
PY
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"
