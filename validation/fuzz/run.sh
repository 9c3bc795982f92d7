#!/usr/bin/env bash
# Coverage-guided fuzzing of dustagg's readers with libFuzzer (clang, AddressSanitizer, UBSan).
# Usage: validation/fuzz/run.sh [SECONDS [READER...]] (default 600 s each for agg checkpoint
# material study). Builds build-fuzz/ with clang, copies the seeds of validation/fuzz/corpus/READER
# (regenerated with `run.sh --seed-corpus` from build/bin/dustagg) into build-fuzz/corpus/READER,
# and fuzzes each reader in turn; findings land in build-fuzz/findings/READER/ (crash-*, leak-*,
# timeout-*), and the script exits 1 if there is any. Needs clang (Debian's clang package:
# `make fuzz-deps`). Reproduce a finding: build-fuzz/bin/fuzz_READER FILE.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
corpus=$root/validation/fuzz/corpus
if [[ ${1:-} == --seed-corpus ]]; then
  # One small file of each kind.
  bin=$root/build/bin/dustagg
  t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
  "$bin" bcca --monomers 16 --seed 1 -o "$t/b.agg" >/dev/null
  "$bin" compress "$t/b.agg" --phi 0.3 --strain-rate 1e-4 --log-every 1 -o "$t/c" --checkpoint-every 1e-9 >/dev/null 2>&1 &
  pid=$!; for _ in $(seq 100); do [[ -f $t/c.checkpoint ]] && break; sleep 0.05; done; kill -TERM $pid; wait $pid || true
  mkdir -p "$corpus"/{agg,checkpoint,material,study}
  cp "$t/b.agg" "$corpus/agg/seed"
  cp "$t/c.checkpoint" "$corpus/checkpoint/seed"
  cp "$root/tests/fuzz/ice.toml" "$corpus/material/seed"
  cp "$root/studies/tiny.toml" "$corpus/study/seed"
  exit 0
fi
seconds=${1:-600}
shift || true
readers=("$@")
[[ ${#readers[@]} -gt 0 ]] || readers=(agg checkpoint material study)
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -g -O1"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DDUSTAGG_ARCH= -DDUSTAGG_CUDA=OFF -DDUSTAGG_BUILD_TESTS=OFF -DDUSTAGG_BUILD_BENCH=OFF \
  -DDUSTAGG_FUZZ=ON >/dev/null
cmake --build build-fuzz --target "${readers[@]/#/fuzz_}" -j "${JOBS:-2}"
found=0
for r in "${readers[@]}"; do
  mkdir -p "build-fuzz/findings/$r" "build-fuzz/corpus/$r"
  cp -n "$corpus/$r"/* "build-fuzz/corpus/$r/" 2>/dev/null || true
  fuzzer=build-fuzz/bin/fuzz_$r
  [[ -x $fuzzer ]] || { echo "run.sh: no fuzzer at $fuzzer (the build above did not make it)" >&2; exit 2; }
  echo "== fuzz_$r for $seconds s"
  # stderr carries the readers' warnings for each input; libFuzzer's own lines start with '#' or '=='.
  "$fuzzer" "build-fuzz/corpus/$r" -max_total_time="$seconds" -max_len=262144 \
    -artifact_prefix="build-fuzz/findings/$r/" -rss_limit_mb=4096 -print_final_stats=1 2>&1 |
    grep -E '^(#[0-9]+ +(INITED|DONE|pulse)|==[0-9]+==|stat::|SUMMARY|Done|MS:|artifact_prefix|Test unit)' || true
  if compgen -G "build-fuzz/findings/$r/*" >/dev/null; then found=1; ls -l "build-fuzz/findings/$r"; fi
done
exit $found
