#!/usr/bin/env bash
# Issue 5, bad input: each gets the contract's answer (exit status 2 and exactly one line on stderr,
# "dustagg: error: <what>: <why>", naming where) and no result is lost.
set -uo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
fail=0
expect_error() {  # name, pattern, command...
  local name=$1 pattern=$2; shift 2
  local err rc
  err=$("$@" 2>&1 >/dev/null); rc=$?
  if [[ $rc -ne 2 ]]; then echo "FAIL $name: exit $rc, want 2: $err"; fail=1; return; fi
  if [[ $(printf '%s\n' "$err" | wc -l) -ne 1 || $err != "dustagg: error: "* ]]; then
    echo "FAIL $name: stderr is not exactly one 'dustagg: error: ' line: $err"; fail=1; return
  fi
  if ! grep -qE "$pattern" <<<"$err"; then echo "FAIL $name: message '$err' lacks /$pattern/"; fail=1; return; fi
  echo "ok: $name -> $err"
}
base=$src/studies/tiny.toml
sed 's/^samples = 2/samples = 2\nsampels = 3/' "$base" >"$w/unknown.toml"
expect_error unknown-key "unknown.toml.*\[study\].*'sampels'.*did you mean 'samples'" "$bin" study run "$w/unknown.toml" -o "$w/o1"
sed 's/^velocities_m_per_s = .*/velocites_m_per_s = [2.0]/' "$base" >"$w/misspelt.toml"
expect_error misspelt-key "\[grid\].*velocites_m_per_s.*did you mean" "$bin" study run "$w/misspelt.toml" -o "$w/o2"
sed 's/^velocities_m_per_s = .*/velocities_m_per_s = []/' "$base" >"$w/empty.toml"
expect_error empty-grid "velocities_m_per_s.*empty grid" "$bin" study run "$w/empty.toml" -o "$w/o3"
sed 's/^"0.5" = .*/"0.5" = [5, 500]/' "$base" >"$w/big.toml"
expect_error radius-too-large "radius 500 r1.*cannot|larger than the compressed cell" "$bin" study run "$w/big.toml" -o "$w/o4"
[[ ! -e $w/o4/runs ]] || { echo "FAIL radius-too-large: started running"; fail=1; }
# A directory that holds another study is refused, and its results stay.
mkdir -p "$w/other" && sed 's/^name = "tiny"/name = "other"/' "$base" >"$w/other.toml"
"$bin" study slurm "$w/other.toml" -o "$w/other" >/dev/null 2>&1 || { echo "FAIL: could not set up the other study"; fail=1; }
cp "$w/other/study.json" "$w/before.json"
expect_error other-study "holds a different study" "$bin" study run "$base" -o "$w/other"
cmp -s "$w/before.json" "$w/other/study.json" || { echo "FAIL other-study: study.json was overwritten"; fail=1; }
sed 's/^seed = 11/seed = "eleven"/' "$base" >"$w/nonnum.toml"
expect_error non-numeric "\[study\]\.seed.*must be a number" "$bin" study run "$w/nonnum.toml" -o "$w/o5"
exit $fail
