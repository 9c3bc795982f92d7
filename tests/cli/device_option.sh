#!/usr/bin/env bash
# --device (issue 15): offered by collide, compress, sphere and bench; `gpu` on a command whose
# driver still steps the CPU System is refused with one error line and exit status 2 (not run on
# the CPU unasked); an unknown device is a usage error. `collide --device gpu` (issue 14: the
# driver on the backend seam) runs on the CUDA backend where there is one, and elsewhere (no
# CUDA in the build, or no device) is refused in one line, exit 2, with no run directory left.
# (Running `bench --device gpu` needs a GPU: bench/gpu_check.sh.)
# Usage: device_option.sh <dustagg-binary> <source-dir>
set -uo pipefail
bin=$1 fail=0 w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
note() { fail=1; echo "FAIL: $*"; }

for c in collide compress sphere bench; do
  "$bin" "$c" --help 2>&1 | grep -q -- "--device" || note "$c --help does not offer --device"
done

expect_refused() {
  local name=$1; shift
  "$@" >"$w/out" 2>"$w/err"
  local rc=$?
  if [[ $rc -ne 2 ]]; then note "$name: exit status $rc, want 2 ($(head -c 300 "$w/err"))"; return; fi
  if [[ $(wc -l <"$w/err") -ne 1 ]] || ! grep -q "^dustagg: error: --device: gpu is not wired into $name yet$" "$w/err"; then
    note "$name: not the one-line refusal: $(cat "$w/err")"; return
  fi
  if compgen -G "$w/res*" >/dev/null; then note "$name: left output"; return; fi
  echo "ok: $name -> $(cat "$w/err")"
}
"$bin" cpe --radius 5 --phi 0.5 -o "$w/s5.agg" >/dev/null 2>&1 || note "cpe failed"
"$bin" collide "$w/s5.agg" --velocity 5 --end-coefficient 50 -q -o "$w/res" --device gpu >"$w/out" 2>"$w/err"
rc=$?
if [[ $rc -eq 0 ]]; then
  grep -q '"backend": "cuda"' "$w/res/summary.json" || note "collide --device gpu ran but summary.json does not say backend cuda"
  echo "ok: collide --device gpu ran on the CUDA backend"
  rm -rf "$w/res"
elif [[ $rc -eq 2 && $(wc -l <"$w/err") -eq 1 ]] && grep -q '^dustagg: error: --device' "$w/err"; then
  [[ -e "$w/res" ]] && note "collide --device gpu refused but left $w/res"
  echo "ok: collide -> $(cat "$w/err")"
else
  note "collide --device gpu: exit status $rc, want 0 or the one-line --device error: $(head -c 300 "$w/err")"
fi
"$bin" collide "$w/s5.agg" --velocity 5 --end-coefficient 50 -q -o "$w/cpu" --device cpu >"$w/out" 2>"$w/err" || note "collide --device cpu failed: $(head -c 300 "$w/err")"
grep -q '"backend": "cpu"' "$w/cpu/summary.json" 2>/dev/null || note "collide --device cpu: summary.json does not say backend cpu"
expect_refused compress "$bin" compress "$w/a.agg" --phi 0.3 -o "$w/res" --device gpu
expect_refused sphere "$bin" sphere "$w/a.agg" --radius 5 -o "$w/res.agg" --device gpu

"$bin" bench --device tpu --steps 1 >"$w/out" 2>&1 && note "bench --device tpu was accepted"
"$bin" bench --device cpu --monomers 10 --steps 2 --json >"$w/out" 2>&1 || note "bench --device cpu failed: $(head -c 300 "$w/out")"
exit $fail
