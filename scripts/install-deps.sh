#!/usr/bin/env bash
# Installs the Debian packages finwing needs; does nothing when all are present.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config make
  libmujoco-dev libqhull-dev libmujoco-samples
  libeigen3-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
  libboost-dev libnlopt-cxx-dev libtbb-dev
  libopenmpi-dev openmpi-bin
  libosmesa6-dev libassimp-dev liblodepng-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  libgtest-dev libgmock-dev libbenchmark-dev
  libssl-dev
  python3 python3-matplotlib python3-numpy
  clang-14 libclang-rt-14-dev clang-tidy-14 clang-format-14 cppcheck llvm-14
  ccache
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
