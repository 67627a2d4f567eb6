#!/usr/bin/env bash
# Installs the Debian 12 packages manitour needs, only those that are missing.
# A second run checks with dpkg-query and installs nothing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libmujoco-dev libeigen3-dev liburdfdom-dev libassimp-dev libompl-dev libosmesa6-dev ffmpeg
  libqhull-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libyaml-cpp-dev libcli11-dev
  libfmt-dev libtbb-dev liborocos-kdl-dev clang-format
  libjs-three chromium nodejs  # the report's 3D view (three.js inlined) and its browser tests
  firefox-esr xvfb xauth libgl1-mesa-dri  # Firefox's test (WebGL with llvmpipe in a virtual X server)
  # The Python module (python/), its tests and the Dask sweep, for Debian's /usr/bin/python3.
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-distributed
  python3-matplotlib
)
# `install_deps.sh fuzz`: also clang and libFuzzer for the MANITOUR_FUZZ build (`make fuzz`).
if [ "${1:-}" = "fuzz" ]; then
  packages+=(clang libclang-rt-14-dev)
fi
# `install_deps.sh tidy`: also clang-tidy (`make tidy`).
if [ "${1:-}" = "tidy" ]; then
  packages+=(clang-tidy-14)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "manitour: installing ${#missing[@]} Debian package(s): ${missing[*]}" >&2
sudo=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "manitour: error: not root and no sudo; install: ${missing[*]}" >&2; exit 2; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
