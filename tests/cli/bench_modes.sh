#!/usr/bin/env bash
# `dustagg bench` (issue 6) in its modes, at sizes a test can afford: --json carries the figures and
# the timing breakdown; --sizes runs each size in a child process and prints one row per size;
# --write-positions writes the LAMMPS comparison input (x y z agg_id, metres, one line per monomer);
# a bad --size-list is refused. Speed itself is never asserted (benchmarks, not tests).
# Usage: bench_modes.sh <dustagg-binary> <source-dir>
set -uo pipefail
bin=$1
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
fail=0
note() { echo "FAIL: $*"; fail=1; }

if "$bin" bench --monomers 200 --steps 20 --threads 1 --json >"$w/one.json" 2>"$w/err"; then
  python3 - "$w/one.json" <<'PY' || note "bench --json fields"
import json, sys
d = json.load(open(sys.argv[1]))
for k in ("particle_steps_per_s", "steps_per_s", "monomers", "peak_rss_run_bytes", "contacts_final"):
    assert k in d, k
assert d["monomers"] > 300 and d["particle_steps_per_s"] > 0
b = d["code"]["build"]  # the vector units the figures were measured with
assert isinstance(b["march"], str) and isinstance(b["vector_options"], str) and b["compiler"], b
PY
else
  note "bench --json failed: $(head -c 300 "$w/err")"
fi

if "$bin" bench --sizes --size-list 200,400 --steps 10 --threads 1 >"$w/sizes.txt" 2>"$w/err"; then
  rows=$(awk '$1 ~ /^[0-9]+$/' "$w/sizes.txt" | wc -l)
  [[ $rows -eq 2 ]] || note "bench --sizes printed $rows rows, want 2: $(cat "$w/sizes.txt")"
else
  note "bench --sizes failed: $(head -c 300 "$w/err")"
fi

if "$bin" bench --monomers 200 --write-positions "$w/pos.txt" >/dev/null 2>"$w/err"; then
  python3 - "$w/pos.txt" <<'PY' || note "positions file format"
import sys
rows = [l.split() for l in open(sys.argv[1]) if not l.startswith("#")]
assert len(rows) > 300
assert all(len(r) == 4 and r[3] in ("1", "2") for r in rows)
x1 = max(float(r[0]) for r in rows if r[3] == "1"); x2 = min(float(r[0]) for r in rows if r[3] == "2")
assert x1 < x2  # aggregate 1 at smaller x (it moves +x)
PY
else
  note "bench --write-positions failed: $(head -c 300 "$w/err")"
fi

"$bin" bench --sizes --size-list 200,x >/dev/null 2>"$w/err"
rc=$?
[[ $rc -eq 2 ]] && grep -q "size-list" "$w/err" || note "bad --size-list: exit $rc, $(head -c 300 "$w/err")"

exit $fail
