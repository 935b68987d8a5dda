#!/usr/bin/env bash
# Installs the Debian packages cubsim needs (only the missing ones), then configures and builds
# into build/. Safe to run again: it is quick when nothing changed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

packages=(
  build-essential cmake pkg-config clang git python3
  libode-dev libeigen3-dev libopencv-dev libosmesa6-dev
  libboost-dev libboost-filesystem-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libspdlog-dev nlohmann-json3-dev
  libsndfile1-dev libfftw3-dev espeak-ng libsamplerate0-dev libespeak-ng-dev
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]})); then
  echo "setup.sh: installing ${missing[*]}"
  sudo=()
  if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
fi

if [[ ! -f build/CMakeCache.txt ]]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo ${CUBSIM_CMAKE_ARGS:-}
fi
cmake --build build --parallel "$(nproc)"
