#!/usr/bin/env bash
# `dustagg disk` (docs/physics.md Section 9, issue 5): bad disk files and bad m_v1 input each give exit
# status 2 and one line on stderr "dustagg: error: FILE: field 'KEY': ..."; the placeholder disk is
# flagged on stderr and in the JSON; a real run writes its curve CSV.
# Usage: disk_bad_input.sh <dustagg-binary> <source-dir>
set -uo pipefail
bin=$1
src=$2
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
fail=0
note() { echo "FAIL: $*"; fail=1; }

# expect_error NAME PATTERN CMD...: exit 2, one stderr line starting "dustagg: error: " matching PATTERN.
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

good='M_star_Msun = 1.0
r_au = 30
T_K = 20
Sigma_g_g_cm2 = 27
alpha = 1e-3'
disk() { printf '%s\n%s\n' "$good" "$1" >"$w/$2.toml"; echo "$w/$2.toml"; }
drop() { printf '%s\n' "$good" | grep -v "^$1 " >"$w/$2.toml"; echo "$w/$2.toml"; }

expect_error "unknown key" "unknown.toml: field 'alfa': unknown key" "$bin" disk --disk "$(disk 'alfa = 1' unknown)" --m-v1 0.4=1e-8
expect_error "misspelt unit" "unit.toml: field 'T_C': unknown key" "$bin" disk --disk "$(disk 'T_C = 1' unit)" --m-v1 0.4=1e-8
expect_error "missing key" "missing.toml: missing field 'alpha'" "$bin" disk --disk "$(drop alpha missing)" --m-v1 0.4=1e-8
printf '%s\n' "$good" | sed 's/^alpha = .*/alpha = -1e-3/' >"$w/negative.toml"
expect_error "negative value" "negative.toml: field 'alpha': must be positive" "$bin" disk --disk "$w/negative.toml" --m-v1 0.4=1e-8
printf '%s\n' "$good" | sed 's/^T_K = .*/T_K = "cold"/' >"$w/text.toml"
expect_error "non-numeric value" "text.toml: field 'T_K': must be a number" "$bin" disk --disk "$w/text.toml" --m-v1 0.4=1e-8
printf '%s\n' "$good" | sed 's/^T_K = .*/T_K = 0/' >"$w/zero.toml"
expect_error "zero value" "zero.toml: field 'T_K': must be positive" "$bin" disk --disk "$w/zero.toml" --m-v1 0.4=1e-8
expect_error "bad cutoff" "cutoff.toml: field 'cutoff': unknown value" "$bin" disk --disk "$(disk 'cutoff = "soft"' cutoff)" --m-v1 0.4=1e-8
expect_error "bad placeholder flag" "flag.toml: field 'placeholder': must be true or false" "$bin" disk --disk "$(disk 'placeholder = "yes"' flag)" --m-v1 0.4=1e-8
echo 'alpha = [' >"$w/broken.toml"
expect_error "not TOML" "broken.toml:1: not valid TOML" "$bin" disk --disk "$w/broken.toml" --m-v1 0.4=1e-8
expect_error "missing file" "nofile.toml: cannot open" "$bin" disk --disk "$w/nofile.toml" --m-v1 0.4=1e-8

# Bad m_v1 input.
expect_error "m-v1 without =" "--m-v1 '0.4': expected PHI=MASS_G" "$bin" disk --m-v1 0.4
expect_error "m-v1 not a number" "not a finite number" "$bin" disk --m-v1 0.4=heavy
expect_error "m-v1 negative" "m_v1 must be positive" "$bin" disk --m-v1 0.4=-1e-8
expect_error "m-v1 phi out of range" "filling factor must lie in" "$bin" disk --m-v1 1.4=1e-8
expect_error "m-v1 twice" "given twice" "$bin" disk --m-v1 0.4=1e-8 --m-v1 0.4=2e-8
expect_error "no phi at all" "no filling factor" "$bin" disk
expect_error "one m_v1 cannot extrapolate" "fewer than two" "$bin" disk --m-v1 0.4=1e-8 --phi 0.35
echo '{"m_v1": {"0.4": 1e-8}}' >"$w/r1.json"
expect_error "results without m_v1_g" "r1.json: expected an object with an object field 'm_v1_g'" "$bin" disk --results "$w/r1.json"
echo '{"m_v1_g": {"0.4": "1e-8"}}' >"$w/r2.json"
expect_error "results value not a number" "r2.json: field 'm_v1_g.0.4': must be a number" "$bin" disk --results "$w/r2.json"
echo '{"m_v1_g": {"dense": 1e-8}}' >"$w/r3.json"
expect_error "results key not a phi" "r3.json: field 'm_v1_g.dense'" "$bin" disk --results "$w/r3.json"
echo '{"m_v1_g": ' >"$w/r4.json"
expect_error "results not JSON" "r4.json: not valid JSON" "$bin" disk --results "$w/r4.json"

