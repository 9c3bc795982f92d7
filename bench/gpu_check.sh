#!/usr/bin/env bash
# Everything the CUDA backend must show that needs a GPU, in one run of under 10 minutes (for a
# 15-minute GPU turn): a CUDA build, the gpu-labelled parity tests (tests/gpu), the bench state
# hash on the GPU against the CPU engine's (equal: the backends agree bit for bit over 800 steps
# of the bench collision), and the speed of `bench --device gpu` on a 1e6-monomer collision
# against `bench --threads <cores>` on the same node. Usage: bench/gpu_check.sh [build-dir]
# Results go to $OUT (or build-dir/gpu_check): the JSON of each bench, the test log, summary.txt.
# Each stage has a time limit so that the whole stays within 10 minutes on a 16-core GPU node.
set -uo pipefail
root=$(cd "$(dirname "$(readlink -f "$0")")/.." && pwd)
build=${1:-$root/build-cuda}
out=${OUT:-$build/gpu_check}
mkdir -p "$build" "$out"
nvcc=$(command -v nvcc || echo /usr/local/cuda/bin/nvcc)
cores=$(nproc)
export CUDA_MODULE_LOADING=EAGER  # module loading at start-up, not inside the first timed step
summary=()
note() { summary+=("$1"); echo "== $1"; }
start=$SECONDS

nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt" \
  || { echo "gpu_check: no GPU visible (nvidia-smi failed)"; exit 1; }

# 1. Build (only what the checks run).
if cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDUSTAGG_CUDA=ON -DCMAKE_CUDA_COMPILER="$nvcc" \
     -DDUSTAGG_BUILD_BENCH=OFF >"$out/build.log" 2>&1 \
   && cmake --build "$build" -j "$cores" --target dustagg test_gpu >>"$out/build.log" 2>&1; then
  note "build: ok ($((SECONDS - start)) s)"
else
  note "build: FAILED (see $out/build.log)"; printf '%s\n' "${summary[@]}" >"$out/summary.txt"; exit 1
fi
bin=$build/bin/dustagg

# 2. Parity tests (bit for bit against the reference stepper; the bench collision's forces and
# torques over 100 steps; outcome and energy channels after 2e4 steps).
t=$SECONDS
if timeout 300 "$build/bin/test_gpu" --gtest_output="xml:$out/test_gpu.xml" >"$out/test_gpu.log" 2>&1; then
  note "gpu tests: all passed ($((SECONDS - t)) s)"
else
  note "gpu tests: FAILED ($(grep -c '^\[  FAILED  \]' "$out/test_gpu.log") lines; see $out/test_gpu.log)"
fi
grep -E "^(first 100 steps|2e4 steps):" "$out/test_gpu.log" | while read -r line; do echo "   $line"; done
summary+=("$(grep -E "^(first 100 steps|2e4 steps):" "$out/test_gpu.log" | sed 's/^/   /')")

# 3. Same bits: the bench state hash after 800 steps, GPU against this node's CPU engine.
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
timeout 120 "$bin" bench --device gpu --steps 800 --json >"$out/hash_gpu.json" 2>"$out/hash_gpu.err"
timeout 120 "$bin" bench --threads "$cores" --steps 800 --json >"$out/hash_cpu.json" 2>"$out/hash_cpu.err"
hg=$(field "$out/hash_gpu.json" state_hash 2>/dev/null || echo "none: $(head -c 200 "$out/hash_gpu.err")")
hc=$(field "$out/hash_cpu.json" state_hash 2>/dev/null || echo none)
if [[ "$hg" == "$hc" ]]; then note "bench hash (800 steps): gpu $hg = cpu $hc: bit for bit"
else note "bench hash (800 steps): gpu $hg, cpu $hc: DIFFERENT"; fi

# 4. Speed on 1e6 monomers (two phi ~ 0.4 bench spheres of 5e5 each).
timeout 200 "$bin" bench --device gpu --monomers 500000 --steps "${GPU_STEPS:-500}" --json >"$out/speed_gpu.json" 2>"$out/speed_gpu.err"
timeout 200 "$bin" bench --threads "$cores" --monomers 500000 --steps "${CPU_STEPS:-50}" --json >"$out/speed_cpu.json" 2>"$out/speed_cpu.err"
pg=$(field "$out/speed_gpu.json" particle_steps_per_s 2>/dev/null || echo 0)
pc=$(field "$out/speed_cpu.json" particle_steps_per_s 2>/dev/null || echo 0)
eg=$(field "$out/speed_gpu.json" energy_error_rel 2>/dev/null || echo nan)
note "$(python3 -c "import sys; g,c=float(sys.argv[1]),float(sys.argv[2]); print(f'speed, 1e6 monomers: gpu {g:.3e} particle-steps/s, cpu ({sys.argv[3]} threads) {c:.3e}: {g/c if c else 0:.1f}x; goal 1e9: ' + ('met' if g >= 1e9 else 'NOT met'))" "$pg" "$pc" "$cores") (gpu energy error $eg)"

note "total $((SECONDS - start)) s"
printf '%s\n' "${summary[@]}" >"$out/summary.txt"
echo; echo "summary ($out/summary.txt):"; cat "$out/summary.txt"
