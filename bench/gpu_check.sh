#!/usr/bin/env bash
# The first run of the CUDA backend on a GPU machine, in one command of under 8 minutes (a GPU
# machine is lent for about 15 minutes, building, testing and measuring together):
#   1. a CUDA build for sm_90 only (H100/H200) of dustagg and test_gpu; on a machine without the
#      Debian libraries the configure step takes them from third_party/ (cmake/dependencies.cmake);
#   2. the GPU path's parity and determinism tests (`ctest -L gpu`, tests/gpu): FAILS if one
#      fails, and if one is skipped, since a skip here means the GPU was not used;
#   3. `dustagg bench` at 1e4, 1e5 and 1e6 monomers on the GPU and on all the machine's CPU cores
#      in the same run, the same steps on both: particle-steps/s, and the state hashes equal (the
#      backends agree bit for bit); the 1e5 GPU run twice (the same hash: deterministic).
# Usage: bench/gpu_check.sh [--dry-run] [build-dir]        (default build-dir: build-cuda)
#   --dry-run  everything but the device steps, on a machine without a GPU: the same configure and
#              build (nvcc compiles the CUDA sources), the gpu tests listed (not run), the CPU bench
#              at 1e4 and 1e5 monomers with few steps, the summary.
# Writes under $OUT (default build-dir/gpu_check) summary.txt and at most four other files
# (build.log, gpu_tests.log, bench.jsonl: one bench JSON a line, bench.err). Exit status 0 when
# everything that ran passed (the 1e9 particle-steps/s goal is reported, not required).
# Environment: DUSTAGG_BUNDLED_DEPS=ON builds with third_party/ only, as on a bare machine;
# GPU_CHECK_SECONDS (default 450; 1400 for --dry-run) is the whole run's time budget.
set -uo pipefail
dry=0
if [[ ${1:-} == --dry-run ]]; then dry=1; shift; fi
root=$(cd "$(dirname "$(readlink -f "$0")")/.." && pwd)
build=${1:-$root/build-cuda}
out=${OUT:-$build/gpu_check}
mkdir -p "$build" "$out"
rm -f "$out"/{summary.txt,build.log,gpu_tests.log,bench.jsonl,bench.err}
cores=$(nproc)
nvcc=$(command -v nvcc || echo /usr/local/cuda/bin/nvcc)
export CUDA_MODULE_LOADING=EAGER  # module loading at start-up, not inside the first timed step
start=$SECONDS
deadline=$((start + ${GPU_CHECK_SECONDS:-450}))
[[ $dry == 1 ]] && deadline=$((start + ${GPU_CHECK_SECONDS:-1400}))
failed=0
summary=()
note() { summary+=("$1"); echo "== $1"; }
fail() { failed=1; note "$1"; }
finish() {
  note "total $((SECONDS - start)) s; $([[ $failed == 0 ]] && echo 'all checks passed' || echo 'SOME CHECKS FAILED')"
  printf '%s\n' "${summary[@]}" >"$out/summary.txt"
  echo; echo "summary ($out/summary.txt):"; cat "$out/summary.txt"
  exit $failed
}
# Seconds a stage may take: its own limit, or what is left of the budget.
limit() { local left=$((deadline - SECONDS - 5)); ((left < $1)) && echo $((left > 0 ? left : 1)) || echo "$1"; }

note "gpu_check$([[ $dry == 1 ]] && echo ' --dry-run (no device steps)') on $(hostname), $cores CPU cores, $(date -u +%FT%TZ)"
note "code: $(git -C "$root" describe --always --dirty --tags 2>/dev/null || echo 'no git (see the code block in bench.jsonl)')"
if [[ $dry == 0 ]]; then
  if ! gpu=$(nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader 2>&1) || [[ -z $gpu ]]; then
    fail "no GPU visible (nvidia-smi: $(echo "$gpu" | head -1))"; finish
  fi
  gpu=$(echo "$gpu" | head -1)
  note "gpu: $gpu"
fi

# 1. Configure and build (only what the checks run). The compiler cache where there is one: paths
# relative to the checkout, so that another checkout's objects are found.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_CUDA_COMPILER_LAUNCHER=ccache)
fi
t=$SECONDS
if timeout "$(limit 120)" cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDUSTAGG_CUDA=ON \
     -DCMAKE_CUDA_COMPILER="$nvcc" -DCMAKE_CUDA_ARCHITECTURES=90 -DDUSTAGG_BUILD_BENCH=OFF -DDUSTAGG_BUILD_TESTS=ON \
     -DDUSTAGG_BUNDLED_DEPS="${DUSTAGG_BUNDLED_DEPS:-AUTO}" "${launcher[@]}" >"$out/build.log" 2>&1 \
   && nice -n 5 timeout "$(limit 1200)" cmake --build "$build" -j "$cores" --target dustagg test_gpu >>"$out/build.log" 2>&1; then
  note "build (sm_90; dustagg, test_gpu): ok in $((SECONDS - t)) s"
  while read -r l; do summary+=("   $l"); done < <(grep -E '^-- dustagg: (libraries|not built)' "$out/build.log" | sed 's/^-- dustagg: //')
