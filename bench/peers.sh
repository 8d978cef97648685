#!/usr/bin/env bash
# Installs the tools the benchmark compares ppfx with, from Debian, when they are missing: libvips-tools (vips),
# imagemagick (convert, mogrify), openimageio-tools (oiiotool), ffmpeg, pfstools and pfstmo (pfsin, pfsout*,
# pfstmo_reinhard02), and python3 for the harness itself. Idempotent: one dpkg query when everything is there.
# A package that apt cannot find or install is skipped with a message; the harness then leaves that peer out.
# Run as root, or with sudo available.      bash bench/peers.sh
set -uo pipefail

packages=(python3 libvips-tools imagemagick openimageio-tools ffmpeg pfstools pfstmo)

installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

missing=()
for p in "${packages[@]}"; do
  installed "$p" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "bench peers: all installed (${packages[*]})"
  exit 0
fi

if ! command -v apt-get >/dev/null 2>&1; then
  echo "bench peers: no apt-get here; missing ${missing[*]}: the harness leaves those peers out" >&2
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO="sudo"
  else
    echo "bench peers: not root and no sudo; missing ${missing[*]}: the harness leaves those peers out" >&2
    exit 0
  fi
fi
export DEBIAN_FRONTEND=noninteractive
echo "bench peers: installing ${missing[*]}" >&2
$SUDO apt-get update -qq || echo "bench peers: apt-get update failed; trying the cached package lists" >&2

# Only what this system's apt knows; one transaction for those, then one by one if that transaction fails.
available=()
for p in "${missing[@]}"; do
  if apt-cache show "$p" >/dev/null 2>&1; then
    available+=("$p")
  else
    echo "bench peers: skipping $p: not in this system's apt sources" >&2
  fi
done
if [ ${#available[@]} -gt 0 ]; then
  if ! $SUDO apt-get install -y -qq --no-install-recommends "${available[@]}" >/dev/null; then
    for p in "${available[@]}"; do
      $SUDO apt-get install -y -qq --no-install-recommends "$p" >/dev/null ||
        echo "bench peers: skipping $p: apt-get install failed" >&2
    done
  fi
fi
for p in "${packages[@]}"; do
  installed "$p" || echo "bench peers: $p is not installed; the harness leaves it out" >&2
done
exit 0
