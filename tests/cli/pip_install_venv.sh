#!/usr/bin/env bash
# Issue 32: the package installs the usual way, `pip install ./python`, offline (--no-index
# --no-build-isolation: Debian's setuptools and pybind11), into a fresh virtual environment made
# with --system-site-packages (Debian's numpy, pandas, matplotlib); then `import dustagg` works
# from any directory and its bindings run a collision that matches the command line's.
# The bindings are those build/ made (build/python/dustagg/_core*.so beside build/bin): setup.py
# packages them (DUSTAGG_PREBUILT_CORE), so this checks the packaging in seconds;
# tests/validation/pip_install_build.sh lets pip compile them.
set -euo pipefail
bin=$(readlink -f "$1"); src=$(readlink -f "$2")
core=$(ls "$(dirname "$bin")"/../python/dustagg/_core*.so)
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# pip builds in the tree it is given (setuptools writes build/ and *.egg-info there): a copy of the
# package, and of the CMakeLists.txt its version comes from.
mkdir "$w/src"
tar -C "$src" --exclude=node_modules --exclude=./python/build --exclude='*.egg-info' --exclude=__pycache__ \
    -cf - CMakeLists.txt python | tar -C "$w/src" -xf -
/usr/bin/python3 -m venv --system-site-packages "$w/venv"
( cd "$w/src" && DUSTAGG_PREBUILT_CORE=$core "$w/venv/bin/pip" install -q --no-index --no-build-isolation ./python ) \
  >"$w/pip.log" 2>&1 || { cat "$w/pip.log"; fail "pip install ./python"; }
rm -rf "$w/src"   # the installed package must not need the tree it came from
"$bin" cpe --radius 5 --phi 0.5 --seed 3 -o "$w/s.agg" >/dev/null 2>&1
"$bin" collide "$w/s.agg" --velocity 10 --seed 5 --end-coefficient 200 -q -o "$w/cli" >/dev/null 2>&1
cd /
env -u PYTHONPATH "$w/venv/bin/python" - "$w" <<'PY' || fail "the installed package"
import os, sys
import dustagg, dustagg.core, dustagg.report.viewer as viewer
w = sys.argv[1]
site = os.path.join(w, "venv", "lib")
for m in (dustagg, dustagg.core, viewer):
    assert os.path.abspath(m.__file__).startswith(site), f"{m.__name__} imported from {m.__file__}, not the venv"
run = dustagg.core.collide(os.path.join(w, "s.agg"), os.path.join(w, "py"), velocity=10, seed=5, end_coefficient=200,
                           progress=False)
diff = dustagg.compare_summaries(run.summary, dustagg.read_summary(os.path.join(w, "cli")), ignore=dustagg.files.RUN_SPECIFIC)
assert diff == [], f"the installed bindings' collision differs from the command line's in {diff}"
print(f"ok: dustagg {dustagg.core.version} from {os.path.dirname(dustagg.__file__)}; its collision matches "
      f"`dustagg collide` ({run.summary['outcome']}, f_gro {run.summary['f_gro']:.4f}); "
      f"viewer script packaged: {os.path.isfile(viewer.BUNDLE)}")
PY