else
  fail "build: FAILED after $((SECONDS - t)) s: $(grep -m1 -E 'error|Error' "$out/build.log" | cut -c1-300)"
  finish
fi
bin=$build/bin/dustagg

# 2. The GPU path's parity and determinism tests (label gpu).
t=$SECONDS
if [[ $dry == 1 ]]; then
  n=$(ctest --test-dir "$build" -L gpu -N 2>/dev/null | sed -n 's/^Total Tests: //p')
  ctest --test-dir "$build" -L gpu -N >"$out/gpu_tests.log" 2>&1
  if [[ ${n:-0} -gt 0 ]]; then note "gpu tests: $n registered (ctest -L gpu), not run (dry run)"
  else fail "gpu tests: none registered (ctest -L gpu -N)"; fi
else
  timeout "$(limit 200)" ctest --test-dir "$build" -L gpu -V --no-tests=error >"$out/gpu_tests.log" 2>&1
  rc=$?
  total=$(grep -oE 'tests failed out of [0-9]+' "$out/gpu_tests.log" | grep -oE '[0-9]+$' | tail -1)
  bad=$(grep -oE '[0-9]+ tests failed' "$out/gpu_tests.log" | grep -oE '^[0-9]+' | tail -1)
  skipped=$(grep -cE '\*\*\*Skipped|\[  SKIPPED \]' "$out/gpu_tests.log")
  if [[ $rc == 0 && ${total:-0} -gt 0 && $skipped == 0 ]]; then
    note "gpu tests: all ${total} passed, none skipped ($((SECONDS - t)) s)"
  elif [[ $rc == 0 && $skipped -gt 0 ]]; then
    fail "gpu tests: FAILED: $skipped skipped on a machine with a GPU ($(grep -m1 -E 'Skipped|SKIPPED' -A1 "$out/gpu_tests.log" | tr '\n' ' ' | cut -c1-200))"
  else
    fail "gpu tests: FAILED (ctest exit $rc; ${bad:-?} of ${total:-?} failed; $((SECONDS - t)) s): $(sed -n '/The following tests FAILED/,$p' "$out/gpu_tests.log" | grep -oE '[A-Za-z0-9_]+\.[A-Za-z0-9_]+ \((Failed|Timeout|[A-Za-z ]+)\)' | head -4 | tr '\n' ' ')$(grep -m1 -oE 'C\+\+ exception with description "[^"]{0,160}' "$out/gpu_tests.log" | sed 's/^/; first: /')"
  fi
  # The figures the parity tests print (tests/gpu).
  while read -r l; do note "   $l"; done < <(grep -E '^[0-9]+: (first 100 steps|2e4 steps):' "$out/gpu_tests.log" | sed 's/^[0-9]*: //' | head -6)
fi

# 3. The bench: GPU and CPU on the same collision and the same steps at each size.
field() { python3 -c "import json,sys; print(json.loads(open(sys.argv[1]).read().splitlines()[int(sys.argv[2])]).get(sys.argv[3], ''))" "$out/bench.jsonl" "$2" "$1" 2>/dev/null; }
touch "$out/bench.jsonl" "$out/bench.err"
# bench LABEL LIMIT ARGS...: one run, its JSON as one line of bench.jsonl; prints its line's index
# (-1: no result).
bench() {
  local label=$1 lim=$2; shift 2
  local left=$((deadline - SECONDS - 5))
  if ((left < 15)); then echo "$label: not run (out of time)" >>"$out/bench.err"; echo -1; return; fi
  echo "== $label: dustagg bench $*" >>"$out/bench.err"
  local json index
  index=$(wc -l <"$out/bench.jsonl")
  json=$(timeout "$(limit "$lim")" "$bin" bench "$@" --json 2>>"$out/bench.err")
  if python3 -c "import json,sys; j=json.loads(sys.argv[1]); j['check_run']=sys.argv[2]; print(json.dumps(j, separators=(',',':')))" \
       "$json" "$label" >>"$out/bench.jsonl" 2>>"$out/bench.err"; then
    echo "$index"
  else
    echo "$label: no result (exit or timeout)" >>"$out/bench.err"; echo -1
  fi
}
fmt_rate() { python3 -c "import sys; v=sys.argv[1]; print(f'{float(v):.3e}' if v else 'none')" "$1"; }
if [[ $dry == 1 ]]; then
  sizes=(10000 100000); steps=(200 20)
else
  # 500 steps at 1e6: the download at the end of run() (~0.6 GB) stays a small part of the time.
  sizes=(10000 100000 1000000); steps=(2000 1000 500)
fi
# Other sizes and steps (total monomers; to try the script itself): GPU_CHECK_SIZES="10000" GPU_CHECK_STEPS="20".
[[ -n ${GPU_CHECK_SIZES:-} ]] && read -r -a sizes <<<"$GPU_CHECK_SIZES"
[[ -n ${GPU_CHECK_STEPS:-} ]] && read -r -a steps <<<"$GPU_CHECK_STEPS"
gpu_1e6=""
for k in "${!sizes[@]}"; do
  n=${sizes[$k]} s=${steps[$k]} m=$((sizes[k] / 2))
  label=$(python3 -c "import sys,math; print(f'1e{round(math.log10(int(sys.argv[1])))}')" "$n")
  first=${first:-$label}
  c=$(bench "cpu $label" 240 --threads "$cores" --monomers "$m" --steps "$s")
  rc_cpu=$( ((c >= 0)) && fmt_rate "$(field particle_steps_per_s "$c")" || echo none)
  hc=$( ((c >= 0)) && field state_hash "$c")
  setup_cpu=$( ((c >= 0)) && field setup_s "$c" | cut -c1-5)
  if [[ $dry == 1 ]]; then
    note "bench $label monomers, $s steps: cpu ($cores threads) $rc_cpu particle-steps/s (set-up ${setup_cpu:-?} s, hash ${hc:-none}); gpu not run (dry run)"
    [[ $rc_cpu == none ]] && fail "bench $label: the CPU run gave no result (see bench.err)"
    continue
  fi
  g=$(bench "gpu $label" 120 --device gpu --monomers "$m" --steps "$s")
  rg=$( ((g >= 0)) && field particle_steps_per_s "$g")
  hg=$( ((g >= 0)) && field state_hash "$g")
  ratio=$(python3 -c "import sys; g,c=sys.argv[1:3]; print(f'{float(g)/float(c):.1f}x' if g and c else '?')" "$rg" "$( ((c >= 0)) && field particle_steps_per_s "$c")")
  note "bench $label monomers, $s steps: gpu $(fmt_rate "$rg") particle-steps/s, cpu ($cores threads) $rc_cpu: gpu/cpu $ratio (set-up ${setup_cpu:-?} s)"
  if [[ -n $hg && $hg == "$hc" ]]; then note "   state hash: gpu = cpu ($hg): bit for bit"
  else fail "   state hash: gpu ${hg:-none}, cpu ${hc:-none}: DIFFERENT"; fi
  if [[ $n == 100000 ]]; then
    g2=$(bench "gpu $label again" 120 --device gpu --monomers "$m" --steps "$s")
    hg2=$( ((g2 >= 0)) && field state_hash "$g2")
    if [[ -n $hg2 && $hg2 == "$hg" ]]; then note "   again on the gpu: the same hash (deterministic)"
    else fail "   again on the gpu: hash ${hg2:-none} against ${hg:-none}: NOT deterministic"; fi
  fi
  [[ $n == 1000000 ]] && gpu_1e6=$rg
done
if [[ $dry == 0 ]]; then
  note "goal 1e9 particle-steps/s at 1e6 monomers: $(python3 -c "import sys; g=sys.argv[1]; print(('met' if float(g) >= 1e9 else f'NOT met ({float(g)/1e9:.2f} of it)') if g else 'not measured')" "$gpu_1e6")"
fi
# The CPU-side instantiation of the GPU kernels, where this build has it (issue 29): its hash
# must be the CPU engine's at the first size.
if "$bin" bench --help 2>/dev/null | grep -q host-kernels; then
  h=$(bench "host-kernels $first" 240 --device host-kernels --threads "$cores" --monomers $((sizes[0] / 2)) --steps "${steps[0]}")
  c0=$(python3 -c "import json,sys; [print(j.get('state_hash','')) for j in map(json.loads, open(sys.argv[1])) if j.get('check_run')==sys.argv[2]]" "$out/bench.jsonl" "cpu $first" 2>/dev/null | head -1)
  hh=$( ((h >= 0)) && field state_hash "$h")
  if [[ -n $hh && $hh == "$c0" ]]; then note "host-kernels $first: the CPU engine's state hash ($hh)"
  else fail "host-kernels $first: hash ${hh:-none} against the CPU engine's ${c0:-none}: DIFFERENT"; fi
fi
finish