# The placeholder disk says so: a warning line on stderr, a field in the JSON, a banner in the table.
if "$bin" disk --m-v1 0.4=1.676e-8 --m-v1 0.5=3e-8 --phi 0.35,0.4,0.5 --json --curve-csv "$w/curve.csv" \
    >"$w/out.json" 2>"$w/err"; then
  grep -q '^dustagg: warning: .*PLACEHOLDER' "$w/err" || note "placeholder: no warning on stderr: $(cat "$w/err")"
  python3 - "$w/out.json" "$w/curve.csv" <<'PY' || note "placeholder JSON / CSV check failed"
import csv, json, sys
j = json.load(open(sys.argv[1]))
assert j["placeholder_disk"] is True, j["placeholder_disk"]
res = {r["phi"]: r for r in j["results"]}
assert res[0.35]["m_v1_source"] == "power_law_fit", res[0.35]["m_v1_source"]
r = res[0.4]
assert r["status"] == "found" and abs(r["R_cut_um"] - 101.6) < 0.5, r["R_cut_um"]
assert r["R_cut_um"] < r["R_max_um"] < 105, r["R_max_um"]
assert r["alternate_cutoff"]["cutoff"] == "sharp"
assert len(r["curve"]["R_um"]) == 201 and len(j["reference_curve"]["v_imp_m_s"]) == 201
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(rows) == 3 * 201 and "v_bounce_m_s" in rows[0], len(rows)
print(f"ok: placeholder JSON: R_cut {r['R_cut_um']:.2f} um, R_max {r['R_max_um']:.2f} um, "
      f"v_imp {r['v_imp_at_R_max_m_s']:.4f} m/s; {len(rows)} CSV rows")
PY
else
  note "placeholder run failed: $(cat "$w/err")"
fi
"$bin" disk --disk "$src/studies/disk_imlup_placeholder.toml" --m-v1 0.4=1.676e-8 >"$w/out" 2>"$w/err" || note "placeholder file run failed"
grep -q 'PLACEHOLDER' "$w/out" || note "placeholder table has no banner"
grep -q 'warning' "$w/err" || note "placeholder file: no warning"
# A real (non-placeholder) disk: no warning, "placeholder_disk": false.
"$bin" disk --disk "$(disk 'name = "test"' real)" --m-v1 0.4=1e-8 --json >"$w/real.json" 2>"$w/err" || note "real disk run failed"
[[ -s $w/err ]] && note "real disk: unexpected stderr: $(cat "$w/err")"
grep -q '"placeholder_disk": false' "$w/real.json" || note "real disk: placeholder_disk is not false"
# --results with a null entry is accepted (skipped with a note).
echo '{"m_v1_g": {"0.4": 1.676e-8, "0.45": null}, "other": 1}' >"$w/ok.json"
"$bin" disk --results "$w/ok.json" --json >"$w/out" 2>"$w/err"
rc=$?
if [[ $rc -ne 0 ]]; then
  note "--results with a null entry: exit status $rc, want 0: $(cat "$w/err")"
else
  [[ $(grep -c '^dustagg: note: .*ok.json: no m_v1 for phi = 0.45; skipped$' "$w/err") -eq 1 ]] \
    || note "--results with a null entry: no one-line note that phi 0.45 was skipped: $(cat "$w/err")"
  python3 - "$w/out" <<'PY' || note "--results with a null entry: the results are not phi 0.4 alone"
import json, sys
j = json.load(open(sys.argv[1]))
assert [(r["phi"], r["m_v1_source"]) for r in j["results"]] == [(0.4, "given")], j["results"]
PY
fi

[[ $fail -eq 0 ]] && echo "all disk CLI checks passed"
exit $fail
