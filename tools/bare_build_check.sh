#!/usr/bin/env bash
# Shows that the core and its unit tests build and pass on a machine that has only a compiler,
# CMake and make (as a bare GPU machine has, there with nvcc): a minimal Debian 12 chroot
# (debootstrap --variant=minbase, then g++, cmake and make alone), the checkout copied in, a
# configure that takes CLI11, toml++, nlohmann-json, fmt, xxHash and GoogleTest from third_party/
# and leaves MPI, SQLite, zlib and the Python bindings out (cmake/dependencies.cmake), a build of
# dustagg and test_unit, and the unit tests run. CUDA is off there (the CUDA sources are compiled by
# bench/gpu_check.sh --dry-run with this machine's nvcc). Run as root:
#   tools/bare_build_check.sh [CHROOT_DIR]     # default /work/chroot/bookworm, kept for the next run
# The chroot is made once (about 3 minutes, Debian packages through apt's mirror); the build in it
# has no compiler cache: 12 CPU-minutes (57 minutes of wall time on the shared 2-core VM, 2026-12-22).
set -euo pipefail
root=$(cd "$(dirname "$(readlink -f "$0")")/.." && pwd)
dir=${1:-/work/chroot/bookworm}
jobs=${JOBS:-2}
start=$SECONDS
[[ $(id -u) -eq 0 ]] || { echo "bare_build_check: needs root (debootstrap, chroot)" >&2; exit 2; }
case $dir in "$root"|"$root"/*) echo "bare_build_check: the chroot must be outside the checkout" >&2; exit 2 ;; esac

# 1. The chroot: Debian's minimal base and the three tools, nothing else.
if [[ ! -x $dir/usr/bin/g++ || ! -x $dir/usr/bin/cmake || ! -x $dir/usr/bin/make ]]; then
  command -v debootstrap >/dev/null || apt-get install -y -qq debootstrap >/dev/null
  # The mirror apt uses here (Debian packages are reachable through it).
  mirror=$(grep -rhoE '(URIs:|^deb) +https?://[^ ]*debian[^ ]*' /etc/apt/sources.list /etc/apt/sources.list.d/ 2>/dev/null \
           | grep -v security | head -1 | awk '{print $2}')
  mirror=${mirror:-http://deb.debian.org/debian}
  [[ -x $dir/bin/sh ]] || debootstrap --variant=minbase bookworm "$dir" "$mirror" >/dev/null
  chroot "$dir" /bin/sh -c 'export DEBIAN_FRONTEND=noninteractive; apt-get update -qq &&
    apt-get install -y -qq --no-install-recommends g++ cmake make >/dev/null'
  echo "chroot made in $((SECONDS - start)) s"
fi
# Nothing dustagg builds against may be in it.
for f in usr/include/CLI usr/include/toml++ usr/include/nlohmann usr/include/fmt usr/include/xxhash.h \
         usr/include/gtest usr/src/googletest usr/include/sqlite3.h usr/include/zlib.h usr/include/mpi.h \
         usr/bin/python3 usr/bin/pkg-config usr/bin/nvcc usr/local/cuda; do
  [[ ! -e $dir/$f ]] || { echo "bare_build_check: $dir has /$f: not a bare machine" >&2; exit 1; }
done
echo "chroot: $(chroot "$dir" dpkg-query -W -f='${Package}\n' | wc -l) Debian packages; $(chroot "$dir" g++ --version | head -1); $(chroot "$dir" cmake --version | head -1)"

# 2. The checkout as it is (tracked and untracked files, not the ignored ones), fresh each run.
rm -rf "$dir/src/dustagg" "$dir/build/dustagg"
mkdir -p "$dir/src/dustagg" "$dir/build"
(cd "$root" && git ls-files -co --exclude-standard -z | xargs -0 tar -c --no-recursion -f - 2>/dev/null) \
  | tar -x -C "$dir/src/dustagg"

# 3. Configure, build, test inside (proc for /proc/self/exe and the CPU count).
mountpoint -q "$dir/proc" || mount -t proc proc "$dir/proc"
trap 'umount "$dir/proc" 2>/dev/null || true' EXIT
t=$SECONDS
chroot "$dir" /bin/sh -c "cd /src/dustagg && cmake -S . -B /build/dustagg -DCMAKE_BUILD_TYPE=Release -DDUSTAGG_CUDA=OFF \
  -DDUSTAGG_BUILD_BENCH=OFF" >"$dir/build/configure.log" 2>&1 \
  || { tail -20 "$dir/build/configure.log"; echo "bare_build_check: configure FAILED"; exit 1; }
grep -E '^-- dustagg: (libraries|not built)' "$dir/build/configure.log"
echo "configure: $((SECONDS - t)) s"
t=$SECONDS
chroot "$dir" /bin/sh -c "nice -n 5 cmake --build /build/dustagg -j $jobs --target dustagg test_unit" >"$dir/build/build.log" 2>&1 \
  || { grep -m5 -E 'error|Error' "$dir/build/build.log"; echo "bare_build_check: build FAILED ($dir/build/build.log)"; exit 1; }
echo "build (dustagg, test_unit; -j $jobs, no cache): $((SECONDS - t)) s"
t=$SECONDS
chroot "$dir" /bin/sh -c "cd /build/dustagg && /build/dustagg/bin/test_unit --gtest_brief=1" >"$dir/build/test_unit.log" 2>&1 \
  || { tail -30 "$dir/build/test_unit.log"; echo "bare_build_check: unit tests FAILED"; exit 1; }
tail -1 "$dir/build/test_unit.log"
# The features left out say so (one line, exit status 2).
chroot "$dir" /build/dustagg/bin/dustagg study run /src/dustagg/CMakeLists.txt -o /tmp/x --mpi 2>&1 | head -1 || true
chroot "$dir" /bin/sh -c '/build/dustagg/bin/dustagg bcca --monomers 16 -o /tmp/b16.agg >/dev/null &&
  /build/dustagg/bin/dustagg export /tmp/b16.agg -o /tmp/b16.vtp --encoding zlib' 2>&1 | head -1 || true
# The same bits as the system build: the bench state hash (1000 steps of the 2e4-monomer bench),
# against this machine's build/bin/dustagg where there is one.
hb=$(chroot "$dir" /build/dustagg/bin/dustagg bench --threads "$jobs" --json 2>/dev/null | sed -n 's/.*"state_hash": "\(.*\)".*/\1/p')
if [[ -x $root/build/bin/dustagg ]]; then
  hs=$("$root/build/bin/dustagg" bench --threads "$jobs" --json 2>/dev/null | sed -n 's/.*"state_hash": "\(.*\)".*/\1/p')
  [[ -n $hb && $hb == "$hs" ]] || { echo "bare_build_check: bench state hash $hb here, $hs in build/: DIFFERENT"; exit 1; }
  echo "bench state hash: $hb, the same as build/bin/dustagg's (system libraries)"
else
  echo "bench state hash: $hb (no build/bin/dustagg here to compare with)"
fi
echo "bare_build_check: unit tests pass in a chroot with only g++, cmake and make; total $((SECONDS - start)) s"
