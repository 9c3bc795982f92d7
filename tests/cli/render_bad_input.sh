#!/usr/bin/env bash
# `dustagg render` (issue 18): a run directory and an aggregate file give real PNG pictures; bad
# input (missing path, a folder that is not a run, an incomplete run, a file that is not an
# aggregate, a non-PNG or unwritable output) gives exit status 2, one line "dustagg: error: ..."
# on stderr, and writes nothing.
# Usage: render_bad_input.sh <dustagg-binary> <source-dir>
set -uo pipefail
bin=$1
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
fail=0
note() { echo "FAIL: $*"; fail=1; }

expect_error() {
  local name=$1 pattern=$2; shift 2
  "$@" >"$w/out" 2>"$w/err"
  local rc=$?
  if [[ $rc -ne 2 ]]; then note "$name: exit status $rc, want 2 ($(head -c 300 "$w/err"))"; return; fi
  if [[ $(wc -l <"$w/err") -ne 1 ]] || ! grep -q '^dustagg: error: ' "$w/err"; then
    note "$name: stderr is not one error line: $(cat "$w/err")"; return
  fi
  if ! grep -qE -- "$pattern" "$w/err"; then note "$name: error does not match '$pattern': $(cat "$w/err")"; return; fi
  echo "ok: $name -> $(cat "$w/err")"
}
is_png() { [[ $(head -c 8 "$1" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a && $(stat -c %s "$1") -gt 20000 ]]; }

"$bin" cpe --radius 5 --phi 0.45 --seed 2 -o "$w/c.agg" >/dev/null 2>&1 || { echo "FAIL: cpe"; exit 1; }
"$bin" collide "$w/c.agg" --velocity 8 --end-coefficient 300 -q -o "$w/run" >/dev/null 2>&1 || { echo "FAIL: collide"; exit 1; }
"$bin" render "$w/run" -o "$w/run.png" >/dev/null 2>"$w/err" && is_png "$w/run.png" || note "render of a run: $(tail -1 "$w/err")"
"$bin" render "$w/c.agg" -o "$w/agg.png" >/dev/null 2>"$w/err" && is_png "$w/agg.png" || note "render of an aggregate: $(tail -1 "$w/err")"

mkdir -p "$w/empty" "$w/partial"
cp "$w/run/summary.json" "$w/partial/"
printf 'not an aggregate' >"$w/bad.agg"
head -c 100 "$w/c.agg" >"$w/short.agg"
expect_error "missing run" "nothing: does not exist" "$bin" render "$w/nothing" -o "$w/x.png"
expect_error "folder that is not a run" "empty: is not a finished collision run" "$bin" render "$w/empty" -o "$w/x.png"
expect_error "run without snapshots" "partial: has no collision.pvd" "$bin" render "$w/partial" -o "$w/x.png"
expect_error "not an aggregate" "bad.agg" "$bin" render "$w/bad.agg" -o "$w/x.png"
expect_error "truncated aggregate" "short.agg" "$bin" render "$w/short.agg" -o "$w/x.png"
expect_error "not a png" "x.svg: the picture is written as PNG" "$bin" render "$w/run" -o "$w/x.svg"
expect_error "no such folder for the output" "its directory does not exist" "$bin" render "$w/run" -o "$w/no/x.png"
[[ -e $w/x.png || -e $w/x.svg ]] && note "bad input wrote a picture"
cp "$w/run.png" "$w/keep.png"
expect_error "bad input keeps an existing picture" "does not exist" "$bin" render "$w/nothing" -o "$w/run.png"
cmp -s "$w/run.png" "$w/keep.png" || note "bad input overwrote an existing picture"
exit $fail
