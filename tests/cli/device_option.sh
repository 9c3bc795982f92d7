#!/usr/bin/env bash
# --device (issue 15): offered by collide, compress, sphere and bench; `gpu` on a command whose
# driver still steps the CPU System is refused with one error line and exit status 2 (not run on
# the CPU unasked); an unknown device is a usage error. (Running `bench --device gpu` needs a GPU:
# bench/gpu_check.sh.)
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
expect_refused collide "$bin" collide "$w/a.agg" --velocity 1 -o "$w/res" --device gpu
expect_refused compress "$bin" compress "$w/a.agg" --phi 0.3 -o "$w/res" --device gpu
expect_refused sphere "$bin" sphere "$w/a.agg" --radius 5 -o "$w/res.agg" --device gpu

"$bin" bench --device tpu --steps 1 >"$w/out" 2>&1 && note "bench --device tpu was accepted"
"$bin" bench --device cpu --monomers 10 --steps 2 --json >"$w/out" 2>&1 || note "bench --device cpu failed: $(head -c 300 "$w/out")"
exit $fail
