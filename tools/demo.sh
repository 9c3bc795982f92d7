#!/usr/bin/env bash
# The main job on its embedded default: the demo study (studies/demo.toml), end to end, then its
# report. Rerunning resumes: finished tasks are skipped.
set -euo pipefail
bin=build/bin/dustagg
out=${DEMO_OUT:-demo-out}
jobs=${JOBS:-2}
start=$(date +%s)
"$bin" study run studies/demo.toml -o "$out" --jobs "$jobs"
"$bin" report "$out" >/dev/null
echo "demo finished in $(( $(date +%s) - start )) s; open $(readlink -f "$out")/index.html"
