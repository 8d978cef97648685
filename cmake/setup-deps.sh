#!/usr/bin/env bash
# Installs the Debian packages ppfx builds, tests and runs with, when any is missing. Idempotent and quiet when
# everything is there (one dpkg query). Run as root, or with sudo available.
set -euo pipefail

packages=(
  cmake ninja-build pkg-config g++ clang libclang-rt-14-dev
  libglm-dev libopenimageio-dev openimageio-tools nlohmann-json3-dev
  libpng-dev libjpeg62-turbo-dev libtiff-dev libopenexr-dev
  libegl-dev libgl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0
  libpugixml-dev libcli11-dev libfmt-dev
  libfreetype-dev fonts-dejavu-core libtinygltf-dev assimp-testmodels
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  libglfw3-dev libimgui-dev xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "ppfx setup: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
