#!/usr/bin/env bash
# Coverage-guided fuzzing of dustagg's readers with libFuzzer (clang, AddressSanitizer, UBSan).
# Usage: validation/fuzz/run.sh [SECONDS] (default 600). Builds build-fuzz/ with clang, seeds the
# corpus from validation/fuzz/corpus (regenerated with `run.sh --seed-corpus` from build/bin/dustagg)
# and fuzzes; findings land in build-fuzz/findings/ (crash-*, leak-*, timeout-*).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
corpus=$root/validation/fuzz/corpus
if [[ ${1:-} == --seed-corpus ]]; then
  # One small file of each kind, prefixed by the byte that selects its reader.
  bin=$root/build/bin/dustagg
  t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
  "$bin" bcca --monomers 16 --seed 1 -o "$t/b.agg" >/dev/null
  "$bin" compress "$t/b.agg" --phi 0.3 --strain-rate 1e-4 --log-every 1 -o "$t/c" --checkpoint-every 1e-9 >/dev/null 2>&1 &
  pid=$!; for _ in $(seq 100); do [[ -f $t/c.checkpoint ]] && break; sleep 0.05; done; kill -TERM $pid; wait $pid || true
  { printf '\x00'; cat "$t/b.agg"; } >"$corpus/agg"
  { printf '\x01'; cat "$t/c.checkpoint"; } >"$corpus/checkpoint"
  { printf '\x02'; cat "$root/tests/fuzz/ice.toml"; } >"$corpus/material"
  { printf '\x03'; cat "$root/studies/tiny.toml"; } >"$corpus/study"
  exit 0
fi
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -g -O1"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DDUSTAGG_ARCH= -DDUSTAGG_BUILD_TESTS=OFF -DDUSTAGG_BUILD_BENCH=OFF -DDUSTAGG_FUZZ=ON >/dev/null
cmake --build build-fuzz --target fuzz_readers -j "${JOBS:-2}"
mkdir -p build-fuzz/findings build-fuzz/corpus
cp -n "$corpus"/* build-fuzz/corpus/ 2>/dev/null || true
build-fuzz/validation/fuzz/fuzz_readers build-fuzz/corpus -max_total_time="${1:-600}" -max_len=262144 \
  -artifact_prefix=build-fuzz/findings/ -rss_limit_mb=4096
