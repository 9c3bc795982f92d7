#!/usr/bin/env bash
# Seeded mutation test of the inputs (issue 17): tests/fuzz/mutate_inputs.py.
set -uo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
/usr/bin/python3 "$src/tests/fuzz/mutate_inputs.py" "$bin" "$w" 17
