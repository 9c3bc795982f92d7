#!/usr/bin/env bash
# Issue 32, validation (compiles the library, minutes on 2 cores): `pip install ./python` from a
# copy of the tree with no build in it, as a new user would, offline, into a fresh venv; then
# `import dustagg` (its bindings included) works from another directory.
set -euo pipefail
src=$(readlink -f "$2")   # $1, the program, is not used: pip builds its own
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
mkdir "$w/src"
tar -C "$src" --exclude=./.git --exclude='./build*' --exclude=node_modules --exclude=./python/build \
    --exclude='*.egg-info' --exclude=__pycache__ --exclude=./demo-out --exclude=./out -cf - . | tar -C "$w/src" -xf -
/usr/bin/python3 -m venv --system-site-packages "$w/venv"
start=$(date +%s)
( cd "$w/src" && "$w/venv/bin/pip" install -q --no-index --no-build-isolation ./python ) >"$w/pip.log" 2>&1 \
  || { tail -30 "$w/pip.log"; echo "FAIL: pip install ./python"; exit 1; }
cd /
env -u PYTHONPATH "$w/venv/bin/python" -c "import dustagg, dustagg.core; print('ok: pip install ./python built', dustagg.core.__file__ and dustagg.core._core.__file__)" \
  || { echo "FAIL: import dustagg after pip install"; exit 1; }
echo "pip install ./python (the bindings compiled) took $(( $(date +%s) - start )) s"
