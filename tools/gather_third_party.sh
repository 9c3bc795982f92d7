#!/usr/bin/env bash
# Gathers into third_party/ the libraries a collision run and the tests need, from the Debian 12
# packages the system build uses (so both builds have the same versions), for machines that have
# only a compiler, CMake and nvcc (a GPU machine; cmake/dependencies.cmake falls back to these
# where the system's are absent). Header-only libraries as headers (fmt in its header-only mode,
# xxHash as xxhash.h), GoogleTest as the sources Debian ships for building it. Each keeps its
# copyright file. Run it after a Debian update of one of them and commit third_party/:
#   tools/gather_third_party.sh          # needs apt-get (downloads the .deb files; installs nothing)
set -euo pipefail
root=$(cd "$(dirname "$(readlink -f "$0")")/.." && pwd)
dest=$root/third_party
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# directory in third_party/ | Debian package | what of it (paths inside the package)
specs=(
  "cli11|libcli11-dev|usr/include/CLI"
  "tomlplusplus|libtomlplusplus-dev|usr/include/toml++"
  "nlohmann_json|nlohmann-json3-dev|usr/include/nlohmann"
  "fmt|libfmt-dev|usr/include/fmt"
  "xxhash|libxxhash-dev|usr/include/xxhash.h"
  "googletest|googletest|usr/src/googletest/CMakeLists.txt usr/src/googletest/googletest/CMakeLists.txt usr/src/googletest/googletest/cmake usr/src/googletest/googletest/include usr/src/googletest/googletest/src"
)

cd "$work"
pkgs=()
for s in "${specs[@]}"; do IFS='|' read -r _ pkg _ <<<"$s"; pkgs+=("$pkg"); done
# apt's sandbox user must be able to write here.
chmod 777 "$work"
apt-get download -qq "${pkgs[@]}" 2>&1 | grep -v 'unsandboxed' || true

rm -rf "$dest"
mkdir -p "$dest"
{
  echo "# third_party"
  echo
  echo "Copies of the libraries that a collision run and the tests need, for machines that have only a"
  echo "compiler, CMake and nvcc (cmake/dependencies.cmake uses them where the system's are absent;"
  echo "\`-DDUSTAGG_BUNDLED_DEPS=ON\` always, \`OFF\` never). Made by \`tools/gather_third_party.sh\` from"
  echo "the Debian 12 packages the system build uses; do not edit by hand. Each folder has the"
  echo "package's copyright file (COPYRIGHT)."
  echo
  echo "| folder | Debian package | version | taken |"
  echo "|---|---|---|---|"
} >"$dest/README.md"

for s in "${specs[@]}"; do
  IFS='|' read -r dir pkg paths <<<"$s"
  deb=$(ls "$work"/"${pkg}"_*.deb)
  version=$(dpkg-deb -f "$deb" Version)
  x=$work/x-$pkg
  dpkg-deb -x "$deb" "$x"
  if [[ $dir == googletest ]]; then
    for p in $paths; do
      rel=${p#usr/src/googletest/}
      mkdir -p "$dest/$dir/$(dirname "$rel")"
      cp -a "$x/$p" "$dest/$dir/$rel"
    done
  else
    mkdir -p "$dest/$dir/include"
    for p in $paths; do cp -a "$x/$p" "$dest/$dir/include/"; done
  fi
  cp "$x/usr/share/doc/$pkg/copyright" "$dest/$dir/COPYRIGHT"
  echo "| $dir | $pkg | $version | ${paths//usr\/src\/googletest\//} |" >>"$dest/README.md"
done
echo "third_party/: $(du -sh "$dest" | cut -f1), $(find "$dest" -type f | wc -l) files"
