#!/usr/bin/env bash
# Bad input to the preparation commands (issue 3): each gets exit status 2, one line on stderr
# starting "dustagg: error:", and leaves no output file behind.
# Usage: prepare_bad_input.sh <dustagg-binary> <source-dir>
set -uo pipefail
bin=$1
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
fail=0
note() { echo "FAIL: $*"; fail=1; }

# expect_error NAME OUTPUT_GLOB CMD...: the command must fail cleanly and write nothing matching.
expect_error() {
  local name=$1 glob=$2; shift 2
  "$@" >"$w/out" 2>"$w/err"
  local rc=$?
  local lines; lines=$(wc -l <"$w/err")
  if [[ $rc -ne 2 ]]; then note "$name: exit status $rc, want 2 ($(head -c 300 "$w/err"))"; return; fi
  if [[ $lines -ne 1 ]] || ! grep -q '^dustagg: error: ' "$w/err"; then note "$name: stderr is not one error line: $(cat "$w/err")"; return; fi
  if compgen -G "$glob" >/dev/null; then note "$name: left output $(echo $glob)"; return; fi
  echo "ok: $name -> $(cat "$w/err")"
}

"$bin" bcca --monomers 64 --seed 1 -o "$w/b.agg" >/dev/null || { echo "FAIL: cannot make a BCCA"; exit 1; }
"$bin" compress "$w/b.agg" --phi 0.3 --strain-rate 1e-3 -o "$w/c" >/dev/null 2>&1 || { echo "FAIL: cannot compress"; exit 1; }
[[ -f $w/c_phi0.3.agg && -f $w/c.csv ]] || { echo "FAIL: compress outputs missing: $(ls "$w")"; exit 1; }
cell=$w/c_phi0.3.agg

# Damaged files: not an aggregate, truncated, from a newer format version, NaN positions.
echo "this is not an aggregate" >"$w/text.agg"
size=$(stat -c %s "$w/b.agg")
head -c $((size - 100)) "$w/b.agg" >"$w/trunc.agg"
head -c 40 "$w/b.agg" >"$w/trunc_header.agg"
python3 - "$w" <<'PY'
import json, struct, sys, os
w = sys.argv[1]
raw = open(os.path.join(w, "b.agg"), "rb").read()
magic = b"DUSTAGG-AGGREGATE\n"
n = struct.unpack("<Q", raw[len(magic):len(magic) + 8])[0]
start = len(magic) + 8
header = json.loads(raw[start:start + n])
data = raw[start + n:]
def write(name, h, d):
    hb = json.dumps(h).encode()
    open(os.path.join(w, name), "wb").write(magic + struct.pack("<Q", len(hb)) + hb + d)
newer = dict(header, format_version=header["format_version"] + 1)
write("newer.agg", newer, data)
x = next(a for a in header["arrays"] if a["name"] == "x")
d = bytearray(data)
d[x["offset"]:x["offset"] + 8] = struct.pack("<d", float("nan"))
write("nan.agg", header, bytes(d))
PY

for f in text trunc trunc_header newer nan; do
  expect_error "info $f" "$w/none*" "$bin" info "$w/$f.agg"
  expect_error "compress $f" "$w/o_$f*" "$bin" compress "$w/$f.agg" --phi 0.4 -o "$w/o_$f"
  expect_error "sphere $f" "$w/s_$f*" "$bin" sphere "$w/$f.agg" --radius 5 -o "$w/s_$f.agg"
  expect_error "export $f" "$w/e_$f*" "$bin" export "$w/$f.agg" -o "$w/e_$f.vtp"
done
expect_error "info missing file" "$w/none*" "$bin" info "$w/does-not-exist.agg"
# The settle rules are for head-on impacts (docs/collisions.md, "Offset impacts").
expect_error "collide --early-end on with an impact parameter" "$w/off*" "$bin" collide "$w/b.agg" --velocity 10 --impact-parameter 3 --early-end on -o "$w/off"

# Filling factors outside (0, 0.74).
for p in 0.8 0.74 0 -0.1 nan; do
  expect_error "compress --phi $p" "$w/p*" "$bin" compress "$w/b.agg" --phi="$p" -o "$w/p"
  expect_error "cpe --phi $p" "$w/q*" "$bin" cpe --radius 5 --phi="$p" -o "$w/q.agg"
done
expect_error "compress --phi 0.4,0.9" "$w/p*" "$bin" compress "$w/b.agg" --phi 0.4,0.9 -o "$w/p"
expect_error "compress below the input's phi" "$w/r*" "$bin" compress "$cell" --phi 0.2 -o "$w/r"

# Radii: negative, NaN, zero, larger than the cell can tile; sphere of an open aggregate.
for r in -1 nan 0 1e6; do
  expect_error "sphere --radius $r" "$w/s.agg*" "$bin" sphere "$cell" --radius="$r" -o "$w/s.agg"
done
expect_error "sphere of an open aggregate" "$w/s.agg*" "$bin" sphere "$w/b.agg" --radius 5 -o "$w/s.agg"
expect_error "cpe --radius -3" "$w/q*" "$bin" cpe --radius=-3 --phi 0.4 -o "$w/q.agg"
expect_error "bcca 1000 monomers" "$w/out_bcca*" "$bin" bcca --monomers 1000 -o "$w/out_bcca.agg"
expect_error "compress --strain-rate -1" "$w/out_rate*" "$bin" compress "$w/b.agg" --phi 0.4 --strain-rate=-1 -o "$w/out_rate"

# A run killed midway leaves no snapshot and no temporary under the final names.
"$bin" bcca --monomers 1024 --seed 2 -o "$w/big.agg" >/dev/null
"$bin" compress "$w/big.agg" --phi 0.5 --strain-rate 1e-6 --threads 1 -o "$w/k" >/dev/null 2>&1 &
pid=$!
sleep 2
kill "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
if compgen -G "$w/k_phi*" >/dev/null || compgen -G "$w/*.tmp.*" >/dev/null || [[ -e $w/k.csv ]]; then
  note "killed compress left outputs: $(ls "$w" | grep '^k')"
else
  echo "ok: killed compress left only its in-progress log ($(ls "$w" | grep '^k' | tr '\n' ' '))"
fi

# No temporaries anywhere.
if compgen -G "$w/*.tmp.*" >/dev/null; then note "temporary files left: $(ls "$w"/*.tmp.*)"; fi
exit $fail
