#!/usr/bin/env bash
# --device (issues 14, 15): offered by collide, compress, sphere, bench and study run/task. `gpu`
# runs on the CUDA backend where there is one (the outputs say backend "cuda"), and elsewhere (no
# CUDA in the build, or no device) is refused in one line, exit 2, with no output left (not run
# on the CPU unasked); an unknown device is a usage error. A study run with --device hands it to
# every task (the task log's "the same as" line carries it). (The GPU results themselves are
# checked against the CPU by tests/gpu, bench/gpu_check.sh.)
# Usage: device_option.sh <dustagg-binary> <source-dir>
set -uo pipefail
bin=$1 src=$2 fail=0 w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
note() { fail=1; echo "FAIL: $*"; }

for c in collide compress sphere bench "study run" "study task"; do
  $bin $c --help 2>&1 | grep -q -- "--device" || note "$c --help does not offer --device"
done

# gpu: ran (then `check_ran` looks at what it wrote), or the one-line --device refusal and nothing left.
expect_gpu() {
  local name=$1 out=$2 check_ran=$3; shift 3
  "$@" >"$w/out" 2>"$w/err"
  local rc=$?
  if [[ $rc -eq 0 ]]; then
    eval "$check_ran" || note "$name --device gpu ran but: $check_ran"
    echo "ok: $name --device gpu ran on the CUDA backend"
    rm -rf "$out"*
  elif [[ $rc -eq 2 && $(wc -l <"$w/err") -eq 1 ]] && grep -q '^dustagg: error: --device' "$w/err"; then
    compgen -G "$out*" >/dev/null && note "$name --device gpu refused but left $(compgen -G "$out*" | head -1)"
    echo "ok: $name -> $(cat "$w/err")"
  else
    note "$name --device gpu: exit status $rc, want 0 or the one-line --device error: $(head -c 300 "$w/err")"
  fi
}

"$bin" cpe --radius 5 --phi 0.5 -o "$w/s5.agg" >/dev/null 2>&1 || note "cpe failed"
"$bin" bcca --monomers 64 --seed 2 -o "$w/b64.agg" >/dev/null 2>&1 || note "bcca failed"
expect_gpu collide "$w/res" 'grep -q "\"backend\": \"cuda\"" "$w/res/summary.json"' \
  "$bin" collide "$w/s5.agg" --velocity 5 --end-coefficient 50 -q -o "$w/res" --device gpu
expect_gpu compress "$w/cres" '[[ -f $w/cres_phi0.1.agg ]]' \
  "$bin" compress "$w/b64.agg" --phi 0.1 --strain-rate 1e-3 -o "$w/cres" --device gpu
"$bin" compress "$w/b64.agg" --phi 0.3 --strain-rate 1e-3 -o "$w/cell" >/dev/null 2>&1 || note "compress on the CPU failed"
expect_gpu sphere "$w/sres" '[[ -f $w/sres.agg ]]' \
  "$bin" sphere "$w/cell_phi0.3.agg" --radius 3 --relax-fast -o "$w/sres.agg" --device gpu
"$bin" collide "$w/s5.agg" --velocity 5 --end-coefficient 50 -q -o "$w/cpu" --device cpu >"$w/out" 2>"$w/err" || note "collide --device cpu failed: $(head -c 300 "$w/err")"
grep -q '"backend": "cpu"' "$w/cpu/summary.json" 2>/dev/null || note "collide --device cpu: summary.json does not say backend cpu"

# A study run hands its device to the tasks: the runner starts `study task ... --device gpu`, whose
# log shows it in the equivalent command. Where no GPU can be used it is refused before the study
# directory is made.
"$bin" study run "$src/studies/tiny.toml" -o "$w/study" --device gpu --quiet >"$w/out" 2>"$w/err"
rc=$?
if [[ $rc -eq 2 ]]; then
  [[ $(wc -l <"$w/err") -eq 1 ]] && grep -q '^dustagg: error: --device' "$w/err" || note "study run --device gpu: not the one-line refusal: $(cat "$w/err")"
  [[ -e $w/study ]] && note "study run --device gpu refused but made $w/study"
  echo "ok: study run -> $(cat "$w/err")"
else
  log=$(ls "$w"/study/logs/*.log 2>/dev/null | grep -v bcca | head -1)
  if [[ -z $log ]] || ! grep -q -- "--device gpu" "$log"; then
    note "study run --device gpu (exit $rc): no task log carries --device gpu"
  else
    echo "ok: study run --device gpu -> $(basename "$log") carries --device gpu"
  fi
fi

# Slurm scripts for a GPU partition: one GPU and --device gpu for the stages that step a state,
# none for bcca. Written without a GPU at hand (a login node), so not refused for the lack of one.
"$bin" study slurm "$src/studies/tiny.toml" -o "$w/sl" --device gpu >"$w/out" 2>"$w/err"
rc=$?
if [[ $rc -eq 0 ]]; then
  for st in compress sphere collide; do
    grep -q -- '--gres=gpu:1' "$w/sl/slurm/$st.sbatch" && grep -q -- '--device gpu' "$w/sl/slurm/$st.sbatch" ||
      note "study slurm --device gpu: $st.sbatch asks for no GPU: $(cat "$w/sl/slurm/$st.sbatch")"
  done
  grep -q -- 'gpu' "$w/sl/slurm/bcca.sbatch" && note "study slurm --device gpu: bcca.sbatch asks for a GPU"
  echo "ok: study slurm --device gpu -> $(grep -- '--device' "$w/sl/slurm/collide.sbatch" | cut -c1-60)..."
else
  [[ $rc -eq 2 && $(wc -l <"$w/err") -eq 1 ]] && grep -q '^dustagg: error: --device: this build has no CUDA backend' "$w/err" \
    || note "study slurm --device gpu failed (exit $rc, want 2 and one error line): $(cat "$w/err")"
  echo "ok: study slurm -> $(cat "$w/err")"
fi

# An unknown device: the bad-input contract, exit status 2 and exactly one error line, naming --device.
"$bin" bench --device tpu --steps 1 >"$w/out" 2>"$w/err"
rc=$?
[[ $rc -eq 2 && $(wc -l <"$w/err") -eq 1 ]] && grep -q '^dustagg: error: .*--device: tpu' "$w/err" \
  || note "bench --device tpu: exit status $rc, want 2 and one '--device' error line: $(head -c 300 "$w/err")"
"$bin" bench --device cpu --monomers 10 --steps 2 --json >"$w/out" 2>&1 || note "bench --device cpu failed: $(head -c 300 "$w/out")"
exit $fail
